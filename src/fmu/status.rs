//! The outcome of a call, in the core's words: [`Status`], ordered from best to worst. Each
//! standard converts it to its C enum at its boundary only (`fmi2Status`, `fmi3Status`, whose
//! first five values are these).

/// How a call went. Statuses only worsen: an instance's [`super::Phase`] follows the worst one
/// ([`super::instance::Instance::fail_to`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    /// Done.
    Ok,
    /// Done, with a warning in the log.
    Warning,
    /// Not done; the instance can go on as the standard allows (a step that failed).
    Discard,
    /// Not done; the instance is in the Error phase.
    Error,
    /// Not done; the instance is unusable (only freeing it is legal).
    Fatal,
}

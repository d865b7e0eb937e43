//! The encoding of model states inside serialized FMU states: what [`super::Model::save`] and
//! [`super::Model::restore`] implementations use. Bincode with fixed-width integers and a size
//! limit, so that a garbage length cannot make a decoder allocate unboundedly.
use serde::{Deserialize, Serialize};

/// The codec, shared with the core's own snapshot format.
pub(crate) fn codec() -> impl bincode::Options {
    use bincode::Options;
    bincode::DefaultOptions::new()
        .with_fixint_encoding()
        .with_limit(64 << 20)
}

/// Encodes a model's state (for [`super::Model::save`]).
pub fn encode<T: Serialize>(value: &T) -> Vec<u8> {
    use bincode::Options;
    codec().serialize(value).unwrap_or_default()
}

/// Decodes a model's state (for [`super::Model::restore`]); the error names what is wrong.
pub fn decode<T: for<'de> Deserialize<'de>>(bytes: &[u8]) -> Result<T, String> {
    use bincode::Options;
    codec()
        .deserialize(bytes)
        .map_err(|e| format!("corrupt model state: {e}"))
}

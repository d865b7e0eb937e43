//! Fixed-step classical Runge-Kutta (RK4), kept outside the models (Fossen's MSS style).
use nalgebra::SVector;

/// The most integration steps one FMI call takes (about 2-3 s of the plant's RK4 steps or the
/// controller's inner steps on the slowest machine measured), so that no setting makes a call
/// hang or allocate without bound.
pub const MAX_STEPS_PER_CALL: f64 = 1e6;

/// Refuses a `span` of time (`what`: "a communication step", ...) that takes more than `max`
/// `steps` ("steps", "inner steps") of the setting `name = step`, naming it. Inlined: on every
/// `fmi2DoStep`, the test is one division and one comparison; the message is out of line.
#[inline]
pub fn check_span(
    what: &str,
    span: f64,
    steps: &str,
    name: &str,
    step: f64,
    max: f64,
) -> Result<(), String> {
    let n = span / step;
    if n > max {
        return Err(too_many_steps(what, span, n, steps, name, step, max));
    }
    Ok(())
}

/// The message of [`check_span`].
#[cold]
fn too_many_steps(
    what: &str,
    span: f64,
    n: f64,
    steps: &str,
    name: &str,
    step: f64,
    max: f64,
) -> String {
    format!(
        "{what} of {span:e} s is {n:.3e} {steps} of {name} = {step:e} s, more than the {max:e} \
         one call takes: take smaller steps or a larger {name}"
    )
}

/// One RK4 step of `x_dot = f(t, x)` from `t` over `h`.
pub fn rk4_step<const N: usize>(
    f: impl Fn(f64, &SVector<f64, N>) -> SVector<f64, N>,
    t: f64,
    x: &SVector<f64, N>,
    h: f64,
) -> SVector<f64, N> {
    let k1 = f(t, x);
    rk4_step_from(f, t, x, h, k1)
}

/// One RK4 step given its first stage `k1 = f(t, x)` (when the caller has it anyway).
pub fn rk4_step_from<const N: usize>(
    f: impl Fn(f64, &SVector<f64, N>) -> SVector<f64, N>,
    t: f64,
    x: &SVector<f64, N>,
    h: f64,
    k1: SVector<f64, N>,
) -> SVector<f64, N> {
    let k2 = f(t + 0.5 * h, &(x + 0.5 * h * k1));
    let k3 = f(t + 0.5 * h, &(x + 0.5 * h * k2));
    let k4 = f(t + h, &(x + h * k3));
    x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
}

/// The right-hand side of `x_dot = f(t, x)` at the four stages of one RK4 step, named by their
/// index rather than their time: stage 0 at `t`, 1 and 2 at `t + h/2`, 3 at `t + h`. A caller
/// whose `f` holds time-dependent inputs per stage (the plant's thrust) picks them by index
/// instead of comparing times, and an `#[inline(always)]` implementation is inlined at all
/// three call sites (a closure cannot be marked so on stable Rust).
pub trait Stages<const N: usize> {
    /// `f(t_i, x)` at stage `i` (1, 2 or 3; the caller gives stage 0 as `k1`).
    fn stage(&mut self, i: usize, x: &SVector<f64, N>) -> SVector<f64, N>;
}

/// [`rk4_step_from`] with the right-hand side by stage: the same sums in the same order, so
/// the same result bit for bit when `f.stage(i, x)` is `f(t_i, x)`.
#[inline(always)]
pub fn rk4_step_stages<const N: usize>(
    f: &mut impl Stages<N>,
    x: &SVector<f64, N>,
    h: f64,
    k1: SVector<f64, N>,
) -> SVector<f64, N> {
    let k2 = f.stage(1, &(x + 0.5 * h * k1));
    let k3 = f.stage(2, &(x + 0.5 * h * k2));
    let k4 = f.stage(3, &(x + h * k3));
    x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
}

/// The inner steps that cover `[t, t + h]` with steps of at most `dt`: `(count, size)`.
/// Equal sizes, so a communication step that is a multiple of `dt` lands on the `dt` grid.
pub fn inner_steps(h: f64, dt: f64) -> (usize, f64) {
    let n = ((h / dt) - 1e-9).ceil().max(1.0) as usize;
    (n, h / n as f64)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector2;

    #[test]
    fn harmonic_oscillator_fourth_order() {
        // x'' = -x from (1, 0): after 2 pi the error of RK4 scales with h^4.
        let f = |_t: f64, x: &Vector2<f64>| Vector2::new(x[1], -x[0]);
        let err = |n: usize| {
            let h = 2.0 * std::f64::consts::PI / n as f64;
            let mut x = Vector2::new(1.0, 0.0);
            for k in 0..n {
                x = rk4_step(f, k as f64 * h, &x, h);
            }
            (x - Vector2::new(1.0, 0.0)).norm()
        };
        let ratio = err(100) / err(200);
        assert!((ratio - 16.0).abs() < 1.0, "convergence ratio {ratio}");
    }

    #[test]
    fn inner_steps_cover_the_interval() {
        assert_eq!(inner_steps(0.01, 0.001).0, 10);
        assert_eq!(inner_steps(0.0105, 0.001).0, 11);
        assert_eq!(inner_steps(0.0001, 0.001).0, 1);
    }
}

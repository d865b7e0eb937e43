//! The error transformation of paper Eqs. 5 and 8 with its exact partial derivatives
//! (`docs/controller.md`: the error transformation), per axis.
//!
//! `theta = 2 e / ((1 + delta) rho) + c`, `sigma = artanh(theta)`,
//! `sigma_r = eps sign(sigma) (|sigma| - sigma_max)^2` outside the band `|sigma| <= sigma_max`
//! and 0 inside it, so that `sigma_r_dot = r1 + r2 e_dot` (Eq. 11) with
//!
//! ```text
//! g  = 2 eps max(|sigma| - sigma_max, 0) / (1 - theta^2)
//! r2 = g 2 / ((1 + delta) rho)            = d sigma_r / d e
//! r1 = -g (theta - c) rho_dot / rho       = d sigma_r / d t
//! ```
//!
//! The paper's printed `r1`, `r2` (after Eq. 11) are for `delta = 1`, carry `rho` where
//! `rho_dot` belongs, and use `sigma - sign(sigma) sigma_max`, which for `sigma < 0` is
//! `-(|sigma| - sigma_max)` times the wrong sign; the forms above are the derivatives of Eq. 8
//! and are checked against finite differences below.

/// Largest `|theta|` used: outside the funnel `theta` is clamped here (no infinite `artanh`).
pub const THETA_MAX: f64 = 1.0 - 1e-9;

/// The constants of the transformation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transformation {
    /// Overshoot parameter `delta` in (0, 1].
    pub delta: f64,
    /// `sigma_max = artanh(theta_t)`.
    pub sigma_max: f64,
    /// `eps` of Eq. 8.
    pub epsilon: f64,
    /// `theta_t = tanh(sigma_max)`: `|sigma| > sigma_max` exactly where `|theta| > theta_t`.
    theta_t: f64,
}

/// One axis transformed at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Transformed {
    /// `theta` (clamped to `|theta| <= THETA_MAX`).
    pub theta: f64,
    /// `sigma_r` of Eq. 8.
    pub sigma_r: f64,
    /// `d sigma_r / d t`.
    pub r1: f64,
    /// `d sigma_r / d e`, >= 0.
    pub r2: f64,
    /// `sigma_r / r2` in finite form, 0 inside the band.
    pub sigma_r_over_r2: f64,
    /// `r1 / r2 = -e rho_dot / rho` (its limit from outside the band; finite everywhere).
    pub r1_over_r2: f64,
    /// The error has reached the funnel boundary (`|theta_raw| >= 1`).
    pub outside: bool,
}

/// The offset `c` of Eq. 5 from the sign of the initial error.
pub fn offset(delta: f64, e0: f64) -> f64 {
    if e0 >= 0.0 {
        (delta - 1.0) / (1.0 + delta)
    } else {
        (1.0 - delta) / (1.0 + delta)
    }
}

/// `r2 / (r2^2 + eps_r^2)`: stands for `1/r2` in terms that do not vanish with `r2`,
/// and goes to 0 (not infinity) inside the band.
pub fn regularised_reciprocal(r2: f64, eps_r: f64) -> f64 {
    r2 / (r2 * r2 + eps_r * eps_r)
}

impl Transformation {
    /// From `delta`, `theta_t` and `eps` (validated by the caller).
    pub fn new(delta: f64, theta_t: f64, epsilon: f64) -> Self {
        Self {
            delta,
            sigma_max: theta_t.atanh(),
            epsilon,
            theta_t,
        }
    }

    /// Transforms the error `e` with offset `c` against the funnel `rho`, `rho_dot`.
    #[inline(always)]
    #[allow(
        clippy::neg_cmp_op_on_partial_ord,
        reason = "the negated comparisons send a NaN error inside the funnel branch on purpose"
    )]
    pub fn apply(&self, e: f64, c: f64, rho: f64, rho_dot: f64) -> Transformed {
        let scale = 2.0 / ((1.0 + self.delta) * rho); // d theta / d e
        let raw = e * scale + c;
        let outside = raw.is_nan() || raw.abs() >= 1.0;
        let theta = raw.clamp(-THETA_MAX, THETA_MAX);
        // rho_dot / rho: one division for the six axes (the same operands on each; inlined, the
        // compiler forms it once).
        let rate = rho_dot / rho;
        let r1_over_r2 = -e * rate;
        // Inside the band (|theta| <= theta_t, and NaN) the result needs no logarithm.
        let a = theta.abs();
        if !(a > self.theta_t) {
            return Transformed {
                theta,
                r1_over_r2,
                outside,
                ..Default::default()
            };
        }
        let excess = self.excess(a);
        let sign = 1.0f64.copysign(theta); // sign(sigma), theta != 0
        let one_minus_theta2 = 1.0 - theta * theta;
        let g = 2.0 * self.epsilon * excess / one_minus_theta2;
        Transformed {
            theta,
            sigma_r: self.epsilon * sign * excess * excess,
            r1: -g * (theta - c) * rate,
            r2: g * scale,
            sigma_r_over_r2: sign * excess * one_minus_theta2 * (1.0 + self.delta) * rho / 4.0,
            r1_over_r2,
            outside,
        }
    }
}

impl Transformation {
    /// `|sigma| - sigma_max` for `a = |theta|` in `(theta_t, THETA_MAX]`: the difference of
    /// two artanh as one, `artanh(a) - artanh(theta_t) = artanh(d)`,
    /// `d = (a - theta_t) / (1 - a theta_t)` in `(0, 1)`, without the cancellation of the
    /// difference; `artanh(d)` from a polynomial where `d <= 1/4` (98 % of the calls in Case 2's
    /// loop). Beyond, `1 - d` would cancel: `artanh(a) - sigma_max` with
    /// `artanh(a) = 0.5 ln(1 + 2a/(1 - a))` (`1 - a` exact).
    #[inline(always)]
    fn excess(&self, a: f64) -> f64 {
        let d = (a - self.theta_t) / (1.0 - a * self.theta_t);
        if d <= 0.25 {
            artanh_small(d)
        } else {
            0.5 * (2.0 * a / (1.0 - a)).ln_1p() - self.sigma_max
        }
    }

    /// [`Self::apply`] on six axes sharing `rho`, `rho_dot`, equal to it bit for bit: first
    /// `theta` on all six (and nothing more when all are inside the band, as in most steps),
    /// then the excess of `|sigma|` over `sigma_max` where positive, then the rest on all six, selected to zero inside the
    /// band, without a branch: the six chains `excess` -> `g` -> `r2` overlap instead of waiting
    /// on each other, and the caller's reciprocals of `r2` pair up (`divpd`). Case 2's step
    /// 1.8 % faster. Inlined, as [`Self::apply`].
    #[inline(always)]
    pub fn apply6(&self, e: &[f64; 6], c: &[f64; 6], rho: f64, rho_dot: f64) -> [Transformed; 6] {
        let scale = 2.0 / ((1.0 + self.delta) * rho); // d theta / d e
        let rate = rho_dot / rho;
        let raw: [f64; 6] = std::array::from_fn(|i| e[i] * scale + c[i]);
        let theta: [f64; 6] = std::array::from_fn(|i| raw[i].clamp(-THETA_MAX, THETA_MAX));
        let mut out: [Transformed; 6] = std::array::from_fn(|i| Transformed {
            theta: theta[i],
            r1_over_r2: -e[i] * rate,
            outside: raw[i].is_nan() || raw[i].abs() >= 1.0,
            ..Default::default()
        });
        let near: [bool; 6] = std::array::from_fn(|i| theta[i].abs() > self.theta_t);
        if !near.iter().any(|&n| n) {
            return out;
        }
        // (Loops, not `array::map`: that one is not inlined.)
        let mut excess = [0.0; 6];
        for i in 0..6 {
            if near[i] {
                excess[i] = self.excess(theta[i].abs());
            }
        }
        for i in 0..6 {
            let (th, x) = (theta[i], excess[i]);
            let sign = 1.0f64.copysign(th); // sign(sigma), as in `apply`
            let one_minus_theta2 = 1.0 - th * th;
            let g = 2.0 * self.epsilon * x / one_minus_theta2;
            // Selected field by field (blends, not a branch the work would sink into).
            let keep = near[i] && x > 0.0;
            let pick = |v: f64| if keep { v } else { 0.0 };
            out[i].sigma_r = pick(self.epsilon * sign * x * x);
            out[i].r1 = pick(-g * (th - c[i]) * rate);
            out[i].r2 = pick(g * scale);
            out[i].sigma_r_over_r2 =
                pick(sign * x * one_minus_theta2 * (1.0 + self.delta) * rho / 4.0);
        }
        out
    }
}

/// `artanh(d)` for `0 < d <= 1/4` within 2 ulp of std's `atanh`: its series `d + d s Q(s)`, `s = d^2`,
/// `Q(s) = 1/3 + s/5 + s^2/7 + ..` to `s^11/25` (the rest below `s^12/25 < 2e-16 / 2^8`
/// relative).
#[inline(always)]
fn artanh_small(d: f64) -> f64 {
    const Q: [f64; 12] = [
        1.0 / 3.0,
        1.0 / 5.0,
        1.0 / 7.0,
        1.0 / 9.0,
        1.0 / 11.0,
        1.0 / 13.0,
        1.0 / 15.0,
        1.0 / 17.0,
        1.0 / 19.0,
        1.0 / 21.0,
        1.0 / 23.0,
        1.0 / 25.0,
    ];
    // Estrin's scheme: four levels of products instead of Horner's chain of eleven.
    let s = d * d;
    let (s2, s4) = (s * s, (s * s) * (s * s));
    let q03 = (Q[0] + Q[1] * s) + s2 * (Q[2] + Q[3] * s);
    let q47 = (Q[4] + Q[5] * s) + s2 * (Q[6] + Q[7] * s);
    let q8b = (Q[8] + Q[9] * s) + s2 * (Q[10] + Q[11] * s);
    let q = (q03 + s4 * q47) + (s4 * s4) * q8b;
    d + d * (s * q)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::controller::ppf::PerformanceFunction;
    use approx::assert_relative_eq;

    /// A small LCG: reproducible points without a dependency.
    fn uniform(state: &mut u64) -> f64 {
        *state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (*state >> 11) as f64 / (1u64 << 53) as f64
    }

    #[test]
    fn r1_r2_are_the_partial_derivatives() {
        let ppf = PerformanceFunction::new(1.5, 0.5, 40.0, 1.0, 2.0);
        let mut seed = 7;
        let (mut n_in, mut n_out) = (0, 0);
        for &delta in &[1.0, 0.6, 0.25] {
            let tr = Transformation::new(delta, 0.2, 0.3);
            for &e0 in &[0.5, -0.5] {
                let c = offset(delta, e0);
                for _ in 0..400 {
                    let t = 38.0 * uniform(&mut seed) + 0.5;
                    let (rho, rho_dot) = ppf.eval(t);
                    // theta uniformly in (-0.97, 0.97), mapped back to e.
                    let theta = 1.94 * uniform(&mut seed) - 0.97;
                    let e = (theta - c) * (1.0 + delta) * rho / 2.0;
                    let s = |e: f64, t: f64| {
                        let (rho, rho_dot) = ppf.eval(t);
                        tr.apply(e, c, rho, rho_dot).sigma_r
                    };
                    let x = tr.apply(e, c, rho, rho_dot);
                    let (he, ht) = (1e-6, 1e-5);
                    let d_e = (s(e + he, t) - s(e - he, t)) / (2.0 * he);
                    let d_t = (s(e, t + ht) - s(e, t - ht)) / (2.0 * ht);
                    assert_relative_eq!(x.r2, d_e, epsilon = 1e-6, max_relative = 1e-5);
                    assert_relative_eq!(x.r1, d_t, epsilon = 1e-6, max_relative = 1e-4);
                    assert!(x.r2 >= 0.0 && !x.outside);
                    if x.r2 > 0.0 {
                        n_out += 1;
                        assert_relative_eq!(
                            x.sigma_r_over_r2,
                            x.sigma_r / x.r2,
                            max_relative = 1e-10
                        );
                        assert_relative_eq!(
                            x.r1_over_r2,
                            x.r1 / x.r2,
                            max_relative = 1e-9,
                            epsilon = 1e-12
                        );
                        assert_eq!(x.sigma_r.signum(), x.theta.signum());
                    } else {
                        n_in += 1;
                        assert_eq!((x.sigma_r, x.sigma_r_over_r2), (0.0, 0.0));
                    }
                }
            }
        }
        assert!(n_in > 200 && n_out > 1000, "in {n_in}, out {n_out}");
    }

    #[test]
    fn excess_is_the_difference_of_the_artanh() {
        for k in 1..=100_000 {
            let d = k as f64 * 2.5e-6;
            let want = d.atanh();
            let got = artanh_small(d);
            assert!(
                (got - want).abs() <= 2.0 * want * f64::EPSILON,
                "artanh({d}): {got} against {want}"
            );
        }
        for theta_t in [0.3, 0.6, 0.9] {
            let tr = Transformation::new(1.0, theta_t, 1.0);
            for k in 1..=10_000 {
                let a = theta_t + (THETA_MAX - theta_t) * (k as f64 / 10_000.0).powi(3);
                let want = a.atanh() - tr.sigma_max;
                let got = tr.excess(a);
                assert!((got - want).abs() <= 1e-15, "{a}: {got} {want}");
            }
        }
    }

    #[test]
    fn six_at_once_is_the_same() {
        let tr = Transformation::new(0.5, 0.6, 0.8);
        let mut state = 7;
        for k in 0..20_000 {
            // Mostly mixed: some axes inside the band, some beyond it, some outside the funnel.
            let spread = [0.3, 1.0, 2.0][k % 3];
            let e: [f64; 6] = std::array::from_fn(|_| spread * (2.0 * uniform(&mut state) - 1.0));
            let c: [f64; 6] = std::array::from_fn(|i| if i % 2 == 0 { 1.0 / 3.0 } else { -0.2 });
            let (rho, rho_dot) = (0.5 + uniform(&mut state), -uniform(&mut state));
            let six = tr.apply6(&e, &c, rho, rho_dot);
            for i in 0..6 {
                assert_eq!(six[i], tr.apply(e[i], c[i], rho, rho_dot), "{e:?} axis {i}");
            }
        }
        let e = [f64::NAN, 0.0, -0.0, 1e300, -1e300, 0.1];
        let (six, one) = (
            tr.apply6(&e, &[0.0; 6], 1.0, -0.1),
            tr.apply(e[0], 0.0, 1.0, -0.1),
        );
        assert!(six[0].theta.is_nan() && one.theta.is_nan() && six[0].outside && one.outside);
        assert_eq!((six[0].sigma_r, six[0].r2), (one.sigma_r, one.r2));
        for i in 1..6 {
            assert_eq!(six[i], tr.apply(e[i], 0.0, 1.0, -0.1));
        }
    }

    #[test]
    fn sigma_r_is_odd_for_the_symmetric_funnel() {
        let tr = Transformation::new(1.0, 0.1, 0.4);
        for &e in &[0.05, 0.3, 0.9, 1.1] {
            let (p, m) = (tr.apply(e, 0.0, 1.2, -0.05), tr.apply(-e, 0.0, 1.2, -0.05));
            assert_eq!(p.sigma_r, -m.sigma_r);
            assert_eq!(p.r2, m.r2);
            assert_eq!(p.r1, -m.r1);
        }
    }

    #[test]
    fn outside_the_funnel_is_finite_and_flagged() {
        let tr = Transformation::new(0.5, 0.2, 0.2);
        for &(e, c) in &[
            (0.6, offset(0.5, 1.0)),
            (-2.0, offset(0.5, 1.0)),
            (1e6, 0.0),
            (-0.6, offset(0.5, -1.0)),
        ] {
            let x = tr.apply(e, c, 0.5, -0.02);
            assert!(x.outside, "e = {e}");
            for v in [
                x.theta,
                x.sigma_r,
                x.r1,
                x.r2,
                x.sigma_r_over_r2,
                x.r1_over_r2,
            ] {
                assert!(v.is_finite(), "e = {e}: {x:?}");
            }
            assert!(x.theta.abs() <= THETA_MAX);
        }
        assert!(!tr.apply(0.3, 0.0, 0.5, 0.0).outside);
        assert!(tr.apply(0.38, 0.0, 0.5, 0.0).outside);
    }

    #[test]
    fn regularised_reciprocal_limits() {
        assert_eq!(regularised_reciprocal(0.0, 0.01), 0.0);
        assert_relative_eq!(regularised_reciprocal(10.0, 0.01), 0.1, max_relative = 1e-5);
    }
}

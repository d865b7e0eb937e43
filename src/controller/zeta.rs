//! The finite-time term `zeta^P(x) = sign(x) |x|^P |tanh(x/omega)|^(P+1)` of paper Eq. 14.
//!
//! The paper writes `(x)^P tanh^(P+1)(x/omega)`, which for fractional `P` is only real for
//! `x >= 0`; the odd extension above is the one its proof uses (`z^T zeta(z) >= 0`,
//! Eq. 25). Computed as `sign(x) |x tanh(x/omega)|^P |tanh(x/omega)|`: one power, and
//! `|tanh(x/omega)|` from a polynomial where `|x/omega| <= 1/2` (almost every call in a closed
//! loop), from one `expm1` beyond.

use crate::marine::Vector6;

/// `zeta^P` with its constants.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Zeta {
    /// Exponent `P` in (0, 1).
    pub p: f64,
    /// `1/omega`.
    inv_omega: f64,
    /// `P == 1/3` (the paper's value): `cbrt` instead of `powf`.
    cube_root: bool,
}

impl Zeta {
    /// `P` in (0, 1), `omega > 0` (validated by the caller).
    pub fn new(p: f64, omega: f64) -> Self {
        Self {
            p,
            inv_omega: 1.0 / omega,
            cube_root: p == 1.0 / 3.0,
        }
    }

    /// `zeta^P(x)`.
    #[inline]
    pub fn eval(&self, x: f64) -> f64 {
        let y = (x * self.inv_omega).abs();
        let t = if y <= SMALL {
            tanh_small(y)
        } else {
            tanh_large(y)
        }; // |tanh(x/omega)|
        let xt = x.abs() * t;
        let pow = if self.cube_root {
            cbrt(xt)
        } else {
            xt.powf(self.p)
        };
        (pow * t).copysign(x)
    }

    /// `zeta^P` of each component, equal to [`Self::eval`] bit for bit. The six `tanh` go
    /// first (the polynomial on all six when all are small, `expm1` on all six when all are
    /// large, each its own way when mixed) and the roots after, so that the six root
    /// iterations (chains of divisions) overlap instead of waiting on each other. Inlined: its
    /// result returned through memory and read back in other pieces than it was written
    /// stalls the loads (store forwarding fails).
    #[inline(always)]
    #[allow(
        clippy::neg_cmp_op_on_partial_ord,
        reason = "`!(x < a)` sends NaN the large way, as in `eval`; `x >= a` would not"
    )]
    pub fn eval6(&self, x: &Vector6) -> Vector6 {
        let y: [f64; 6] = std::array::from_fn(|i| (x[i] * self.inv_omega).abs());
        let (mut any_large, mut all_large) = (false, true);
        for v in y {
            let large = !(v <= SMALL); // y > 1/2 or NaN
            any_large |= large;
            all_large &= large;
        }
        // (Loops, not `array::map`: that one is not inlined.)
        let mut t = [0.0; 6];
        if !any_large {
            for i in 0..6 {
                t[i] = tanh_small(y[i]);
            }
        } else if all_large {
            for i in 0..6 {
                t[i] = tanh_large(y[i]);
            }
        } else {
            for i in 0..6 {
                t[i] = if y[i] <= SMALL {
                    tanh_small(y[i])
                } else {
                    tanh_large(y[i])
                };
            }
        }
        let xt: [f64; 6] = std::array::from_fn(|i| x[i].abs() * t[i]);
        let pow = if self.cube_root {
            cbrt6(&xt)
        } else {
            std::array::from_fn(|i| xt[i].powf(self.p))
        };
        Vector6::from_fn(|i, _| (pow[i] * t[i]).copysign(x[i]))
    }
}

/// [`cbrt`] of six values, bit for bit, in lockstep: the six guesses, then each Halley step on
/// all six, with no branch inside (so that the compiler can pair the lanes). Zeros take the
/// same steps on a stand-in and are put back after; subnormal and non-finite values (never, in
/// a closed loop) take [`cbrt`] one by one.
#[inline(always)]
fn cbrt6(x: &[f64; 6]) -> [f64; 6] {
    let v: [f64; 6] = std::array::from_fn(|i| if x[i] == 0.0 { 1.0 } else { x[i] });
    // Zero (now 1) or normal, on all six at once: no early exit, and NaN fails.
    let (mut lo, mut hi) = (true, true);
    for w in v {
        lo &= w >= f64::MIN_POSITIVE;
        hi &= w < f64::INFINITY;
    }
    if !(lo & hi) {
        return std::array::from_fn(|i| cbrt(x[i]));
    }
    let mut y: [f64; 6] = std::array::from_fn(|i| cbrt_guess(v[i]));
    for _ in 0..2 {
        for i in 0..6 {
            y[i] = halley(y[i], v[i]);
        }
    }
    std::array::from_fn(|i| if x[i] == 0.0 { 0.0 } else { y[i] })
}

/// Where [`tanh_small`] holds.
const SMALL: f64 = 0.5;

/// `tanh(y)` for `0 <= y <= 1/2` within 0.73 ulp, without a division: `y + y s Q(s)`, `s = y^2`,
/// with `Q` of degree 10 the Chebyshev interpolant of `(tanh(y)/y - 1)/s` on `s` in `[0, 1/4]`
/// (its Taylor series `-1/3 + 2 s/15 - 17 s^2/315 + ..`, tuned to the interval).
#[inline]
fn tanh_small(y: f64) -> f64 {
    const Q: [f64; 11] = [
        -0.3333333333333333,
        0.1333333333333323,
        -0.053968253968089755,
        0.0218694885258676,
        -0.008863235198659135,
        0.0035921217969498704,
        -0.0014557608138655873,
        0.0005894667419101905,
        -0.00023635364294136244,
        8.819580305745065e-05,
        -2.295330465333733e-05,
    ];
    // Estrin's scheme: four levels of products instead of Horner's chain of ten.
    let s = y * y;
    let (s2, s4) = (s * s, (s * s) * (s * s));
    let q03 = (Q[0] + Q[1] * s) + s2 * (Q[2] + Q[3] * s);
    let q47 = (Q[4] + Q[5] * s) + s2 * (Q[6] + Q[7] * s);
    let q8a = (Q[8] + Q[9] * s) + s2 * Q[10];
    let q = (q03 + s4 * q47) + (s4 * s4) * q8a;
    y + y * (s * q)
}

/// `tanh(y)` for `y > 1/2` (and NaN): `-m/(2 + m)`, `m = expm1(-2 y)` in `(-1, 0]`, no overflow.
#[inline]
fn tanh_large(y: f64) -> f64 {
    let m = (-2.0 * y).exp_m1();
    -m / (2.0 + m)
}

/// Cube root of `x >= 0` to within 1e-14 relative: an exponent-halving guess and two Halley
/// steps, about 4 ns against 15-20 ns for `f64::cbrt` (a software routine in Rust's runtime,
/// which was half the cost of a controller step). Zero, subnormal and non-finite `x` go to
/// `f64::cbrt`.
#[inline]
pub fn cbrt(x: f64) -> f64 {
    if !(f64::MIN_POSITIVE..f64::INFINITY).contains(&x) {
        return x.cbrt();
    }
    let mut y = cbrt_guess(x);
    for _ in 0..2 {
        y = halley(y, x);
    }
    y
}

/// bits(x)/3 + (2/3) bits(1.0), tuned (about 3 % off): the classic cube-root guess.
#[inline]
fn cbrt_guess(x: f64) -> f64 {
    f64::from_bits(x.to_bits() / 3 + 0x2A9F_7893_782D_A1CE)
}

/// One Halley step towards `x^(1/3)` from `y`: `y (y^3 + 2x) / (2 y^3 + x)` (cubic convergence).
#[inline]
fn halley(y: f64, x: f64) -> f64 {
    let y3 = y * y * y;
    y * ((y3 + 2.0 * x) / (2.0 * y3 + x))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn six_at_once_is_the_same() {
        let z = Zeta::new(1.0 / 3.0, 0.1);
        let x = Vector6::new(-2.0, -0.05, 0.0, 1e-7, 0.3, 40.0);
        assert_eq!(z.eval6(&x), x.map(|xi| z.eval(xi)));
        let z = Zeta::new(0.7, 0.4);
        assert_eq!(z.eval6(&x), x.map(|xi| z.eval(xi)));
    }
    use approx::assert_relative_eq;

    #[test]
    fn matches_the_definition() {
        for &(p, w) in &[(1.0 / 3.0, 0.1), (0.6, 0.5)] {
            let z = Zeta::new(p, w);
            for k in -50..=50 {
                let x = k as f64 * 0.07;
                let def = x.signum() * x.abs().powf(p) * (x / w).tanh().abs().powf(p + 1.0);
                assert_relative_eq!(z.eval(x), def, epsilon = 1e-15, max_relative = 1e-13);
            }
        }
    }

    #[test]
    fn tanh_within_an_ulp() {
        // Against std's tanh (itself within an ulp or so): both pieces, at the switch too.
        for k in 0..=200_000 {
            let y = k as f64 * 2.0e-5;
            let (got, want) = if y <= SMALL {
                (tanh_small(y), y.tanh())
            } else {
                (tanh_large(y), y.tanh())
            };
            assert!(
                (got - want).abs() <= 2.0 * want.abs() * f64::EPSILON,
                "tanh({y}): {got} against {want}"
            );
        }
        for y in [1e-300, 1e-20, 1e-8, 3e-3] {
            assert_relative_eq!(tanh_small(y), y.tanh(), max_relative = f64::EPSILON);
        }
        assert_eq!(tanh_small(0.0), 0.0);
        assert_eq!(tanh_large(40.0), 1.0);
        assert!(tanh_large(f64::NAN).is_nan());
    }

    #[test]
    fn fast_cube_root() {
        for k in -300..300 {
            for &m in &[1.0, 1.3, 2.9, 7.7] {
                let x = m * 10f64.powi(k);
                assert_relative_eq!(cbrt(x), x.cbrt(), max_relative = 1e-14);
            }
        }
        for x in [0.0, 1e-310, f64::INFINITY] {
            assert_eq!(cbrt(x), x.cbrt());
        }
        assert!(cbrt(f64::NAN).is_nan());
    }

    #[test]
    fn odd_and_continuous() {
        let z = Zeta::new(1.0 / 3.0, 0.1);
        assert_eq!(z.eval(0.0), 0.0);
        let mut prev = z.eval(-3.0);
        for k in -30_000..=30_000 {
            let x = k as f64 * 1e-4;
            assert_eq!(z.eval(-x), -z.eval(x));
            let v = z.eval(x);
            // Continuous: the slope of zeta is bounded (about 4.5 near x = omega for these values).
            assert!((v - prev).abs() < 1e-4 * 10.0, "jump at {x}");
            assert!(v * x >= 0.0);
            prev = v;
        }
        // Large |x|: |x|^P; small |x|: |x|^(2P+1) / omega^(P+1).
        assert_relative_eq!(z.eval(8.0), 2.0, max_relative = 1e-12);
        assert_relative_eq!(
            z.eval(1e-3),
            1e-5 / 0.1f64.powf(4.0 / 3.0),
            max_relative = 1e-3
        );
    }
}

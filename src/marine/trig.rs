//! Sine and cosine in pure Rust: the `libm` crate's port of FreeBSD's msun (fdlibm), so that
//! every platform and libc gives the same bits, and the attitude's angles, which are nearly
//! always within `pi/4`, take msun's two kernel polynomials inline, without a call.
//!
//! The kernels below are msun's `k_sin.c` and `k_cos.c` (Copyright (C) 1993 by Sun
//! Microsystems, Inc. "Permission to use, copy, modify, and distribute this software is freely
//! granted, provided that this notice is preserved."), with the tail `y = 0` that
//! `libm::sincos` passes for `|x| <= pi/4`: [`sin_cos`] equals `libm::sincos` bit for bit.

/// `(sin x, cos x)`, both within an ulp (msun).
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    let ix = ((x.to_bits() >> 32) as u32) & 0x7fff_ffff;
    // |x| < 2^-27 sqrt(2): sin x = x, cos x = 1 to the last bit (and sin(-0) = -0).
    if ix < 0x3e46_a09e {
        return (x, 1.0);
    }
    // |x| ~<= pi/4: the kernels alone; else msun's argument reduction (libm::sincos).
    if ix <= 0x3fe9_21fb {
        (k_sin(x), k_cos(x))
    } else {
        libm::sincos(x)
    }
}

/// `sin x` (msun, `libm::sin`).
#[inline]
pub fn sin(x: f64) -> f64 {
    libm::sin(x)
}

/// msun's `__kernel_sin(x, 0, 0)` on `[-pi/4, pi/4]`: `x + S1 x^3 + .. + S6 x^13`, error
/// below `2^-58` relative to `sin x`.
#[inline]
#[allow(
    clippy::excessive_precision,
    reason = "msun's constants as printed (the same doubles)"
)]
fn k_sin(x: f64) -> f64 {
    const S1: f64 = -1.66666666666666324348e-01;
    const S2: f64 = 8.33333333332248946124e-03;
    const S3: f64 = -1.98412698298579493134e-04;
    const S4: f64 = 2.75573137070700676789e-06;
    const S5: f64 = -2.50507602534068634195e-08;
    const S6: f64 = 1.58969099521155010221e-10;
    let z = x * x;
    let w = z * z;
    let r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
    let v = z * x;
    x + v * (S1 + z * r)
}

/// msun's `__kernel_cos(x, 0)` on `[-pi/4, pi/4]`: `1 - x^2/2 + C1 x^4 + .. + C6 x^14`,
/// summed so that `1 - x^2/2` loses nothing.
#[inline]
#[allow(
    clippy::excessive_precision,
    reason = "msun's constants as printed (the same doubles)"
)]
fn k_cos(x: f64) -> f64 {
    const C1: f64 = 4.16666666666666019037e-02;
    const C2: f64 = -1.38888888888741095749e-03;
    const C3: f64 = 2.48015872894767294178e-05;
    const C4: f64 = -2.75573143513906633035e-07;
    const C5: f64 = 2.08757232129817482790e-09;
    const C6: f64 = -1.13596475577881948265e-11;
    let z = x * x;
    let w = z * z;
    let r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    // msun adds `z r - x y` with the tail y = 0: `x * 0.0` is a signed zero, and `z r - (+-0)`
    // is `z r` (never zero here: |x| >= 2^-27 sqrt(2) makes z r about 2^-58 at least).
    w + (((1.0 - w) - hz) + z * r)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn is_libm_bit_for_bit_and_within_an_ulp_of_std() {
        // sin_cos(v), asserted bit for bit libm's sincos(v).
        let same_as_libm = |v: f64| {
            let (s, c) = sin_cos(v);
            let (ls, lc) = libm::sincos(v);
            assert_eq!(
                (s.to_bits(), c.to_bits()),
                (ls.to_bits(), lc.to_bits()),
                "x = {v}"
            );
            (s, c)
        };
        let mut x = 1e-12_f64;
        let mut n = 0;
        while x < 1e4 {
            for v in [x, -x, x * 1.000_123_4, -x * 0.999_87] {
                let (s, c) = same_as_libm(v);
                let (ss, sc) = v.sin_cos();
                assert!(
                    (s - ss).abs() <= ss.abs() * f64::EPSILON,
                    "sin {v}: {s} {ss}"
                );
                assert!((c - sc).abs() <= f64::EPSILON, "cos {v}: {c} {sc}");
                n += 1;
            }
            x *= 1.001;
        }
        assert!(n > 10_000);
        for v in [
            0.0,
            -0.0,
            std::f64::consts::FRAC_PI_4,
            0.785_398_163_5,
            1e-30,
            f64::MIN_POSITIVE,
        ] {
            same_as_libm(v);
        }
        assert!(sin_cos(f64::NAN).0.is_nan() && sin_cos(f64::INFINITY).1.is_nan());
    }
}

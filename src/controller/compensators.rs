//! The rates of the compensators `A` and `B` (paper Eqs. 15 and 22) over one inner step.
//!
//! ```text
//! A_dot = -k1 A - a1 zeta(A) + r2 (J B) + r2 (J q_ac)
//! B_dot = -k2 B - b1 zeta(B) + M^-1 q_tau
//! ```
//!
//! With the second filter on, `M^-1 q_tau = M^-1 (tau_ac - tau_c)` contains `-J^T (r2 A)`
//! (from `-J^T (r2 z1)` in `tau_c`, `z1 = sigma_r - A`), so with `G = diag(r2) J` the pair
//! `A_dot = .. + G B`, `B_dot = .. - G^T A` is the skew cross term that Eqs. 17 and 23 cancel.
//! It conserves `|A|^2 + |B|^2` and rotates at a rate of order `r2 |J|`, which grows without
//! bound as the error nears the funnel (`r2 ~ 1/(1 - theta^2)`, about 1e9 at the clamp).
//! Explicit Euler multiplies the pair's norm by `sqrt(1 + (h |G|)^2)` per step: after a funnel
//! exit it overflows within a few communication steps. The pair is therefore taken by the
//! trapezoidal rule (norm-preserving for any `h |G|`), everything else by explicit Euler.
//!
//! The trapezoidal step solved for `A+` (substitute `B+ = b1 - (h/2) G^T A+` into
//! `A+ = a1 + (h/2) G B+`):
//!
//! ```text
//! (I + (h/2)^2 D (J J^T) D) A+ = a1 + (h/2) G b1,    B+ = b1 - (h/2) G^T A+,    D = diag(r2)
//! ```
//!
//! `J` is block-diagonal, and `J J^T` depends only on the held attitude: for the translational
//! block `R_zyx R_zyx^T = I` (a rotation), so the solve is a division per axis (in `R`'s frame
//! each axis is its own 2x2 skew pair); for the rotational block `T_zyx T_zyx^T` is formed once
//! per communication step ([`super::law_api::Held`]) and the 3x3 system solved by `L D L^T`.
use crate::marine::{Matrix3, Vector3, Vector6};

/// What one step of the compensators' rates needs.
#[derive(Clone, Copy, Debug)]
pub struct Step<'a> {
    /// The block `R_zyx` of `J`.
    pub r: &'a Matrix3,
    /// The block `T_zyx` of `J`.
    pub t: &'a Matrix3,
    /// `T_zyx T_zyx^T`.
    pub t_tt: &'a Matrix3,
    /// `r2` of Eq. 11 per axis (`G = diag(r2) J`).
    pub r2: &'a Vector6,
    /// The compensators `A`, `B`.
    pub a: &'a Vector6,
    pub b: &'a Vector6,
    /// `q_ac = alpha_f - alpha`.
    pub q_ac: &'a Vector6,
    /// The explicit parts without the `G` terms (`f_b` with `M^-1 q_tau` as computed, which
    /// holds `-G^T A` when `skew` is true).
    pub f_a: &'a Vector6,
    pub f_b: &'a Vector6,
    /// `q_tau` holds `-G^T A`: the skew pair is taken by the trapezoidal rule.
    pub skew: bool,
    /// The step, s.
    pub h: f64,
}

/// `(A_dot, B_dot)` over the step `s.h`.
pub fn rates(s: &Step) -> (Vector6, Vector6) {
    let Step {
        r,
        t,
        t_tt,
        r2,
        a,
        b,
        q_ac,
        f_a,
        f_b,
        skew,
        h,
    } = *s;
    let (mut a_dot, mut b_dot) = (Vector6::zeros(), Vector6::zeros());
    for (k, j) in [(0, r), (3, t)] {
        let part = |v: &Vector6| Vector3::new(v[k], v[k + 1], v[k + 2]);
        let d = part(r2); // G = diag(d) J on this block
        let (a3, b3, fa, fb) = (part(a), part(b), part(f_a), part(f_b));
        let (ad, bd) = if d == Vector3::zeros() {
            // Inside the band: no coupling (G = 0), the trapezoidal step is the explicit one.
            (fa, fb)
        } else if !skew {
            // A_dot = f_a + G (q_ac + B)
            (fa + d.component_mul(&(j * (part(q_ac) + b3))), fb)
        } else {
            let hh = 0.5 * h;
            // a1 = A + h (f_a + G q_ac) + (h/2) G B; b1 = B + h (f_b + G^T A) - (h/2) G^T A,
            // the -G^T A held in f_b added back: that part is taken implicitly.
            let a1 = a3 + h * fa + d.component_mul(&(j * (h * part(q_ac) + hh * b3)));
            let b1 = b3 + h * fb + hh * j.tr_mul(&d.component_mul(&a3));
            let rhs = a1 + hh * d.component_mul(&(j * b1));
            let c = hh * hh;
            let a_new = if k == 0 {
                // (I + (h/2)^2 D^2) A+ = rhs: R_zyx R_zyx^T = I.
                Vector3::from_fn(|i, _| rhs[i] / (1.0 + c * d[i] * d[i]))
            } else {
                let s =
                    Matrix3::from_fn(|i, l| c * d[i] * t_tt[(i, l)] * d[l]) + Matrix3::identity();
                ldlt_solve(&s, &rhs)
            };
            let b_new = b1 - hh * j.tr_mul(&d.component_mul(&a_new));
            ((a_new - a3) / h, (b_new - b3) / h)
        };
        a_dot.fixed_rows_mut::<3>(k).copy_from(&ad);
        b_dot.fixed_rows_mut::<3>(k).copy_from(&bd);
    }
    (a_dot, b_dot)
}

/// `S x = y` for a symmetric positive definite 3x3 `S` (its lower triangle read) by `S = L D L^T`,
/// `L` unit lower triangular: no square roots. A non-finite `S` gives a non-finite `x` (the
/// caller then reports the non-finite state).
fn ldlt_solve(s: &Matrix3, y: &Vector3) -> Vector3 {
    let d0 = s[(0, 0)];
    let (l10, l20) = (s[(1, 0)] / d0, s[(2, 0)] / d0);
    let d1 = s[(1, 1)] - l10 * s[(1, 0)];
    let e21 = s[(2, 1)] - l20 * s[(1, 0)]; // l21 d1
    let l21 = e21 / d1;
    let d2 = s[(2, 2)] - l20 * s[(2, 0)] - l21 * e21;
    // L z = y, then D L^T x = z.
    let z1 = y[1] - l10 * y[0];
    let z2 = y[2] - l20 * y[0] - l21 * z1;
    let x2 = z2 / d2;
    let x1 = z1 / d1 - l21 * x2;
    let x0 = y[0] / d0 - l10 * x1 - l20 * x2;
    Vector3::new(x0, x1, x2)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::marine::{Matrix6, jacobian};
    use approx::assert_relative_eq;

    /// [`rates`] with the blocks taken from the 6x6 `J`.
    #[allow(
        clippy::too_many_arguments,
        reason = "a test helper spelling out every input of `rates` from a 6x6 J"
    )]
    fn rates6(
        j: &Matrix6,
        r2: &Vector6,
        a: &Vector6,
        b: &Vector6,
        q_ac: &Vector6,
        f_a: &Vector6,
        f_b: &Vector6,
        skew: bool,
        h: f64,
    ) -> (Vector6, Vector6) {
        let r: Matrix3 = j.fixed_view::<3, 3>(0, 0).into();
        let t: Matrix3 = j.fixed_view::<3, 3>(3, 3).into();
        rates(&Step {
            r: &r,
            t: &t,
            t_tt: &(t * t.transpose()),
            r2,
            a,
            b,
            q_ac,
            f_a,
            f_b,
            skew,
            h,
        })
    }

    #[test]
    fn the_step_solves_the_trapezoidal_equations() {
        // A+ = a1 + (h/2) G B+ and B+ = b1 - (h/2) G^T A+ with a1 = A + h f_a' + (h/2) G B,
        // b1 = B + h f_b' - (h/2) G^T A (f_a' = f_a + G q_ac, f_b' = f_b + G^T A), for weak and
        // stiff couplings and some axes inside the band.
        let h = 1e-3;
        let j = jacobian(&Vector6::new(1.0, 2.0, 3.0, 0.3, -0.5, 2.0));
        let (a, b) = (
            Vector6::new(0.3, -0.1, 0.2, 0.05, -0.4, 0.1),
            Vector6::new(0.1, -0.2, 0.5, 0.02, 0.4, -0.1),
        );
        let (q, f_a) = (
            Vector6::repeat(0.05),
            Vector6::new(0.1, 0.2, -0.3, 0.4, 0.0, -0.1),
        );
        for r2 in [
            Vector6::new(0.2, 0.0, 0.5, 0.1, 0.3, 0.0),
            Vector6::new(3.0, 40.0, 0.0, 0.0, 7.0, 0.0),
            Vector6::new(1e9, 2.0, 5e8, 3e8, 1.0, 1e9),
        ] {
            let g = Matrix6::from_fn(|i, l| r2[i] * j[(i, l)]);
            let f_b = Vector6::new(-0.1, 0.0, 0.3, 0.2, -0.2, 0.1) - g.tr_mul(&a);
            let (ad, bd) = rates6(&j, &r2, &a, &b, &q, &f_a, &f_b, true, h);
            let (an, bn) = (a + h * ad, b + h * bd);
            let a1 = a + h * (f_a + g * q) + 0.5 * h * (g * b);
            let b1 = b + h * (f_b + g.tr_mul(&a)) - 0.5 * h * g.tr_mul(&a);
            // A backward-stable solve leaves a residual of order eps |S| |x|, |S| ~ (h r2)^2.
            let scale = 1.0 + (r2.amax() * h).powi(2);
            assert_relative_eq!(an, a1 + 0.5 * h * (g * bn), epsilon = 1e-14 * scale);
            assert_relative_eq!(bn, b1 - 0.5 * h * g.tr_mul(&an), epsilon = 1e-14 * scale);
            // The same step as the 6x6 solve for B+ by Cholesky, (I + (h/2)^2 G^T G) B+ =
            // b1 - (h/2) G^T a1 (the form this step took before): the same to rounding, which
            // the system's condition, about (h r2)^2, amplifies alike in both.
            let s = Matrix6::identity() + (0.25 * h * h) * g.tr_mul(&g);
            let b_chol = s.cholesky().unwrap().solve(&(b1 - 0.5 * h * g.tr_mul(&a1)));
            let a_chol = a1 + 0.5 * h * (g * b_chol);
            assert_relative_eq!(bn, b_chol, epsilon = 1e-15 * scale);
            assert_relative_eq!(an, a_chol, epsilon = 1e-15 * scale);
            println!(
                "h r2 <= {:.0e}: against Cholesky {:.1e} (A), {:.1e} (B)",
                h * r2.amax(),
                (an - a_chol).amax(),
                (bn - b_chol).amax()
            );
        }
    }

    #[test]
    fn skew_pair_keeps_its_norm_for_any_stiffness() {
        let j = jacobian(&Vector6::new(0.0, 0.0, 0.0, 0.2, -0.3, 1.0));
        let zero = Vector6::zeros();
        let (mut a, mut b) = (
            Vector6::repeat(0.3),
            Vector6::new(0.1, -0.2, 0.5, 0.0, 0.4, -0.1),
        );
        let n0 = a.norm_squared() + b.norm_squared();
        for r2 in [0.1, 10.0, 1e9] {
            for _ in 0..100 {
                let (ad, bd) = rates6(
                    &j,
                    &Vector6::repeat(r2),
                    &a,
                    &b,
                    &zero,
                    &zero,
                    &-(j.tr_mul(&(r2 * a))),
                    true,
                    1e-3,
                );
                a += 1e-3 * ad;
                b += 1e-3 * bd;
            }
            assert_relative_eq!(a.norm_squared() + b.norm_squared(), n0, max_relative = 1e-9);
        }
    }

    #[test]
    fn small_coupling_matches_explicit_euler() {
        let j = jacobian(&Vector6::new(0.0, 0.0, 0.0, 0.1, 0.2, 0.3));
        let r2 = Vector6::new(0.2, 0.0, 0.5, 0.1, 0.3, 0.0);
        let (a, b, q) = (
            Vector6::repeat(0.1),
            Vector6::repeat(-0.2),
            Vector6::repeat(0.05),
        );
        let f_a = Vector6::repeat(0.01);
        let f_b = Vector6::repeat(0.02) - j.tr_mul(&r2.component_mul(&a));
        let g = Matrix6::from_fn(|i, l| r2[i] * j[(i, l)]);
        let (ad, bd) = rates6(&j, &r2, &a, &b, &q, &f_a, &f_b, true, 1e-3);
        // Explicit rates, to first order in h.
        assert_relative_eq!(ad, f_a + g * (b + q), epsilon = 1e-3);
        assert_relative_eq!(bd, f_b, epsilon = 1e-3);
        let (ad, bd) = rates6(&j, &r2, &a, &b, &q, &f_a, &f_b, false, 1e-3);
        assert_relative_eq!(ad, f_a + g * (b + q), epsilon = 1e-15);
        assert_eq!(bd, f_b);
    }
}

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
//! `J` is block-diagonal (`R_zyx`, `T_zyx`), so the implicit solve is two 3x3 Cholesky solves.
use crate::marine::{Matrix3, Matrix6, Vector3, Vector6};

/// `(A_dot, B_dot)` over a step `h`. `f_a`, `f_b`: the explicit parts without the `G` terms
/// (`f_b` with `M^-1 q_tau` as computed, which holds `-G^T A` when `skew` is true).
#[allow(clippy::too_many_arguments)]
pub fn rates(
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
    let (mut a_dot, mut b_dot) = (Vector6::zeros(), Vector6::zeros());
    for k in [0, 3] {
        let g = Matrix3::from_fn(|i, l| r2[k + i] * j[(k + i, k + l)]);
        let part = |v: &Vector6| Vector3::new(v[k], v[k + 1], v[k + 2]);
        let (a3, b3) = (part(a), part(b));
        let fa = part(f_a) + g * part(q_ac);
        let (ad, bd) = if !skew {
            (fa + g * b3, part(f_b))
        } else if g == Matrix3::zeros() {
            // Inside the band: no coupling, the trapezoidal step is the explicit one.
            (fa, part(f_b))
        } else {
            // Add back the -G^T A held in f_b: that part is taken implicitly.
            skew_step(&g, &a3, &b3, &fa, &(part(f_b) + g.tr_mul(&a3)), h)
        };
        a_dot.fixed_rows_mut::<3>(k).copy_from(&ad);
        b_dot.fixed_rows_mut::<3>(k).copy_from(&bd);
    }
    (a_dot, b_dot)
}

/// `((A+ - A)/h, (B+ - B)/h)` for `A_dot = f_a + G B`, `B_dot = f_b - G^T A` with `f_a`, `f_b`
/// explicit and the skew pair trapezoidal: `(I + (h/2)^2 G^T G) B+ = ..`, then `A+`.
fn skew_step(
    g: &Matrix3,
    a: &Vector3,
    b: &Vector3,
    f_a: &Vector3,
    f_b: &Vector3,
    h: f64,
) -> (Vector3, Vector3) {
    let hh = 0.5 * h;
    let a1 = a + h * f_a + hh * (g * b);
    let b1 = b + h * f_b - hh * g.tr_mul(a);
    let s = Matrix3::identity() + (hh * hh) * g.tr_mul(g);
    match s.cholesky() {
        Some(ch) => {
            let b_new = ch.solve(&(b1 - hh * g.tr_mul(&a1)));
            let a_new = a1 + hh * (g * b_new);
            ((a_new - a) / h, (b_new - b) / h)
        }
        // Only for a non-finite G; the caller then reports the non-finite state.
        None => (f_a + g * b, f_b - g.tr_mul(a)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::marine::jacobian;
    use approx::assert_relative_eq;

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
                let (ad, bd) = rates(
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
        let (ad, bd) = rates(&j, &r2, &a, &b, &q, &f_a, &f_b, true, 1e-3);
        // Explicit rates, to first order in h.
        assert_relative_eq!(ad, f_a + g * (b + q), epsilon = 1e-3);
        assert_relative_eq!(bd, f_b, epsilon = 1e-3);
        let (ad, bd) = rates(&j, &r2, &a, &b, &q, &f_a, &f_b, false, 1e-3);
        assert_relative_eq!(ad, f_a + g * (b + q), epsilon = 1e-15);
        assert_eq!(bd, f_b);
    }
}

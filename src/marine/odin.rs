//! The ODIN AUV's rigid-body, hydrodynamic and restoring terms of paper Eq. 1 (Fossen 2021, Ch. 3-6),
//! and its thrust configuration matrix `E` (paper Section 4.1).
//!
//! One copy of the physics: the plant integrates it, the controller uses it as its nominal model.
use super::{Matrix3, Matrix6, Matrix6x8, Matrix8x6, Vector3, Vector6, smtrx};
use crate::num::Num;
use serde::{Deserialize, Serialize};

/// Physical parameters. `Default` is the S1 set of `docs/model.md` (a substitute: sphere
/// physics sized to ODIN, since the paper's cited numbers could not be found).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct OdinParams {
    /// Mass `m`, kg.
    pub m: f64,
    /// Gravity `g`, m/s2.
    pub g: f64,
    /// Buoyancy `B`, N (weight `W = m g`).
    pub buoyancy: f64,
    /// Centre of gravity `r_G` in the body frame (origin at CB), m.
    pub r_g: [f64; 3],
    /// Centre of buoyancy `r_B`, m.
    pub r_b: [f64; 3],
    /// Principal moments of inertia about CG `I_x, I_y, I_z`, kg m2.
    pub inertia: [f64; 3],
    /// Added-mass derivatives `X_udot, Y_vdot, Z_wdot, K_pdot, M_qdot, N_rdot` (kg, kg m2), <= 0.
    pub added_mass: [f64; 6],
    /// Linear damping `X_u, Y_v, Z_w, K_p, M_q, N_r` (N s/m, N m s), <= 0.
    pub linear_damping: [f64; 6],
    /// Quadratic damping `X_uu, .., N_rr` (N s2/m2, N m s2), <= 0.
    pub quadratic_damping: [f64; 6],
    /// Horizontal thruster lever `R`, m (paper Section 4.1).
    pub r_thruster: f64,
    /// Vertical thruster lever `R_z`, m (paper Section 4.1).
    pub rz_thruster: f64,
}

impl Default for OdinParams {
    fn default() -> Self {
        Self {
            m: 125.0,
            g: 9.81,
            buoyancy: 1226.25,
            r_g: [0.0, 0.0, 0.05],
            r_b: [0.0, 0.0, 0.0],
            inertia: [5.0, 5.0, 5.0],
            added_mass: [-62.5, -62.5, -62.5, 0.0, 0.0, 0.0],
            linear_damping: [-20.0, -20.0, -20.0, -5.0, -5.0, -5.0],
            quadratic_damping: [-152.0, -152.0, -152.0, -20.0, -20.0, -20.0],
            r_thruster: 0.381,
            rz_thruster: 0.508,
        }
    }
}

/// One number of [`OdinParams`] as a named parameter: name, unit, meaning and source, field.
pub type Named = (
    &'static str,
    &'static str,
    &'static str,
    fn(&mut OdinParams) -> &mut f64,
);

/// Every number of [`OdinParams`] under its parameter name (`docs/model.md`, `docs/interface.md`):
/// the one list behind the plant's vehicle parameters and the controller's nominal model, so
/// that the two FMUs publish the same names, units, meanings and defaults.
#[rustfmt::skip]
pub const PARAMETERS: &[Named] = &[
    ("m", "kg", "Mass (S1 substitute: often quoted ODIN mass)", |p| &mut p.m),
    ("g", "m/s2", "Gravity", |p| &mut p.g),
    ("B", "N", "Buoyancy (S1: neutral, = m g)", |p| &mut p.buoyancy),
    ("x_g", "m", "Centre of gravity x in body frame (S1)", |p| &mut p.r_g[0]),
    ("y_g", "m", "Centre of gravity y (S1)", |p| &mut p.r_g[1]),
    ("z_g", "m", "Centre of gravity z (S1: bottom-heavy)", |p| &mut p.r_g[2]),
    ("x_b", "m", "Centre of buoyancy x (S1: origin at CB)", |p| &mut p.r_b[0]),
    ("y_b", "m", "Centre of buoyancy y (S1)", |p| &mut p.r_b[1]),
    ("z_b", "m", "Centre of buoyancy z (S1)", |p| &mut p.r_b[2]),
    ("I_x", "kg.m2", "Moment of inertia about CG (S1: between solid sphere and shell)", |p| &mut p.inertia[0]),
    ("I_y", "kg.m2", "Moment of inertia about CG (S1)", |p| &mut p.inertia[1]),
    ("I_z", "kg.m2", "Moment of inertia about CG (S1)", |p| &mut p.inertia[2]),
    ("X_udot", "kg", "Added mass (S1: sphere, half the displaced mass)", |p| &mut p.added_mass[0]),
    ("Y_vdot", "kg", "Added mass (S1)", |p| &mut p.added_mass[1]),
    ("Z_wdot", "kg", "Added mass (S1)", |p| &mut p.added_mass[2]),
    ("K_pdot", "kg.m2", "Added inertia (S1: ideal sphere, 0)", |p| &mut p.added_mass[3]),
    ("M_qdot", "kg.m2", "Added inertia (S1)", |p| &mut p.added_mass[4]),
    ("N_rdot", "kg.m2", "Added inertia (S1)", |p| &mut p.added_mass[5]),
    ("X_u", "N.s/m", "Linear damping (S1: appendages, ducts)", |p| &mut p.linear_damping[0]),
    ("Y_v", "N.s/m", "Linear damping (S1)", |p| &mut p.linear_damping[1]),
    ("Z_w", "N.s/m", "Linear damping (S1)", |p| &mut p.linear_damping[2]),
    ("K_p", "N.m.s", "Linear damping (S1)", |p| &mut p.linear_damping[3]),
    ("M_q", "N.m.s", "Linear damping (S1)", |p| &mut p.linear_damping[4]),
    ("N_r", "N.m.s", "Linear damping (S1)", |p| &mut p.linear_damping[5]),
    ("X_uu", "N.s2/m2", "Quadratic damping (S1: 0.5 rho C_D A, C_D = 1, r = 0.3076 m)", |p| &mut p.quadratic_damping[0]),
    ("Y_vv", "N.s2/m2", "Quadratic damping (S1)", |p| &mut p.quadratic_damping[1]),
    ("Z_ww", "N.s2/m2", "Quadratic damping (S1)", |p| &mut p.quadratic_damping[2]),
    ("K_pp", "N.m.s2", "Quadratic damping (S1)", |p| &mut p.quadratic_damping[3]),
    ("M_qq", "N.m.s2", "Quadratic damping (S1)", |p| &mut p.quadratic_damping[4]),
    ("N_rr", "N.m.s2", "Quadratic damping (S1)", |p| &mut p.quadratic_damping[5]),
    ("R", "m", "Horizontal thruster lever (paper Section 4.1)", |p| &mut p.r_thruster),
    ("R_z", "m", "Yaw lever of the horizontal thrusters (paper Section 4.1)", |p| &mut p.rz_thruster),
];

impl OdinParams {
    /// Rejects values outside the physical range, naming the parameter and its value: `m`, `g`,
    /// the inertias and the levers finite and > 0, `B` >= 0, added mass and damping <= 0
    /// (Fossen's sign), the centres finite.
    pub fn validate(&self) -> Result<(), String> {
        let mut p = self.clone();
        for (name, _, _, field) in PARAMETERS {
            let v = *field(&mut p);
            let ok = match *name {
                "m" | "g" | "I_x" | "I_y" | "I_z" | "R" | "R_z" => v.is_finite() && v > 0.0,
                "B" => v.is_finite() && v >= 0.0,
                _ if name.starts_with(['x', 'y', 'z']) => v.is_finite(),
                _ => v.is_finite() && v <= 0.0,
            };
            if !ok {
                let rule = match *name {
                    "m" | "g" | "I_x" | "I_y" | "I_z" | "R" | "R_z" => "finite and > 0",
                    "B" => "finite and >= 0",
                    _ if name.starts_with(['x', 'y', 'z']) => "finite",
                    _ => "finite and <= 0 (Fossen's sign)",
                };
                return Err(format!("parameter {name} = {} must be {rule}", Num(v)));
            }
        }
        Ok(())
    }
}

/// The model's matrices, precomputed from [`OdinParams`].
#[derive(Clone, Debug)]
pub struct OdinModel {
    /// `M_RB` (Fossen Eq. 3.44).
    pub m_rb: Matrix6,
    /// `M_A = -diag(X_udot, ..)`.
    pub m_a: Matrix6,
    /// `M = M_RB + M_A`.
    pub m: Matrix6,
    /// `M^-1`.
    pub m_inv: Matrix6,
    /// `M` and `M^-1` for their products with a vector ([`MassMatrix::mul`]).
    pub m_mul: MassMatrix,
    pub m_inv_mul: MassMatrix,
    /// `E`, 6x8.
    pub e: Matrix6x8,
    /// `E+ = E^T (E E^T)^-1`.
    pub e_pinv: Matrix8x6,
    weight: f64,
    buoyancy: f64,
    r_g: Vector3,
    r_b: Vector3,
    d_lin: Vector6,
    d_quad: Vector6,
    /// The same numbers as plain arrays for [`Self::nu_dot_at`], the plant's hot path.
    flat: Flat,
}

/// `M_RB`'s `m`, `I_O` and `r_G`, `M_A`'s diagonal, the damping, the restoring constants and
/// `M^-1`, as plain arrays (matrices by columns): what [`OdinModel::nu_dot_at`] reads.
#[derive(Clone, Debug)]
struct Flat {
    m: f64,
    i_o: [[f64; 3]; 3],
    r_g: [f64; 3],
    m_a: [f64; 6],
    d_lin: [f64; 6],
    d_quad: [f64; 6],
    /// `W - B`, `x_G W - x_B B`, `y_G W - y_B B`, `z_G W - z_B B` (Fossen Eq. 4.6).
    w_b: f64,
    wb_x: f64,
    wb_y: f64,
    wb_z: f64,
}

/// `M` or `M^-1` by columns, for its product with a vector.
///
/// With the centre of gravity on the z axis (`r_G = (0, 0, z_G)`, ODIN's S1 set and the
/// paper's vehicle) `M_RB = [m I, -m S(r_G); m S(r_G), I_O]` (Fossen Eq. 3.44) couples only
/// surge with pitch (`m z_G`) and sway with roll (`-m z_G`), `I_O` and `M_A` are diagonal, and
/// `M^-1` has the same pattern: ten of the 36 entries are not zero. [`Self::mul`] then sums only
/// those, in the order of the full product (nalgebra's, by columns), so the result is the
/// same bit for bit: a term with a zero entry adds a signed zero, which leaves any nonzero
/// sum as it is.
#[derive(Clone, Debug)]
pub struct MassMatrix {
    cols: [[f64; 6]; 6],
    /// Every entry outside the ten of [`Self::PATTERN`] is zero.
    sparse: bool,
}

impl MassMatrix {
    /// The entries `(row, column)` that the coupling of a centre of gravity on the z axis
    /// leaves: the diagonal, surge-pitch and sway-roll.
    const PATTERN: [(usize, usize); 10] = [
        (0, 0),
        (1, 1),
        (2, 2),
        (3, 3),
        (4, 4),
        (5, 5),
        (0, 4),
        (4, 0),
        (1, 3),
        (3, 1),
    ];

    /// From a 6x6 matrix; sparse if its entries outside the pattern are all zero.
    pub fn new(m: &Matrix6) -> Self {
        let sparse =
            (0..6).all(|i| (0..6).all(|j| Self::PATTERN.contains(&(i, j)) || m[(i, j)] == 0.0));
        Self {
            cols: std::array::from_fn(|j| std::array::from_fn(|i| m[(i, j)])),
            sparse,
        }
    }

    /// `A v`, bit for bit nalgebra's `A * v` (see the type).
    #[inline(always)]
    pub fn mul(&self, v: &Vector6) -> Vector6 {
        Vector6::from(self.mul_array(&[v[0], v[1], v[2], v[3], v[4], v[5]]))
    }

    /// [`Self::mul`] on plain arrays.
    #[inline(always)]
    pub fn mul_array(&self, v: &[f64; 6]) -> [f64; 6] {
        let c = &self.cols;
        if self.sparse {
            // The nonzero terms of row i, columns in ascending order as in the full sum.
            return [
                c[0][0] * v[0] + c[4][0] * v[4],
                c[1][1] * v[1] + c[3][1] * v[3],
                c[2][2] * v[2],
                c[1][3] * v[1] + c[3][3] * v[3],
                c[0][4] * v[0] + c[4][4] * v[4],
                c[5][5] * v[5],
            ];
        }
        let mut out = c[0].map(|m| m * v[0]);
        for (j, col) in c.iter().enumerate().skip(1) {
            for i in 0..6 {
                out[i] += col[i] * v[j];
            }
        }
        out
    }
}

impl OdinModel {
    /// Builds the matrices. `M` must be positive definite (the caller validates the parameters).
    pub fn new(p: &OdinParams) -> Self {
        let r_g = Vector3::from(p.r_g);
        let s_rg = smtrx(&r_g);
        let i_g = Matrix3::from_diagonal(&Vector3::from(p.inertia));
        // I_O = I_G - m S(r_G)^2 (parallel-axis theorem, Fossen Eq. 3.37).
        let i_o = i_g - p.m * s_rg * s_rg;
        let mut m_rb = Matrix6::zeros();
        m_rb.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(p.m * Matrix3::identity()));
        m_rb.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-p.m * s_rg));
        m_rb.fixed_view_mut::<3, 3>(3, 0).copy_from(&(p.m * s_rg));
        m_rb.fixed_view_mut::<3, 3>(3, 3).copy_from(&i_o);
        let m_a = Matrix6::from_diagonal(&(-Vector6::from(p.added_mass)));
        let m = m_rb + m_a;
        let m_inv = m.try_inverse().unwrap_or_else(Matrix6::zeros);
        let e = thrust_matrix(p.r_thruster, p.rz_thruster);
        let (weight, buoyancy, r_b) = (p.m * p.g, p.buoyancy, Vector3::from(p.r_b));
        let flat = Flat {
            m: m_rb[(0, 0)],
            i_o: std::array::from_fn(|j| std::array::from_fn(|i| m_rb[(3 + i, 3 + j)])),
            r_g: p.r_g,
            m_a: std::array::from_fn(|i| m_a[(i, i)]),
            d_lin: p.linear_damping.map(|d| -d),
            d_quad: p.quadratic_damping.map(|d| -d),
            w_b: weight - buoyancy,
            wb_x: r_g.x * weight - r_b.x * buoyancy,
            wb_y: r_g.y * weight - r_b.y * buoyancy,
            wb_z: r_g.z * weight - r_b.z * buoyancy,
        };
        Self {
            m_rb,
            m_a,
            m_mul: MassMatrix::new(&m),
            m_inv_mul: MassMatrix::new(&m_inv),
            m,
            m_inv,
            e,
            e_pinv: pseudo_inverse(&e),
            weight,
            buoyancy,
            r_g,
            r_b,
            d_lin: -Vector6::from(p.linear_damping),
            d_quad: -Vector6::from(p.quadratic_damping),
            flat,
        }
    }

    /// `C_RB(nu) nu` (Fossen Eq. 3.46, the `m2c` parametrization).
    ///
    /// `M_RB = [m I, -m S(r_G); m S(r_G), I_O]` (Eq. 3.44), so the blocks of Eq. 3.46 are
    /// `a = M11 nu1 + M12 nu2 = m (nu1 + nu2 x r_G)`, `b = M21 nu1 + M22 nu2 = m r_G x nu1 + I_O nu2`
    /// and `C_RB(nu) nu = [nu2 x a; nu1 x a + nu2 x b]`: the product without the 6x6 matrix.
    #[inline]
    pub fn coriolis_rb(&self, nu: &Vector6) -> Vector6 {
        let (nu1, nu2) = split(nu);
        let m = self.m_rb[(0, 0)];
        let i_o = self.m_rb.fixed_view::<3, 3>(3, 3);
        let a = m * (nu1 + nu2.cross(&self.r_g));
        let b = m * self.r_g.cross(&nu1) + i_o * nu2;
        join(&nu2.cross(&a), &(nu1.cross(&a) + nu2.cross(&b)))
    }

    /// `C_A(nu_r) nu_r` (Fossen Eq. 6.43, the same parametrization on `M_A`).
    ///
    /// `M_A = diag(m_A1, m_A2)` is diagonal, so `a = m_A1 nu1`, `b = m_A2 nu2` (componentwise)
    /// and `C_A(nu_r) nu_r = [nu2 x a; nu1 x a + nu2 x b]` (Eq. 3.46 on `M_A`).
    #[inline]
    pub fn coriolis_a(&self, nu_r: &Vector6) -> Vector6 {
        let (nu1, nu2) = split(nu_r);
        let d = self.m_a.diagonal();
        let a = Vector3::new(d[0] * nu1.x, d[1] * nu1.y, d[2] * nu1.z);
        let b = Vector3::new(d[3] * nu2.x, d[4] * nu2.y, d[5] * nu2.z);
        join(&nu2.cross(&a), &(nu1.cross(&a) + nu2.cross(&b)))
    }

    /// `D(nu_r) nu_r` with linear and quadratic diagonal damping (`docs/model.md`).
    pub fn damping(&self, nu_r: &Vector6) -> Vector6 {
        Vector6::from_fn(|i, _| (self.d_lin[i] + self.d_quad[i] * nu_r[i].abs()) * nu_r[i])
    }

    /// Restoring forces `g(eta)` for weight at `r_G` and buoyancy at `r_B` (Fossen Eq. 4.6, `gvect`).
    pub fn restoring(&self, eta: &Vector6) -> Vector6 {
        self.restoring_at(&super::Attitude::of(eta))
    }

    /// `g(eta)` from precomputed sines and cosines (the plant's hot path).
    pub fn restoring_at(&self, att: &super::Attitude) -> Vector6 {
        let (w, b) = (self.weight, self.buoyancy);
        let (sphi, cphi, sth, cth) = (att.sphi, att.cphi, att.sth, att.cth);
        let (rg, rb) = (&self.r_g, &self.r_b);
        Vector6::new(
            (w - b) * sth,
            -(w - b) * cth * sphi,
            -(w - b) * cth * cphi,
            -(rg.y * w - rb.y * b) * cth * cphi + (rg.z * w - rb.z * b) * cth * sphi,
            (rg.z * w - rb.z * b) * sth + (rg.x * w - rb.x * b) * cth * cphi,
            -(rg.x * w - rb.x * b) * cth * sphi - (rg.y * w - rb.y * b) * sth,
        )
    }

    /// `F = C_RB(nu) nu + C_A(nu_r) nu_r + D(nu_r) nu_r + g(eta)`: everything but `tau` in Eq. 1.
    pub fn forces(&self, eta: &Vector6, nu: &Vector6, nu_r: &Vector6) -> Vector6 {
        self.forces_at(&super::Attitude::of(eta), nu, nu_r)
    }

    /// [`Self::forces`] with the attitude's sines and cosines given.
    pub fn forces_at(&self, att: &super::Attitude, nu: &Vector6, nu_r: &Vector6) -> Vector6 {
        self.coriolis_rb(nu) + self.coriolis_a(nu_r) + self.damping(nu_r) + self.restoring_at(att)
    }

    /// `nu_dot = M^-1 (tau - F)` (paper Eq. 1), for a current without rotation
    /// (`nu_r = [nu1 - v_c; nu2]`: the angular parts of `nu` and `nu_r` are the same).
    pub fn nu_dot(&self, eta: &Vector6, nu: &Vector6, nu_r: &Vector6, tau: &Vector6) -> Vector6 {
        self.nu_dot_at(&super::Attitude::of(eta), nu, nu_r, tau)
    }

    /// [`Self::nu_dot`] with the attitude's sines and cosines given, written on plain numbers
    /// for the plant's hot path: `nu_dot = M^-1 (tau - F)` (paper Eq. 1) with
    /// `F = C_RB(nu) nu + C_A(nu_r) nu_r + D(nu_r) nu_r + g(eta)` as in [`Self::forces`], its
    /// terms in Fossen's vector forms and the two Coriolis products taken together.
    ///
    /// Eq. 3.46 on `M_RB` and on `M_A` (Eq. 6.43) gives, with `nu_r2 = nu2`,
    ///
    /// ```text
    /// C_RB(nu) nu   = [nu2 x a_RB; nu1 x a_RB + nu2 x b_RB],  a_RB = m (nu1 + nu2 x r_G),
    ///                                                         b_RB = m r_G x nu1 + I_O nu2
    /// C_A(nu_r) nu_r = [nu2 x a_A; nu_r1 x a_A + nu2 x b_A],  a_A = M_A1 nu_r1, b_A = M_A2 nu2
    /// ```
    ///
    /// so their sum is `[nu2 x (a_RB + a_A); nu1 x a_RB + nu_r1 x a_A + nu2 x (b_RB + b_A)]`:
    /// six cross products instead of eight. The result equals the matrix form to rounding
    /// (a test checks it), not bit for bit.
    #[inline(always)]
    pub fn nu_dot_at(
        &self,
        att: &super::Attitude,
        nu: &Vector6,
        nu_r: &Vector6,
        tau: &Vector6,
    ) -> Vector6 {
        // Bit for bit (a NaN equals itself here): a NaN velocity is the caller's to refuse, and
        // it did, as a non-finite state; with `==` this check turned it into a panic.
        debug_assert!(
            (3..6).all(|i| nu_r[i].to_bits() == nu[i].to_bits()),
            "a current without rotation"
        );
        let k = &self.flat;
        let (nu1, nu2) = ([nu[0], nu[1], nu[2]], [nu[3], nu[4], nu[5]]);
        let nr1 = [nu_r[0], nu_r[1], nu_r[2]];
        // a_RB = m (nu1 + nu2 x r_G), b_RB = m r_G x nu1 + I_O nu2 (Fossen Eq. 3.46).
        let a_rb = scale(k.m, add(nu1, cross(nu2, k.r_g)));
        let b_rb = add(scale(k.m, cross(k.r_g, nu1)), mat3(&k.i_o, nu2));
        // a_A = M_A1 nu_r1, b_A = M_A2 nu2 (M_A diagonal).
        let a_a = [k.m_a[0] * nr1[0], k.m_a[1] * nr1[1], k.m_a[2] * nr1[2]];
        let b_a = [k.m_a[3] * nu2[0], k.m_a[4] * nu2[1], k.m_a[5] * nu2[2]];
        // C_RB(nu) nu + C_A(nu_r) nu_r.
        let c1 = cross(nu2, add(a_rb, a_a));
        let c2 = add(
            add(cross(nu1, a_rb), cross(nr1, a_a)),
            cross(nu2, add(b_rb, b_a)),
        );
        let c = [c1[0], c1[1], c1[2], c2[0], c2[1], c2[2]];
        // g(eta) (Fossen Eq. 4.6): W - B and the moments of W r_G - B r_B, with
        // cos(theta) sin(phi) and cos(theta) cos(phi) formed once.
        let (sth, cs, cc) = (att.sth, att.cth * att.sphi, att.cth * att.cphi);
        let g = [
            k.w_b * sth,
            -k.w_b * cs,
            -k.w_b * cc,
            k.wb_z * cs - k.wb_y * cc,
            k.wb_z * sth + k.wb_x * cc,
            -k.wb_x * cs - k.wb_y * sth,
        ];
        // tau - F with D(nu_r) nu_r = (D_lin + D_quad |nu_r|) nu_r, then M^-1 (tau - F).
        let mut v = [0.0; 6];
        for i in 0..6 {
            let d = (k.d_lin[i] + k.d_quad[i] * nu_r[i].abs()) * nu_r[i];
            v[i] = tau[i] - ((c[i] + d) + g[i]);
        }
        Vector6::from(self.m_inv_mul.mul_array(&v))
    }

    /// Potential energy of weight and buoyancy relative to the upright attitude, J
    /// (with `W = B`: `W z_G (1 - cos theta cos phi)`), for energy checks.
    pub fn potential_energy(&self, eta: &Vector6) -> f64 {
        // Weight acts at R r_G, buoyancy at R r_B; z points down, so U = -W z_G + B z_B.
        let r = super::rzyx(eta[3], eta[4], eta[5]);
        let zg = (r * self.r_g)[2] - self.r_g.z;
        let zb = (r * self.r_b)[2] - self.r_b.z;
        -self.weight * zg + self.buoyancy * zb - (self.weight - self.buoyancy) * eta[2]
    }
}

/// `a x b` (nalgebra's order of operations).
#[inline]
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// `a + b`.
#[inline]
fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// `s a`.
#[inline]
fn scale(s: f64, a: [f64; 3]) -> [f64; 3] {
    [s * a[0], s * a[1], s * a[2]]
}

/// `A v` for `A` by columns, summed by columns (as nalgebra).
#[inline]
fn mat3(a: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    let mut y = [a[0][0] * v[0], a[0][1] * v[0], a[0][2] * v[0]];
    for j in 1..3 {
        for i in 0..3 {
            y[i] += a[j][i] * v[j];
        }
    }
    y
}

/// `nu = [nu1; nu2]`, linear and angular parts.
#[inline]
fn split(nu: &Vector6) -> (Vector3, Vector3) {
    (
        Vector3::new(nu[0], nu[1], nu[2]),
        Vector3::new(nu[3], nu[4], nu[5]),
    )
}

/// `[f1; f2]`.
#[inline]
fn join(f1: &Vector3, f2: &Vector3) -> Vector6 {
    Vector6::new(f1.x, f1.y, f1.z, f2.x, f2.y, f2.z)
}

/// ODIN's thrust configuration matrix `E` (paper Section 4.1): T1-T4 horizontal, T5-T8 vertical.
pub fn thrust_matrix(r: f64, rz: f64) -> Matrix6x8 {
    let s = std::f64::consts::FRAC_PI_4.sin();
    let rs = r * s;
    #[rustfmt::skip]
    let e = Matrix6x8::from_row_slice(&[
        s,  -s,  -s,   s,  0.0,  0.0,  0.0,  0.0,
        s,   s,  -s,  -s,  0.0,  0.0,  0.0,  0.0,
        0.0, 0.0, 0.0, 0.0, -1.0, -1.0, -1.0, -1.0,
        0.0, 0.0, 0.0, 0.0,  rs,   rs,  -rs,  -rs,
        0.0, 0.0, 0.0, 0.0,  rs,  -rs,  -rs,   rs,
        rz, -rz,  rz, -rz,  0.0,  0.0,  0.0,  0.0,
    ]);
    e
}

/// `E+ = E^T (E E^T)^-1`; `E E^T` is diagonal for ODIN, so this is `E^T` with rows scaled.
pub fn pseudo_inverse(e: &Matrix6x8) -> Matrix8x6 {
    let eet = e * e.transpose();
    let inv = eet.try_inverse().unwrap_or_else(Matrix6::zeros);
    e.transpose() * inv
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn model() -> OdinModel {
        OdinModel::new(&OdinParams::default())
    }

    #[test]
    fn coriolis_does_no_work() {
        let md = model();
        for nu in [
            Vector6::new(0.5, -0.2, 0.3, 0.1, -0.4, 0.7),
            Vector6::new(-1.0, 2.0, 0.1, 1.5, 0.2, -0.3),
        ] {
            assert_relative_eq!(nu.dot(&md.coriolis_rb(&nu)), 0.0, epsilon = 1e-12);
            assert_relative_eq!(nu.dot(&md.coriolis_a(&nu)), 0.0, epsilon = 1e-12);
        }
    }

    /// Fossen Eq. 3.46 assembled as a 6x6 matrix from the blocks of `M`, times `nu`.
    fn m2c_times(m: &Matrix6, nu: &Vector6) -> Vector6 {
        let nu1 = nu.fixed_rows::<3>(0);
        let nu2 = nu.fixed_rows::<3>(3);
        let a = m.fixed_view::<3, 3>(0, 0) * nu1 + m.fixed_view::<3, 3>(0, 3) * nu2;
        let b = m.fixed_view::<3, 3>(3, 0) * nu1 + m.fixed_view::<3, 3>(3, 3) * nu2;
        let mut c = Matrix6::zeros();
        c.fixed_view_mut::<3, 3>(0, 3).copy_from(&-smtrx(&a));
        c.fixed_view_mut::<3, 3>(3, 0).copy_from(&-smtrx(&a));
        c.fixed_view_mut::<3, 3>(3, 3).copy_from(&-smtrx(&b));
        c * nu
    }

    #[test]
    fn coriolis_products_are_the_m2c_matrices_times_nu() {
        let p = OdinParams {
            r_g: [0.02, -0.03, 0.05],
            inertia: [5.0, 6.0, 7.0],
            added_mass: [-62.5, -50.0, -40.0, -1.0, -2.0, -3.0],
            ..OdinParams::default()
        };
        let md = OdinModel::new(&p);
        let nu = Vector6::new(0.5, -0.2, 0.3, 0.1, -0.4, 0.7);
        assert_relative_eq!(
            md.coriolis_rb(&nu),
            m2c_times(&md.m_rb, &nu),
            epsilon = 1e-12
        );
        assert_relative_eq!(md.coriolis_a(&nu), m2c_times(&md.m_a, &nu), epsilon = 1e-12);
    }

    #[test]
    fn level_and_neutral_has_no_restoring_force() {
        let md = model();
        let eta = Vector6::new(3.0, -2.0, 10.0, 0.0, 0.0, 1.3);
        assert_eq!(md.restoring(&eta), Vector6::zeros());
    }

    #[test]
    fn restoring_is_gradient_of_potential_in_pitch() {
        // With phi = 0 the pitch moment is dU/dtheta.
        let md = model();
        let (th, h) = (0.3, 1e-6);
        let u = |t: f64| md.potential_energy(&Vector6::new(0.0, 0.0, 0.0, 0.0, t, 0.0));
        let du = (u(th + h) - u(th - h)) / (2.0 * h);
        assert_relative_eq!(
            md.restoring(&Vector6::new(0.0, 0.0, 0.0, 0.0, th, 0.0))[4],
            du,
            epsilon = 1e-6
        );
    }

    #[test]
    fn mass_matrix_is_symmetric_positive_definite() {
        let md = model();
        assert_relative_eq!(md.m, md.m.transpose(), epsilon = 0.0);
        assert!(md.m.cholesky().is_some());
        assert_relative_eq!(md.m * md.m_inv, Matrix6::identity(), epsilon = 1e-12);
    }

    #[test]
    fn nu_dot_is_the_matrix_form() {
        let p = OdinParams {
            r_g: [0.02, -0.03, 0.05],
            r_b: [0.01, 0.02, -0.01],
            buoyancy: 1200.0,
            inertia: [5.0, 6.0, 7.0],
            added_mass: [-62.5, -50.0, -40.0, -1.0, -2.0, -3.0],
            ..OdinParams::default()
        };
        for md in [model(), OdinModel::new(&p)] {
            let eta = Vector6::new(1.0, 2.0, 3.0, 0.3, -0.5, 2.0);
            let nu = Vector6::new(0.5, -0.2, 0.3, 0.1, -0.4, 0.7);
            let nu_r = nu - Vector6::new(0.3, -0.4, 0.1, 0.0, 0.0, 0.0);
            let tau = Vector6::new(10.0, -20.0, 5.0, 1.0, -2.0, 3.0);
            let f = m2c_times(&md.m_rb, &nu)
                + m2c_times(&md.m_a, &nu_r)
                + md.damping(&nu_r)
                + md.restoring(&eta);
            let want = md.m_inv * (tau - f);
            assert_relative_eq!(
                md.nu_dot(&eta, &nu, &nu_r, &tau),
                want,
                max_relative = 1e-13
            );
        }
    }

    #[test]
    fn mass_products_are_nalgebras_bit_for_bit() {
        let off_axis = OdinParams {
            r_g: [0.02, -0.03, 0.05],
            ..OdinParams::default()
        };
        let mut seed = 11u64;
        let mut uniform = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 20.0 - 10.0
        };
        for (p, sparse) in [(OdinParams::default(), true), (off_axis, false)] {
            let md = OdinModel::new(&p);
            assert_eq!((md.m_mul.sparse, md.m_inv_mul.sparse), (sparse, sparse));
            for _ in 0..1000 {
                let v = Vector6::from_fn(|_, _| uniform());
                for (a, b) in [(&md.m_mul, md.m), (&md.m_inv_mul, md.m_inv)] {
                    let (got, want) = (a.mul(&v), b * v);
                    assert!(
                        got.iter()
                            .zip(&want)
                            .all(|(x, y)| x.to_bits() == y.to_bits())
                    );
                }
            }
        }
    }

    #[test]
    fn pseudo_inverse_is_right_inverse() {
        let md = model();
        assert_relative_eq!(md.e * md.e_pinv, Matrix6::identity(), epsilon = 1e-12);
        let eet = md.e * md.e.transpose();
        assert_relative_eq!(
            eet,
            Matrix6::from_diagonal(&eet.diagonal()),
            epsilon = 1e-15
        );
    }
}

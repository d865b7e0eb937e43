//! The plant as a pure derivative: `x = [eta; nu]`, `x_dot = f(x, tau, nu_c)` (paper Eq. 1).
use crate::marine::trig::sin_cos;
use crate::marine::{Attitude, OdinModel, Vector3, Vector6};
use nalgebra::SVector;

/// State `[eta (m, rad); nu (m/s, rad/s)]`.
pub type State = SVector<f64, 12>;

/// `eta` of a state.
#[inline(always)]
pub fn eta(x: &State) -> Vector6 {
    x.fixed_rows::<6>(0).into_owned()
}

/// `nu` of a state.
#[inline(always)]
pub fn nu(x: &State) -> Vector6 {
    x.fixed_rows::<6>(6).into_owned()
}

/// The body-frame current `nu_c = [R_zyx^T V_c (cos psi_c, sin psi_c, 0); 0]` (`docs/model.md`).
pub fn current_body(eta: &Vector6, speed: f64, direction: f64) -> Vector6 {
    current_body_at(&Attitude::of(eta), speed, direction)
}

/// [`current_body`] with the attitude's sines and cosines given.
pub fn current_body_at(att: &Attitude, speed: f64, direction: f64) -> Vector6 {
    let (s, c) = sin_cos(direction);
    let ned = Vector3::new(speed * c, speed * s, 0.0);
    let body = att.rzyx().transpose() * ned;
    Vector6::new(body.x, body.y, body.z, 0.0, 0.0, 0.0)
}

/// `eta_dot = J(eta) nu`, `nu_dot = M^-1 (tau - C_RB(nu) nu - C_A(nu_r) nu_r - D(nu_r) nu_r - g(eta))`,
/// `nu_r = nu - nu_c` (paper Eq. 1, in the `M nu_dot` form the paper writes).
#[inline(always)]
pub fn derivative(model: &OdinModel, x: &State, tau: &Vector6, nu_c: &Vector6) -> State {
    derivative_at(model, &Attitude::of(&eta(x)), x, tau, nu_c)
}

/// [`derivative`] with the attitude of `x` given (shared with the current's transform).
#[inline(always)]
pub fn derivative_at(
    model: &OdinModel,
    att: &Attitude,
    x: &State,
    tau: &Vector6,
    nu_c: &Vector6,
) -> State {
    let nu = nu(x);
    let eta_dot = crate::marine::eta_dot(att, &nu);
    let nu_dot = model.nu_dot_at(att, &nu, &(nu - nu_c), tau);
    let mut xd = State::zeros();
    xd.fixed_rows_mut::<6>(0).copy_from(&eta_dot);
    xd.fixed_rows_mut::<6>(6).copy_from(&nu_dot);
    xd
}

/// Kinetic plus potential energy, J (for the passivity check).
pub fn energy(model: &OdinModel, x: &State) -> f64 {
    let nu = nu(x);
    0.5 * nu.dot(&(model.m * nu)) + model.potential_energy(&eta(x))
}

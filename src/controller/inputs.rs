//! The checks of a communication step's arguments and held inputs before the controller steps:
//! the time and the step, the measurements and, with `reference` 2, the reference inputs. The
//! fast test runs on every step; the first bad element is named only when it fails.
use crate::marine::Vector6;
use crate::num::first_non_finite;

fn finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// `Err` naming the first bad argument or input: `t`, `h > 0` finite, `eta_meas`, `nu_meas`
/// and (when given) the reference inputs `[eta_d_in, eta_d_dot_in, eta_d_ddot_in]` finite.
pub(super) fn check(
    t: f64,
    h: f64,
    eta_meas: &Vector6,
    nu_meas: &Vector6,
    reference: Option<&[Vector6; 3]>,
) -> Result<(), String> {
    if !(t.is_finite() && h.is_finite() && h > 0.0) {
        return Err(format!(
            "do_step: t = {t:e}, h = {h:e}: need finite t and h > 0"
        ));
    }
    // The fast test on every step; the element is named only when one fails.
    if !(finite(eta_meas.as_slice()) && finite(nu_meas.as_slice())) {
        let inputs = [
            ("eta_meas", eta_meas.as_slice()),
            ("nu_meas", nu_meas.as_slice()),
        ];
        let (name, x) = first_non_finite(&inputs).unwrap_or_default();
        return Err(format!(
            "do_step at t = {t:e}: input {name} = {x:e} is not finite"
        ));
    }
    if let Some(external) = reference
        && !external.iter().all(|x| finite(x.as_slice()))
    {
        let [pos, vel, acc] = external;
        let reference = [
            ("eta_d_in", pos.as_slice()),
            ("eta_d_dot_in", vel.as_slice()),
            ("eta_d_ddot_in", acc.as_slice()),
        ];
        let (name, x) = first_non_finite(&reference).unwrap_or_default();
        return Err(format!(
            "do_step at t = {t:e}: reference input {name} = {x:e} is not finite"
        ));
    }
    Ok(())
}

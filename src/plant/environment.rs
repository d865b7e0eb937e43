//! Ocean current (Gauss-Markov speed, random-walk direction) and filtered measurement noise,
//! sampled on fixed grids so that both depend only on time and seed (`docs/model.md`).
use crate::num::Num;
use crate::rng::Rng;
use serde::{Deserialize, Serialize};

/// Random streams of one seed.
const STREAM_CURRENT: u64 = 1;
const STREAM_NOISE: u64 = 2;

/// Ocean current parameters (paper Section 4.1 (3), interpretation of `docs/model.md`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CurrentParams {
    /// Gauss-Markov rate `mu`, 1/s (2).
    pub mu: f64,
    /// Mean of the speed's driving noise `w1`, m/s2 (1).
    pub w_mean: f64,
    /// Variance of `w1` (2).
    pub w_variance: f64,
    /// Variance of the direction's driving noise `w2`, deg2/s2 (50).
    pub phase_variance_deg: f64,
    /// Speed limit `V_max`, m/s (1).
    pub v_max: f64,
    /// `V_c(0)`, m/s (0.5).
    pub v0: f64,
    /// `psi_c(0)`, rad (0).
    pub psi0: f64,
    /// Sample time `h_c`, s (0.01).
    pub sample_time: f64,
}

impl Default for CurrentParams {
    fn default() -> Self {
        Self {
            mu: 2.0,
            w_mean: 1.0,
            w_variance: 2.0,
            phase_variance_deg: 50.0,
            v_max: 1.0,
            v0: 0.5,
            psi0: 0.0,
            sample_time: 0.01,
        }
    }
}

/// Measurement-noise parameters (paper Section 4.1 (4), interpretation of `docs/model.md`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NoiseParams {
    /// Variance of the white noise on `eta` (0.05).
    pub eta_variance: f64,
    /// Low-pass cut-off on `eta`, rad/s (2).
    pub eta_cutoff: f64,
    /// Variance of the white noise on `nu` (0.01).
    pub nu_variance: f64,
    /// Low-pass cut-off on `nu`, rad/s (1).
    pub nu_cutoff: f64,
    /// Sample time `h_n`, s (0.01).
    pub sample_time: f64,
    /// What the stated variances mean ([`NoiseReading`]), FMI Integer 1..3 (1).
    pub reading: i32,
    /// Which of the 12 signals carry noise: bit `i` for `eta[i+1]` (i < 6) and `nu[i-5]`,
    /// FMI Integer 0..4095 (4095: all).
    pub channels: i32,
    /// Discretisation of the low-pass filter ([`NoiseFilter`]), FMI Integer 1..2 (1).
    pub filter: i32,
}

/// Readings of the paper's "Gaussian noise of variance s2 through a low-pass filter"
/// (Section 4.1 (4)), as the variance of each white sample `w[k]` they imply.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NoiseReading {
    /// 1: `s2` is the variance of each white sample: `var(w) = s2`.
    SampleVariance = 1,
    /// 2: `s2` is the two-sided power spectral density of continuous white noise, held over
    /// `h_n`: `var(w) = s2 / h_n`.
    SpectralDensity = 2,
    /// 3: `s2` is the stationary variance of the filtered noise:
    /// `var(w) = s2 (1 + a) / (1 - a)` (the inverse of `var(n) = var(w) (1 - a)/(1 + a)`).
    FilteredVariance = 3,
}

/// Discretisations of `w_c / (s + w_c)` on the grid `h_n`: `n[k+1] = a n[k] + (1 - a) w[k]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NoiseFilter {
    /// 1: exact for a held input, `a = exp(-w_c h_n)`.
    Exact = 1,
    /// 2: explicit Euler, `a = 1 - w_c h_n` (needs `w_c h_n < 1`).
    Euler = 2,
}

impl NoiseParams {
    /// The reading, if `reading` names one.
    pub fn reading(&self) -> Option<NoiseReading> {
        match self.reading {
            1 => Some(NoiseReading::SampleVariance),
            2 => Some(NoiseReading::SpectralDensity),
            3 => Some(NoiseReading::FilteredVariance),
            _ => None,
        }
    }

    /// The filter, if `filter` names one.
    pub fn filter(&self) -> Option<NoiseFilter> {
        match self.filter {
            1 => Some(NoiseFilter::Exact),
            2 => Some(NoiseFilter::Euler),
            _ => None,
        }
    }

    /// Rejects an unknown reading, filter or channel mask, and an Euler filter that would not
    /// be stable (`w_c h_n >= 1`), naming the parameter and its value.
    pub fn validate(&self) -> Result<(), String> {
        if self.reading().is_none() {
            return Err(format!(
                "parameter noise_reading = {} must be 1, 2 or 3",
                self.reading
            ));
        }
        let Some(filter) = self.filter() else {
            return Err(format!(
                "parameter noise_filter = {} must be 1 or 2",
                self.filter
            ));
        };
        if !(0..=4095).contains(&self.channels) {
            return Err(format!(
                "parameter noise_channels = {} must be in 0..4095",
                self.channels
            ));
        }
        for (name, wc) in [
            ("noise_eta_cutoff", self.eta_cutoff),
            ("noise_nu_cutoff", self.nu_cutoff),
        ] {
            if filter == NoiseFilter::Euler && wc * self.sample_time >= 1.0 {
                return Err(format!(
                    "parameter {name} = {} times noise_sample_time = {} must be < 1 for noise_filter = 2",
                    Num(wc),
                    Num(self.sample_time)
                ));
            }
        }
        Ok(())
    }

    /// The filters' poles and white-sample variances on `eta` and on `nu`: what
    /// [`Noise::at_with`] needs, computed once when the parameters are applied (the two
    /// `exp` of the exact filter are not taken on every measurement read).
    pub fn filter_coefficients(&self) -> NoiseCoefficients {
        NoiseCoefficients {
            eta: self.coefficients(self.eta_cutoff, self.eta_variance),
            nu: self.coefficients(self.nu_cutoff, self.nu_variance),
        }
    }

    /// The filter pole `a` and the white-sample variance `var(w)` for cut-off `w_c` and the
    /// stated variance `s2` under this reading and filter.
    fn coefficients(&self, w_c: f64, s2: f64) -> (f64, f64) {
        let h = self.sample_time;
        let a = match self.filter() {
            Some(NoiseFilter::Euler) => 1.0 - w_c * h,
            _ => libm::exp(-w_c * h),
        };
        let var = match self.reading() {
            Some(NoiseReading::SpectralDensity) => s2 / h,
            Some(NoiseReading::FilteredVariance) => s2 * (1.0 + a) / (1.0 - a),
            _ => s2,
        };
        (a, var)
    }
}

impl Default for NoiseParams {
    fn default() -> Self {
        Self {
            eta_variance: 0.05,
            eta_cutoff: 2.0,
            nu_variance: 0.01,
            nu_cutoff: 1.0,
            sample_time: 0.01,
            reading: 1,
            channels: 4095,
            filter: 1,
        }
    }
}

/// `(a, var(w))` of the noise on `eta` and on `nu` ([`NoiseParams::filter_coefficients`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NoiseCoefficients {
    eta: (f64, f64),
    nu: (f64, f64),
}

/// The index of the sample that holds at time `t` on a grid of step `h`
/// (robust to `t = k h` computed in floating point).
pub fn sample_index(t: f64, h: f64) -> u64 {
    (t / h + 1e-6).floor().max(0.0) as u64
}

/// Current state: speed `V_c` and direction `psi_c` at sample `k`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Current {
    k: u64,
    v: f64,
    psi: f64,
    rng: Rng,
}

impl Current {
    /// The process at sample 0.
    pub fn new(p: &CurrentParams, seed: u64) -> Self {
        Self {
            k: 0,
            v: p.v0,
            psi: p.psi0,
            rng: Rng::new(seed, STREAM_CURRENT),
        }
    }

    /// Advances to the sample that holds at `t` (never backwards) and returns `(V_c, psi_c)`:
    /// `V[k+1] = clamp(V[k] + h (-mu V[k] + w1), 0, V_max)`, `psi[k+1] = psi[k] + h w2`.
    pub fn at(&mut self, p: &CurrentParams, t: f64) -> (f64, f64) {
        let target = sample_index(t, p.sample_time);
        let h = p.sample_time;
        while self.k < target {
            let w1 = self.rng.gaussian(p.w_mean, p.w_variance);
            let w2 = self.rng.gaussian(0.0, p.phase_variance_deg).to_radians();
            self.v = (self.v + h * (-p.mu * self.v + w1)).clamp(0.0, p.v_max);
            self.psi += h * w2;
            self.k += 1;
        }
        (self.v, self.psi)
    }

    /// `(V_c, psi_c)` of the sample the process holds, without advancing (Model Exchange
    /// reads the held value between its time events).
    pub fn held(&self) -> (f64, f64) {
        (self.v, self.psi)
    }

    /// The index of the sample the process holds.
    pub fn sample(&self) -> u64 {
        self.k
    }
}

/// Checks a sample count `k` decoded from an FMU state against the time `t` of its plant
/// (`what` names the process): not ahead of the sample that holds at `t`, and, when the
/// process is on, no more than `max` samples behind it (the catch-up of the next call).
fn check_samples(what: &str, k: u64, t: f64, h: f64, on: bool, max: f64) -> Result<(), String> {
    let at = sample_index(t, h);
    if k > at.saturating_add(1) {
        return Err(format!(
            "{what} sample index {k} is ahead of the sample {at} that holds at t = {t:e} s"
        ));
    }
    if on && (at - k.min(at)) as f64 > max {
        return Err(format!(
            "{what} sample index {k} is more than {max:e} samples behind the sample {at} that \
             holds at t = {t:e} s"
        ));
    }
    Ok(())
}

impl Current {
    /// Checks a state decoded from an FMU state at plant time `t` (`on`: the current is
    /// enabled): a finite speed within `[0, v_max]`, a finite direction, a generator that can
    /// draw, a sample count consistent with `t`.
    pub fn check(&self, p: &CurrentParams, t: f64, on: bool, max: f64) -> Result<(), String> {
        if !(self.v.is_finite() && (0.0..=p.v_max).contains(&self.v)) {
            return Err(format!(
                "current speed = {:e} m/s is not in [0, current_v_max = {:e}]",
                self.v, p.v_max
            ));
        }
        if !self.psi.is_finite() {
            return Err(format!(
                "current direction = {:e} rad is not finite",
                self.psi
            ));
        }
        if !self.rng.can_draw() {
            return Err("the current's random generator is all zero: it cannot draw".into());
        }
        check_samples("current", self.k, t, p.sample_time, on, max)
    }
}

impl Noise {
    /// Checks a state decoded from an FMU state at plant time `t`, as [`Current::check`]:
    /// finite filter states, a generator that can draw, a sample count consistent with `t`.
    pub fn check(&self, p: &NoiseParams, t: f64, on: bool, max: f64) -> Result<(), String> {
        if let Some((i, x)) = self.n.iter().enumerate().find(|(_, x)| !x.is_finite()) {
            return Err(format!(
                "noise filter state n[{}] = {x:e} is not finite",
                i + 1
            ));
        }
        if !self.rng.can_draw() {
            return Err("the noise's random generator is all zero: it cannot draw".into());
        }
        check_samples("noise", self.k, t, p.sample_time, on, max)
    }
}

/// Low-pass filtered measurement noise on the 12 measured signals, `n[k+1] = a n[k] + (1 - a) w[k]`
/// with `a = exp(-w_c h_n)` (exact discretisation of `w_c/(s + w_c)` under a held input), `n[0] = 0`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Noise {
    k: u64,
    n: [f64; 12],
    rng: Rng,
}

impl Noise {
    /// The filter at rest at sample 0.
    pub fn new(seed: u64) -> Self {
        Self {
            k: 0,
            n: [0.0; 12],
            rng: Rng::new(seed, STREAM_NOISE),
        }
    }

    /// Advances to the sample that holds at `t` and returns `[n_eta; n_nu]`. Every channel
    /// draws its sample whether it carries noise or not, so the mask changes no other draw.
    pub fn at(&mut self, p: &NoiseParams, t: f64) -> [f64; 12] {
        self.at_with(p, &p.filter_coefficients(), t)
    }

    /// [`Self::at`] with the coefficients of `p` given (computed once by the caller).
    pub fn at_with(&mut self, p: &NoiseParams, c: &NoiseCoefficients, t: f64) -> [f64; 12] {
        let target = sample_index(t, p.sample_time);
        let ((a_eta, var_eta), (a_nu, var_nu)) = (c.eta, c.nu);
        while self.k < target {
            for i in 0..12 {
                let (a, var) = if i < 6 {
                    (a_eta, var_eta)
                } else {
                    (a_nu, var_nu)
                };
                let w = self.rng.gaussian(0.0, var);
                self.n[i] = a * self.n[i] + (1.0 - a) * w;
            }
            self.k += 1;
        }
        self.held(p)
    }

    /// `[n_eta; n_nu]` of the sample the filter holds (the channels `p` silences at 0),
    /// without advancing: what Model Exchange reads between its time events.
    pub fn held(&self, p: &NoiseParams) -> [f64; 12] {
        let mut out = self.n;
        for (i, n) in out.iter_mut().enumerate() {
            if p.channels & (1 << i) == 0 {
                *n = 0.0;
            }
        }
        out
    }

    /// The index of the sample the filter holds.
    pub fn sample(&self) -> u64 {
        self.k
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn current_is_bounded_and_has_the_stated_mean() {
        let p = CurrentParams::default();
        let mut c = Current::new(&p, 5);
        let mut sum = 0.0;
        let n = 100_000;
        for k in 1..=n {
            let (v, _) = c.at(&p, k as f64 * p.sample_time);
            assert!((0.0..=p.v_max).contains(&v));
            sum += v;
        }
        let mean = sum / n as f64;
        // 1/mu = 0.5 m/s before clamping; clamping at 0 and 1 shifts it a little.
        assert!((mean - 0.5).abs() < 0.05, "mean current {mean}");
    }

    #[test]
    fn noise_has_the_filtered_standard_deviation() {
        let p = NoiseParams::default();
        let mut nz = Noise::new(9);
        let (mut s0, mut s6) = (0.0, 0.0);
        let n = 200_000;
        for k in 1..=n {
            let v = nz.at(&p, k as f64 * p.sample_time);
            s0 += v[0] * v[0];
            s6 += v[6] * v[6];
        }
        let (sd0, sd6) = ((s0 / n as f64).sqrt(), (s6 / n as f64).sqrt());
        assert!((sd0 - 0.0224).abs() < 0.002, "eta noise sd {sd0}");
        assert!((sd6 - 0.00707).abs() < 0.0007, "nu noise sd {sd6}");
    }

    fn stationary_sd(p: &NoiseParams, channel: usize) -> f64 {
        let mut nz = Noise::new(9);
        let (mut s, n) = (0.0, 200_000);
        for k in 1..=n {
            let v = nz.at(p, k as f64 * p.sample_time)[channel];
            s += v * v;
        }
        (s / n as f64).sqrt()
    }

    #[test]
    fn each_reading_gives_its_variance() {
        let base = NoiseParams::default();
        let a: f64 = libm::exp(-base.eta_cutoff * base.sample_time);
        // reading 2: var(w) = s2 / h_n, so var(n) = s2 / h_n (1 - a)/(1 + a)
        let psd = NoiseParams {
            reading: 2,
            ..base.clone()
        };
        let want = (0.05 / 0.01 * (1.0 - a) / (1.0 + a)).sqrt();
        assert!(
            (stationary_sd(&psd, 0) / want - 1.0).abs() < 0.05,
            "psd reading"
        );
        // reading 3: the filtered noise itself has variance s2
        let out = NoiseParams {
            reading: 3,
            ..base.clone()
        };
        assert!(
            (stationary_sd(&out, 0) / 0.05f64.sqrt() - 1.0).abs() < 0.05,
            "output reading"
        );
        let euler = NoiseParams {
            reading: 3,
            filter: 2,
            ..base
        };
        assert!(
            (stationary_sd(&euler, 6) / 0.01f64.sqrt() - 1.0).abs() < 0.05,
            "euler filter"
        );
    }

    #[test]
    fn the_mask_silences_channels_and_leaves_the_others_bitwise() {
        let all = NoiseParams::default();
        let z_only = NoiseParams {
            channels: 1 << 2,
            ..all.clone()
        };
        let (mut a, mut b) = (Noise::new(4), Noise::new(4));
        for k in 1..=300 {
            let (va, vb) = (a.at(&all, k as f64 * 0.01), b.at(&z_only, k as f64 * 0.01));
            for i in 0..12 {
                let want = if i == 2 { va[i] } else { 0.0 };
                assert_eq!(vb[i].to_bits(), want.to_bits(), "channel {i} at sample {k}");
            }
        }
    }

    #[test]
    fn unknown_readings_are_refused_by_name() {
        let bad = |f: fn(&mut NoiseParams)| {
            let mut p = NoiseParams::default();
            f(&mut p);
            p.validate().unwrap_err()
        };
        assert!(bad(|p| p.reading = 4).contains("noise_reading = 4"));
        assert!(bad(|p| p.filter = 0).contains("noise_filter = 0"));
        assert!(bad(|p| p.channels = 4096).contains("noise_channels = 4096"));
        assert!(bad(|p| (p.filter, p.sample_time) = (2, 1.0)).contains("noise_eta_cutoff"));
        assert!(NoiseParams::default().validate().is_ok());
    }

    #[test]
    fn samples_do_not_depend_on_how_time_is_visited() {
        let p = NoiseParams::default();
        let (mut a, mut b) = (Noise::new(3), Noise::new(3));
        for k in 0..=400 {
            a.at(&p, k as f64 * 0.005);
        }
        for k in 0..=100 {
            b.at(&p, k as f64 * 0.02);
        }
        assert_eq!(a.at(&p, 2.0), b.at(&p, 2.0));
    }
}

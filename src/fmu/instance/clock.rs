//! The instance's own time, kept as `base + n h` so that it accumulates no rounding: every
//! time-dependent part of a model (fault onset, current and noise samples) sees the same time
//! whether the master computes its communication points as `t_k = t_0 + k h` or adds `h` up.
use serde::{Deserialize, Serialize};

/// How far the master's `currentCommunicationPoint` may lie from the instance's own time and
/// still be taken as that time: 1e-9 of the time (and at least 1e-9 s). A master that adds
/// 0.01 s ten thousand times is 1.4e-11 s off at t = 100 s, well inside; a master that skips
/// or repeats a step is a whole step off, and is refused.
pub fn tolerance(t: f64) -> f64 {
    1e-9 * t.abs().max(1.0)
}

/// Whether two step sizes are one: within 1e-9 of each other, relatively.
pub fn same_step(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs())
}

/// The largest step count of a clock: every count up to it is exact in `f64`.
const MAX_COUNT: u64 = 1 << 53;

/// `time = base + n h`: `n` steps of one size `h` since `base`. A step within [`same_step`] of
/// `h` counts as another step of `h` (a master that forms `h` as a difference of two times of
/// its own, in nanoseconds say, is off in the last bits); a step of another size starts a new
/// run from the time reached.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct Clock {
    base: f64,
    h: f64,
    n: u64,
}

impl Clock {
    /// The clock at `t0`, before any step.
    pub fn at(t0: f64) -> Self {
        Self {
            base: t0,
            h: 0.0,
            n: 0,
        }
    }

    /// Checks a clock decoded from an FMU state: finite base and step, a positive step once
    /// a step was taken, a count that `f64` holds exactly, a base not before `start`.
    pub fn check(&self, start: f64) -> Result<(), String> {
        if !self.base.is_finite() {
            return Err(format!("base = {:e} is not finite", self.base));
        }
        if !(self.h.is_finite() && self.h >= 0.0) {
            return Err(format!("step = {:e} is not finite and >= 0", self.h));
        }
        if self.n > MAX_COUNT {
            return Err(format!("step count n = {} is more than 2^53", self.n));
        }
        if self.n > 0 && self.h == 0.0 {
            return Err(format!("{} steps of size 0", self.n));
        }
        if self.n == 0 && self.h != 0.0 {
            return Err(format!("step = {:e} but no step taken", self.h));
        }
        if self.base < start - tolerance(start) {
            return Err(format!(
                "base = {:e} s is before startTime = {start:e} s",
                self.base
            ));
        }
        Ok(())
    }

    /// Whether no step was taken since `t0` (the clock is [`Clock::at`] `t0`).
    pub fn is_at(&self, t0: f64) -> bool {
        self.n == 0 && self.base.to_bits() == t0.to_bits()
    }

    /// The current time.
    pub fn now(&self) -> f64 {
        if self.n == 0 {
            self.base
        } else {
            self.base + self.n as f64 * self.h
        }
    }

    /// The step the model is to take for the master's `h`: the clock's own `h` when `h` is
    /// [`same_step`] as it, `h` itself otherwise.
    pub fn step(&self, h: f64) -> f64 {
        if self.n > 0 && same_step(h, self.h) {
            self.h
        } else {
            h
        }
    }

    /// Whether the master's `t` is this clock's time, within [`tolerance`].
    pub fn matches(&self, t: f64) -> bool {
        (t - self.now()).abs() <= tolerance(self.now())
    }

    /// The time after a step of `h` from now (what [`Clock::advance`] will give).
    pub fn after(&self, h: f64) -> f64 {
        self.advanced(h).now()
    }

    /// Takes one step of `h`.
    pub fn advance(&mut self, h: f64) {
        *self = self.advanced(h);
    }

    fn advanced(&self, h: f64) -> Self {
        if self.n > 0 && same_step(h, self.h) {
            Self {
                n: self.n + 1,
                ..*self
            }
        } else {
            Self {
                base: self.now(),
                h,
                n: 1,
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_steps_give_the_computed_grid_bit_for_bit() {
        let mut c = Clock::at(0.0);
        let mut summed = 0.0;
        for k in 1..=10_000u32 {
            assert!(c.matches(summed), "step {k}: {summed} against {}", c.now());
            c.advance(0.01);
            summed += 0.01;
            assert_eq!(c.now().to_bits(), (k as f64 * 0.01).to_bits());
        }
        assert!((summed - 100.0).abs() > 1e-12, "the summed time did drift");
    }

    #[test]
    fn a_new_step_size_starts_from_the_time_reached() {
        let mut c = Clock::at(1.0);
        c.advance(0.5);
        c.advance(0.5);
        c.advance(0.25);
        assert_eq!(c.now(), 2.25);
        assert_eq!(c.after(0.25), 2.5);
        assert_eq!(c.now(), 2.25, "after() does not move the clock");
    }

    #[test]
    fn a_step_off_in_the_last_bits_is_the_same_step() {
        let mut c = Clock::at(0.0);
        c.advance(0.01);
        let h = 0.01 * (1.0 + 4.0 * f64::EPSILON);
        assert_eq!(c.step(h), 0.01);
        c.advance(h);
        assert_eq!(c.now().to_bits(), 0.02f64.to_bits());
        assert_eq!(c.step(0.02), 0.02, "another step size is taken as it is");
    }

    #[test]
    fn a_skipped_or_repeated_step_is_refused() {
        let mut c = Clock::at(0.0);
        c.advance(0.01);
        assert!(c.matches(0.01 + 1e-12));
        assert!(!c.matches(0.0));
        assert!(!c.matches(0.02));
    }
}

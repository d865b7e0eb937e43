//! Numbers in messages: exact (the shortest decimal that reads back as the same `f64`, as both
//! `{}` and `{:e}` write it) and short. `{}` alone writes `1e300` with 301 digits and `1e-300`
//! with 300 zeros; [`Num`] keeps the plain form where it is short (`0.5`, `-10000`, `-1.5`: the
//! parameter messages hosts already match) and takes the exponent form otherwise.
use std::fmt;

/// An `f64` for a message (see the module).
#[derive(Clone, Copy, Debug)]
pub struct Num(pub f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let a = self.0.abs();
        if !a.is_finite() || a == 0.0 || (1e-4..1e15).contains(&a) {
            write!(f, "{}", self.0)
        } else {
            write!(f, "{:e}", self.0)
        }
    }
}

/// The first element of the named slices that is not finite, as its name (`name[i]`, 1-based;
/// the bare name for a slice of one) and its value: what a message names. Out of line, for
/// the path that has already found one.
#[cold]
pub fn first_non_finite(named: &[(&str, &[f64])]) -> Option<(String, f64)> {
    named.iter().find_map(|(name, v)| {
        let (i, x) = v.iter().enumerate().find(|(_, x)| !x.is_finite())?;
        let name = if v.len() == 1 {
            name.to_string()
        } else {
            format!("{name}[{}]", i + 1)
        };
        Some((name, *x))
    })
}

#[cfg(test)]
mod tests {
    use super::Num;

    #[test]
    fn short_and_exact() {
        for (x, s) in [
            (0.5, "0.5"),
            (-1e4, "-10000"),
            (1e300, "1e300"),
            (-1e-300, "-1e-300"),
            (f64::NAN, "NaN"),
            (f64::NEG_INFINITY, "-inf"),
            (0.0, "0"),
            (1e15, "1e15"),
            (5e-5, "5e-5"),
        ] {
            assert_eq!(Num(x).to_string(), s);
        }
        for x in [
            0.1 + 0.2,
            1.0 / 3.0,
            6.02214076e23,
            1.602e-19,
            f64::MAX,
            f64::MIN_POSITIVE,
        ] {
            let s = Num(x).to_string();
            assert!(s.len() <= 24, "{s}");
            assert_eq!(s.parse::<f64>().unwrap().to_bits(), x.to_bits(), "{s}");
        }
    }
}

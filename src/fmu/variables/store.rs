//! The current values of a model's variables ([`Store`]): what the instance owns and the
//! model's hooks read and write.
use super::{Value, Variable};
use serde::{Deserialize, Serialize};

/// The current values of a model's variables, indexed by value reference.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Store {
    values: Vec<Value>,
}

impl Store {
    /// Every variable at its start value.
    pub fn new(vars: &[Variable]) -> Self {
        Self {
            values: vars.iter().map(|v| v.start.clone()).collect(),
        }
    }

    /// Number of variables.
    pub fn len(&self) -> usize {
        self.values.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// The value at `vr`.
    pub fn value(&self, vr: u32) -> Option<&Value> {
        self.values.get(vr as usize)
    }

    /// Replaces the value at `vr` (the caller checked the type).
    pub fn set_value(&mut self, vr: u32, v: Value) {
        self.values[vr as usize] = v;
    }

    /// A Real (0 if `vr` is not a Real: the model's own value references are trusted).
    pub fn real(&self, vr: u32) -> f64 {
        match self.values.get(vr as usize) {
            Some(Value::Real(x)) => *x,
            _ => 0.0,
        }
    }

    /// `N` consecutive Reals from `vr`.
    pub fn reals<const N: usize>(&self, vr: u32) -> [f64; N] {
        std::array::from_fn(|i| self.real(vr + i as u32))
    }

    /// Writes a Real.
    pub fn set_real(&mut self, vr: u32, x: f64) {
        if let Some(Value::Real(v)) = self.values.get_mut(vr as usize) {
            *v = x;
        }
    }

    /// Writes consecutive Reals from `vr`.
    pub fn set_reals(&mut self, vr: u32, xs: &[f64]) {
        for (i, x) in xs.iter().enumerate() {
            self.set_real(vr + i as u32, *x);
        }
    }

    /// An Integer.
    pub fn integer(&self, vr: u32) -> i32 {
        match self.values.get(vr as usize) {
            Some(Value::Integer(x)) => *x,
            _ => 0,
        }
    }

    /// A Boolean.
    pub fn boolean(&self, vr: u32) -> bool {
        matches!(self.values.get(vr as usize), Some(Value::Boolean(true)))
    }

    /// Writes a Boolean.
    pub fn set_boolean(&mut self, vr: u32, b: bool) {
        if let Some(Value::Boolean(v)) = self.values.get_mut(vr as usize) {
            *v = b;
        }
    }
}

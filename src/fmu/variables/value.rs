//! The values of variables: [`Value`], one of the four types every model here uses.
use serde::{Deserialize, Serialize};

/// A value (also the start value of a variable).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl Value {
    /// The core's name of the value's type (FMI 2.0 uses the same names; FMI 3.0 maps them).
    pub fn type_name(&self) -> &'static str {
        match self {
            Value::Real(_) => "Real",
            Value::Integer(_) => "Integer",
            Value::Boolean(_) => "Boolean",
            Value::String(_) => "String",
        }
    }

    /// The number of a Real.
    pub fn as_real(&self) -> Option<f64> {
        match self {
            Value::Real(x) => Some(*x),
            _ => None,
        }
    }

    /// The number of an Integer.
    pub fn as_integer(&self) -> Option<i32> {
        match self {
            Value::Integer(x) => Some(*x),
            _ => None,
        }
    }

    /// The text of a String.
    pub fn as_text(&self) -> Option<String> {
        match self {
            Value::String(s) => Some(s.clone()),
            _ => None,
        }
    }

    /// The truth of a Boolean.
    pub fn as_boolean(&self) -> Option<bool> {
        match self {
            Value::Boolean(b) => Some(*b),
            _ => None,
        }
    }
}

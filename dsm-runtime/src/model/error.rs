//! Errors for model data that make no physical sense.

/// A model quantity that is out of its physical range.
///
/// `field` names the quantity as a rotor file spells it (`length`, `od`, `nu`, ...), `value`
/// is what was given, and `reason` says what was expected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("invalid {field} = {value}: {reason}")]
pub struct InvalidValue {
    /// The name of the quantity, as in the rotor file.
    pub field: &'static str,
    /// The value that was given.
    pub value: f64,
    /// What was expected instead.
    pub reason: &'static str,
}

impl InvalidValue {
    pub(crate) fn new(field: &'static str, value: f64, reason: &'static str) -> Self {
        InvalidValue {
            field,
            value,
            reason,
        }
    }
}

/// Checks that `value` is finite and strictly positive.
pub(crate) fn positive(field: &'static str, value: f64) -> Result<f64, InvalidValue> {
    if !value.is_finite() {
        Err(InvalidValue::new(field, value, "must be a finite number"))
    } else if value <= 0.0 {
        Err(InvalidValue::new(field, value, "must be positive"))
    } else {
        Ok(value)
    }
}

/// Checks that `value` is finite and not negative.
pub(crate) fn non_negative(field: &'static str, value: f64) -> Result<f64, InvalidValue> {
    if !value.is_finite() {
        Err(InvalidValue::new(field, value, "must be a finite number"))
    } else if value < 0.0 {
        Err(InvalidValue::new(field, value, "must not be negative"))
    } else {
        Ok(value)
    }
}

/// Checks that `value` is finite.
pub(crate) fn finite(field: &'static str, value: f64) -> Result<f64, InvalidValue> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(InvalidValue::new(field, value, "must be a finite number"))
    }
}

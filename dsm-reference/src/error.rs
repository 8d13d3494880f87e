//! Errors of the reference models.

/// Why a reference evaluation has no finite answer.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ReferenceError {
    /// An input (`lambda` [rad/s], `omega` [rad/s] or a section constant) is NaN or infinite.
    #[error("reference input {field} = {value} is not a finite number")]
    NonFinite {
        /// Which input.
        field: &'static str,
        /// The value that was given.
        value: f64,
    },
    /// The section constants are not physical (`l`, `EJ` must be positive, `rho A`, `rho J`,
    /// `1/(kappa G A)` not negative).
    #[error("reference input {field} = {value} is out of range")]
    OutOfRange {
        /// Which input.
        field: &'static str,
        /// The value that was given.
        value: f64,
    },
    /// The whirl frequency is a clamped-clamped natural frequency of the element (a pole of the
    /// dynamic stiffness), or so close to one that an entry exceeds the f64 range.
    #[error("lambda = {lambda} rad/s is at a pole of the element dynamic stiffness")]
    Pole {
        /// The whirl frequency [rad/s].
        lambda: f64,
    },
    /// The complex whirl frequency is a (complex) clamped-clamped root of the element, or so
    /// close to one that an entry exceeds the f64 range.
    #[error("lambda = {re} + {im} i rad/s is at a pole of the element dynamic stiffness")]
    ComplexPole {
        /// Real part of the whirl frequency [rad/s].
        re: f64,
        /// Imaginary part of the whirl frequency [rad/s].
        im: f64,
    },
}

//! The two axes of the plan besides the theory: the scalar type of a kernel (real `lambda`, or
//! complex `lambda` for damped whirl) and the regime of the element formulas it evaluates.

use crate::emit::kernel::ComplexSpec;
use crate::passes::theory::Theory;
use crate::passes::whirl::Whirl;
use proc_macro2::TokenStream;
use quote::quote;

/// The scalar type of the whirl `lambda` a kernel takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Scalar {
    /// `f64` arithmetic, real `lambda`.
    Real,
    /// `Complex64` arithmetic for a complex `lambda` at a real spin `omega` (docs/theory.md
    /// section 4: the element matrix is analytic in `lambda`, so the same formulas hold).
    Complex,
}

impl Scalar {
    /// Both, in the order their kernels are generated.
    pub(crate) const ALL: [Scalar; 2] = [Scalar::Real, Scalar::Complex];

    /// The regimes the run-time dispatch tells apart, in its order.
    pub(crate) fn dispatch_regimes(self) -> &'static [Regime] {
        match self {
            Scalar::Real => &[Regime::Transfer, Regime::Hyperbolic, Regime::Trigonometric],
            Scalar::Complex => &[Regime::Transfer, Regime::Closed],
        }
    }

    /// The regimes with kernels of their own for theory `t`: `W < 0` occurs for real
    /// `lambda` only with both shear and rotary inertia (elsewhere the trigonometric arm of the
    /// dispatch takes the hyperbolic kernel); for complex `lambda` one scaled closed form
    /// covers both signs of `W`.
    pub(crate) fn regimes(self, t: Theory) -> Vec<Regime> {
        match self {
            Scalar::Real if t.admits_negative_w() => {
                vec![Regime::Transfer, Regime::Hyperbolic, Regime::Trigonometric]
            }
            Scalar::Real => vec![Regime::Transfer, Regime::Hyperbolic],
            Scalar::Complex => vec![Regime::Transfer, Regime::Closed],
        }
    }

    /// The complex type of a kernel's values: `None` for real kernels; for complex ones,
    /// the complex input symbols and the struct fields that stay real.
    pub(crate) fn spec(self, inputs: &[&str], real_fields: &[&str]) -> Option<ComplexSpec> {
        match self {
            Scalar::Real => None,
            Scalar::Complex => Some(ComplexSpec {
                inputs: inputs.iter().map(|s| s.to_string()).collect(),
                real_fields: real_fields.iter().map(|s| s.to_string()).collect(),
            }),
        }
    }

    /// The whirls with kernels of their own: the synchronous ones (`lambda = +-omega`) only
    /// for real `lambda`.
    pub(crate) fn whirls(self) -> &'static [Whirl] {
        match self {
            Scalar::Real => &Whirl::ALL,
            Scalar::Complex => &[Whirl::General],
        }
    }
}

/// The regimes of the element kernels.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Regime {
    /// Small arguments: the transfer matrix with generated series.
    Transfer,
    /// Real, `W >= 0`: Eq. 17 in entire-function form, scaled by `exp(-mu1)`.
    Hyperbolic,
    /// Real, `W < 0`: the same form with `tau1 < 0`.
    Trigonometric,
    /// Complex: the entire-function form with both roots scaled.
    Closed,
}

impl Regime {
    pub(crate) fn ident(self) -> &'static str {
        match self {
            Regime::Transfer => "transfer",
            Regime::Hyperbolic => "hyperbolic",
            Regime::Trigonometric => "trigonometric",
            Regime::Closed => "closed",
        }
    }

    /// The run-time enum value (`Regime::..` or `ComplexRegime::..`).
    pub(crate) fn variant(self, scalar: Scalar) -> TokenStream {
        let v = crate::emit::expr::ident(match self {
            Regime::Transfer => "Transfer",
            Regime::Hyperbolic => "Hyperbolic",
            Regime::Trigonometric => "Trigonometric",
            Regime::Closed => "Closed",
        });
        match scalar {
            Scalar::Real => quote!(Regime::#v),
            Scalar::Complex => quote!(ComplexRegime::#v),
        }
    }
}

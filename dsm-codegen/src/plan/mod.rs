//! The kernel plan: which kernels exist and how each is derived from the formula source.
//!
//! For every scalar type ([`regime::Scalar`]: real `lambda`, complex `lambda`) the shared items
//! ([`common_items`], the Eq. 31 [`combination`]) and for every beam theory
//! ([`theory_kernels`]):
//! - the invariants (Eq. 6 and 10, [`invariants`]), per whirl (real: synchronous forward,
//!   synchronous backward, general; complex: general);
//! - per regime ([`regime::Regime`]) the forward 4x4 matrix and the normalised clamped-clamped
//!   determinant, each straight-line code: `transfer` (small arguments: the entire transfer
//!   matrix with generated series, [`transfer`]) and the closed forms ([`closed`]: real
//!   `hyperbolic`, `W >= 0`, and for Timoshenko `trigonometric`, `W < 0`; complex `closed`);
//! - for real `lambda` the element-prologue forms ([`prepared`]);
//! - the front doors ([`front`]): one dispatch on the regime outside the kernels, the
//!   forward/backward pairs, `k4_<theory>_<whirl>` and the Eq. 31 `k8_<theory>_<whirl>`;
//! - the axial-force kernels ([`axial`]): the effective invariants, then the regime kernels of
//!   the theory with rotary inertia, rescaled (`k4_<theory>_axial_general`, `k8_..`);
//!
//! then one zero-sized type per theory implementing the trait `Theory`, and the dispatch from
//! the run-time `BeamTheory` to it ([`theory_types`]); the file's [`header`]. The rod kernels
//! (axial and torsional, [`rod`]) are a second file, the torque element ([`torque`]) a third.

mod axial;
mod closed;
mod combination;
mod common_items;
mod forms;
mod front;
pub mod header;
mod invariants;
mod prepared;
mod regime;
mod rod;
mod roots;
mod shared_factors;
mod theory_kernels;
mod theory_types;
mod torque;
mod transfer;

pub use forms::GenerateError;
pub use rod::ROD_SERIES_RADIUS;
pub use transfer::{SERIES_RADIUS, SERIES_STEPS};

use crate::emit::kernel::emit;
use crate::emit::render;
use crate::formulas::FormulaSource;
use crate::ir::Graph;
use crate::passes::theory::Theory;
use proc_macro2::{Literal, TokenStream};
use quote::quote;
use regime::Scalar;

/// One generated source file.
#[derive(Debug, Clone)]
pub struct GeneratedFile {
    /// Its file name (`generated.rs`).
    pub name: String,
    pub contents: String,
    /// Names of the kernels in it.
    pub kernels: Vec<String>,
}

/// Generates every kernel: the file dsm-runtime includes.
pub fn generate() -> Result<Vec<GeneratedFile>, GenerateError> {
    let src = FormulaSource::load()?;
    let mut g = Graph::new();
    let el = forms::entire_element(&mut g, &src)?;
    let mut items = TokenStream::new();
    let mut names = Vec::new();
    for scalar in Scalar::ALL {
        items.extend(common_items::shared_items(scalar));
        items.extend(combination::combination(&mut g, &src, scalar)?);
        let mut theories = Vec::new();
        for t in Theory::ALL {
            theories.push(theory_kernels::theory_kernels(
                &mut g, &src, &el, t, scalar,
            )?);
        }
        if scalar == Scalar::Real {
            let len = theories.iter().map(|b| b.prologue_len).max().unwrap_or(0);
            items.extend(prologue_type(len));
        }
        for built in theories {
            for k in &built.kernels {
                items.extend(emit(&g, k).0);
                names.push(k.name.clone());
            }
            items.extend(built.dispatch);
        }
        let (axial_items, axial_names) = axial::axial_kernels(&mut g, &src, scalar)?;
        items.extend(axial_items);
        names.extend(axial_names);
    }
    items.extend(theory_types::theory_types());
    let mut contents = render(&header::header(), items)?;
    contents.push_str(&theory_types::dispatch_macro());
    Ok(vec![
        GeneratedFile {
            name: "generated.rs".into(),
            contents,
            kernels: names,
        },
        rod::rod_file()?,
        torque::torque_file()?,
    ])
}

/// One prologue type for all theories: as long as the longest, the others padded with zeros.
fn prologue_type(len: usize) -> TokenStream {
    let n = Literal::usize_unsuffixed(len);
    quote! {
        /// Length of an [`ElementPrologue`].
        pub const PROLOGUE_LEN: usize = #n;
        /// The element constants of one element, computed once (`prologue_<theory>(s)`) and
        /// read by the prepared kernels at every speed point; slots 0..5 are the section
        /// constants `l, ej, rho_a, rho_j, shear_c`.
        pub type ElementPrologue = [f64; PROLOGUE_LEN];
    }
}

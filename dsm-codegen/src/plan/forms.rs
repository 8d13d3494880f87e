//! What every part of the plan shares: the error type, reading values out of an evaluated
//! formula set, the paper's element in entire-function form, and the forms of one regime.

use crate::emit::kernel::Kernel;
use crate::formulas::{FormulaError, FormulaSource, Value};
use crate::ir::{Graph, Id};
use crate::passes::entire::{self, Roots};
use crate::passes::factor;
use proc_macro2::TokenStream;
use std::collections::HashMap;

/// What can go wrong generating.
#[derive(Debug, thiserror::Error)]
pub enum GenerateError {
    #[error(transparent)]
    Formula(#[from] FormulaError),
    #[error("entire-function form of `{entry}`: {source}")]
    Entire {
        entry: String,
        source: entire::EntireError,
    },
    #[error("scaling of `{entry}` left exp(mu1)^{degree}")]
    Scaling { entry: String, degree: i32 },
    #[error("emitted code does not parse: {0}")]
    Syntax(#[from] syn::Error),
}

pub(crate) fn syms(g: &mut Graph, names: &[&str]) -> HashMap<String, Value> {
    names
        .iter()
        .map(|n| (n.to_string(), Value::Scalar(g.sym(n))))
        .collect()
}

pub(crate) fn scalar(env: &HashMap<String, Value>, name: &str) -> Result<Id, GenerateError> {
    Ok(env
        .get(name)
        .ok_or_else(|| FormulaError::UnknownName(name.into()))?
        .scalar()?)
}

pub(crate) fn matrix(
    env: &HashMap<String, Value>,
    name: &str,
) -> Result<Vec<Vec<Id>>, GenerateError> {
    Ok(env
        .get(name)
        .ok_or_else(|| FormulaError::UnknownName(name.into()))?
        .matrix()?
        .clone())
}

pub(crate) fn map_matrix(
    m: &[Vec<Id>],
    mut f: impl FnMut(Id) -> Result<Id, GenerateError>,
) -> Result<Vec<Vec<Id>>, GenerateError> {
    m.iter()
        .map(|row| row.iter().map(|&x| f(x)).collect())
        .collect()
}

/// The paper's element in entire-function form: the 4x4 matrix and the determinant `d`
/// as `mu1^a mu2^b x`.
pub(crate) struct EntireElement {
    pub(crate) k: Vec<Vec<Id>>,
    pub(crate) d_powers: (i32, i32),
    pub(crate) d: Id,
}

pub(crate) fn entire_element(
    g: &mut Graph,
    src: &FormulaSource,
) -> Result<EntireElement, GenerateError> {
    let fe = src.set("forward_element")?;
    let out = fe.evaluate_symbolic(g)?;
    let layout = src.set("layout")?;
    let mut lin = HashMap::new();
    for n in &layout.inputs {
        lin.insert(n.clone(), out[n].clone());
    }
    let lo = layout.evaluate(g, &lin)?;
    let k = matrix(&lo, "k")?;
    let k = map_matrix(&k, |x| {
        entire::rewrite(g, x, Roots::FORWARD).map_err(|source| GenerateError::Entire {
            entry: "k".into(),
            source,
        })
    })?;
    let d = scalar(&out, "d")?;
    let (a, b, d) = entire::rewrite_with_powers(g, d, Roots::FORWARD).map_err(|source| {
        GenerateError::Entire {
            entry: "d".into(),
            source,
        }
    })?;
    Ok(EntireElement {
        k,
        d_powers: (a, b),
        d,
    })
}

/// The kernels of one theory and scalar type, and the front doors that dispatch to them.
pub(crate) struct Built {
    pub(crate) kernels: Vec<Kernel>,
    pub(crate) dispatch: Vec<TokenStream>,
    /// The number of element-prologue slots the kernels read (0 without a prologue).
    pub(crate) prologue_len: usize,
}

/// The forms of one regime: the 4x4 matrix, the normalised clamped-clamped determinant and
/// the intermediate values bound under their names.
pub(crate) type RegimeForms = (Vec<Vec<Id>>, Id, Vec<(String, Id)>);

/// The forms of a regime with the common factors of their sums taken out
/// ([`crate::passes::factor`]).
pub(crate) fn factored(
    g: &mut Graph,
    k: Vec<Vec<Id>>,
    delta: Id,
    named: Vec<(String, Id)>,
) -> RegimeForms {
    let mut memo = HashMap::new();
    let k = k
        .iter()
        .map(|row| {
            row.iter()
                .map(|&x| factor::factor(g, x, &mut memo))
                .collect()
        })
        .collect();
    let delta = factor::factor(g, delta, &mut memo);
    let named = named
        .into_iter()
        .map(|(n, id)| (n, factor::factor(g, id, &mut memo)))
        .collect();
    (k, delta, named)
}

/// An unsuffixed integer literal (an index).
pub(crate) fn lit(i: usize) -> proc_macro2::Literal {
    proc_macro2::Literal::usize_unsuffixed(i)
}

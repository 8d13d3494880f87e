//! The formula sources: `formulas/raffa_vatta.rs` (the beam) and `formulas/rod.rs` (axial and
//! torsional rods), parsed with `syn`.
//!
//! Each `fn` of the source is a [`FormulaSet`]: its parameters are inputs, its `let`
//! statements formulas. [`FormulaSet::evaluate`] builds the formulas into the IR for given
//! inputs, so every kernel is derived from this one text.

use crate::ir::{Func, Graph, Id};
use std::collections::HashMap;
use syn::{BinOp, Expr, Lit, Pat, Stmt, UnOp};

/// The formula source text, embedded so the generator needs no file at run time.
pub const SOURCE: &str = include_str!("../formulas/raffa_vatta.rs");
/// Its path in the repository, for headers.
pub const SOURCE_PATH: &str = "dsm-codegen/formulas/raffa_vatta.rs";
/// The rod formula source (axial and torsional elements), embedded likewise.
pub const ROD_SOURCE: &str = include_str!("../formulas/rod.rs");
/// Its path in the repository, for headers.
pub const ROD_SOURCE_PATH: &str = "dsm-codegen/formulas/rod.rs";
/// The torque formula source (the shaft element under a constant torque), embedded likewise.
pub const TORQUE_SOURCE: &str = include_str!("../formulas/torque.rs");
/// Its path in the repository, for headers.
pub const TORQUE_SOURCE_PATH: &str = "dsm-codegen/formulas/torque.rs";

/// A value in a formula: a scalar or a matrix of scalars.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Scalar(Id),
    Matrix(Vec<Vec<Id>>),
}

impl Value {
    pub fn scalar(&self) -> Result<Id, FormulaError> {
        match self {
            Value::Scalar(id) => Ok(*id),
            Value::Matrix(_) => Err(FormulaError::Type(
                "expected a scalar, found a matrix".into(),
            )),
        }
    }

    pub fn matrix(&self) -> Result<&Vec<Vec<Id>>, FormulaError> {
        match self {
            Value::Matrix(m) => Ok(m),
            Value::Scalar(_) => Err(FormulaError::Type(
                "expected a matrix, found a scalar".into(),
            )),
        }
    }
}

/// What can go wrong reading the formula source.
#[derive(Debug, thiserror::Error)]
pub enum FormulaError {
    #[error("formula source does not parse: {0}")]
    Parse(#[from] syn::Error),
    #[error("no formula set `{0}` in the formula source")]
    MissingSet(String),
    #[error("formula set `{set}`: no value for input `{input}`")]
    MissingInput { set: String, input: String },
    #[error("unknown name `{0}` in a formula")]
    UnknownName(String),
    #[error("unsupported syntax in a formula: {0}")]
    Unsupported(String),
    #[error("type error in a formula: {0}")]
    Type(String),
}

/// One `fn` of the formula source.
#[derive(Debug, Clone)]
pub struct FormulaSet {
    /// The function's name.
    pub name: String,
    /// Its doc comment (the paper's equation numbers).
    pub doc: String,
    /// Input names, in order.
    pub inputs: Vec<String>,
    /// The `let` statements: name and expression.
    pub formulas: Vec<(String, Expr)>,
}

/// All formula sets of the source.
#[derive(Debug, Clone)]
pub struct FormulaSource {
    pub sets: Vec<FormulaSet>,
}

impl FormulaSource {
    /// Parses the embedded formula source.
    pub fn load() -> Result<Self, FormulaError> {
        Self::parse(SOURCE)
    }

    /// Parses the embedded rod formula source.
    pub fn load_rod() -> Result<Self, FormulaError> {
        Self::parse(ROD_SOURCE)
    }

    /// Parses the embedded torque formula source.
    pub fn load_torque() -> Result<Self, FormulaError> {
        Self::parse(TORQUE_SOURCE)
    }

    pub fn parse(text: &str) -> Result<Self, FormulaError> {
        let file = syn::parse_file(text)?;
        let mut sets = Vec::new();
        for item in file.items {
            let syn::Item::Fn(f) = item else {
                return Err(FormulaError::Unsupported("only `fn` items".into()));
            };
            let mut doc = String::new();
            for attr in &f.attrs {
                if let syn::Meta::NameValue(nv) = &attr.meta {
                    if nv.path.is_ident("doc") {
                        if let Expr::Lit(syn::ExprLit {
                            lit: Lit::Str(s), ..
                        }) = &nv.value
                        {
                            doc.push_str(s.value().trim());
                            doc.push('\n');
                        }
                    }
                }
            }
            let mut inputs = Vec::new();
            for arg in &f.sig.inputs {
                let syn::FnArg::Typed(pt) = arg else {
                    return Err(FormulaError::Unsupported("self parameter".into()));
                };
                inputs.push(pat_name(&pt.pat)?);
            }
            let mut formulas = Vec::new();
            for stmt in &f.block.stmts {
                let Stmt::Local(local) = stmt else {
                    return Err(FormulaError::Unsupported("only `let` statements".into()));
                };
                let name = pat_name(&local.pat)?;
                let init = local.init.as_ref().ok_or_else(|| {
                    FormulaError::Unsupported(format!("`let {name}` without a value"))
                })?;
                formulas.push((name, (*init.expr).clone()));
            }
            sets.push(FormulaSet {
                name: f.sig.ident.to_string(),
                doc,
                inputs,
                formulas,
            });
        }
        Ok(FormulaSource { sets })
    }

    pub fn set(&self, name: &str) -> Result<&FormulaSet, FormulaError> {
        self.sets
            .iter()
            .find(|s| s.name == name)
            .ok_or_else(|| FormulaError::MissingSet(name.into()))
    }
}

fn pat_name(p: &Pat) -> Result<String, FormulaError> {
    match p {
        Pat::Ident(i) => Ok(i.ident.to_string()),
        Pat::Type(t) => pat_name(&t.pat),
        _ => Err(FormulaError::Unsupported(
            "patterns other than a name".into(),
        )),
    }
}

impl FormulaSet {
    /// Builds every formula of the set into `g`, with the inputs bound to `inputs`; returns
    /// all bindings (inputs and formulas) by name.
    pub fn evaluate(
        &self,
        g: &mut Graph,
        inputs: &HashMap<String, Value>,
    ) -> Result<HashMap<String, Value>, FormulaError> {
        let mut env = HashMap::new();
        for name in &self.inputs {
            let v = inputs
                .get(name)
                .cloned()
                .ok_or_else(|| FormulaError::MissingInput {
                    set: self.name.clone(),
                    input: name.clone(),
                })?;
            env.insert(name.clone(), v);
        }
        for (name, expr) in &self.formulas {
            let v = eval(g, &env, expr)?;
            env.insert(name.clone(), v);
        }
        Ok(env)
    }

    /// Builds every formula with each input bound to the symbol of its own name.
    pub fn evaluate_symbolic(&self, g: &mut Graph) -> Result<HashMap<String, Value>, FormulaError> {
        let inputs = self
            .inputs
            .iter()
            .map(|n| (n.clone(), Value::Scalar(g.sym(n))))
            .collect();
        self.evaluate(g, &inputs)
    }

    /// The names of the set's formulas, in order.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.formulas.iter().map(|(n, _)| n.as_str())
    }
}

fn eval(g: &mut Graph, env: &HashMap<String, Value>, e: &Expr) -> Result<Value, FormulaError> {
    match e {
        Expr::Lit(l) => match &l.lit {
            Lit::Float(f) => Ok(Value::Scalar(g.constant(f.base10_parse::<f64>()?))),
            Lit::Int(i) => Ok(Value::Scalar(g.constant(i.base10_parse::<f64>()?))),
            _ => Err(FormulaError::Unsupported("non-numeric literal".into())),
        },
        Expr::Path(p) => {
            let name = p
                .path
                .get_ident()
                .map(|i| i.to_string())
                .unwrap_or_default();
            env.get(&name)
                .cloned()
                .ok_or(FormulaError::UnknownName(name))
        }
        Expr::Paren(p) => eval(g, env, &p.expr),
        Expr::Group(p) => eval(g, env, &p.expr),
        Expr::Unary(u) => match u.op {
            UnOp::Neg(_) => {
                let v = eval(g, env, &u.expr)?;
                let m1 = Value::Scalar(g.constant(-1.0));
                mul(g, &m1, &v)
            }
            _ => Err(FormulaError::Unsupported("unary operator".into())),
        },
        Expr::Binary(b) => {
            let l = eval(g, env, &b.left)?;
            let r = eval(g, env, &b.right)?;
            match b.op {
                BinOp::Add(_) => add(g, &l, &r, 1.0),
                BinOp::Sub(_) => add(g, &l, &r, -1.0),
                BinOp::Mul(_) => mul(g, &l, &r),
                BinOp::Div(_) => {
                    let r = r.scalar()?;
                    let inv = Value::Scalar(g.pow(r, -1));
                    mul(g, &l, &inv)
                }
                _ => Err(FormulaError::Unsupported("binary operator".into())),
            }
        }
        Expr::Call(c) => {
            let Expr::Path(p) = &*c.func else {
                return Err(FormulaError::Unsupported("call of a non-name".into()));
            };
            let name = p
                .path
                .get_ident()
                .map(|i| i.to_string())
                .unwrap_or_default();
            let f =
                Func::from_name(&name).ok_or_else(|| FormulaError::UnknownName(name.clone()))?;
            if c.args.len() != 1 {
                return Err(FormulaError::Unsupported(format!(
                    "`{name}` takes one argument"
                )));
            }
            let x = eval(g, env, &c.args[0])?.scalar()?;
            Ok(Value::Scalar(g.call(f, x)))
        }
        Expr::Array(a) => {
            let rows: Vec<Value> = a
                .elems
                .iter()
                .map(|e| eval(g, env, e))
                .collect::<Result<_, _>>()?;
            if rows.iter().all(|r| matches!(r, Value::Scalar(_))) {
                // A row vector is a 1 x n matrix only as part of a matrix literal.
                return Ok(Value::Matrix(vec![rows
                    .iter()
                    .map(|r| r.scalar())
                    .collect::<Result<_, _>>()?]));
            }
            let mut m = Vec::new();
            for r in rows {
                let rm = r.matrix()?;
                if rm.len() != 1 {
                    return Err(FormulaError::Unsupported(
                        "arrays nested deeper than two".into(),
                    ));
                }
                m.push(rm[0].clone());
            }
            if m.iter().any(|r| r.len() != m[0].len()) {
                return Err(FormulaError::Type("ragged matrix literal".into()));
            }
            Ok(Value::Matrix(m))
        }
        Expr::Index(ix) => {
            let idx = match &*ix.index {
                Expr::Lit(syn::ExprLit {
                    lit: Lit::Int(i), ..
                }) => i.base10_parse::<usize>()?,
                _ => return Err(FormulaError::Unsupported("non-literal index".into())),
            };
            // m[i][j]: the inner index expression is m[i], a row.
            match &*ix.expr {
                Expr::Index(inner) => {
                    let i = match &*inner.index {
                        Expr::Lit(syn::ExprLit {
                            lit: Lit::Int(i), ..
                        }) => i.base10_parse::<usize>()?,
                        _ => return Err(FormulaError::Unsupported("non-literal index".into())),
                    };
                    let m = eval(g, env, &inner.expr)?;
                    let m = m.matrix()?;
                    m.get(i)
                        .and_then(|row| row.get(idx))
                        .map(|&id| Value::Scalar(id))
                        .ok_or_else(|| {
                            FormulaError::Type(format!("index [{i}][{idx}] out of range"))
                        })
                }
                _ => Err(FormulaError::Unsupported(
                    "single index; write m[i][j]".into(),
                )),
            }
        }
        _ => Err(FormulaError::Unsupported(format!(
            "expression {}",
            quote::quote!(#e)
        ))),
    }
}

fn add(g: &mut Graph, l: &Value, r: &Value, sign: f64) -> Result<Value, FormulaError> {
    let s = g.constant(sign);
    match (l, r) {
        (Value::Scalar(a), Value::Scalar(b)) => {
            let nb = g.mul(&[s, *b]);
            Ok(Value::Scalar(g.add(&[*a, nb])))
        }
        (Value::Matrix(a), Value::Matrix(b)) => {
            if a.len() != b.len() || a[0].len() != b[0].len() {
                return Err(FormulaError::Type("matrix sum of different shapes".into()));
            }
            let m = a
                .iter()
                .zip(b)
                .map(|(ra, rb)| {
                    ra.iter()
                        .zip(rb)
                        .map(|(&x, &y)| {
                            let ny = g.mul(&[s, y]);
                            g.add(&[x, ny])
                        })
                        .collect()
                })
                .collect();
            Ok(Value::Matrix(m))
        }
        _ => Err(FormulaError::Type("sum of a scalar and a matrix".into())),
    }
}

fn mul(g: &mut Graph, l: &Value, r: &Value) -> Result<Value, FormulaError> {
    match (l, r) {
        (Value::Scalar(a), Value::Scalar(b)) => Ok(Value::Scalar(g.mul(&[*a, *b]))),
        (Value::Scalar(a), Value::Matrix(m)) | (Value::Matrix(m), Value::Scalar(a)) => {
            Ok(Value::Matrix(
                m.iter()
                    .map(|row| row.iter().map(|&x| g.mul(&[*a, x])).collect())
                    .collect(),
            ))
        }
        (Value::Matrix(a), Value::Matrix(b)) => {
            if a[0].len() != b.len() {
                return Err(FormulaError::Type(
                    "matrix product of mismatched shapes".into(),
                ));
            }
            let mut out = Vec::with_capacity(a.len());
            for row in a {
                let mut orow = Vec::with_capacity(b[0].len());
                for j in 0..b[0].len() {
                    let terms: Vec<Id> = row
                        .iter()
                        .zip(b)
                        .map(|(&x, brow)| g.mul(&[x, brow[j]]))
                        .collect();
                    orow.push(g.add(&terms));
                }
                out.push(orow);
            }
            Ok(Value::Matrix(out))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_formula_source_parses_into_its_sets() {
        let src = FormulaSource::load().unwrap();
        for name in [
            "invariants",
            "roots",
            "forward_element",
            "forward_element_w_negative",
            "layout",
            "transfer",
            "stiffness_from_transfer",
            "stiffness_from_transfer_symmetric",
            "anisotropic",
        ] {
            assert!(src.set(name).is_ok(), "{name}");
        }
        let fe = src.set("forward_element").unwrap();
        assert_eq!(fe.inputs, ["mu1", "mu2", "sigma", "l", "ej"]);
        assert!(fe.names().any(|n| n == "k24"));
    }

    #[test]
    fn matrix_formulas_multiply() {
        let src = FormulaSource::parse(
            "fn f(a: f64) { let m = [[a, 1.0], [0.0, a]]; let p = m * m; let q = p[0][1]; }",
        )
        .unwrap();
        let mut g = Graph::new();
        let a = g.sym("a");
        let env = src.sets[0]
            .evaluate(
                &mut g,
                &[("a".to_string(), Value::Scalar(a))].into_iter().collect(),
            )
            .unwrap();
        let q = env["q"].scalar().unwrap();
        let v = g
            .eval(q, &[("a".to_string(), 3.0)].into_iter().collect())
            .unwrap();
        assert_eq!(v, 6.0);
    }
}

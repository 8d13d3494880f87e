//! Eq. 31 (formula set `anisotropic`): the 8x8 real-plane element from the forward matrix
//! `Kf = K(lambda)` and the backward matrix `Kb = K(-lambda)`, for either scalar type.

use super::forms::{lit, matrix, GenerateError};
use super::regime::Scalar;
use crate::emit::expr::{float, ident};
use crate::formulas::{FormulaSource, Value};
use crate::ir::{Graph, Id, Node};
use proc_macro2::TokenStream;
use quote::quote;

/// The combination function: `anisotropic` (real) or `anisotropic_complex`.
pub(crate) fn combination(
    g: &mut Graph,
    src: &FormulaSource,
    scalar: Scalar,
) -> Result<TokenStream, GenerateError> {
    let set = src.set("anisotropic")?;
    let sym_matrix = |g: &mut Graph, p: &str| -> Vec<Vec<Id>> {
        (0..4)
            .map(|i| (0..4).map(|j| g.sym(&format!("{p}{i}{j}"))).collect())
            .collect()
    };
    let kf = sym_matrix(g, "kf");
    let kb = sym_matrix(g, "kb");
    let inputs = [
        ("kf".to_string(), Value::Matrix(kf)),
        ("kb".to_string(), Value::Matrix(kb)),
    ]
    .into_iter()
    .collect();
    let out = set.evaluate(g, &inputs)?;
    let sum = matrix(&out, "k_xx")?;
    let diff = matrix(&out, "k_xy_over_i")?;
    Ok(match scalar {
        Scalar::Real => real_combination(g, &sum, &diff),
        Scalar::Complex => complex_combination(g, &sum, &diff),
    })
}

/// Every entry written once into an array literal: no zero-initialised 1 KiB result.
fn real_combination(g: &Graph, sum: &[Vec<Id>], diff: &[Vec<Id>]) -> TokenStream {
    let mut stmts = TokenStream::new();
    let mut cell: Vec<Vec<TokenStream>> = vec![vec![TokenStream::new(); 8]; 8];
    for i in 0..4 {
        for j in 0..4 {
            let sum_e = index_expr(g, sum[i][j]);
            let diff_e = index_expr(g, diff[i][j]);
            let kxx = ident(&format!("kxx{i}{j}"));
            let kxy = ident(&format!("kxy{i}{j}"));
            stmts.extend(quote! {
                let #kxx = #sum_e;
                let #kxy = #diff_e;
            });
            cell[i][j] = quote!(Complex64::new(#kxx, 0.0));
            cell[i + 4][j + 4] = quote!(Complex64::new(#kxx, 0.0));
            cell[i][j + 4] = quote!(Complex64::new(0.0, #kxy));
            cell[i + 4][j] = quote!(Complex64::new(0.0, -#kxy));
        }
    }
    let rows = cell.iter().map(|row| quote!([#(#row),*]));
    quote! {
        /// Eq. 31 (formula set `anisotropic`): `K11 = K22 = (Kf + Kb)/2`, `K12 = -K21 = (i/2)(Kf - Kb)`,
        /// DOFs `(X0, a0, X1, a1, Y0, b0, Y1, b1)`; `U* diag(Kf, Kb) U` with a unitary `U`,
        /// Hermitian for real `lambda`.
        #[inline(always)]
        #[allow(clippy::all, unused_parens)]
        pub fn anisotropic(kf: &[[f64; 4]; 4], kb: &[[f64; 4]; 4]) -> [[Complex64; 8]; 8] {
            #stmts
            [#(#rows),*]
        }
    }
}

fn complex_combination(g: &Graph, sum: &[Vec<Id>], diff: &[Vec<Id>]) -> TokenStream {
    let mut stmts = TokenStream::new();
    for i in 0..4 {
        for j in 0..4 {
            let sum_e = index_expr(g, sum[i][j]);
            let diff_e = index_expr(g, diff[i][j]);
            let (si, sj) = (lit(i + 4), lit(j + 4));
            let (i, j) = (lit(i), lit(j));
            stmts.extend(quote! {
                let kxx = #sum_e;
                let kxy = #diff_e;
                k[#i][#j] = kxx;
                k[#si][#sj] = kxx;
                k[#i][#sj] = Complex64::new(-kxy.im, kxy.re);
                k[#si][#j] = Complex64::new(kxy.im, -kxy.re);
            });
        }
    }
    quote! {
        /// Eq. 31 (formula set `anisotropic`) for complex `Kf = K(lambda)` and
        /// `Kb = K(-lambda)`: `K11 = K22 = (Kf + Kb)/2`, `K12 = -K21 = (i/2)(Kf - Kb)`.
        #[inline]
        #[allow(clippy::all, unused_parens)]
        pub fn anisotropic_complex(kf: &[[Complex64; 4]; 4], kb: &[[Complex64; 4]; 4]) -> [[Complex64; 8]; 8] {
            let mut k = [[Complex64::new(0.0, 0.0); 8]; 8];
            #stmts
            k
        }
    }
}

/// Prints a combination of the symbols `kfIJ`, `kbIJ` as indexing expressions; a term with a
/// negative coefficient as a subtraction.
fn index_expr(g: &Graph, id: Id) -> TokenStream {
    match g.node(id) {
        Node::Sym(s) => {
            let arr = ident(&s[..2]);
            let i = lit(s[2..3].parse().unwrap_or(0));
            let j = lit(s[3..4].parse().unwrap_or(0));
            quote!(#arr[#i][#j])
        }
        Node::Const(b) => float(f64::from_bits(*b)),
        Node::Add(ts) => {
            let mut out = index_expr(g, ts[0]);
            for &t in &ts[1..] {
                out = match negated(g, t) {
                    Some(n) => quote!(#out - #n),
                    None => {
                        let e = index_expr(g, t);
                        quote!(#out + #e)
                    }
                };
            }
            quote!((#out))
        }
        Node::Mul(fs) => {
            let fs: Vec<TokenStream> = fs.iter().map(|&t| index_expr(g, t)).collect();
            let first = &fs[0];
            let rest = &fs[1..];
            quote!((#first #(* #rest)*))
        }
        _ => quote!(compile_error!("unsupported node in the Eq. 31 combination")),
    }
}

/// `t = -x` printed as `x` (a product with the coefficient -1 and one other factor).
fn negated(g: &Graph, t: Id) -> Option<TokenStream> {
    match g.node(t) {
        Node::Mul(fs) if fs.len() == 2 && g.const_value(fs[0]) == Some(-1.0) => {
            Some(index_expr(g, fs[1]))
        }
        _ => None,
    }
}

//! The torque kernels (formula source `formulas/torque.rs`; docs/theory.md section 13), a
//! third generated file (`torque.rs`): the shaft element under a constant torque, whose
//! characteristic polynomial in the wavenumber is a full quartic.
//!
//! Straight-line kernels from the formula sets: the dimensionless invariants per theory
//! (`torque_invariants`), the quartic's coefficients (`torque_characteristic`), the starting
//! roots (`torque_seeds`, the torque-free biquadratic's), the state of one exponential
//! solution (`torque_mode`), the system matrix (`torque_system`) and the stiffness from a
//! transfer matrix (the beam source's `stiffness_from_transfer`, in complex arithmetic).
//! Around them the generator writes the numerical route, the same for every theory:
//! - the four roots by Aberth-Ehrlich iteration from the seeds (cubic convergence, all roots
//!   at once, so none is found twice), polished by Newton steps;
//! - `basis` regime (the roots at least `TORQUE_SEPARATION` apart): the exponential basis,
//!   each solution anchored at the end where it is largest (`|exp| <= 1`: no overflow at
//!   large arguments), and `K = F U^-1` by Gaussian elimination with partial pivoting;
//! - `transfer` regime (roots close together: small arguments, `lambda -> 0`, where the
//!   basis degenerates): `exp(H)` by Taylor series with scaling and squaring, then the block
//!   formula of `stiffness_from_transfer`.

use super::forms::{matrix, scalar, GenerateError};
use crate::emit::expr::{float, ident};
use crate::emit::kernel::{emit, ComplexSpec, Kernel, Output};
use crate::emit::render;
use crate::formulas::{FormulaSource, Value, TORQUE_SOURCE, TORQUE_SOURCE_PATH};
use crate::ir::{Graph, Id};
use crate::passes::theory::{self, Theory};
use proc_macro2::TokenStream;
use quote::quote;
use std::collections::HashMap;

/// The basis regime needs the four roots at least this far apart (in `kappa = k l`): the
/// conditioning of the basis matrix is about the inverse of the closest pair's distance.
pub const TORQUE_SEPARATION: f64 = 0.5;

fn complex(inputs: &[&str], real_fields: &[&str]) -> Option<ComplexSpec> {
    Some(ComplexSpec {
        inputs: inputs.iter().map(|s| s.to_string()).collect(),
        real_fields: real_fields.iter().map(|s| s.to_string()).collect(),
    })
}

/// How a kernel of the invariants `p` reads them.
fn invariant_reads(names: &[&str]) -> Vec<(String, TokenStream)> {
    names
        .iter()
        .map(|n| {
            let read = if *n == "it" {
                quote!(Complex64::new(0.0, p.theta))
            } else {
                let i = ident(n);
                quote!(p.#i)
            };
            (n.to_string(), read)
        })
        .collect()
}

fn syms(g: &mut Graph, names: &[&str]) -> HashMap<String, Value> {
    names
        .iter()
        .map(|n| (n.to_string(), Value::Scalar(g.sym(n))))
        .collect()
}

/// The straight-line kernels, in order.
fn torque_kernels(
    g: &mut Graph,
    src: &FormulaSource,
    beam: &FormulaSource,
) -> Result<Vec<Kernel>, GenerateError> {
    let mut kernels = Vec::new();
    for t in Theory::ALL {
        let th = t.ident();
        let sub = theory::invariant_substitutions(g, t);
        let inv = src.set("torque_invariants")?.evaluate_symbolic(g)?;
        let mut fields = vec![
            ("l".to_string(), g.sym("l")),
            ("ej".to_string(), g.sym("ej")),
        ];
        for f in ["beta", "gamma", "rho_t", "theta"] {
            let e = scalar(&inv, f)?;
            fields.push((f.to_string(), g.substitute(e, &sub)));
        }
        let mut inputs: Vec<(String, TokenStream)> = ["rho_a", "rho_j", "shear_c", "ej", "l"]
            .iter()
            .map(|n| {
                let i = ident(n);
                (n.to_string(), quote!(s.#i))
            })
            .collect();
        for n in ["lambda", "omega", "torque"] {
            let i = ident(n);
            inputs.push((n.to_string(), quote!(#i)));
        }
        kernels.push(Kernel {
            name: format!("torque_invariants_{th}"),
            doc: vec![format!(
                " The dimensionless invariants of the {th} element under the torque `torque` [N m] at whirl `lambda` [rad/s], spin `omega` [rad/s] (formula set `torque_invariants`)."
            )],
            params: quote!(s: &SectionConstants, lambda: Complex64, omega: f64, torque: f64),
            ret: quote!(TorqueInvariants),
            inputs,
            named: vec![],
            output: Output::Struct("TorqueInvariants".into(), fields),
            complex: complex(&["lambda"], &["l", "ej", "gamma", "theta"]),
            prelude: TokenStream::new(),
        });
    }
    let names = ["beta", "gamma", "rho_t", "it"];
    let ch = {
        let env = syms(g, &names);
        src.set("torque_characteristic")?.evaluate(g, &env)?
    };
    let coeffs = ["c0", "c1", "c2", "c3"]
        .iter()
        .map(|n| scalar(&ch, n))
        .collect::<Result<Vec<Id>, _>>()?;
    kernels.push(Kernel {
        name: "torque_characteristic".into(),
        doc: vec![" The coefficients `[c0, c1, c2, c3]` of the monic characteristic quartic `kappa^4 + c3 kappa^3 + c2 kappa^2 + c1 kappa + c0` of the invariants `p` (formula set `torque_characteristic`).".into()],
        params: quote!(p: &TorqueInvariants),
        ret: quote!([Complex64; 4]),
        inputs: invariant_reads(&names),
        named: vec![],
        output: Output::Array(coeffs),
        complex: complex(&["beta", "rho_t", "it"], &[]),
        prelude: TokenStream::new(),
    });
    let seeds = src.set("torque_seeds")?.evaluate_symbolic(g)?;
    let (s1, s2) = (scalar(&seeds, "s1")?, scalar(&seeds, "s2")?);
    let (n1, n2) = (g.neg(s1), g.neg(s2));
    kernels.push(Kernel {
        name: "torque_seeds".into(),
        doc: vec![" Starting roots: the roots of the even part `kappa^4 + c2 kappa^2 + c0` of the quartic `c` (formula set `torque_seeds`).".into()],
        params: quote!(c: &[Complex64; 4]),
        ret: quote!([Complex64; 4]),
        inputs: vec![
            ("c0".to_string(), quote!(c[0])),
            ("c2".to_string(), quote!(c[2])),
        ],
        named: vec![],
        output: Output::Array(vec![s1, n1, s2, n2]),
        complex: complex(&["c0", "c2"], &[]),
        prelude: TokenStream::new(),
    });
    let mode = {
        let mut env = syms(g, &["beta", "gamma", "it"]);
        env.insert("kappa".into(), Value::Scalar(g.sym("kappa")));
        src.set("torque_mode")?.evaluate(g, &env)?
    };
    let state = ["z", "psi", "q", "ms"]
        .iter()
        .map(|n| scalar(&mode, n))
        .collect::<Result<Vec<Id>, _>>()?;
    let mut mode_inputs = invariant_reads(&["beta", "gamma", "it"]);
    mode_inputs.push(("kappa".into(), quote!(kappa)));
    kernels.push(Kernel {
        name: "torque_mode".into(),
        doc: vec![" The dimensionless state `(Z, l Psi, Q l^3/EJ, Ms l^2/EJ)` of the solution `exp(kappa s/l)` for a root `kappa` of the quartic of `p` (formula set `torque_mode`).".into()],
        params: quote!(p: &TorqueInvariants, kappa: Complex64),
        ret: quote!([Complex64; 4]),
        inputs: mode_inputs,
        named: vec![],
        output: Output::Array(state),
        complex: complex(&["beta", "it", "kappa"], &[]),
        prelude: TokenStream::new(),
    });
    let h = {
        let env = syms(g, &names);
        matrix(&src.set("torque_system")?.evaluate(g, &env)?, "h")?
    };
    kernels.push(Kernel {
        name: "torque_system".into(),
        doc: vec![" The dimensionless system matrix `H` of `y' = H y` over `s/l` of the invariants `p` (formula set `torque_system`).".into()],
        params: quote!(p: &TorqueInvariants),
        ret: quote!([[Complex64; 4]; 4]),
        inputs: invariant_reads(&names),
        named: vec![],
        output: Output::Matrix(h),
        complex: complex(&["beta", "rho_t", "it"], &[]),
        prelude: TokenStream::new(),
    });
    let tin: Vec<Vec<Id>> = (0..4)
        .map(|i| (0..4).map(|j| g.sym(&format!("t{i}{j}"))).collect())
        .collect();
    let env = [("t".to_string(), Value::Matrix(tin))]
        .into_iter()
        .collect();
    let kd = matrix(
        &beam.set("stiffness_from_transfer")?.evaluate(g, &env)?,
        "k",
    )?;
    let tnames: Vec<String> = (0..4)
        .flat_map(|i| (0..4).map(move |j| format!("t{i}{j}")))
        .collect();
    let tinputs = (0..4)
        .flat_map(|i| (0..4).map(move |j| (i, j)))
        .map(|(i, j)| {
            let (a, b) = (super::forms::lit(i), super::forms::lit(j));
            (format!("t{i}{j}"), quote!(t[#a][#b]))
        })
        .collect();
    let trefs: Vec<&str> = tnames.iter().map(String::as_str).collect();
    kernels.push(Kernel {
        name: "torque_stiffness_from_transfer".into(),
        doc: vec![" The dimensionless end loads `(-Q(0), -Ms(0), Q(l), Ms(l)) = K (Z0, Psi0, Z1, Psi1)` from the dimensionless transfer matrix `t` (formula set `stiffness_from_transfer` of the beam source).".into()],
        params: quote!(t: &[[Complex64; 4]; 4]),
        ret: quote!([[Complex64; 4]; 4]),
        inputs: tinputs,
        named: vec![],
        output: Output::Matrix(kd),
        complex: complex(&trefs, &[]),
        prelude: TokenStream::new(),
    });
    Ok(kernels)
}

/// The numerical route around the straight-line kernels, and the front doors.
fn route() -> TokenStream {
    let sep = float(TORQUE_SEPARATION);
    quote! {
        /// The basis regime of the torque kernels needs the four roots (in `kappa = k l`) at
        /// least this far apart; closer roots take the transfer regime.
        pub const TORQUE_SEPARATION: f64 = #sep;

        /// The dimensionless invariants of an element under a torque: the input of the
        /// torque kernels.
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub struct TorqueInvariants {
            /// Length `l` \[m\].
            pub l: f64,
            /// Bending stiffness `E J` [N m^2].
            pub ej: f64,
            /// `beta = m l^4/EJ` [-], `m = rho A lambda^2`.
            pub beta: Complex64,
            /// `gamma = c EJ/l^2` [-] (0 without shear).
            pub gamma: f64,
            /// `rho + theta^2` [-], `rho = r l^2/EJ`, `r = rho J (lambda^2 - 2 omega lambda)`.
            pub rho_t: Complex64,
            /// `theta = T l/(2 EJ)` [-].
            pub theta: f64,
        }

        /// Which route a torque kernel takes.
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub enum TorqueRegime {
            /// Roots apart: the exponential basis.
            Basis,
            /// Roots close (small arguments): the transfer matrix.
            Transfer,
        }

        /// `p(x)` and `p'(x)` of the monic quartic `c` (Horner).
        #[inline]
        fn quartic(c: &[Complex64; 4], x: Complex64) -> (Complex64, Complex64) {
            let mut p = Complex64::new(1.0, 0.0);
            let mut dp = Complex64::new(0.0, 0.0);
            for k in (0..4).rev() {
                dp = dp * x + p;
                p = p * x + c[k];
            }
            (p, dp)
        }

        /// The four roots of the monic quartic `c`: Aberth-Ehrlich iteration from
        /// [`torque_seeds`] (moved apart by a thousandth, so that equal seeds start distinct),
        /// to a relative step of four ulps, then one Newton step each.
        pub fn torque_roots(c: &[Complex64; 4]) -> [Complex64; 4] {
            let mut z = torque_seeds(c);
            let scale = z.iter().fold(c[3].norm(), |m, x| m.max(x.norm()));
            if scale == 0.0 || !scale.is_finite() {
                return z;
            }
            for (j, zj) in z.iter_mut().enumerate() {
                let a = 0.7 + 1.3 * j as f64;
                *zj += Complex64::new(a.cos(), a.sin()) * (1e-3 * scale);
            }
            for _ in 0..80 {
                let mut done = true;
                for j in 0..4 {
                    let (p, dp) = quartic(c, z[j]);
                    if p.norm() == 0.0 {
                        continue;
                    }
                    let mut s = Complex64::new(0.0, 0.0);
                    for k in 0..4 {
                        if k != j {
                            s += (z[j] - z[k]).inv();
                        }
                    }
                    let den = dp - p * s;
                    let w = p / den;
                    if !(w.re.is_finite() && w.im.is_finite()) {
                        continue;
                    }
                    z[j] -= w;
                    if w.norm() > 4.0 * f64::EPSILON * z[j].norm().max(1e-3 * scale) {
                        done = false;
                    }
                }
                if done {
                    break;
                }
            }
            for zj in z.iter_mut() {
                let (p, dp) = quartic(c, *zj);
                let w = p / dp;
                if w.re.is_finite() && w.im.is_finite() {
                    *zj -= w;
                }
            }
            z
        }

        /// The smallest distance between two of the roots `kappa`.
        pub fn torque_separation(kappa: &[Complex64; 4]) -> f64 {
            let mut d = f64::INFINITY;
            for i in 0..4 {
                for j in i + 1..4 {
                    d = d.min((kappa[i] - kappa[j]).norm());
                }
            }
            d
        }

        /// `X` with `a X = b` (Gaussian elimination, partial pivoting); a singular `a` (a
        /// pole of the element) gives non-finite entries.
        fn solve4(
            mut a: [[Complex64; 4]; 4],
            mut b: [[Complex64; 4]; 4],
        ) -> [[Complex64; 4]; 4] {
            for col in 0..4 {
                let mut piv = col;
                for r in col + 1..4 {
                    if a[r][col].norm() > a[piv][col].norm() {
                        piv = r;
                    }
                }
                a.swap(col, piv);
                b.swap(col, piv);
                let d = a[col][col].inv();
                for r in col + 1..4 {
                    let f = a[r][col] * d;
                    for c in col..4 {
                        let v = a[col][c];
                        a[r][c] -= f * v;
                    }
                    for c in 0..4 {
                        let v = b[col][c];
                        b[r][c] -= f * v;
                    }
                }
            }
            let mut x = [[Complex64::new(0.0, 0.0); 4]; 4];
            for c in 0..4 {
                for r in (0..4).rev() {
                    let mut acc = b[r][c];
                    for k in r + 1..4 {
                        acc -= a[r][k] * x[k][c];
                    }
                    x[r][c] = acc / a[r][r];
                }
            }
            x
        }

        /// `K = (EJ/l^3) S_l K_d S_l`, `S_l = diag(1, l, 1, l)`, from the dimensionless `kd`
        /// (transposed when `transposed`).
        #[inline]
        fn to_si(p: &TorqueInvariants, kd: &[[Complex64; 4]; 4], transposed: bool) -> [[Complex64; 4]; 4] {
            let sl = [1.0, p.l, 1.0, p.l];
            let e = p.ej / (p.l * p.l * p.l);
            let mut k = [[Complex64::new(0.0, 0.0); 4]; 4];
            for i in 0..4 {
                for j in 0..4 {
                    let v = if transposed { kd[j][i] } else { kd[i][j] };
                    k[i][j] = v * (e * sl[i] * sl[j]);
                }
            }
            k
        }

        /// The forward 4x4 matrix of the invariants `p` in the basis regime: the exponential
        /// solutions at the roots `kappa`, each anchored at the end where it is largest.
        pub fn k4_torque_basis(p: &TorqueInvariants, kappa: &[Complex64; 4]) -> [[Complex64; 4]; 4] {
            let one = Complex64::new(1.0, 0.0);
            let mut ut = [[Complex64::new(0.0, 0.0); 4]; 4];
            let mut ft = [[Complex64::new(0.0, 0.0); 4]; 4];
            for (j, &kj) in kappa.iter().enumerate() {
                let v = torque_mode(p, kj);
                let n = v.iter().fold(0.0f64, |m, x| m.max(x.norm()));
                let v = v.map(|x| x / n);
                let (a0, a1) = if kj.re > 0.0 { ((-kj).exp(), one) } else { (one, kj.exp()) };
                ut[j] = [v[0] * a0, v[1] * a0, v[0] * a1, v[1] * a1];
                ft[j] = [-v[2] * a0, -v[3] * a0, v[2] * a1, v[3] * a1];
            }
            // K U = F, i.e. U^T K^T = F^T.
            to_si(p, &solve4(ut, ft), true)
        }

        /// `exp(h)` by Taylor series (to `|x|^19/19!`) after scaling `x = h/2^s` to a row-sum
        /// norm of at most 1/2, then `s` squarings.
        fn expm4(h: &[[Complex64; 4]; 4]) -> [[Complex64; 4]; 4] {
            let norm = h
                .iter()
                .map(|r| r.iter().map(|x| x.norm()).sum::<f64>())
                .fold(0.0f64, f64::max);
            let s = if norm > 0.5 { (norm / 0.5).log2().ceil() as i32 } else { 0 };
            let f = 0.5f64.powi(s);
            let x = h.map(|r| r.map(|v| v * f));
            let mul = |a: &[[Complex64; 4]; 4], b: &[[Complex64; 4]; 4]| {
                let mut c = [[Complex64::new(0.0, 0.0); 4]; 4];
                for i in 0..4 {
                    for j in 0..4 {
                        for k in 0..4 {
                            c[i][j] += a[i][k] * b[k][j];
                        }
                    }
                }
                c
            };
            let mut sum = [[Complex64::new(0.0, 0.0); 4]; 4];
            for (i, row) in sum.iter_mut().enumerate() {
                row[i] = Complex64::new(1.0, 0.0);
            }
            let mut term = sum;
            for k in 1..=19 {
                term = mul(&term, &x).map(|r| r.map(|v| v / k as f64));
                for i in 0..4 {
                    for j in 0..4 {
                        sum[i][j] += term[i][j];
                    }
                }
            }
            for _ in 0..s {
                sum = mul(&sum, &sum);
            }
            sum
        }

        /// The forward 4x4 matrix of the invariants `p` in the transfer regime.
        pub fn k4_torque_transfer(p: &TorqueInvariants) -> [[Complex64; 4]; 4] {
            let t = expm4(&torque_system(p));
            to_si(p, &torque_stiffness_from_transfer(&t), false)
        }

        /// The invariants of theory `theory` (see [`torque_invariants_timoshenko`]).
        #[inline]
        pub fn torque_invariants(
            theory: BeamTheory,
            s: &SectionConstants,
            lambda: Complex64,
            omega: f64,
            torque: f64,
        ) -> TorqueInvariants {
            match theory {
                BeamTheory::EulerBernoulli => torque_invariants_euler_bernoulli(s, lambda, omega, torque),
                BeamTheory::Shear => torque_invariants_shear(s, lambda, omega, torque),
                BeamTheory::Rayleigh => torque_invariants_rayleigh(s, lambda, omega, torque),
                BeamTheory::Timoshenko => torque_invariants_timoshenko(s, lambda, omega, torque),
            }
        }

        /// The forward 4x4 matrix of the invariants `p` and the regime it took.
        pub fn k4_torque_of(p: &TorqueInvariants) -> ([[Complex64; 4]; 4], TorqueRegime) {
            let kappa = torque_roots(&torque_characteristic(p));
            if torque_separation(&kappa) >= TORQUE_SEPARATION {
                (k4_torque_basis(p, &kappa), TorqueRegime::Basis)
            } else {
                (k4_torque_transfer(p), TorqueRegime::Transfer)
            }
        }

        /// The forward 4x4 matrix `Kf` [N/m, N, N m by entry] of the element under the
        /// torque `torque` [N m] (docs/theory.md section 13: along the section normal,
        /// semi-tangential end moments), DOFs `(Z0, Psi0, Z1, Psi1)`, end loads
        /// `(-Q(0), -Ms(0), Q(l), Ms(l))`, at a complex whirl `lambda` [rad/s] and real spin
        /// `omega` [rad/s]. Hermitian for real `lambda`.
        pub fn k4_torque_complex(
            theory: BeamTheory,
            s: &SectionConstants,
            lambda: Complex64,
            omega: f64,
            torque: f64,
        ) -> [[Complex64; 4]; 4] {
            k4_torque_of(&torque_invariants(theory, s, lambda, omega, torque)).0
        }

        /// [`k4_torque_complex`] at a real whirl `lambda` [rad/s] (Hermitian).
        #[inline]
        pub fn k4_torque(
            theory: BeamTheory,
            s: &SectionConstants,
            lambda: f64,
            omega: f64,
            torque: f64,
        ) -> [[Complex64; 4]; 4] {
            k4_torque_complex(theory, s, Complex64::new(lambda, 0.0), omega, torque)
        }

        /// The Eq. 31 8x8 real-plane matrix, DOFs `(X0, a0, X1, a1, Y0, b0, Y1, b1)`, of the
        /// element under the torque `torque` [N m] at a complex whirl `lambda` [rad/s] and
        /// real spin `omega` [rad/s]: from `Kf = K(lambda, T)` and the backward
        /// `Kb = K(-lambda, -T)` (the mirror image `y -> -y` reverses the torque as it
        /// reverses the spin). Hermitian for real `lambda`.
        pub fn k8_torque_complex(
            theory: BeamTheory,
            s: &SectionConstants,
            lambda: Complex64,
            omega: f64,
            torque: f64,
        ) -> [[Complex64; 8]; 8] {
            anisotropic_complex(
                &k4_torque_complex(theory, s, lambda, omega, torque),
                &k4_torque_complex(theory, s, -lambda, omega, -torque),
            )
        }

        /// [`k8_torque_complex`] at a real whirl `lambda` [rad/s] (Hermitian).
        #[inline]
        pub fn k8_torque(
            theory: BeamTheory,
            s: &SectionConstants,
            lambda: f64,
            omega: f64,
            torque: f64,
        ) -> [[Complex64; 8]; 8] {
            k8_torque_complex(theory, s, Complex64::new(lambda, 0.0), omega, torque)
        }
    }
}

/// The header of the torque file.
fn header() -> String {
    let hash = super::header::fnv1a64(TORQUE_SOURCE.as_bytes());
    let version = env!("CARGO_PKG_VERSION");
    let refresh = super::header::REFRESH_COMMAND;
    format!(
        "\
@generated by dsm-codegen {version}: do not edit. Change the formulas or the generator and run
    {refresh}
`cargo build` compiles its own fresh copy (OUT_DIR); dsm-codegen/tests/committed.rs fails while
this file differs from it.

From {TORQUE_SOURCE_PATH} (FNV-1a 64: {hash:016x}): the shaft element under a constant torque
from the four roots of its quartic characteristic polynomial (Aberth-Ehrlich from the
torque-free roots); the exponential basis where the roots are {TORQUE_SEPARATION} apart, the
transfer matrix (Taylor series, scaling and squaring) where they are closer.

Guarantees, and the tests that prove them:
- max|dK|/max|K| <= 1e-12 against the arbitrary-precision torque element of dsm-reference,
  real and complex lambda, all four theories; Hermitian for real lambda; at zero torque the
  plain element to rounding: dsm-runtime/tests/kernel_accuracy_torque.rs.
"
    )
}

/// The torque file: its kernels and the numerical route.
pub(crate) fn torque_file() -> Result<super::GeneratedFile, GenerateError> {
    let src = FormulaSource::load_torque()?;
    let beam = FormulaSource::load()?;
    let mut g = Graph::new();
    let kernels = torque_kernels(&mut g, &src, &beam)?;
    let mut items = route();
    let mut names = Vec::new();
    for k in &kernels {
        items.extend(emit(&g, k).0);
        names.push(k.name.clone());
    }
    let contents = render(&header(), items)?;
    Ok(super::GeneratedFile {
        name: "torque.rs".into(),
        contents,
        kernels: names,
    })
}

//! The front doors of one theory: the dispatch on the regime outside the straight-line
//! kernels, the forward/backward pairs, and the kernels by whirl (`k4_<theory>_<whirl>`,
//! `k8_<theory>_<whirl>`), for real and for complex `lambda`.

use super::regime::{Regime, Scalar};
use crate::emit::expr::ident;
use proc_macro2::TokenStream;
use quote::quote;

/// The front doors of the real kernels of theory `th`, whose regimes with kernels of their
/// own are `regimes` (the others take the hyperbolic kernel).
pub(crate) fn real_front_doors(th: &str, regimes: &[Regime]) -> Vec<TokenStream> {
    let mut dispatch = Vec::new();
    let prep_arms = Scalar::Real.dispatch_regimes().iter().map(|&rg| {
        let v = rg.variant(Scalar::Real);
        if rg == Regime::Transfer {
            let f = ident(&format!("k4_{th}_transfer_with_prepared"));
            let series = ident(&format!("transfer_series_{th}"));
            quote!(#v => #f(e, p, &#series(p)))
        } else {
            let target = if regimes.contains(&rg) {
                rg
            } else {
                Regime::Hyperbolic
            };
            let f = ident(&format!("k4_{th}_{}_prepared", target.ident()));
            quote!(#v => #f(e, p))
        }
    });
    let k4_prep = ident(&format!("k4_{th}_prepared"));
    let pair_prep = ident(&format!("k4_{th}_pair_prepared"));
    let pair_into = ident(&format!("k4_{th}_pair_prepared_into"));
    let inv_prep = ident(&format!("invariants_{th}_prepared"));
    let with_prep = ident(&format!("k4_{th}_transfer_with_prepared"));
    let series_fn = ident(&format!("transfer_series_{th}"));
    let doc_kp = format!(" Forward 4x4 matrix of the {th} theory at the invariants `p` of the element with prologue `e` (`prologue_{th}`): dispatches on [`regime`].");
    let doc_pp = format!(" The forward and backward 4x4 matrices `(Kf(lambda, omega), Kf(-lambda, omega))` of the {th} element with prologue `e` (`prologue_{th}`), whirl `lambda` and spin `omega` [rad/s]: where both are in the transfer regime, both series first and then both matrices in one straight-line block.");
    let doc_into = format!(" `k4_{th}_pair_prepared` written into `kf`, `kb` (the same arithmetic, bit for bit): each branch stores its matrices in place, where a returned pair is built in a temporary and copied (~30 instructions an element, callgrind).");
    let sync_into = ident(&format!("k4_{th}_sync_pair_prepared_into"));
    let inv_sf = ident(&format!("invariants_{th}_sync_forward_prepared"));
    let inv_sb = ident(&format!("invariants_{th}_sync_backward_prepared"));
    let doc_sync = format!(" The synchronous forward and backward 4x4 matrices `(Kf(omega, omega), Kf(-omega, omega))` of the {th} element with prologue `e` (`prologue_{th}`), spin `omega` [rad/s], written into `kf`, `kb`: the synchronous invariants (by powers of the speed where the theory has shear) with the element constants of `e`, both chains interleaved in the transfer regime.");
    dispatch.push(quote! {
        #[doc = #doc_sync]
        #[inline(always)]
        pub fn #sync_into(e: &ElementPrologue, omega: f64, kf: &mut [[f64; 4]; 4], kb: &mut [[f64; 4]; 4]) {
            let pf = #inv_sf(e, omega);
            let pb = #inv_sb(e, omega);
            if regime(&pf) == Regime::Transfer && regime(&pb) == Regime::Transfer {
                let sf = #series_fn(&pf);
                let sb = #series_fn(&pb);
                *kf = #with_prep(e, &pf, &sf);
                *kb = #with_prep(e, &pb, &sb);
            } else {
                *kf = #k4_prep(e, &pf);
                *kb = #k4_prep(e, &pb);
            }
        }
    });
    dispatch.push(quote! {
        #[doc = #doc_kp]
        #[inline(always)]
        pub fn #k4_prep(e: &ElementPrologue, p: &Invariants) -> [[f64; 4]; 4] {
            match regime(p) { #(#prep_arms),* }
        }
        #[doc = #doc_pp]
        #[inline(always)]
        pub fn #pair_prep(e: &ElementPrologue, lambda: f64, omega: f64) -> ([[f64; 4]; 4], [[f64; 4]; 4]) {
            let pf = #inv_prep(e, lambda, omega);
            let pb = #inv_prep(e, -lambda, omega);
            if regime(&pf) == Regime::Transfer && regime(&pb) == Regime::Transfer {
                let sf = #series_fn(&pf);
                let sb = #series_fn(&pb);
                (#with_prep(e, &pf, &sf), #with_prep(e, &pb, &sb))
            } else {
                (#k4_prep(e, &pf), #k4_prep(e, &pb))
            }
        }
        #[doc = #doc_into]
        #[inline(always)]
        pub fn #pair_into(e: &ElementPrologue, lambda: f64, omega: f64, kf: &mut [[f64; 4]; 4], kb: &mut [[f64; 4]; 4]) {
            let pf = #inv_prep(e, lambda, omega);
            let pb = #inv_prep(e, -lambda, omega);
            if regime(&pf) == Regime::Transfer && regime(&pb) == Regime::Transfer {
                let sf = #series_fn(&pf);
                let sb = #series_fn(&pb);
                *kf = #with_prep(e, &pf, &sf);
                *kb = #with_prep(e, &pb, &sb);
            } else {
                *kf = #k4_prep(e, &pf);
                *kb = #k4_prep(e, &pb);
            }
        }
    });

    // Dispatch on the regime, outside the kernels.
    let arms = |prefix: &str| {
        let arms = Scalar::Real.dispatch_regimes().iter().map(|&rg| {
            let target = if regimes.contains(&rg) {
                rg
            } else {
                Regime::Hyperbolic
            };
            let f = ident(&format!("{prefix}_{th}_{}", target.ident()));
            let v = rg.variant(Scalar::Real);
            quote!(#v => #f(p))
        });
        quote!(#(#arms),*)
    };
    let k4_arms = arms("k4");
    let det_arms = arms("clamped_determinant");
    let k4 = ident(&format!("k4_{th}"));
    let det = ident(&format!("clamped_determinant_{th}"));
    let doc_k4 = format!(
        " Forward 4x4 matrix of the {th} theory at the invariants `p`: dispatches on [`regime`]."
    );
    let doc_det = format!(" Normalised clamped-clamped determinant of the {th} theory: dispatches on [`regime`] (positive factor `exp(-mu1)` in the hyperbolic regime).");
    dispatch.push(quote! {
        #[doc = #doc_k4]
        #[inline(always)]
        pub fn #k4(p: &Invariants) -> [[f64; 4]; 4] {
            match regime(p) { #k4_arms }
        }
        #[doc = #doc_det]
        // Not `always`: the front door's `match` on the theory then calls one function per
        // theory instead of holding all of them in one (measured: the merged function was up to
        // 1.5x slower through a run-time theory, criterion).
        #[inline]
        pub fn #det(p: &Invariants) -> f64 {
            match regime(p) { #det_arms }
        }
    });
    // The general whirl only: the synchronous matrices (`lambda = +-omega`) are wanted as a
    // pair by every production caller (the element cache of the response and the critical
    // speeds, `k4_<theory>_sync_pair_prepared_into`), so neither a single synchronous 4x4, nor
    // an unprepared synchronous pair, nor a synchronous 8x8 is generated: measured, the
    // prepared pair is the fastest of them (instruction counts of the Nelson-McVaugh
    // response), and one
    // half, or the 8x8 through `anisotropic`, is a composition of it.
    let inv = ident(&format!("invariants_{th}_general"));
    let name4 = ident(&format!("k4_{th}_general"));
    let name8 = ident(&format!("k8_{th}_general"));
    let pro_fn = ident(&format!("prologue_{th}"));
    let d4 = format!(" Forward 4x4 matrix `Kf`, {th} theory, general.");
    let d8 = format!(" Eq. 31 8x8 real-plane matrix, DOFs `(X0, a0, X1, a1, Y0, b0, Y1, b1)`, {th} theory, general: from `Kf = K(lambda)` and the backward `Kb = K(-lambda)`.");
    // The 8x8 through the prologue: bit for bit what the element cache computes. The single
    // 4x4 keeps the unprepared arithmetic (the complex-form response, which uses it, sits near
    // its backward-error test bar at one point; BENCHMARKS.md, "Kernel rounding and the stepped-rotor response"). No prepared single
    // 4x4 of its own: every prepared caller wants the pair, and one half is
    // `k4_<theory>_prepared(e, &invariants_<theory>_prepared(..))`.
    dispatch.push(quote! {
        // `inline`, not `always`: see the determinant dispatch above.
        #[doc = #d4]
        #[inline]
        pub fn #name4(s: &SectionConstants, lambda: f64, omega: f64) -> [[f64; 4]; 4] {
            #k4(&#inv(s, lambda, omega))
        }
        #[doc = #d8]
        #[inline]
        pub fn #name8(s: &SectionConstants, lambda: f64, omega: f64) -> [[Complex64; 8]; 8] {
            let (kf, kb) = #pair_prep(&#pro_fn(s), lambda, omega);
            anisotropic(&kf, &kb)
        }
    });
    dispatch
}

/// The front doors of the complex kernels of theory `th`.
pub(crate) fn complex_front_doors(th: &str) -> Vec<TokenStream> {
    let arms = |prefix: &str, suffix: &str| {
        let arms = Scalar::Complex.dispatch_regimes().iter().map(|&rg| {
            let f = ident(&format!("{prefix}_{th}_complex_{}{suffix}", rg.ident()));
            let v = rg.variant(Scalar::Complex);
            quote!(#v => #f(p))
        });
        quote!(#(#arms),*)
    };
    let k4_arms = arms("k4", "");
    let det_arms = arms("clamped_determinant", "");
    let k4 = ident(&format!("k4_{th}_complex"));
    let det = ident(&format!("clamped_determinant_{th}_complex"));
    let inv = ident(&format!("invariants_{th}_complex"));
    let k8g = ident(&format!("k8_{th}_general_complex"));
    let doc_k4 = format!(" Forward 4x4 matrix of the {th} theory at complex invariants `p`: dispatches on [`regime_complex`].");
    let doc_det = format!(" Normalised clamped-clamped determinant of the {th} theory at complex invariants `p`: dispatches on [`regime_complex`].");
    let doc_k8g = format!(" Eq. 31 8x8 real-plane matrix, DOFs `(X0, a0, X1, a1, Y0, b0, Y1, b1)`, {th} theory, complex whirl `lambda` [rad/s], spin `omega` [rad/s]: from `Kf = K(lambda)` and the analytic continuation `Kb = K(-lambda)`.");
    // The 4x4 matrix and the determinant at `(s, lambda, omega)` are not generated: the
    // damped analyses take the 8x8 only (its halves are what `k8_<theory>_general_complex`
    // computes), and a caller of one half composes the invariants and the dispatch.
    let dispatch = vec![quote! {
        #[doc = #doc_k4]
        #[inline]
        pub fn #k4(p: &ComplexInvariants) -> [[Complex64; 4]; 4] {
            match regime_complex(p) { #k4_arms }
        }
        #[doc = #doc_det]
        #[inline]
        pub fn #det(p: &ComplexInvariants) -> ScaledDeterminant {
            match regime_complex(p) { #det_arms }
        }
        #[doc = #doc_k8g]
        #[inline]
        pub fn #k8g(s: &SectionConstants, lambda: Complex64, omega: f64) -> [[Complex64; 8]; 8] {
            anisotropic_complex(&#k4(&#inv(s, lambda, omega)), &#k4(&#inv(s, -lambda, omega)))
        }
    }];
    dispatch
}

// The closed forms of Raffa & Vatta (1996), "The Dynamic Stiffness Method for Linear
// Rotor-Bearing Systems", as corrected in docs/theory.md. This file is the ONLY place the formulas
// are written; dsm-codegen parses it with `syn` and derives every kernel from it.
//
// Syntax: each `fn` is a formula set; its parameters are its inputs, its `let` statements the
// formulas, in the paper's notation and order; the names of the last statements are its
// outputs. Operators `+ - * /`, calls `sqrt cosh sinh cos sin`, nested arrays are matrices
// (`*` is the matrix product), `m[i][j]` indexes. Valid Rust syntax, never compiled.

/// Eq. 6 and 10: the invariants of harmonic whirl `exp(i lambda t)` at spin `omega`.
/// `shear_c = 1/(kappa G A)`; theories switch terms off by `shear_c = 0` (no shear) and
/// `rho_j = 0` (no rotary inertia).
fn invariants(rho_a: f64, rho_j: f64, shear_c: f64, ej: f64, l: f64, lambda: f64, omega: f64) {
    let m = rho_a * lambda * lambda;
    let r = rho_j * (lambda * lambda - 2.0 * omega * lambda);
    let c = shear_c;
    let v = l * l / 2.0 * (m * c + r / ej);
    let w = l * l * l * l * m / ej * (1.0 - r * c);
    let sigma = m * c * l * l;
    // V^2 + W, the discriminant of Eq. 10, as the sum of squares it is (no cancellation when
    // the two roots nearly coincide): (l^2/2)^2 (m c - r/EJ)^2 + l^4 m/EJ.
    let half_gap = l * l / 2.0 * (m * c - r / ej);
    let disc = half_gap * half_gap + l * l * l * l * m / ej;
}

/// Eq. 10: the roots of the characteristic equation (k l)^4 + 2 V (k l)^2 - W = 0.
fn roots(v: f64, w: f64) {
    let mu1 = sqrt(-v + sqrt(v * v + w));
    let mu2 = sqrt(v + sqrt(v * v + w));
}

/// Eq. 14 and 17 (W > 0), in the paper's sign convention (docs/theory.md section 3): the sign of
/// `g` and the leading minus of `K24` are corrected.
fn forward_element(mu1: f64, mu2: f64, sigma: f64, l: f64, ej: f64) {
    let f = (mu1 + sigma / mu1) / l;
    let g = (sigma / mu2 - mu2) / l;
    let d = l * (2.0 * f * g * (cosh(mu1) * cos(mu2) - 1.0) + (f * f - g * g) * sin(mu2) * sinh(mu1));
    let p = f * mu1 - g * mu2;
    let k11 = -(ej / d) * f * g * p * (f * cos(mu2) * sinh(mu1) - g * sin(mu2) * cosh(mu1));
    let k22 = (ej / d) * p * (f * sin(mu2) * cosh(mu1) + g * cos(mu2) * sinh(mu1));
    let k13 = (ej / d) * f * g * p * (f * sinh(mu1) - g * sin(mu2));
    let k24 = -(ej / d) * p * (g * sinh(mu1) + f * sin(mu2));
    let k12 = (ej / d) * f * g * ((f * mu1 + g * mu2) * (cos(mu2) * cosh(mu1) - 1.0) + (f * mu2 - g * mu1) * sin(mu2) * sinh(mu1));
    let k23 = (ej / d) * f * g * p * (cos(mu2) - cosh(mu1));
}

/// The same entries above the shear cut-off (W < 0): mu1 = i m1, f = i f1, D = i D1.
fn forward_element_w_negative(m1: f64, mu2: f64, sigma: f64, l: f64, ej: f64) {
    let f1 = (m1 - sigma / m1) / l;
    let g = (sigma / mu2 - mu2) / l;
    let d1 = l * (2.0 * f1 * g * (cos(m1) * cos(mu2) - 1.0) - (f1 * f1 + g * g) * sin(m1) * sin(mu2));
    let p1 = f1 * m1 + g * mu2;
    let k11 = -(ej / d1) * f1 * g * p1 * (f1 * cos(mu2) * sin(m1) + g * sin(mu2) * cos(m1));
    let k22 = -(ej / d1) * p1 * (f1 * sin(mu2) * cos(m1) + g * cos(mu2) * sin(m1));
    let k13 = (ej / d1) * f1 * g * p1 * (f1 * sin(m1) + g * sin(mu2));
    let k24 = (ej / d1) * p1 * (g * sin(m1) + f1 * sin(mu2));
    let k12 = (ej / d1) * f1 * g * ((g * mu2 - f1 * m1) * (cos(m1) * cos(mu2) - 1.0) - (f1 * mu2 - g * m1) * sin(m1) * sin(mu2));
    let k23 = -(ej / d1) * f1 * g * p1 * (cos(mu2) - cos(m1));
}

/// Eq. 17's layout in the paper's convention, then docs/theory.md's: `K = S K_paper S`,
/// `S = diag(1, -1, 1, -1)`.
fn layout(k11: f64, k22: f64, k13: f64, k24: f64, k12: f64, k23: f64) {
    let k_paper = [
        [k11, k12, k13, -k23],
        [k12, k22, k23, k24],
        [k13, k23, k11, -k12],
        [-k23, k24, -k12, k22],
    ];
    let s = [[1.0, 0.0, 0.0, 0.0], [0.0, -1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, -1.0]];
    let k = s * k_paper * s;
}

/// Section 2 as a first-order system in the state (Z, Psi, Q, M): y' = H y, with
/// Z' = Psi + c Q, Psi' = M / EJ, Q' = -m Z, M' = -Q - r Psi.
/// The transfer matrix exp(H l) is entire in (m, r, c): `exp(X) = C(X^2) + X S(X^2)` with
/// C(t) = cosh(sqrt t), S(t) = sinh(sqrt t)/sqrt t, and for X^2 (eigenvalues tau1, tau2, the
/// roots of t^2 + 2 V t - W = 0) phi(X^2) = phi0 I + phi1 X^2 by divided differences
/// (`ch0, ch1` for C, `sh0, sh1` for S; entire in V and W).
fn transfer(m: f64, r: f64, c: f64, ej: f64, l: f64, ch0: f64, ch1: f64, sh0: f64, sh1: f64) {
    let x = [
        [0.0, l, c * l, 0.0],
        [0.0, 0.0, 0.0, l / ej],
        [-m * l, 0.0, 0.0, 0.0],
        [0.0, -r * l, -l, 0.0],
    ];
    let eye = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];
    let x2 = x * x;
    let t = ch0 * eye + ch1 * x2 + x * (sh0 * eye + sh1 * x2);
}

/// End loads (-Q(0), -M(0), Q(l), M(l)) = K (Z0, Psi0, Z1, Psi1) from the transfer matrix
/// blocks [[A, B], [C, D]]: K = [[B^-1 A, -B^-1], [C - D B^-1 A, D B^-1]]. det B is the
/// clamped-clamped determinant (zero at the element's clamped-clamped roots).
fn stiffness_from_transfer(t: [[f64; 4]; 4]) {
    let det_b = t[0][2] * t[1][3] - t[0][3] * t[1][2];
    let bi = [[t[1][3] / det_b, -t[0][3] / det_b], [-t[1][2] / det_b, t[0][2] / det_b]];
    let a = [[t[0][0], t[0][1]], [t[1][0], t[1][1]]];
    let cc = [[t[2][0], t[2][1]], [t[3][0], t[3][1]]];
    let dd = [[t[2][2], t[2][3]], [t[3][2], t[3][3]]];
    let ba = bi * a;
    let db = dd * bi;
    let lower = cc - dd * ba;
    let k = [
        [ba[0][0], ba[0][1], -bi[0][0], -bi[0][1]],
        [ba[1][0], ba[1][1], -bi[1][0], -bi[1][1]],
        [lower[0][0], lower[0][1], db[0][0], db[0][1]],
        [lower[1][0], lower[1][1], db[1][0], db[1][1]],
    ];
}

/// The same stiffness from the top half `[A, B]` of the transfer matrix only, by the symmetries
/// of a uniform element (exact algebra): reciprocity `K = K^T` and end-for-end mirror symmetry
/// `K = P K P`, `P: (Z0, Psi0, Z1, Psi1) -> (Z1, -Psi1, Z0, -Psi0)`; six distinct entries, no
/// `C - D B^-1 A`. Used for the theories with shear only: the shear-rigid theories keep the
/// full form, whose rounding the Rayleigh response of the stepped Nelson-McVaugh rotor needs
/// (BENCHMARKS.md, "Kernel rounding and the stepped-rotor response").
fn stiffness_from_transfer_symmetric(t: [[f64; 4]; 4]) {
    let det_b = t[0][2] * t[1][3] - t[0][3] * t[1][2];
    let b00 = t[1][3] / det_b;
    let b01 = -t[0][3] / det_b;
    let b10 = -t[1][2] / det_b;
    let b11 = t[0][2] / det_b;
    let k00 = b00 * t[0][0] + b01 * t[1][0];
    let k01 = b00 * t[0][1] + b01 * t[1][1];
    let k11 = b10 * t[0][1] + b11 * t[1][1];
    let k = [
        [k00, k01, -b00, -b01],
        [k01, k11, b01, -b11],
        [-b00, b01, k00, -k01],
        [-b01, -b11, -k01, k11],
    ];
}

/// Eq. 31: the 8x8 real-plane element, DOFs (X0, a0, X1, a1, Y0, b0, Y1, b1), from the forward
/// matrix kf = K(lambda) and the backward matrix kb = K(-lambda):
/// K11 = K22 = (Kf + Kb)/2, K12 = -K21 = (i/2)(Kf - Kb).
fn anisotropic(kf: [[f64; 4]; 4], kb: [[f64; 4]; 4]) {
    let k_xx = 0.5 * (kf + kb);
    let k_xy_over_i = 0.5 * (kf - kb);
}

/// The exponentially scaled hyperbolic functions of a root `x` (`Re x >= 0`, so `|q| <= 1`):
/// `q = exp(-x)`, `ch = cosh(x) q` and `sh_x = sinh(x) q = (1 - q^2)/2` (the kernels divide it
/// by `x`), all from `em = exp(-x) - 1`: no overflow at large `x`, no cancellation at small.
fn scaled_hyperbolic(x: f64) {
    let em = expm1(-x);
    let q = 1.0 + em;
    let ch = 0.5 * (1.0 + q * q);
    let sh_x = -0.5 * em * (2.0 + em);
}

/// Axial force `axial` [N] (tension positive) on the slope: `rho A z_tt = [kappa G A (z' - psi)]'
/// + P z''`, rotation equation unchanged (docs/theory.md section 12). In the state
/// (Z, Psi, V, M) with the end force `V = kappa G A (z' - psi) + P z'`, the scaled state
/// (Z, Psi/e, V/e, M), `e = 1 + c P`, obeys the plain equations of section 2 with the
/// effective coefficients below: the element is the plain element of the theory with rotary
/// inertia (`r` is nonzero), its invariants
/// `V = (l^2/2)(m c/e + (r - P/e)/EJ)`, `W = (l^4 m/EJ)(1 - r c)/e`.
fn axial_invariants(rho_a: f64, rho_j: f64, shear_c: f64, ej: f64, l: f64, lambda: f64, omega: f64, axial: f64) {
    let e = 1.0 + shear_c * axial;
    // At rest (`lambda = 0`) m and W vanish while V does not: the closed form's entries and its
    // determinant share the factor tau1 tau2 = -W (and, with shear, F G, which is built from
    // m), an exact 0/0 there. The floor moves m off it by `1e-100 EJ/l^4`, so W by about 1e-100:
    // the element is analytic in m, so K moves by ~1e-100 relative; no bit of m changes wherever
    // `rho A lambda^2/e > 1e-84 EJ/l^4`, and the powers up to W^2 stay normal numbers.
    let m = rho_a * lambda * lambda / e + 1.0e-100 * ej / (l * l * l * l);
    let r = rho_j * (lambda * lambda - 2.0 * omega * lambda) * e - axial;
    let c = shear_c;
    let ej_e = ej * e;
    let v = l * l / 2.0 * (m * c + r / ej_e);
    let w = l * l * l * l * m / ej_e * (1.0 - r * c);
    let sigma = m * c * l * l;
    let half_gap = l * l / 2.0 * (m * c - r / ej_e);
    let disc = half_gap * half_gap + l * l * l * l * m / ej_e;
}

/// The end loads of the axial-force element from the effective element's `k` (docs/theory.md
/// section 12): back from the scaled state, the translation-translation block times `e`, the
/// rotation-rotation block divided by `e`, the mixed blocks unchanged (symmetric).
fn axial_stiffness(k: [[f64; 4]; 4], e: f64) {
    let k_axial = [
        [e * k[0][0], k[0][1], e * k[0][2], k[0][3]],
        [k[1][0], k[1][1] / e, k[1][2], k[1][3] / e],
        [e * k[2][0], k[2][1], e * k[2][2], k[2][3]],
        [k[3][0], k[3][1] / e, k[3][2], k[3][3] / e],
    ];
}

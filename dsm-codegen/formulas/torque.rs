// The rotating shaft element under a constant torque T (docs/theory.md section 13): the torque
// acts along the normal of the cross-section, `psi`, and the element's end moments are the
// semi-tangential ones, `Ms = EJ psi' - (i/2) T psi`, which make the element Hermitian for real
// lambda. This file is the ONLY place the torque formulas are written; dsm-codegen parses it
// with `syn` and derives every torque kernel from it. Syntax as in raffa_vatta.rs; the
// imaginary unit enters only through the input `it = i theta` (a complex input).

/// The dimensionless coefficients of the element at whirl `lambda` and spin `omega`
/// (docs/theory.md section 2) and the torque's `theta = T l/(2 EJ)`; `rho_t = rho + theta^2`
/// is the coefficient the semi-tangential moment leaves in the moment equation.
fn torque_invariants(rho_a: f64, rho_j: f64, shear_c: f64, ej: f64, l: f64, lambda: f64, omega: f64, torque: f64) {
    let m = rho_a * lambda * lambda;
    let r = rho_j * (lambda * lambda - 2.0 * omega * lambda);
    let beta = m * l * l * l * l / ej;
    let gamma = shear_c * ej / (l * l);
    let theta = torque * l / (2.0 * ej);
    let rho_t = r * l * l / ej + theta * theta;
}

/// The system matrix of y' = H y over s/l in the dimensionless state
/// (Z, l Psi, Q l^3/EJ, Ms l^2/EJ): Z' = Psi + gamma Q, Psi' = i theta Psi + Ms,
/// Q' = -beta Z, Ms' = -(rho + theta^2) Psi - Q + i theta Ms.
fn torque_system(beta: f64, gamma: f64, rho_t: f64, it: f64) {
    let h = [
        [0.0, 1.0, gamma, 0.0],
        [0.0, it, 0.0, 1.0],
        [-beta, 0.0, 0.0, 0.0],
        [0.0, -rho_t, -1.0, it],
    ];
}

/// The characteristic polynomial det(kappa I - H) = ((kappa - i theta)^2 + rho + theta^2)
/// (kappa^2 + gamma beta) - beta = kappa^4 + c3 kappa^3 + c2 kappa^2 + c1 kappa + c0 of the
/// wavenumber kappa = k l: a full quartic (the odd powers are the torque's).
fn torque_characteristic(beta: f64, gamma: f64, rho_t: f64, it: f64) {
    let rho = rho_t + it * it;
    let gb = gamma * beta;
    let c3 = -2.0 * it;
    let c2 = rho + gb;
    let c1 = -2.0 * it * gb;
    let c0 = rho * gb - beta;
}

/// Starting values for the roots: the roots of the even part kappa^4 + c2 kappa^2 + c0 (the
/// torque-free element's, section 3).
fn torque_seeds(c2: f64, c0: f64) {
    let disc = sqrt(c2 * c2 - 4.0 * c0);
    let s1 = sqrt(0.5 * (disc - c2));
    let s2 = sqrt(-0.5 * (disc + c2));
}

/// The state (Z, l Psi, Q l^3/EJ, Ms l^2/EJ) of the solution exp(kappa s/l) for a root
/// kappa of the characteristic polynomial (the rows of H v = kappa v, no division).
fn torque_mode(kappa: f64, beta: f64, gamma: f64, it: f64) {
    let z = kappa;
    let psi = kappa * kappa + gamma * beta;
    let q = -beta;
    let ms = (kappa - it) * psi;
}

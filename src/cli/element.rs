//! `dsm element`: the dynamic stiffness matrices of one uniform shaft element.

use super::error::CliError;
use clap::{ArgGroup, Args};
use dsm_runtime::{BeamTheory, Material, ShaftElement};
use serde::Serialize;
use std::io::Write;

/// Arguments of `dsm element`.
#[derive(Debug, Clone, Args)]
#[command(group(ArgGroup::new("shear_modulus").required(true).args(["nu", "g"])))]
pub struct ElementArgs {
    /// Beam theory: euler-bernoulli, shear, rayleigh or timoshenko.
    #[arg(long, value_name = "T", default_value = "timoshenko")]
    pub theory: BeamTheory,
    /// Length [m].
    #[arg(long, value_name = "L", allow_negative_numbers = true)]
    pub length: f64,
    /// Outer diameter [m].
    #[arg(long, value_name = "D", allow_negative_numbers = true)]
    pub od: f64,
    /// Inner diameter [m].
    #[arg(
        long,
        value_name = "D",
        default_value_t = 0.0,
        allow_negative_numbers = true
    )]
    pub id: f64,
    /// Young's modulus [Pa].
    #[arg(long = "E", value_name = "E", allow_negative_numbers = true)]
    pub e: f64,
    /// Density [kg/m^3].
    #[arg(long, value_name = "R", allow_negative_numbers = true)]
    pub rho: f64,
    /// Poisson's ratio [-].
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub nu: Option<f64>,
    /// Shear modulus [Pa].
    #[arg(long = "G", value_name = "G", allow_negative_numbers = true)]
    pub g: Option<f64>,
    /// Shear coefficient [-] (default: Cowper's for a hollow circle).
    #[arg(long, value_name = "K", allow_negative_numbers = true)]
    pub kappa: Option<f64>,
    /// Axial force in the element [N], tension positive (docs/theory.md section 12).
    #[arg(
        long = "axial-force",
        value_name = "P",
        default_value_t = 0.0,
        allow_negative_numbers = true
    )]
    pub axial_force: f64,
    /// Whirl frequency lambda: rad/s, or with a unit (positive: forward, negative: backward).
    #[arg(long, value_name = "LAM", value_parser = super::speed::parse_signed_speed, allow_negative_numbers = true)]
    pub lambda: f64,
    /// Spin speed omega: rad/s, or with a unit.
    #[arg(long, value_name = "OMEGA", value_parser = super::speed::parse_signed_speed, allow_negative_numbers = true)]
    pub spin: f64,
    /// JSON output (the default; the flag is accepted for symmetry with other commands).
    #[arg(long)]
    pub json: bool,
}

#[derive(Serialize)]
struct ElementJson {
    units: serde_json::Value,
    #[serde(rename = "K4_forward")]
    k4_forward: [[f64; 4]; 4],
    #[serde(rename = "K4_backward")]
    k4_backward: [[f64; 4]; 4],
    #[serde(rename = "K8")]
    k8: Vec<Vec<[f64; 2]>>,
}

/// Builds the element and prints its matrices as JSON.
pub fn run(a: &ElementArgs, out: &mut impl Write) -> Result<(), CliError> {
    let bad = |e: dsm_runtime::InvalidValue| {
        CliError::BadInput(format!("--{} = {}: {}", e.field, e.value, e.reason))
    };
    for (name, v) in [("lambda", a.lambda), ("spin", a.spin)] {
        if !v.is_finite() {
            return Err(CliError::BadInput(format!(
                "--{name} = {v}: must be a finite number"
            )));
        }
    }
    let material = match (a.nu, a.g) {
        (Some(nu), None) => Material::with_poisson(a.e, a.rho, nu),
        (None, Some(g)) => Material::with_shear_modulus(a.e, a.rho, g),
        _ => {
            return Err(CliError::BadInput(
                "give exactly one of --nu and --G".into(),
            ))
        }
    }
    .map_err(bad)?;
    let el = ShaftElement::new(a.length, a.od, a.id, material, a.kappa, a.theory)
        .map_err(bad)?
        .with_axial_force(a.axial_force)
        .map_err(|e| CliError::BadInput(format!("--axial-force = {}: {}", e.value, e.reason)))?;
    let kf = el.forward(a.lambda, a.spin);
    let kb = el.backward(a.lambda, a.spin);
    let k8 = el.anisotropic(a.lambda, a.spin);
    let all_finite = kf.iter().chain(kb.iter()).flatten().all(|x| x.is_finite());
    if !all_finite {
        return Err(CliError::Failed(format!(
            "lambda = {} rad/s is a clamped-clamped natural frequency of this element: its dynamic stiffness is infinite there",
            a.lambda
        )));
    }
    let json = ElementJson {
        // SI: translation-translation entries in N/m, translation-rotation in N (per rad),
        // rotation-rotation in N m (per rad).
        units: serde_json::json!({
            "K4_forward": "SI: N/m, N, N m by DOF pair",
            "K4_backward": "SI: N/m, N, N m by DOF pair",
            "K8": "SI: N/m, N, N m by DOF pair",
        }),
        k4_forward: kf,
        k4_backward: kb,
        k8: k8
            .iter()
            .map(|row| row.iter().map(|z| [z.re, z.im]).collect())
            .collect(),
    };
    super::output::write_value(out, &json)?;
    Ok(())
}

//! The arguments of `dsm modes`, apart from the command so that its undamped
//! (`super::modes`) and damped (`super::damped_modes`) parts both read them.

use super::roots::{parse_mode, ModePick};
use clap::{ArgGroup, Args};
use dsm_runtime::BeamTheory;
use std::path::PathBuf;

/// Arguments of `dsm modes`.
///
/// A mode is named by the label `dsm critical` and `dsm whirl` print: its count index within
/// its branch, `1f`, `2b`, ... (isotropic bearings: a forward and a backward branch) or `1`,
/// `2`, ... (anisotropic bearings: one branch).
#[derive(Debug, Clone, Args)]
#[command(group(ArgGroup::new("which").required(true).args(["critical", "whirl", "damped"])))]
#[command(group(ArgGroup::new("spun").multiple(true).args(["whirl", "damped"])))]
#[command(group(ArgGroup::new("format").args(["json", "csv"])))]
pub struct ModesArgs {
    /// The rotor file (TOML).
    pub rotor: PathBuf,
    /// The critical speed labelled MODE by `dsm critical` (`1f`, `2b`, or `3` for a rotor of
    /// one branch).
    #[arg(long, value_name = "MODE", value_parser = parse_mode)]
    pub critical: Option<ModePick>,
    /// Spin speed for `--whirl` and `--damped`: rad/s, or with a unit (`500`, `4775rpm`,
    /// `80Hz`).
    #[arg(
        long,
        visible_alias = "speed",
        value_name = "OMEGA",
        requires = "spun",
        value_parser = super::speed::parse_speed,
        allow_negative_numbers = true
    )]
    pub spin: Option<f64>,
    /// The whirl speed at `--spin` labelled MODE by `dsm whirl` (`1f`, `2b`, or `3`).
    #[arg(long, value_name = "MODE", requires = "spin", value_parser = parse_mode)]
    pub whirl: Option<ModePick>,
    /// The damped mode shape at `--spin` of the damped eigenvalue `--mode I` (the I-th by
    /// damped frequency, as `dsm damped` numbers them), as orbit ellipses along the shaft.
    #[arg(long, requires_all = ["spin", "mode"])]
    pub damped: bool,
    /// With `--damped`: the eigenvalue index I, from 1, ascending damped frequency.
    #[arg(long, value_name = "I", requires = "damped")]
    pub mode: Option<usize>,
    /// With `--damped`: equal intervals an element between the stations (every node and
    /// N - 1 points inside every element).
    #[arg(
        long,
        value_name = "N",
        default_value_t = 10,
        requires = "damped",
        conflicts_with = "points"
    )]
    pub per_element: usize,
    /// Points a shaft element (ends included); `--critical` and `--whirl`.
    #[arg(long, value_name = "N", default_value_t = 10)]
    pub points: usize,
    /// Override the beam theory of every element.
    #[arg(long, value_name = "THEORY")]
    pub beam: Option<BeamTheory>,
    /// JSON output.
    #[arg(long)]
    pub json: bool,
    /// CSV output, one row a point along the shaft.
    #[arg(long)]
    pub csv: bool,
    /// Also write the shape along the shaft as SVG.
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
    /// Speeds of `--svg` in rpm (the output stays in rad/s).
    #[arg(long, requires = "svg")]
    pub rpm: bool,
}

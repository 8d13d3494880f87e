//! The arguments of `dsm critical`, apart from the command so that its undamped
//! (`super::critical`) and damped (`super::damped_critical`) parts both read them.

use super::roots::RootSelection;
use clap::{ArgGroup, Args};
use dsm_runtime::BeamTheory;
use std::path::PathBuf;

/// Arguments of `dsm critical`.
///
/// Each root is labelled by its count index within its branch: `1f`, `2f`, ... the forward
/// and `1b`, `2b`, ... the backward critical speeds of a rotor on isotropic bearings, `1`,
/// `2`, ... for anisotropic bearings (one branch). `dsm modes --critical` takes the label.
#[derive(Debug, Clone, Args)]
#[command(group(ArgGroup::new("format").args(["json", "csv"])))]
pub struct CriticalArgs {
    /// The rotor file (TOML).
    pub rotor: PathBuf,
    /// How many, and which direction.
    #[command(flatten)]
    pub select: RootSelection,
    /// Override the beam theory of every element.
    #[arg(long, value_name = "THEORY")]
    pub beam: Option<BeamTheory>,
    /// JSON output.
    #[arg(long)]
    pub json: bool,
    /// CSV output, one row a critical speed.
    #[arg(long)]
    pub csv: bool,
    /// Also draw the mode shapes of the critical speeds found as SVG: one panel a root, the
    /// rotor's outline under them.
    #[arg(long, value_name = "FILE", conflicts_with = "damped")]
    pub svg: Option<PathBuf>,
    /// The damped critical speeds: the spins where a tracked mode's damped natural frequency
    /// equals the spin (or an order of it), with log decrement, damping ratio and the peak
    /// of the unbalance response near each.
    #[arg(long)]
    pub damped: bool,
    /// With `--damped`: the orders of the excitation lines, comma-separated (`0.5,1,2`)
    /// [default: 1].
    #[arg(long, value_name = "LIST", value_parser = super::orders::parse_orders, allow_hyphen_values = true, requires = "damped")]
    pub orders: Option<super::orders::Orders>,
    /// Speeds of `--svg` in rpm (the output stays in rad/s).
    #[arg(long, requires = "svg")]
    pub rpm: bool,
}

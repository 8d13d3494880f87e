//! `dsm._dsm`: the compiled half of the Python package `dsm` (the other half, the
//! Python classes users see, is `python/dsm/`).
//!
//! No numerics here: a rotor is read, edited and written by `dsm-runtime`; every analysis is
//! the command line's subcommand run in-process on the rotor held (`dsm::cli::embed`), whose
//! JSON document Python reads; the unbalance-response sweep, whose arrays are large, is the
//! library's `sweep_parallel` copied into numpy arrays, and its JSON is the command line's
//! writer (`dsm::cli::response::write_sweep_json`). The GIL is released around every solve.
//!
//! Errors cross as one internal exception `_Failure(kind, message)`; `python/dsm/_errors.py`
//! turns it into the public exception of that kind. A panic (a bug) is caught here and
//! crosses as kind `internal`, never as a crashed interpreter.

use dsm::cli::error::CliError;
use dsm_runtime::{BearingCoefficients, BearingLaw, Disk, ResponseSweep, Rotor};
use num_complex::Complex64;
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;
use std::sync::Arc;

pyo3::create_exception!(_dsm, _Failure, pyo3::exceptions::PyException);

/// A failure of `kind` (`rotor-file`, `ross`, `input`, `solver`, `io`, `internal`).
fn failure(kind: &str, message: impl std::fmt::Display) -> PyErr {
    _Failure::new_err((kind.to_string(), message.to_string()))
}

fn cli_failure(e: CliError) -> PyErr {
    let kind = match &e {
        CliError::BadInput(_) => "input",
        CliError::Failed(_) => "solver",
        CliError::Io(_) => "io",
    };
    failure(kind, dsm::cli::error::first_line(&e.to_string()))
}

/// Runs `f` with the GIL released; a panic becomes a `internal` failure.
fn solve<T: Send>(py: Python<'_>, f: impl FnOnce() -> PyResult<T> + Send) -> PyResult<T> {
    py.detach(|| {
        catch_unwind(AssertUnwindSafe(f)).unwrap_or_else(|p| {
            let why = p
                .downcast_ref::<String>()
                .map(String::as_str)
                .or_else(|| p.downcast_ref::<&str>().copied())
                .unwrap_or("panic");
            Err(failure(
                "internal",
                format!("internal error (a bug): {why}"),
            ))
        })
    })
}

/// A rotor (immutable; the `with_` methods return edited copies) and the file name its
/// messages carry.
#[pyclass(frozen, module = "dsm._dsm")]
struct RotorCore {
    rotor: Arc<Rotor>,
    file: PathBuf,
}

impl RotorCore {
    fn new(rotor: Rotor, file: PathBuf) -> Self {
        RotorCore {
            rotor: Arc::new(rotor),
            file,
        }
    }

    fn edited(&self, rotor: Rotor) -> Self {
        RotorCore::new(rotor, self.file.clone())
    }
}

#[pymethods]
impl RotorCore {
    /// Reads a rotor file (TOML).
    #[staticmethod]
    fn from_file(py: Python<'_>, path: PathBuf) -> PyResult<Self> {
        solve(py, || {
            let rotor = Rotor::from_file(&path).map_err(|e| failure("rotor-file", e))?;
            Ok(RotorCore::new(rotor, path))
        })
    }

    /// Reads a rotor file's text; `name` stands for the file in messages.
    #[staticmethod]
    fn from_toml(py: Python<'_>, text: String, name: String) -> PyResult<Self> {
        solve(py, || {
            let rotor = Rotor::from_toml_str(&text, &name).map_err(|e| failure("rotor-file", e))?;
            Ok(RotorCore::new(rotor, PathBuf::from(name)))
        })
    }

    /// Converts the text of a rotor saved by ROSS (TOML), `name` its file; returns the rotor
    /// and the warnings of the import.
    #[staticmethod]
    fn from_ross_toml(py: Python<'_>, text: String, name: String) -> PyResult<(Self, Vec<String>)> {
        solve(py, || {
            let imported = dsm::ross::import(&text, &name).map_err(|e| failure("ross", e))?;
            let warnings = imported.warnings.iter().map(|w| w.to_string()).collect();
            Ok((
                RotorCore::new(imported.rotor, PathBuf::from(name)),
                warnings,
            ))
        })
    }

    /// The rotor file text (reads back as the same rotor).
    fn to_toml(&self) -> String {
        self.rotor.to_toml_string()
    }

    /// The name the messages give the rotor's file.
    #[getter]
    fn file(&self) -> String {
        self.file.display().to_string()
    }

    #[getter]
    fn name(&self) -> String {
        self.rotor.name().to_string()
    }

    #[getter]
    fn node_count(&self) -> usize {
        self.rotor.node_count()
    }

    /// Axial positions of the nodes [m].
    fn node_positions(&self) -> Vec<f64> {
        self.rotor.node_positions()
    }

    /// The constant coefficients of the bearing at `node`, as a dict (`None` for a
    /// speed-table bearing); `None` if no bearing is there.
    fn bearing<'py>(&self, py: Python<'py>, node: usize) -> PyResult<Option<Bound<'py, PyDict>>> {
        let Some(b) = self.rotor.bearings().iter().find(|b| b.node == node) else {
            return Ok(None);
        };
        let d = PyDict::new(py);
        match &b.law {
            BearingLaw::Constant(c) => {
                for (k, v) in BearingCoefficients::NAMES.iter().zip(c.to_array()) {
                    d.set_item(k, v)?;
                }
            }
            _ => d.set_item("table", true)?,
        }
        Ok(Some(d))
    }

    /// A copy with the bearing at `node` given constant coefficients: those in `given`
    /// (name -> value, [N/m] and [N s/m]) replace the bearing's, the rest are kept; a node
    /// without a bearing gets one (coefficients not given are 0).
    fn with_bearing(&self, node: usize, given: Vec<(String, f64)>) -> PyResult<Self> {
        let mut parts = (*self.rotor).clone().into_parts();
        let at = parts.bearings.iter().position(|b| b.node == node);
        let mut c = match at.map(|i| &parts.bearings[i].law) {
            Some(BearingLaw::Constant(c)) => c.to_array(),
            Some(_) if given.len() < 8 => {
                return Err(failure(
                    "input",
                    format!(
                        "with_bearing: the bearing at node {node} is a speed table; give all \
                         eight coefficients to replace it"
                    ),
                ))
            }
            _ => [0.0; 8],
        };
        for (k, v) in &given {
            let Some(i) = BearingCoefficients::NAMES.iter().position(|n| n == k) else {
                return Err(failure(
                    "input",
                    format!("with_bearing: `{k}` is not a bearing coefficient (kxx, kxy, kyx, kyy, cxx, cxy, cyx, cyy)"),
                ));
            };
            c[i] = *v;
        }
        let bearing = dsm_runtime::Bearing::constant(node, BearingCoefficients::from_array(c))
            .map_err(|e| failure("input", format!("with_bearing: node {node}: {e}")))?;
        match at {
            Some(i) => parts.bearings[i] = bearing,
            None => parts.bearings.push(bearing),
        }
        let rotor = parts
            .build()
            .map_err(|e| failure("input", format!("with_bearing: {e}")))?;
        Ok(self.edited(rotor))
    }

    /// A copy with the disk at `node` given mass [kg] and inertias `jd`, `ip` [kg m^2]
    /// (`None` keeps the disk's value).
    #[pyo3(signature = (node, mass=None, jd=None, ip=None))]
    fn with_disk(
        &self,
        node: usize,
        mass: Option<f64>,
        jd: Option<f64>,
        ip: Option<f64>,
    ) -> PyResult<Self> {
        let mut parts = (*self.rotor).clone().into_parts();
        let Some(d) = parts.disks.iter_mut().find(|d| d.node == node) else {
            return Err(failure(
                "input",
                format!("with_disk: no disk at node {node}"),
            ));
        };
        *d = Disk::new(
            node,
            mass.unwrap_or(d.mass),
            jd.unwrap_or(d.jd),
            ip.unwrap_or(d.ip),
        )
        .map_err(|e| failure("input", format!("with_disk: node {node}: {e}")))?;
        let rotor = parts
            .build()
            .map_err(|e| failure("input", format!("with_disk: {e}")))?;
        Ok(self.edited(rotor))
    }

    /// A copy with shaft element `index` (from the left end, 0-based) `length` [m] long.
    fn with_element_length(&self, index: usize, length: f64) -> PyResult<Self> {
        let mut parts = (*self.rotor).clone().into_parts();
        let count = parts.elements.len();
        let Some(el) = parts.elements.get_mut(index) else {
            return Err(failure(
                "input",
                format!(
                    "with_element: no element {index} (the rotor has elements 0 to {})",
                    count - 1
                ),
            ));
        };
        if !(length.is_finite() && length > 0.0) {
            return Err(failure(
                "input",
                format!(
                    "with_element: element {index}: length = {length} m must be finite and > 0"
                ),
            ));
        }
        el.length = length;
        let rotor = parts
            .build()
            .map_err(|e| failure("input", format!("with_element: {e}")))?;
        Ok(self.edited(rotor))
    }

    /// Runs the command line's subcommand `command` with `flags` on this rotor; returns its
    /// `--json` document.
    fn run_json(&self, py: Python<'_>, command: String, flags: Vec<String>) -> PyResult<String> {
        solve(py, || {
            let bytes = dsm::cli::embed::json(&self.rotor, &self.file, &command, &flags)
                .map_err(cli_failure)?;
            String::from_utf8(bytes).map_err(|e| failure("internal", e))
        })
    }

    /// The unbalance response at `speeds` [rad/s] (the library's sweep), reported at `nodes`
    /// (default: every node).
    #[pyo3(signature = (speeds, nodes=None))]
    fn sweep(
        &self,
        py: Python<'_>,
        speeds: PyReadonlyArray1<'_, f64>,
        nodes: Option<Vec<usize>>,
    ) -> PyResult<SweepCore> {
        let speeds = speeds.as_slice()?.to_vec();
        let rotor = Arc::clone(&self.rotor);
        let last = rotor.node_count() - 1;
        let nodes = nodes.unwrap_or_else(|| (0..=last).collect());
        if let Some(k) = nodes.iter().find(|&&k| k > last) {
            return Err(failure(
                "input",
                format!("node {k} is out of range (the rotor has nodes 0 to {last})"),
            ));
        }
        let file = self.file.clone();
        solve(py, || {
            let sweep = dsm_runtime::sweep_parallel(&rotor, &speeds)
                .map_err(|e| failure("input", format!("{}: {e}", file.display())))?;
            Ok(SweepCore {
                rotor,
                sweep,
                nodes,
            })
        })
    }
}

/// `v` (row-major) as a numpy array of `shape`.
fn grid<'py, T: numpy::Element>(
    py: Python<'py>,
    shape: (usize, usize),
    v: Vec<T>,
) -> PyResult<Bound<'py, numpy::PyArray2<T>>> {
    Array2::from_shape_vec(shape, v)
        .map(|a| a.into_pyarray(py))
        .map_err(|e| failure("internal", e))
}

/// A solved unbalance-response sweep and the nodes it reports.
#[pyclass(frozen, module = "dsm._dsm")]
struct SweepCore {
    rotor: Arc<Rotor>,
    sweep: ResponseSweep,
    nodes: Vec<usize>,
}

#[pymethods]
impl SweepCore {
    /// The arrays of the solution: `speeds` (n,) [rad/s], `residual` (n,), `nodes` (m,),
    /// `x`, `y` complex (n, m) [m], `errors` (index, message) of failed points (their rows
    /// NaN), m = len(nodes).
    fn displacements<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let (n, m) = (self.sweep.speeds.len(), self.nodes.len());
        let nan = Complex64::new(f64::NAN, f64::NAN);
        let mut x = vec![nan; n * m];
        let mut y = vec![nan; n * m];
        let mut residual = vec![f64::NAN; n];
        let mut errors = Vec::new();
        for i in 0..n {
            match self.sweep.point(i) {
                Ok(p) => {
                    residual[i] = p.residual;
                    for (j, &k) in self.nodes.iter().enumerate() {
                        x[i * m + j] = p.nodes[k].x;
                        y[i * m + j] = p.nodes[k].y;
                    }
                }
                Err(e) => errors.push((i, e.to_string())),
            }
        }
        let d = PyDict::new(py);
        d.set_item("speeds", self.sweep.speeds.clone().into_pyarray(py))?;
        d.set_item("residual", residual.into_pyarray(py))?;
        d.set_item("nodes", self.nodes.clone().into_pyarray(py))?;
        d.set_item("x", grid(py, (n, m), x)?)?;
        d.set_item("y", grid(py, (n, m), y)?)?;
        d.set_item("errors", errors)?;
        Ok(d)
    }

    /// The orbits (the library's `NodeResponse::orbit`): semi-axes `a`, `b` (n, m) [m],
    /// `angle` of `a` from x (n, m) [deg], `whirl` (n, m) as codes into `whirl_names`
    /// (the command line's classes: largest motion at the speed as the scale).
    fn orbits<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        const NAMES: [&str; 4] = ["", "forward", "backward", "mixed"];
        let (n, m) = (self.sweep.speeds.len(), self.nodes.len());
        let mut a = vec![f64::NAN; n * m];
        let mut b = vec![f64::NAN; n * m];
        let mut angle = vec![f64::NAN; n * m];
        let mut whirl = vec![0u8; n * m];
        for i in 0..n {
            if let Ok(p) = self.sweep.point(i) {
                let scale = p.nodes.iter().map(|r| r.orbit().major).fold(0.0, f64::max);
                for (j, &k) in self.nodes.iter().enumerate() {
                    let o = p.nodes[k].orbit();
                    a[i * m + j] = o.major;
                    b[i * m + j] = o.minor;
                    angle[i * m + j] = o.angle.to_degrees();
                    let name = dsm::cli::output::orbit_whirl(&o, scale);
                    whirl[i * m + j] = NAMES.iter().position(|&w| w == name).unwrap_or(0) as u8;
                }
            }
        }
        let d = PyDict::new(py);
        d.set_item("a", grid(py, (n, m), a)?)?;
        d.set_item("b", grid(py, (n, m), b)?)?;
        d.set_item("angle", grid(py, (n, m), angle)?)?;
        d.set_item("whirl", grid(py, (n, m), whirl)?)?;
        d.set_item("whirl_names", ["none", "forward", "backward", "mixed"])?;
        Ok(d)
    }

    /// The command line's `dsm response --json` document of this sweep.
    fn to_json(&self, py: Python<'_>) -> PyResult<String> {
        solve(py, || {
            let mut out = Vec::new();
            dsm::cli::response::write_sweep_json(&self.rotor, &self.sweep, &self.nodes, &mut out)
                .map_err(cli_failure)?;
            String::from_utf8(out).map_err(|e| failure("internal", e))
        })
    }
}

#[pymodule]
fn _dsm(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<RotorCore>()?;
    m.add_class::<SweepCore>()?;
    m.add("_Failure", m.py().get_type::<_Failure>())?;
    Ok(())
}

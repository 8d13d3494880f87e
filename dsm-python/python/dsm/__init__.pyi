# Type stubs of the Python package `dsm` (docs/python.md). Units are SI: speeds and
# frequencies [rad/s], lengths [m], masses [kg], inertias [kg m^2], stiffness [N/m], damping
# [N s/m]; angles in results [deg]. Array shapes are in the docstrings of the package.
from os import PathLike
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]
ComplexArray = npt.NDArray[np.complex128]
IntArray = npt.NDArray[np.int64]
StrArray = npt.NDArray[np.str_]
Grid = Union[Tuple[float, float, int], str]
Path = Union[str, "PathLike[str]"]

class DsmError(Exception): ...
class InputError(DsmError, ValueError): ...
class RotorFileError(InputError): ...
class RossImportError(RotorFileError): ...
class SolverError(DsmError, RuntimeError): ...
class InternalError(DsmError, RuntimeError): ...

def grid(start: float, stop: float, count: int) -> FloatArray:
    """The command line's START:STOP:COUNT grid [rad/s], shape (count,)."""

class Material:
    E: float
    rho: float
    nu: Optional[float]
    G: Optional[float]
    def __init__(self, E: float, rho: float, nu: Optional[float] = ..., G: Optional[float] = ...) -> None: ...

class Element:
    def __init__(self, length: float, od: float, material: Union[Material, str], id: Optional[float] = ...,
                 kappa: Optional[float] = ..., beam: Optional[str] = ...) -> None: ...

class Disk:
    def __init__(self, node: int, mass: float, jd: float, ip: float) -> None: ...

class Bearing:
    def __init__(self, node: int, kxx: Any = ..., kxy: Any = ..., kyx: Any = ..., kyy: Any = ...,
                 cxx: Any = ..., cxy: Any = ..., cyx: Any = ..., cyy: Any = ...,
                 speeds: Optional[Sequence[float]] = ..., interpolation: Optional[str] = ...,
                 extrapolation: Optional[str] = ...) -> None: ...

class Support:
    def __init__(self, node: int, kind: str = ...) -> None: ...

class Unbalance:
    def __init__(self, node: int, me: float, phase: Optional[float] = ...) -> None: ...

class Result:
    @property
    def units(self) -> Dict[str, str]: ...
    def to_json(self) -> str: ...
    def to_dict(self) -> Dict[str, Any]: ...
    def __getitem__(self, key: str) -> Any: ...

class Roots(Result):
    speed: FloatArray  # (n,) [rad/s]
    index: IntArray  # (n,)
    whirl: StrArray  # (n,)
    forward_fraction: FloatArray  # (n,)
    mode: StrArray  # (n,)
    spin: Optional[float]
    note: Optional[str]
    @property
    def speeds(self) -> FloatArray: ...
    def __len__(self) -> int: ...

class CriticalSpeeds(Roots): ...
class WhirlSpeeds(Roots): ...

class CampbellDiagram(Result):
    spins: FloatArray  # (n,) [rad/s]
    speeds: FloatArray  # (k, n) [rad/s]
    curve: Dict[str, np.ndarray]  # (k,) each
    log_dec: FloatArray  # (k, n), damped diagrams only

class ModeShape(Result):
    position: FloatArray  # (p,) [m]
    element: IntArray  # (p,)
    x: ComplexArray  # (p,)
    y: ComplexArray  # (p,)
    slope_x: ComplexArray  # (p,) [1/m]
    slope_y: ComplexArray  # (p,) [1/m]
    a: FloatArray  # (p,)
    b: FloatArray  # (p,)
    whirl: StrArray  # (p,)
    speed: float
    spin: float
    index: int
    mode: str

class DampedSolution(Result):
    frequency: FloatArray  # (n,) [rad/s]
    growth: FloatArray  # (n,) [1/s]
    damping_ratio: FloatArray
    log_dec: FloatArray
    whirl: StrArray
    forward_fraction: FloatArray
    multiplicity: IntArray
    stability: StrArray
    growth_accuracy: FloatArray  # [1/s]
    spin: float

class StabilityMap(Result):
    spins: FloatArray  # (n,) [rad/s]
    frequency: FloatArray  # (n, k) [rad/s]
    growth: FloatArray  # (n, k) [1/s]
    log_dec: FloatArray  # (n, k)
    damping_ratio: FloatArray  # (n, k)
    verdict: str
    onset: Optional[Dict[str, Any]]

class UcsMap(Result):
    stiffness: FloatArray  # (n,) [N/m]
    critical_speeds: FloatArray  # (n, k) [rad/s]
    intersections: Dict[str, np.ndarray]

class SeparationAnalysis(Result):
    speed: FloatArray  # (n,) [rad/s]
    amplitude: FloatArray  # (n,) [m]
    amplification_factor: FloatArray
    margin_percent: FloatArray  # [%]
    required_margin_percent: FloatArray  # [%]
    meets: npt.NDArray[np.bool_]
    half_power: FloatArray  # (n, 2) [rad/s]
    node: int
    operating: Tuple[float, float]

class Level1Screening(Result):
    q: FloatArray  # (n,) [N/m]
    log_decrement: FloatArray  # (n,)
    frequency: FloatArray  # (n,) [rad/s]
    growth: FloatArray  # (n,) [1/s]
    spin: float
    qa: float
    q0: Optional[float]
    verdict: str

class StaticDeflection(Result):
    node: np.ndarray
    position: np.ndarray
    x: np.ndarray
    y: np.ndarray
    slope_x: np.ndarray
    slope_y: np.ndarray
    reactions: List[Dict[str, Any]]
    stations: List[Dict[str, Any]]

class FrequencyResponse(Result):
    frequency: np.ndarray
    h: np.ndarray
    magnitude: np.ndarray
    phase: np.ndarray

class AxialModes(Result):
    index: np.ndarray
    frequency: np.ndarray
    rigid_body: np.ndarray
    max_force: np.ndarray

class BearingCoefficientsOverSpeed(Result):
    speed: np.ndarray
    k: np.ndarray
    c: np.ndarray
    eccentricity_ratio: np.ndarray
    attitude_angle: np.ndarray

class TorsionalModes(Result):
    index: IntArray
    frequency: FloatArray  # (n,) [rad/s]
    rigid_body: npt.NDArray[np.bool_]
    max_torque: FloatArray  # [N m/rad]

class UnbalanceResponse:
    speeds: FloatArray  # (n,) [rad/s]
    nodes: npt.NDArray[np.uint64]  # (m,)
    x: ComplexArray  # (n, m) [m]
    y: ComplexArray  # (n, m) [m]
    residual: FloatArray  # (n,)
    errors: List[Tuple[int, str]]
    @property
    def a(self) -> FloatArray: ...  # (n, m) [m]
    @property
    def b(self) -> FloatArray: ...  # (n, m) [m]
    @property
    def angle(self) -> FloatArray: ...  # (n, m) [deg]
    @property
    def whirl(self) -> StrArray: ...  # (n, m)
    @classmethod
    def from_json(cls, text: str) -> "UnbalanceResponse": ...
    def to_json(self) -> str: ...
    def to_dict(self) -> Dict[str, Any]: ...
    def __len__(self) -> int: ...

class Rotor:
    @classmethod
    def from_file(cls, path: Path) -> "Rotor": ...
    @classmethod
    def from_toml(cls, text: str, name: str = ...) -> "Rotor": ...
    @classmethod
    def build(cls, name: str, elements: Sequence[Element], disks: Sequence[Disk] = ...,
              bearings: Sequence[Bearing] = ..., supports: Sequence[Support] = ...,
              unbalances: Sequence[Unbalance] = ..., materials: Optional[Mapping[str, Material]] = ...,
              beam: Optional[str] = ..., description: Optional[str] = ...) -> "Rotor": ...
    @classmethod
    def from_ross(cls, ross_rotor: Any) -> "Rotor": ...
    @classmethod
    def from_ross_toml(cls, text: str, name: str = ...) -> "Rotor": ...
    def to_toml(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def node_count(self) -> int: ...
    @property
    def node_positions(self) -> FloatArray: ...  # (node_count,) [m]
    def bearing(self, node: int) -> Optional[Dict[str, float]]: ...
    def with_bearing(self, node: int, **coefficients: float) -> "Rotor": ...
    def with_disk(self, node: int, mass: Optional[float] = ..., jd: Optional[float] = ...,
                  ip: Optional[float] = ...) -> "Rotor": ...
    def with_element(self, index: int, length: float) -> "Rotor": ...
    def critical_speeds(self, count: Optional[int] = ..., max: Optional[float] = ...,
                        direction: str = ...) -> CriticalSpeeds: ...
    def whirl_speeds(self, spin: float, count: Optional[int] = ..., max: Optional[float] = ...,
                     direction: str = ...) -> WhirlSpeeds: ...
    def campbell(self, spins: Grid, count: int = ..., undamped: Optional[bool] = ...,
                 orders: Optional[Sequence[float]] = ...) -> CampbellDiagram: ...
    def unbalance_response(self, speeds: npt.ArrayLike, nodes: Optional[Sequence[int]] = ...) -> UnbalanceResponse: ...
    def mode_shape(self, critical: Union[str, int, None] = ..., spin: Optional[float] = ...,
                   whirl: Union[str, int, None] = ..., points: int = ..., damped: bool = ...,
                   mode: Optional[int] = ..., per_element: Optional[int] = ...) -> ModeShape: ...
    def damped(self, spin: float, count: Optional[int] = ..., max: Optional[float] = ...) -> DampedSolution: ...
    def stability(self, spins: Grid, count: int = ...) -> StabilityMap: ...
    def ucs(self, stiffness: Grid, count: int = ...) -> UcsMap: ...
    def separation(self, node: int, speeds: Grid, operating: Tuple[float, float]) -> SeparationAnalysis: ...
    def level1(self, nodes: Optional[Sequence[int]] = ..., spin: Optional[float] = ...,
               q: Optional[Grid] = ..., analysis: Optional[Path] = ...) -> Level1Screening: ...
    def torsional(self, count: Optional[int] = ..., max: Optional[float] = ...) -> TorsionalModes: ...
    def axial(self, count: Optional[int] = ..., max: Optional[float] = ...) -> AxialModes: ...
    def static_deflection(self, gravity: Tuple[float, float] = ..., speed: Optional[float] = ..., stations: Optional[int] = ...) -> StaticDeflection: ...
    def frf(self, spin: float, input: str, output: str, frequencies: Any, quantity: str = ...) -> FrequencyResponse: ...
    def bearing_coefficients(self, node: int, speeds: Any) -> BearingCoefficientsOverSpeed: ...

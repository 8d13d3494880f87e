"""dsm: exact rotordynamics by the dynamic stiffness method (Raffa & Vatta, 1996), from Python.

A thin layer over the Rust library ``dsm-runtime``: every analysis is the ``dsm`` command
line's subcommand run in-process (the GIL released), its results the command line's JSON
document with numpy arrays of it; the unbalance-response sweep is the library's ``sweep``.
SI units throughout: speeds and frequencies in rad/s, lengths in m, masses in kg, inertias in
kg m^2, stiffness in N/m, damping in N s/m, angles in degrees in results.

>>> import dsm
>>> rotor = dsm.Rotor.from_file("rotors/raffa-vatta-fig4.toml")
>>> rotor.critical_speeds(count=3, direction="forward").speed  # rad/s
"""

import math
import numbers
import os
import tempfile

import numpy as np

from . import _dsm
from ._errors import (
    DsmError,
    InputError,
    InternalError,
    RossImportError,
    RotorFileError,
    SolverError,
    translated,
)
from ._results import (
    CampbellDiagram,
    CriticalSpeeds,
    DampedSolution,
    Level1Screening,
    ModeShape,
    Result,
    Roots,
    SeparationAnalysis,
    StabilityMap,
    TorsionalModes,
    StaticDeflection,
    FrequencyResponse,
    AxialModes,
    BearingCoefficientsOverSpeed,
    UcsMap,
    UnbalanceResponse,
    WhirlSpeeds,
)

__all__ = [
    "Rotor",
    "Material",
    "Element",
    "Disk",
    "Bearing",
    "Support",
    "Unbalance",
    "grid",
    "DsmError",
    "InputError",
    "RotorFileError",
    "RossImportError",
    "SolverError",
    "InternalError",
    "Result",
    "Roots",
    "CriticalSpeeds",
    "WhirlSpeeds",
    "CampbellDiagram",
    "ModeShape",
    "DampedSolution",
    "StabilityMap",
    "UcsMap",
    "SeparationAnalysis",
    "Level1Screening",
    "TorsionalModes",
    "StaticDeflection",
    "FrequencyResponse",
    "AxialModes",
    "BearingCoefficientsOverSpeed",
    "UnbalanceResponse",
]


def _num(x):
    """A number as the command line reads it back to the same double (shortest repr)."""
    if isinstance(x, str):
        return x
    if isinstance(x, bool) or not isinstance(x, numbers.Real):
        raise InputError(f"{x!r} is not a number")
    return repr(float(x))


def _int(x, what):
    if isinstance(x, bool) or not isinstance(x, numbers.Integral):
        raise InputError(f"{what} = {x!r} is not a whole number")
    return str(int(x))


def _range(r, what):
    """``(start, stop, count)`` or the command line's ``"START:STOP:COUNT"`` text."""
    if isinstance(r, str):
        return r
    try:
        start, stop, count = r
    except (TypeError, ValueError):
        raise InputError(f"{what} must be (start, stop, count) or 'START:STOP:COUNT', not {r!r}") from None
    return f"{_num(start)}:{_num(stop)}:{_int(count, what + ' count')}"


def grid(start, stop, count):
    """The command line's grid ``START:STOP:COUNT`` [rad/s]: ``count`` evenly spaced values,
    both ends included, the same doubles as ``dsm`` computes. Shape (count,)."""
    count = int(count)
    if count < 1:
        raise InputError(f"grid count = {count} must be at least 1")
    start, stop = float(start), float(stop)
    if count == 1:
        return np.array([start])
    step = (stop - start) / (count - 1)
    g = start + step * np.arange(count, dtype=float)
    g[0], g[-1] = start, stop
    return g


def _toml_value(v):
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, numbers.Integral):
        return str(int(v))
    if isinstance(v, (list, tuple, np.ndarray)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    x = float(v)
    if not math.isfinite(x):
        return "nan" if math.isnan(x) else ("inf" if x > 0 else "-inf")
    return repr(x)


class _Part:
    """A table of the rotor file; its fields are the file's keys (docs/rotor-file.md)."""

    _table = ""
    _keys = {}

    def _entries(self):
        return [(self._keys.get(k, k), v) for k, v in vars(self).items() if v is not None]

    def _toml(self):
        lines = [f"[[{self._table}]]"]
        lines += [f"{k} = {_toml_value(v)}" for k, v in self._entries()]
        return "\n".join(lines)

    def __repr__(self):
        fields = ", ".join(f"{k}={v!r}" for k, v in vars(self).items() if v is not None)
        return f"dsm.{type(self).__name__}({fields})"


class Material:
    """An isotropic material: Young's modulus ``E`` [Pa], density ``rho`` [kg/m^3], and
    Poisson's ratio ``nu`` [-] or shear modulus ``G`` [Pa]."""

    def __init__(self, E, rho, nu=None, G=None):
        self.E, self.rho, self.nu, self.G = E, rho, nu, G

    def _toml(self, name):
        lines = [f"[materials.{name}]"]
        lines += [f"{k} = {_toml_value(v)}" for k, v in vars(self).items() if v is not None]
        return "\n".join(lines)

    def __repr__(self):
        fields = ", ".join(f"{k}={v!r}" for k, v in vars(self).items() if v is not None)
        return f"dsm.Material({fields})"


class Element(_Part):
    """A uniform shaft element, from the left end: ``length`` [m], outer diameter ``od`` [m],
    bore ``id`` [m] (default 0), ``material`` (a :class:`Material`, or the name of one given
    to :meth:`Rotor.build`), shear coefficient ``kappa`` [-] (default Cowper's), ``beam``
    theory of this element (``timoshenko``, ``rayleigh``, ``shear``, ``euler-bernoulli``)."""

    _table = "shaft"

    def __init__(self, length, od, material, id=None, kappa=None, beam=None):
        self.length, self.od, self.id = length, od, id
        self.material, self.kappa, self.beam = material, kappa, beam


class Disk(_Part):
    """A rigid disk at ``node``: ``mass`` [kg], diametral and polar moments of inertia
    ``jd``, ``ip`` [kg m^2]."""

    _table = "disk"
    _keys = {"jd": "Jd", "ip": "Ip"}

    def __init__(self, node, mass, jd, ip):
        self.node, self.mass, self.jd, self.ip = node, mass, jd, ip


class Bearing(_Part):
    """A linear bearing at ``node``: stiffness ``kxx``, ``kxy``, ``kyx``, ``kyy`` [N/m] and
    damping ``cxx``, ``cxy``, ``cyx``, ``cyy`` [N s/m] (default 0). For a speed-dependent
    bearing give ``speeds`` [rad/s] and each coefficient as a sequence of the same length;
    ``interpolation`` (``linear``, ``pchip``) and ``extrapolation`` (``hold``, ``linear``)."""

    _table = "bearing"

    def __init__(self, node, kxx=None, kxy=None, kyx=None, kyy=None, cxx=None, cxy=None, cyx=None, cyy=None,
                 speeds=None, interpolation=None, extrapolation=None):
        self.node = node
        self.kxx, self.kxy, self.kyx, self.kyy = kxx, kxy, kyx, kyy
        self.cxx, self.cxy, self.cyx, self.cyy = cxx, cxy, cyx, cyy
        self.speeds, self.interpolation, self.extrapolation = speeds, interpolation, extrapolation


class Support(_Part):
    """A rigid support at ``node``: ``kind`` ``"pinned"`` (displacements held) or
    ``"clamped"`` (displacements and slopes held)."""

    _table = "support"

    def __init__(self, node, kind="pinned"):
        self.node, self.kind = node, kind


class Unbalance(_Part):
    """A rotating unbalance at ``node``: ``me`` mass times eccentricity [kg m], ``phase``
    angular position at t = 0 [rad]."""

    _table = "unbalance"

    def __init__(self, node, me, phase=None):
        self.node, self.me, self.phase = node, me, phase


def _direction(direction):
    if direction is None:
        return "both"
    if direction not in ("forward", "backward", "both"):
        raise InputError(f"direction = {direction!r} must be 'forward', 'backward' or 'both'")
    return direction


class Rotor:
    """A rotor: shaft elements, disks, bearings, supports, unbalances (docs/rotor-file.md).

    Immutable: the ``with_*`` methods return edited copies (for design and tolerance
    studies). Pickles as its rotor file text. Every analysis releases the GIL while it
    solves, so threads and Dask workers run in parallel.
    """

    __slots__ = ("_core",)

    def __init__(self, core):
        if not isinstance(core, _dsm.RotorCore):
            raise TypeError("use Rotor.from_file, Rotor.from_toml, Rotor.build or Rotor.from_ross")
        self._core = core

    # --- making a rotor ------------------------------------------------------------------

    @classmethod
    def from_file(cls, path):
        """Reads a rotor file (TOML, docs/rotor-file.md). Raises :class:`RotorFileError`
        naming the file, line, key and value of a mistake."""
        with translated():
            return cls(_dsm.RotorCore.from_file(os.fspath(path)))

    @classmethod
    def from_toml(cls, text, name="<string>"):
        """Reads the text of a rotor file; ``name`` stands for the file in messages."""
        with translated():
            return cls(_dsm.RotorCore.from_toml(text, name))

    @classmethod
    def build(cls, name, elements, disks=(), bearings=(), supports=(), unbalances=(), materials=None,
              beam=None, description=None):
        """A rotor from parts: ``elements`` (:class:`Element`, left to right; element i joins
        nodes i and i+1), ``disks``, ``bearings``, ``supports``, ``unbalances``;
        ``materials`` a dict name -> :class:`Material` for elements that name theirs;
        ``beam`` the theory of every element (default ``timoshenko``). Checked as a rotor
        file is (it is written as one): mistakes raise :class:`RotorFileError`."""
        return cls.from_toml(
            _rotor_toml(name, elements, disks, bearings, supports, unbalances, materials, beam, description),
            f"<rotor {name}>",
        )

    @classmethod
    def from_ross(cls, ross_rotor):
        """Converts a live ROSS ``Rotor`` (the ``ross-rotordynamics`` package) through dsm's
        ROSS import (``dsm import-ross``): saved as ROSS's TOML, then read exactly or not at
        all (:class:`RossImportError` names the ROSS table, key and value); what the import
        leaves out (axial coefficients, colours) is a warning (:mod:`warnings`). Needs ROSS
        installed (``pip install ross-rotordynamics``); without it, ``ImportError`` says so."""
        try:
            import ross  # noqa: F401
        except ImportError:
            raise ImportError(
                "Rotor.from_ross needs ROSS (pip install ross-rotordynamics); "
                "or save the ROSS rotor with rotor.save('r.toml') and run `dsm import-ross r.toml`"
            ) from None
        if not hasattr(ross_rotor, "save"):
            raise InputError(f"from_ross: {type(ross_rotor).__name__} is not a ROSS Rotor (it has no save method)")
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "ross-rotor.toml")
            ross_rotor.save(path)
            with open(path, encoding="utf-8") as f:
                text = f.read()
        return cls.from_ross_toml(text, name=f"<ROSS rotor {getattr(ross_rotor, 'tag', None) or 'rotor'}>")

    @classmethod
    def from_ross_toml(cls, text, name="<ROSS file>"):
        """Converts the text of a rotor saved by ROSS (``rotor.save``, TOML); warnings about
        what the import leaves out (axial coefficients, colours) go to :mod:`warnings`."""
        import warnings

        with translated():
            core, notes = _dsm.RotorCore.from_ross_toml(text, name)
        for w in notes:
            warnings.warn(w, stacklevel=2)
        return cls(core)

    def to_toml(self):
        """The rotor file text; ``Rotor.from_toml(r.to_toml())`` is the same rotor."""
        return self._core.to_toml()

    def __reduce__(self):
        return (_from_pickle, (self._core.to_toml(), self._core.file))

    def __eq__(self, other):
        return isinstance(other, Rotor) and self.to_toml() == other.to_toml()

    def __hash__(self):
        return hash(self.to_toml())

    def __repr__(self):
        return f"<dsm.Rotor {self.name!r}: {self.node_count} nodes>"

    @property
    def name(self):
        """The rotor's name (str)."""
        return self._core.name

    @property
    def node_count(self):
        """How many nodes (one more than shaft elements)."""
        return self._core.node_count

    @property
    def node_positions(self):
        """Axial positions of the nodes [m], shape (node_count,)."""
        return np.array(self._core.node_positions())

    def bearing(self, node):
        """The bearing at ``node`` as a dict of its constant coefficients ([N/m], [N s/m]),
        ``{"table": True}`` for a speed table, None if there is none."""
        return self._core.bearing(node)

    # --- copies for studies --------------------------------------------------------------

    def with_bearing(self, node, **coefficients):
        """A copy whose bearing at ``node`` has constant coefficients: those given
        (``kxx``, ``kxy``, ``kyx``, ``kyy`` [N/m], ``cxx``, ``cxy``, ``cyx``, ``cyy``
        [N s/m]) replace the bearing's, the rest are kept; a node without a bearing gets
        one (coefficients not given are 0)."""
        with translated():
            given = [(k, float(v)) for k, v in coefficients.items()]
            return Rotor(self._core.with_bearing(int(node), given))

    def with_disk(self, node, mass=None, jd=None, ip=None):
        """A copy whose disk at ``node`` has mass [kg] and inertias ``jd``, ``ip``
        [kg m^2] (None keeps the disk's value)."""
        f = lambda v: None if v is None else float(v)
        with translated():
            return Rotor(self._core.with_disk(int(node), f(mass), f(jd), f(ip)))

    def with_element(self, index, length):
        """A copy whose shaft element ``index`` (0-based from the left) is ``length`` [m]
        long (its nodes move; the elements to the right keep their lengths)."""
        with translated():
            return Rotor(self._core.with_element_length(int(index), float(length)))

    # --- analyses ------------------------------------------------------------------------

    def _run(self, cls, command, flags):
        with translated():
            return cls(self._core.run_json(command, [str(f) for f in flags]))

    def critical_speeds(self, count=None, max=None, direction="forward"):
        """Undamped synchronous critical speeds, ascending, certified by the
        Wittrick-Williams count (none missed): the lowest ``count``, or all below ``max``
        [rad/s] (default: as ``dsm critical``); ``direction`` ``forward``, ``backward`` or
        ``both``. A damped or skew-coupled rotor's undamped problem is solved (``note``
        says what it dropped). Returns :class:`CriticalSpeeds` (``speed`` shape (n,)).
        The document of ``dsm critical --json``."""
        return self._run(CriticalSpeeds, "critical", _roots_flags(count, max, direction))

    def whirl_speeds(self, spin, count=None, max=None, direction="both"):
        """Undamped whirl speeds (natural frequencies) [rad/s] at spin speed ``spin``
        [rad/s]: the lowest ``count`` or all below ``max``. Returns :class:`WhirlSpeeds`.
        ``dsm whirl --json``."""
        flags = ["--spin", _num(spin)] + _roots_flags(count, max, direction)
        return self._run(WhirlSpeeds, "whirl", flags)

    def campbell(self, spins, count=8, undamped=None, orders=None):
        """Campbell diagram over the spin grid ``spins`` = (start, stop, count) [rad/s] (or
        ``"0:30000rpm:301"``): ``count`` whirl speeds a spin. Damped (tracked modes, log
        decrements, damped critical speeds of ``orders``, e.g. ``[1, 2]``) on a damped
        rotor unless ``undamped=True``. Returns :class:`CampbellDiagram` (``spins`` (n,),
        ``speeds`` (k, n)). ``dsm campbell --json``."""
        flags = ["--speeds", _range(spins, "spins"), "--count", _int(count, "count")]
        if undamped:
            flags.append("--undamped")
        if orders is not None:
            flags += ["--orders", ",".join(_num(o) for o in orders)]
        return self._run(CampbellDiagram, "campbell", flags)

    def unbalance_response(self, speeds, nodes=None):
        """Steady-state unbalance response at the spin speeds ``speeds`` [rad/s] (any 1-D
        sequence, shape (n,)) of the rotor's ``[[unbalance]]`` tables, at ``nodes``
        (default: every node). The library's sweep, in parallel on rayon's threads
        (``RAYON_NUM_THREADS``; the same bits serially). Returns
        :class:`UnbalanceResponse` (``x``, ``y``, ``a``, ``b`` shape (n, m))."""
        arr = np.ascontiguousarray(np.atleast_1d(np.asarray(speeds, dtype=float)))
        if arr.ndim != 1:
            raise InputError(f"speeds must be one-dimensional, not shape {arr.shape}")
        if nodes is not None:
            nodes = [int(k) for k in np.atleast_1d(nodes)]
            if any(k < 0 for k in nodes):
                raise InputError(f"nodes {nodes}: a node is >= 0")
        with translated():
            core = self._core.sweep(arr, nodes)
        return UnbalanceResponse(core)

    def mode_shape(self, critical=None, spin=None, whirl=None, points=10, damped=False, mode=None,
                   per_element=None):
        """A mode shape along the shaft, exact inside the elements, sampled at ``points``
        points an element: of the critical speed labelled ``critical`` (``"1f"``, ``"2b"``,
        or ``1`` on anisotropic bearings, as :meth:`critical_speeds` labels them), or of
        the whirl speed ``whirl`` at ``spin`` [rad/s]; ``damped=True`` with ``spin`` and
        ``mode`` (1-based) the orbits of a damped eigenvalue (``per_element`` points an
        element). Returns :class:`ModeShape` (arrays shape (p,)). ``dsm modes --json``."""
        flags = []
        if critical is not None:
            flags += ["--critical", str(critical)]
        if spin is not None:
            flags += ["--spin", _num(spin)]
        if whirl is not None:
            flags += ["--whirl", str(whirl)]
        if damped:
            flags += ["--damped"]
            if mode is not None:
                flags += ["--mode", _int(mode, "mode")]
            if per_element is not None:
                flags += ["--per-element", _int(per_element, "per_element")]
        else:
            flags += ["--points", _int(points, "points")]
        return self._run(ModeShape, "modes", flags)

    def damped(self, spin, count=None, max=None):
        """Damped whirl eigenvalues at spin ``spin`` [rad/s]: the lowest ``count`` (or
        those with damped frequency below ``max`` [rad/s]), each with log decrement,
        damping ratio, whirl and a certified growth accuracy. Returns
        :class:`DampedSolution`. ``dsm damped --json``."""
        flags = ["--spin", _num(spin)]
        if count is not None:
            flags += ["--count", _int(count, "count")]
        if max is not None:
            flags += ["--max", _num(max)]
        return self._run(DampedSolution, "damped", flags)

    def stability(self, spins, count=4):
        """Stability map: the ``count`` lowest damped modes tracked over the spin grid
        ``spins`` = (start, stop, count) [rad/s], log decrements, the onset speed of
        instability. Returns :class:`StabilityMap` (arrays shape (n, count)).
        ``dsm stability --json``."""
        flags = ["--speeds", _range(spins, "spins"), "--modes", _int(count, "count")]
        return self._run(StabilityMap, "stability", flags)

    def ucs(self, stiffness, count=4):
        """Undamped critical speed map (API 684): ``count`` forward critical speeds over the
        isotropic bearing stiffness grid ``stiffness`` = (start, stop, count) [N/m]
        (logarithmic), and where the rotor's own bearings cross them. Returns
        :class:`UcsMap`. ``dsm ucs --json``."""
        flags = ["--stiffness", _range(stiffness, "stiffness"), "--count", _int(count, "count")]
        return self._run(UcsMap, "ucs", flags)

    def separation(self, node, speeds, operating):
        """Amplification factors and API 617 separation margins of every peak of the damped
        unbalance response at ``node`` over the grid ``speeds`` = (start, stop, count)
        [rad/s], against the operating range ``operating`` = (min, max) [rad/s]. Returns
        :class:`SeparationAnalysis`. ``dsm separation --json``."""
        lo, hi = operating
        flags = ["--node", _int(node, "node"), "--speeds", _range(speeds, "speeds"),
                 "--operating", f"{_num(lo)}:{_num(hi)}"]
        return self._run(SeparationAnalysis, "separation", flags)

    def level1(self, nodes=None, spin=None, q=None, analysis=None):
        """API 617 Level I stability screening: log decrement of the first forward mode
        against cross-coupled stiffness at the bearing ``nodes`` at the maximum continuous
        speed ``spin`` [rad/s], over ``q`` = (start, stop, count) [N/m]; or the values of an
        analysis file ``analysis`` (path, docs/analysis.md). Returns
        :class:`Level1Screening`. ``dsm level1 --json``."""
        flags = []
        for k in np.atleast_1d(nodes) if nodes is not None else []:
            flags += ["--node", _int(int(k), "node")]
        if spin is not None:
            flags += ["--spin", _num(spin)]
        if q is not None:
            flags += ["--q", _range(q, "q")]
        if analysis is not None:
            flags += ["--analysis", os.fspath(analysis)]
        return self._run(Level1Screening, "level1", flags)

    def torsional(self, count=None, max=None):
        """Torsional natural frequencies of the shaft train [rad/s], certified (none
        missed): the lowest ``count`` or all below ``max`` [rad/s]. Returns
        :class:`TorsionalModes`. ``dsm torsional --json``."""
        flags = []
        if count is not None:
            flags += ["--count", _int(count, "count")]
        if max is not None:
            flags += ["--max", _num(max)]
        return self._run(TorsionalModes, "torsional", flags)

    def axial(self, count=None, max=None):
        """Axial natural frequencies of the shaft train [rad/s], certified (none missed), on
        the rotor's thrust bearings: the lowest ``count`` or all below ``max`` [rad/s].
        Returns :class:`AxialModes`. ``dsm axial --json``."""
        flags = []
        if count is not None:
            flags += ["--count", _int(count, "count")]
        if max is not None:
            flags += ["--max", _num(max)]
        return self._run(AxialModes, "axial", flags)

    def static_deflection(self, gravity=(0.0, -9.81), speed=None, stations=None):
        """Static deflection under gravity ``gravity`` = (gx, gy) [m/s^2], exact inside
        elements, bearings at spin ``speed`` [rad/s] (default at rest), ``stations``
        intervals an element. Returns :class:`StaticDeflection`. ``dsm static --json``."""
        gx, gy = gravity
        flags = ["--gravity", f"{_num(gx)},{_num(gy)}"]
        if speed is not None:
            flags += ["--speed", _num(speed)]
        if stations is not None:
            flags += ["--stations", _int(stations, "stations")]
        return self._run(StaticDeflection, "static", flags)

    def frf(self, spin, input, output, frequencies, quantity="receptance"):
        """Frequency response function at spin ``spin`` [rad/s] from ``input`` to ``output``
        (``"NODE:DIR"``, DIR x, y, rx or ry) over ``frequencies`` = (start, stop, count)
        [rad/s]; ``quantity`` ``receptance``, ``mobility`` or ``accelerance``. Returns
        :class:`FrequencyResponse` (complex ``h`` (n,)). ``dsm frf --json``."""
        flags = [
            "--spin", _num(spin), "--input", str(input), "--output", str(output),
            "--frequencies", _range(frequencies, "frequencies"),
        ]
        if quantity == "mobility":
            flags.append("--mobility")
        elif quantity == "accelerance":
            flags.append("--accelerance")
        elif quantity != "receptance":
            raise InputError(f"quantity must be receptance, mobility or accelerance, not {quantity!r}")
        return self._run(FrequencyResponse, "frf", flags)

    def bearing_coefficients(self, node, speeds):
        """The bearing at ``node`` over the spin speeds ``speeds`` = (start, stop, count)
        [rad/s]: coefficients, and a journal bearing's eccentricity ratio and attitude angle.
        Returns :class:`BearingCoefficientsOverSpeed`. ``dsm bearing --json``."""
        flags = ["--node", _int(node, "node"), "--speeds", _range(speeds, "speeds")]
        return self._run(BearingCoefficientsOverSpeed, "bearing", flags)


def _roots_flags(count, max, direction):
    flags = []
    if count is not None:
        flags += ["--count", _int(count, "count")]
    if max is not None:
        flags += ["--max", _num(max)]
    return flags + ["--direction", _direction(direction)]


def _from_pickle(text, file):
    return Rotor.from_toml(text, file)


def _rotor_toml(name, elements, disks, bearings, supports, unbalances, materials, beam, description):
    materials = dict(materials or {})
    named = {id(m): n for n, m in materials.items()}
    lines = [f"name = {_toml_value(name)}"]
    if description is not None:
        lines.append(f"description = {_toml_value(description)}")
    if beam is not None:
        lines.append(f"beam = {_toml_value(beam)}")
    tables = []
    for e in elements:
        if isinstance(e.material, Material) and id(e.material) not in named:
            n = f"material{len(materials)}"
            while n in materials:
                n += "_"
            materials[n] = e.material
            named[id(e.material)] = n
    for n, m in materials.items():
        tables.append(m._toml(n))
    for e in elements:
        mat = named[id(e.material)] if isinstance(e.material, Material) else e.material
        t = Element(e.length, e.od, mat, e.id, e.kappa, e.beam)
        tables.append(t._toml())
    for group in (disks, bearings, supports, unbalances):
        tables += [p._toml() for p in group]
    return "\n".join(lines) + "\n\n" + "\n\n".join(tables) + "\n"

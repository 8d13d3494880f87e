"""Result objects: the command line's JSON document, its lists as numpy arrays.

Every result holds the exact ``--json`` document of the matching ``dsm`` subcommand:
``to_json()`` is that text, ``to_dict()`` its parse, pickling ships the text (floats are
written shortest-round-trip, so the arrays of an unpickled result are the same to the bit).
The arrays are views of the document's lists, nothing computed here. Units are the
document's ``units`` object: speeds and frequencies in rad/s, lengths in m, angles in deg,
growth rates in 1/s.
"""

import json

import numpy as np

from ._errors import translated


def _floats(values):
    """A float array of ``values``; ``None`` (the JSON of a non-finite value) is NaN."""
    return np.array([np.nan if v is None else v for v in values], dtype=float)


def _column(rows, key):
    """The field ``key`` of every row, as an array of its kind (float, int, bool or str)."""
    values = [r.get(key) for r in rows]
    present = [v for v in values if v is not None]
    if present and all(isinstance(v, bool) for v in present):
        return np.array(values, dtype=bool)
    if present and all(isinstance(v, int) and not isinstance(v, bool) for v in present):
        if len(present) == len(values):
            return np.array(values, dtype=np.int64)
    if present and all(isinstance(v, str) for v in present):
        return np.array(["" if v is None else v for v in values], dtype=str)
    if present and all(isinstance(v, list) and len(v) == 2 for v in present):
        # [re, im] pairs: complex amplitudes.
        return np.array(
            [complex(np.nan, np.nan) if v is None else complex(_nan(v[0]), _nan(v[1])) for v in values],
            dtype=complex,
        )
    return _floats(values)


def _nan(v):
    return np.nan if v is None else v


class Result:
    """A result of one analysis: the command line's JSON document and numpy arrays of it.

    ``to_json()`` is the document as ``dsm SUBCOMMAND ... --json`` writes it, ``to_dict()``
    its parse; ``result["key"]`` reads a top-level key. Equal results have equal documents.
    """

    #: The document's list of rows whose fields become arrays (attributes of the same names).
    _rows = None

    def __init__(self, text):
        self._text = text
        self._doc = json.loads(text)
        self._build(self._doc)

    def _build(self, doc):
        if self._rows is not None:
            rows = doc.get(self._rows, [])
            for key in _keys(rows):
                setattr(self, key, _column(rows, key))

    def to_json(self):
        """The command line's ``--json`` document (str)."""
        return self._text

    def to_dict(self):
        """The command line's ``--json`` document, parsed (a fresh dict)."""
        return json.loads(self._text)

    @property
    def units(self):
        """The unit of every dimensioned key of the document (dict)."""
        return dict(self._doc.get("units", {}))

    def __getitem__(self, key):
        return self._doc[key]

    def __eq__(self, other):
        return type(self) is type(other) and self._text == other._text

    def __hash__(self):
        return hash(self._text)

    def __reduce__(self):
        return (type(self), (self._text,))

    def __repr__(self):
        if self._rows is not None:
            return f"<dsm.{type(self).__name__}: {len(self._doc.get(self._rows, []))} {self._rows}>"
        return f"<dsm.{type(self).__name__}>"


def _keys(rows):
    seen = []
    for r in rows:
        for k in r:
            if k not in seen:
                seen.append(k)
    return seen


class Roots(Result):
    """Undamped critical or whirl speeds, ascending (``dsm critical`` / ``dsm whirl``).

    Arrays, shape (n,): ``speed`` [rad/s], ``index`` (count index in its branch), ``whirl``
    (``forward``, ``backward``, ``mixed``), ``forward_fraction`` (forward-whirl energy
    fraction, 0 to 1), ``mode`` (label: ``1f``, ``2b``, or ``3`` on anisotropic bearings).
    ``spin`` [rad/s] for whirl speeds; ``note`` says what an undamped problem dropped.
    """

    _rows = None

    def _build(self, doc):
        key = "critical_speeds" if "critical_speeds" in doc else "whirl_speeds"
        self._rows = key
        Result._build(self, doc)
        self.spin = doc.get("spin")
        self.note = doc.get("note")

    @property
    def speeds(self):
        """The speeds [rad/s], shape (n,) (the same array as ``speed``)."""
        return self.speed

    def __len__(self):
        return len(self._doc[self._rows])


class CriticalSpeeds(Roots):
    """Undamped synchronous critical speeds (``dsm critical``); see :class:`Roots`."""


class WhirlSpeeds(Roots):
    """Undamped whirl speeds at one spin (``dsm whirl``); see :class:`Roots`."""


class CampbellDiagram(Result):
    """Whirl speeds over a grid of spins (``dsm campbell``).

    ``spins`` [rad/s] shape (n,); ``speeds`` [rad/s] shape (k, n): curve j's whirl speed at
    each spin (NaN where the curve has no root); ``curve``: the curves' scalar fields
    (``index``, ``whirl`` or ``mode``) as arrays of shape (k,). A damped diagram (the default
    on a damped rotor) also gives ``log_dec`` shape (k, n); ``to_dict()`` has everything
    (points, damped critical speeds).
    """

    def _build(self, doc):
        self.spins = _floats(doc.get("spins", []))
        curves = doc.get("curves", [])
        n = len(self.spins)
        scalar = [k for k in _keys(curves) if all(not isinstance(c.get(k), list) for c in curves)]
        #: Per-curve fields (``index``, ``whirl``, ``mode``...), arrays of shape (k,).
        self.curve = {k: _column(curves, k) for k in scalar}

        def grid(key):
            return np.array([_floats(c[key]) for c in curves]).reshape(len(curves), n)

        self.speeds = grid("speeds") if curves else np.empty((0, n))
        if curves and all("log_decrements" in c for c in curves):
            self.log_dec = grid("log_decrements")


class ModeShape(Result):
    """A mode shape along the shaft (``dsm modes``), exact inside the elements.

    Arrays, shape (p,) over the sampled points: ``position`` [m], ``element``, complex ``x``,
    ``y`` (normalised displacement), ``slope_x``, ``slope_y`` [1/m], orbit semi-axes ``a``,
    ``b``, ``whirl``. Scalars: ``speed``, ``spin`` [rad/s], ``index``, ``mode``.
    """

    _rows = "points"

    def _build(self, doc):
        Result._build(self, doc)
        for k in ("speed", "spin", "index", "mode", "whirl_of_mode", "forward_fraction"):
            if k in doc:
                setattr(self, k, doc[k])
        if "whirl" in doc and not isinstance(doc["whirl"], list):
            self.mode_whirl = doc["whirl"]


class DampedSolution(Result):
    """Damped whirl eigenvalues at one spin (``dsm damped``).

    Arrays, shape (n,): ``frequency`` [rad/s], ``growth`` [1/s], ``damping_ratio``,
    ``log_dec``, ``whirl``, ``forward_fraction``, ``multiplicity``, ``stability``,
    ``growth_accuracy`` [1/s]; ``spin`` [rad/s].
    """

    _rows = "eigenvalues"

    def _build(self, doc):
        Result._build(self, doc)
        self.spin = doc.get("spin")


class StabilityMap(Result):
    """Log decrements over spin (``dsm stability``).

    ``spins`` [rad/s] shape (n,); ``frequency`` [rad/s], ``growth`` [1/s], ``log_dec``,
    ``damping_ratio`` shape (n, k) (mode j at spin i; NaN where a spin has fewer modes);
    ``verdict`` (str), ``onset`` (dict or None).
    """

    def _build(self, doc):
        points = doc.get("points", [])
        self.spins = _floats([p.get("spin") for p in points])
        k = max((len(p.get("eigenvalues", [])) for p in points), default=0)
        for key in ("frequency", "growth", "log_dec", "damping_ratio"):
            a = np.full((len(points), k), np.nan)
            for i, p in enumerate(points):
                for j, e in enumerate(p.get("eigenvalues", [])):
                    a[i, j] = _nan(e.get(key))
            setattr(self, key, a)
        self.verdict = doc.get("verdict")
        self.onset = doc.get("onset")


class UcsMap(Result):
    """Undamped critical speed map (``dsm ucs``).

    ``stiffness`` [N/m] shape (n,), ``critical_speeds`` [rad/s] shape (n, k); the
    intersections with the bearings' own stiffness as arrays of the rows of
    ``intersections``: ``mode``, ``bearing``, ``direction``, ``speed`` [rad/s],
    ``stiffness_at`` [N/m].
    """

    def _build(self, doc):
        points = doc.get("points", [])
        self.stiffness = _floats([p.get("stiffness") for p in points])
        k = max((len(p.get("critical_speeds", [])) for p in points), default=0)
        a = np.full((len(points), k), np.nan)
        for i, p in enumerate(points):
            for j, w in enumerate(p.get("critical_speeds", [])):
                a[i, j] = _nan(w)
        self.critical_speeds = a
        rows = doc.get("intersections", [])
        self.intersections = {key: _column(rows, key) for key in _keys(rows)}


class SeparationAnalysis(Result):
    """Amplification factors and API 617 separation margins (``dsm separation``).

    Arrays, shape (n,) over the response peaks: ``speed`` [rad/s], ``amplitude`` [m],
    ``amplification_factor``, ``af_source``, ``placement``, ``required_margin_percent``,
    ``margin_percent`` [%], ``meets``, ``half_power`` [rad/s] (n, 2).
    """

    _rows = "peaks"

    def _build(self, doc):
        Result._build(self, doc)
        peaks = doc.get("peaks", [])
        if peaks:
            self.half_power = np.array(
                [[_nan(v) for v in (p.get("half_power") or [None, None])] for p in peaks], dtype=float
            )
        self.node = doc.get("node")
        self.operating = tuple(doc.get("operating", ()))


class Level1Screening(Result):
    """API 617 Level I stability screening (``dsm level1``).

    Arrays, shape (n,) over the cross-coupling grid: ``q`` [N/m], ``log_decrement``,
    ``frequency`` [rad/s], ``growth`` [1/s], ``forward_fraction``, ``stability``. Scalars:
    ``spin`` [rad/s], ``qa``, ``q0`` [N/m] (None if not reached), ``verdict``.
    """

    _rows = "points"

    def _build(self, doc):
        Result._build(self, doc)
        for k in ("spin", "qa", "q0", "q0_frequency", "ratio", "log_decrement_at_qa", "verdict", "reasons"):
            setattr(self, k, doc.get(k))


class TorsionalModes(Result):
    """Torsional natural frequencies (``dsm torsional``).

    Arrays, shape (n,): ``index``, ``frequency`` [rad/s], ``rigid_body``, ``max_torque``
    [N m/rad].
    """

    _rows = "natural_frequencies"


class StaticDeflection(Result):
    """Static deflection under gravity (``dsm static``).

    Arrays, shape (n nodes,): ``node``, ``position`` [m], ``x``, ``y`` [m], ``slope_x``,
    ``slope_y`` [rad]; ``reactions`` and ``stations`` are the document's lists (forces [N],
    moments [N m], stresses [Pa]).
    """

    _rows = "nodes"

    @property
    def reactions(self):
        """The bearing and support reactions on the shaft (list of dicts, N and N m)."""
        return list(self._doc.get("reactions", []))

    @property
    def stations(self):
        """Deflection, shear, moment and stress along the shaft (list of dicts)."""
        return list(self._doc.get("stations", []))


class FrequencyResponse(Result):
    """A frequency response function at one spin (``dsm frf``).

    Arrays, shape (n,): ``frequency`` [rad/s], complex ``h`` (receptance [m/N], or the
    mobility or accelerance asked for), ``magnitude``, ``phase`` [deg].
    """

    _rows = "points"

    def _build(self, doc):
        super()._build(doc)
        rows = doc.get("points", [])
        self.h = np.array([complex(*r["h"]) for r in rows], dtype=complex)


class AxialModes(Result):
    """Axial natural frequencies (``dsm axial``).

    Arrays, shape (n,): ``index``, ``frequency`` [rad/s], ``rigid_body``, ``max_force``
    [N/m].
    """

    _rows = "natural_frequencies"


class BearingCoefficientsOverSpeed(Result):
    """A bearing's coefficients over spin speed (``dsm bearing``).

    Arrays, shape (n,): ``speed`` [rad/s], ``k`` (n, 2, 2) [N/m], ``c`` (n, 2, 2) [N s/m],
    ``eccentricity_ratio`` and ``attitude_angle`` [rad] (NaN where the bearing is given by
    coefficients).
    """

    _rows = "points"

    def _build(self, doc):
        rows = doc.get("points", [])
        self.speed = np.array([r["speed"] for r in rows], dtype=float)
        self.k = np.array([r["k"] for r in rows], dtype=float).reshape(-1, 2, 2)
        self.c = np.array([r["c"] for r in rows], dtype=float).reshape(-1, 2, 2)
        nan = float("nan")
        self.eccentricity_ratio = np.array(
            [nan if r.get("eccentricity_ratio") is None else r["eccentricity_ratio"] for r in rows]
        )
        self.attitude_angle = np.array(
            [nan if r.get("attitude_angle") is None else r["attitude_angle"] for r in rows]
        )


class UnbalanceResponse:
    """Steady-state unbalance response at many spin speeds (the library's ``sweep``).

    Arrays, n speeds and m reported nodes: ``speeds`` [rad/s] (n,), ``nodes`` (m,), complex
    ``x``, ``y`` [m] (n, m) (``x = Re(X e^{i w t})``), orbit semi-axes ``a``, ``b`` [m] (n,
    m), ``angle`` of ``a`` from the x axis [deg] (n, m), ``whirl`` (n, m) names
    (``forward``, ``backward``, ``mixed``, ``none``), ``residual`` (n,) relative residual;
    ``errors``: (index, message) of points that failed (their rows NaN). ``to_json()`` is
    ``dsm response --json``'s document for the same speeds and nodes.
    """

    def __init__(self, core=None, text=None):
        self._core = core
        self._text = text
        self._orbits = None
        if core is not None:
            with translated():
                d = core.displacements()
            self.speeds, self.nodes, self.residual = d["speeds"], d["nodes"], d["residual"]
            self.x, self.y = d["x"], d["y"]
            self.errors = [tuple(e) for e in d["errors"]]
        else:
            self._from_doc(json.loads(text))

    def _orbit(self, key):
        # The orbits are computed on first use: a sweep read only for x, y does not pay.
        if self._orbits is None:
            with translated():
                d = self._core.orbits()
            names = np.array(d["whirl_names"], dtype=str)
            self._orbits = {"a": d["a"], "b": d["b"], "angle": d["angle"], "whirl": names[d["whirl"]]}
        return self._orbits[key]

    a = property(lambda self: self._orbit("a"), doc="Major semi-axis of the orbit [m], shape (n, m).")
    b = property(lambda self: self._orbit("b"), doc="Minor semi-axis of the orbit [m], shape (n, m).")
    angle = property(lambda self: self._orbit("angle"), doc="Angle of the major axis from x [deg], shape (n, m).")
    whirl = property(
        lambda self: self._orbit("whirl"), doc="Whirl of each orbit (forward, backward, mixed, none), shape (n, m)."
    )

    def _from_doc(self, doc):
        points = doc["points"]
        self.speeds = _floats([p["speed"] for p in points])
        good = [p for p in points if "error" not in p]
        nodes = [q["node"] for q in good[0]["nodes"]] if good else []
        self.nodes = np.array(nodes, dtype=np.uint64)
        n, m = len(points), len(nodes)
        self.x = np.full((n, m), complex(np.nan, np.nan))
        self.y = np.full((n, m), complex(np.nan, np.nan))
        a, b, angle = (np.full((n, m), np.nan) for _ in range(3))
        whirl = np.full((n, m), "none", dtype="<U8")
        self.residual = np.full(n, np.nan)
        self.errors = []
        for i, p in enumerate(points):
            if "error" in p:
                self.errors.append((i, p["error"]))
                continue
            self.residual[i] = _nan(p.get("residual"))
            for j, q in enumerate(p["nodes"]):
                self.x[i, j] = complex(_nan(q["x"][0]), _nan(q["x"][1]))
                self.y[i, j] = complex(_nan(q["y"][0]), _nan(q["y"][1]))
                a[i, j], b[i, j], angle[i, j] = _nan(q["a"]), _nan(q["b"]), _nan(q["angle"])
                whirl[i, j] = q["whirl"]
        self._orbits = {"a": a, "b": b, "angle": angle, "whirl": whirl}

    @classmethod
    def from_json(cls, text):
        """The response of a ``dsm response --json`` document (str)."""
        return cls(text=text)

    def to_json(self):
        """The command line's ``dsm response --json`` document (str)."""
        if self._text is None:
            with translated():
                self._text = self._core.to_json()
        return self._text

    def to_dict(self):
        """The command line's ``dsm response --json`` document, parsed."""
        return json.loads(self.to_json())

    def __reduce__(self):
        return (UnbalanceResponse.from_json, (self.to_json(),))

    def __eq__(self, other):
        if not isinstance(other, UnbalanceResponse):
            return NotImplemented
        same = lambda p, q: p.shape == q.shape and np.array_equal(p, q, equal_nan=p.dtype.kind in "fc")
        return (
            all(same(getattr(self, k), getattr(other, k)) for k in ("speeds", "x", "y", "a", "b", "angle", "residual"))
            and np.array_equal(self.whirl, other.whirl)
            and list(self.nodes) == list(other.nodes)
            and self.errors == other.errors
        )

    __hash__ = None

    def __len__(self):
        return len(self.speeds)

    def __repr__(self):
        return f"<dsm.UnbalanceResponse: {len(self.speeds)} speeds x {len(self.nodes)} nodes>"

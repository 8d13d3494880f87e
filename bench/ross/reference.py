"""ROSS's own results for the two ROSS 3.1.0 rotor files, for tests/import_ross.rs.

Loads each ROSS file tests/data/ross/NAME.toml in ROSS, on ROSS's own mesh and on refined meshes (every
shaft element split into 2, 4, 8 equal elements, disks and bearings moved to the same
stations), and saves to tests/data/ross/NAME.json:

- `whirl`: lateral natural frequencies wn [rad/s] at a few spin speeds (run_modal; axial and
  torsional modes of ROSS's 6-DOF nodes removed by their eigenvector content),
- `critical`: lateral synchronous critical speeds [rad/s] (ROSS's run_critical_speed
  iteration, rtol 1e-13),
- `response`: unbalance response (run_unbalance_response) at one node over spin speeds: the
  complex X and Y amplitudes [m] (ROSS's convention: x(t) = Re(X exp(i omega t))).

Run from the repository root:  python bench/ross/reference.py
(needs ross-rotordynamics, see requirements.txt). Not part of the test command.
"""

import copy
import json
import sys
import warnings
from pathlib import Path

import numpy as np
import ross as rs

warnings.filterwarnings("ignore")

ROOT = Path(__file__).resolve().parents[2]
OUT = ROOT / "tests" / "data" / "ross"
REFINEMENTS = [1, 2, 4, 8]

# What is computed for each file: spins of the whirl speeds, the unbalance (node on ROSS's
# mesh, magnitude [kg m], phase [rad]) and the response speeds [rad/s]. sample_rotor's
# speed-dependent bearing is tabulated on 0..1000 rad/s: the speeds go beyond it, where ROSS
# extrapolates linearly.
CASES = {
    "rotor_example": dict(
        spins=[0.0, 500.0, 1000.0],
        modes=6,
        unbalance=(2, 1e-4, 0.0),
        speeds=list(np.linspace(50.0, 1000.0, 20)),
        critical=6,
    ),
    "sample_rotor": dict(
        spins=[],
        modes=0,
        unbalance=(1, 1e-4, 0.0),
        speeds=list(np.linspace(50.0, 1500.0, 30)),
        critical=0,
    ),
}


def refine(rotor, k):
    """The same rotor with every shaft element cut into k equal elements."""
    if k == 1:
        return rotor
    shafts = []
    for el in rotor.shaft_elements:
        for j in range(k):
            shafts.append(
                rs.ShaftElement(
                    L=el.L / k,
                    idl=el.idl,
                    odl=el.odl,
                    idr=el.idr,
                    odr=el.odr,
                    material=el.material,
                    n=el.n * k + j,
                    shear_effects=el.shear_effects,
                    rotary_inertia=el.rotary_inertia,
                    gyroscopic=el.gyroscopic,
                    shear_method_calc=el.shear_method_calc,
                )
            )
    disks = []
    for d in rotor.disk_elements:
        d = copy.deepcopy(d)
        d.n = d.n * k
        disks.append(d)
    bearings = []
    for b in rotor.bearing_elements:
        b = copy.deepcopy(b)
        b.n = b.n * k
        bearings.append(b)
    return rs.Rotor(shafts, disks, bearings)


def lateral(evectors, ndof):
    """Whether each mode is a lateral (bending) mode: most of its displacement is in the
    x, y, alpha, beta DOFs of ROSS's (x, y, z, alpha, beta, theta) nodes."""
    v = np.abs(evectors[:ndof, :]) ** 2
    idx = np.arange(ndof) % 6
    lat = v[np.isin(idx, [0, 1, 3, 4])].sum(axis=0)
    return lat / v.sum(axis=0) > 0.5


def whirl(rotor, spin, count):
    modal = rotor.run_modal(spin, num_modes=4 * count + 8)
    wn = np.asarray(modal.wn)
    keep = lateral(modal.evectors[:, : len(wn)], rotor.ndof)
    wn = wn[keep]
    return sorted(float(w) for w in wn)[:count]


def critical(rotor, count):
    """ROSS's critical-speed iteration (Rotor.run_critical_speed: Newton/secant on
    wn_i(spin) - spin for the i-th natural frequency, started at wn_i(0)) with a tight
    tolerance, keeping the lateral roots; ROSS's own routine stops at the first branch that
    does not converge (one does here) and has a loose default tolerance."""
    from scipy.optimize import newton

    modes = 2 * (count + 6)
    modal = rotor.run_modal(0.0, num_modes=modes)
    wn0 = np.asarray(modal.wn)
    out = []
    # Every branch, lateral or not at spin 0: modes reorder with speed, so a lateral critical
    # speed can lie on a branch that starts on a torsional mode (and vice versa).
    for i in range(len(wn0)):
        f = lambda s, i=i: float(rotor.run_modal(s, num_modes=modes).wn[i]) - s
        try:
            c = float(newton(f, x0=float(wn0[i]), rtol=1e-13, maxiter=100))
        except RuntimeError:
            continue
        # Branch i can meet the spin line on a torsional or axial mode after the modes
        # reorder with speed: keep the root only if the mode found there is lateral.
        modal = rotor.run_modal(c, num_modes=modes)
        wn = np.asarray(modal.wn)
        j = int(np.argmin(np.abs(wn - c)))
        if lateral(modal.evectors[:, : len(wn)], rotor.ndof)[j]:
            out.append(c)
    out = sorted(set(out))
    return out[:count]


def response(rotor, k, unbalance, speeds):
    node, me, phase = unbalance
    n = node * k
    res = rotor.run_unbalance_response(n, me, phase, np.asarray(speeds))
    fr = res.forced_resp
    x, y = fr[6 * n, :], fr[6 * n + 1, :]
    return dict(
        node=n,
        x=[[float(z.real), float(z.imag)] for z in x],
        y=[[float(z.real), float(z.imag)] for z in y],
    )


def main():
    OUT.mkdir(parents=True, exist_ok=True)
    only = sys.argv[1:]
    for name, case in CASES.items():
        if only and name not in only:
            continue
        base = rs.Rotor.load(OUT / f"{name}.toml")
        meshes = []
        for k in REFINEMENTS:
            rotor = refine(base, k)
            m = dict(refinement=k, elements=len(rotor.shaft_elements))
            m["whirl"] = [
                dict(spin=s, wn=whirl(rotor, s, case["modes"])) for s in case["spins"]
            ]
            if case["critical"]:
                m["critical"] = critical(rotor, case["critical"])
            m["response"] = response(rotor, k, case["unbalance"], case["speeds"])
            meshes.append(m)
            print(name, k, m.get("critical"), file=sys.stderr)
        node, me, phase = case["unbalance"]
        fixture = dict(
            source=f"tests/data/ross/{name}.toml",
            ross_version=rs.__version__,
            units="rad/s, m, kg m",
            unbalance=dict(node=node, me=me, phase=phase),
            speeds=[float(s) for s in case["speeds"]],
            meshes=meshes,
        )
        (OUT / f"{name}.json").write_text(json.dumps(fixture, indent=1) + "\n")
        print("wrote", OUT / f"{name}.json", file=sys.stderr)


if __name__ == "__main__":
    main()

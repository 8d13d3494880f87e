"""dsm side by side with ROSS: the same rotors, the same problems, the same run.

Builds the Nelson-McVaugh rotor (rotors/nelson-mcvaugh.toml, through the inverse of
`dsm import-ross`: our rotor file -> ROSS elements) and a uniform shaft in ROSS, times ROSS's
unbalance response, Campbell diagram and critical speeds on the same speeds as dsm's release
binary (`--json`, timed as whole processes, best of 3, so dsm's figures include process start
and file parsing), prints the ratios and the accuracy of ROSS against dsm (exact), and how many
ROSS elements the first 4 critical speeds need for 1e-4 relative accuracy, with that cost.

    cargo build --release
    python bench/ross/compare.py      # any Python with requirements.txt

Not part of the test command. Figures go into BENCHMARKS.md by hand.
"""

import json
import subprocess
import sys
import tempfile
import time
import tomllib
import warnings
from pathlib import Path

import numpy as np
import ross as rs
from scipy.optimize import newton

warnings.filterwarnings("ignore")

ROOT = Path(__file__).resolve().parents[2]
DSM = ROOT / "target" / "release" / "dsm"
NELSON = ROOT / "rotors" / "nelson-mcvaugh.toml"

UNIFORM = """name = "uniform-shaft"
description = "1 m solid steel shaft, d = 50 mm, anisotropic damped bearings at the ends"
beam = "timoshenko"
[materials.steel]
E = 2.1e11
rho = 7800.0
nu = 0.3
[[shaft]]
length = 0.5
od = 0.05
material = "steel"
[[shaft]]
length = 0.5
od = 0.05
material = "steel"
[[bearing]]
node = 0
kxx = 1e7
kyy = 5e6
cxx = 1e3
cyy = 1e3
[[bearing]]
node = 2
kxx = 1e7
kyy = 5e6
cxx = 1e3
cyy = 1e3
[[unbalance]]
node = 1
me = 1e-4
"""

BEAMS = {
    "timoshenko": (True, True),
    "rayleigh": (False, True),
    "shear": (True, False),
    "euler-bernoulli": (False, False),
}


def to_ross(model, split=1, damped=True):
    """The inverse mapping of `dsm import-ross`: a dsm rotor file (parsed TOML) as a ROSS
    rotor, every element cut into `split` equal ROSS elements."""
    materials = {}
    for name, m in model["materials"].items():
        kw = dict(name=name.replace(" ", "_"), rho=m["rho"], E=m["E"])
        if "nu" in m:
            kw["Poisson"] = m["nu"]
        else:
            kw["G_s"] = m["G"]
        materials[name] = rs.Material(**kw)
    shafts = []
    for i, s in enumerate(model["shaft"]):
        if "kappa" in s:
            raise ValueError("an explicit kappa has no ROSS equivalent")
        shear, rotary = BEAMS[s.get("beam", model.get("beam", "timoshenko"))]
        for j in range(split):
            shafts.append(
                rs.ShaftElement(
                    L=s["length"] / split,
                    idl=s.get("id", 0.0),
                    odl=s["od"],
                    material=materials[s["material"]],
                    n=i * split + j,
                    shear_effects=shear,
                    rotary_inertia=rotary,
                    gyroscopic=rotary,
                    shear_method_calc="cowper",
                )
            )
    disks = [
        rs.DiskElement(n=d["node"] * split, m=d["mass"], Id=d["Jd"], Ip=d["Ip"])
        for d in model.get("disk", [])
    ]
    bearings = []
    for b in model.get("bearing", []):
        if "speeds" in b:
            raise ValueError("speed tables are not mapped here")
        c = {k: b.get(k, 0.0) for k in ("kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy")}
        if not damped:
            for k in ("cxx", "cxy", "cyx", "cyy"):
                c[k] = 0.0
        bearings.append(rs.BearingElement(n=b["node"] * split, **c))
    return rs.Rotor(shafts, disks, bearings)


def best(f, repeat=3):
    """(result, best wall time [s]) of `repeat` calls."""
    t = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = f()
        t.append(time.perf_counter() - t0)
    return out, min(t)


def dsm(*args):
    def call():
        p = subprocess.run([str(DSM), *map(str, args), "--json"], capture_output=True, text=True)
        if p.returncode != 0:
            sys.exit(f"dsm {args}: {p.stderr}")
        return json.loads(p.stdout)

    return best(call)


def lateral(evectors, ndof):
    v = np.abs(evectors[:ndof, :]) ** 2
    idx = np.arange(ndof) % 6
    return v[np.isin(idx, [0, 1, 3, 4])].sum(axis=0) / v.sum(axis=0) > 0.5


def ross_critical(rotor, count, rtol=1e-10):
    """ROSS's critical-speed iteration (as Rotor.run_critical_speed: Newton on
    wn_i(spin) - spin from wn_i(0)) on the lateral branches only."""
    modes = 2 * (count + 6)
    modal = rotor.run_modal(0.0, num_modes=modes)
    wn0 = np.asarray(modal.wn)
    out = []
    # Every branch: modes reorder with speed, so a lateral critical speed can lie on a branch
    # that starts on a torsional or axial mode.
    for i in range(len(wn0)):
        f = lambda s, i=i: float(rotor.run_modal(s, num_modes=modes).wn[i]) - s
        try:
            c = float(newton(f, x0=float(wn0[i]), rtol=rtol, maxiter=100))
        except RuntimeError:
            continue
        m = rotor.run_modal(c, num_modes=modes)
        wn = np.asarray(m.wn)
        if lateral(m.evectors[:, : len(wn)], rotor.ndof)[int(np.argmin(np.abs(wn - c)))]:
            out.append(c)
    return sorted(set(out))[:count]


def compare(name, path, model, splits):
    print(f"\n## {name}\n")
    crit, t_dsm_crit = dsm("critical", path, "--count", 4)
    crit = [c["speed"] for c in crit["critical_speeds"]]
    lo, hi, n = 0.05 * crit[0], 1.2 * crit[3], 200
    speeds = np.linspace(lo, hi, n)
    u = model["unbalance"][0]

    resp, t_dsm_resp = dsm(
        "response", path, "--speeds", f"{lo}:{hi}:{n}", "--node", u["node"]
    )
    camp, t_dsm_camp = dsm("campbell", path, "--spins", f"0:{hi}:100", "--count", 8)

    rotor = to_ross(model)
    node = u["node"]
    rr, t_ross_resp = best(
        lambda: rotor.run_unbalance_response(node, u["me"], u.get("phase", 0.0), speeds), 1
    )
    undamped = to_ross(model, damped=False)
    _, t_ross_camp = best(lambda: undamped.run_campbell(np.linspace(0, hi, 100), frequencies=8), 1)
    rc, t_ross_crit = best(lambda: ross_critical(undamped, 4), 1)

    # Accuracy of ROSS's own mesh against dsm (exact): response magnitude at the node.
    x_d = np.array([complex(*p["nodes"][0]["x"]) for p in resp["points"]])
    y_d = np.array([complex(*p["nodes"][0]["y"]) for p in resp["points"]])
    fr = rr.forced_resp
    x_r, y_r = fr[6 * node, :], fr[6 * node + 1, :]
    size = np.maximum(np.abs(x_d), np.abs(y_d))
    resp_err = np.max(np.maximum(np.abs(x_r - x_d), np.abs(y_r - y_d)) / size)
    crit_err = max(abs(a - b) / b for a, b in zip(rc, crit))

    print(f"ROSS mesh: {len(rotor.shaft_elements)} elements, {rotor.ndof} DOF; dsm: {len(model['shaft'])} elements")
    print(f"dsm critical speeds [rad/s]: {', '.join(f'{c:.10g}' for c in crit)}")
    print(f"ROSS critical speeds [rad/s]: {', '.join(f'{c:.10g}' for c in rc)}")
    print()
    print("| problem | ROSS | dsm (whole process) | ROSS / dsm | ROSS error vs dsm |")
    print("|---|---|---|---|---|")
    print(f"| unbalance response, {n} speeds | {t_ross_resp:.3g} s | {t_dsm_resp * 1e3:.3g} ms | {t_ross_resp / t_dsm_resp:.0f}x | {resp_err:.1e} (max over speeds, relative to the orbit) |")
    print(f"| Campbell, 100 spins x 8 | {t_ross_camp:.3g} s | {t_dsm_camp * 1e3:.3g} ms | {t_ross_camp / t_dsm_camp:.0f}x | |")
    print(f"| first 4 critical speeds | {t_ross_crit:.3g} s | {t_dsm_crit * 1e3:.3g} ms | {t_ross_crit / t_dsm_crit:.0f}x | {crit_err:.1e} (max relative) |")

    print()
    print("ROSS elements for 1e-4 relative accuracy on the first 4 critical speeds:")
    print()
    print("| ROSS elements | DOF | max relative error | time |")
    print("|---|---|---|---|")
    for k in splits:
        r = to_ross(model, split=k, damped=False)
        c, t = best(lambda: ross_critical(r, 4), 1)
        err = max(abs(a - b) / b for a, b in zip(c, crit))
        print(f"| {len(r.shaft_elements)} | {r.ndof} | {err:.2e} | {t:.3g} s |")
        sys.stdout.flush()
        if err < 1e-4:
            break


def main():
    if not DSM.exists():
        sys.exit("build dsm first: cargo build --release")
    print(f"ROSS {rs.__version__}, numpy {np.__version__}")
    compare("Nelson-McVaugh (rotors/nelson-mcvaugh.toml)", NELSON, tomllib.loads(NELSON.read_text()), [1, 2, 4])
    with tempfile.TemporaryDirectory() as d:
        p = Path(d) / "uniform.toml"
        p.write_text(UNIFORM)
        compare("uniform shaft (1 m, d = 50 mm, 2 dsm elements)", p, tomllib.loads(UNIFORM), [1, 2, 4, 8, 16, 32])


if __name__ == "__main__":
    main()

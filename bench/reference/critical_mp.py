"""Undamped synchronous critical speeds (or whirl speeds at a fixed spin) of a rotor file in 40-digit
arithmetic, independent of dsm.

Route: every element's dynamic stiffness from the matrix exponential of the first-order field
equations (docs/theory.md section 2; not the closed forms of section 3 that dsm's generator uses), the
8x8 real-plane element of Eq. 31, disks, bearings and rigid supports of section 5 with the damping dropped, and the
determinant of the global Hermitian matrix. Each root is polished by the secant method from a
starting value (dsm's f64 answer, given on the command line),
then certified by a sign change of the pole-free determinant (det K times every element's
clamped-clamped determinant) across +-1e-25 relative.

Usage: python critical_mp.py ROTOR.toml W1 [W2 ...]    (needs mpmath; Python >= 3.11 for tomllib)
Prints JSON: {"rotor": ..., "digits": 40, "critical_speeds": ["...", ...]}.
       python critical_mp.py ROTOR.toml --spin S W1 [W2 ...]    (whirl speeds at spin S [rad/s])
       python critical_mp.py ROTOR.toml [--spin S] --scan MAX N
Counts the sign changes of the pole-free determinant on N equal steps of (0, MAX] (20 digits):
with steps finer than the spacing of the roots this is the number of critical speeds below MAX,
found without any starting value (a check that the list above misses none).
"""

import json
import sys
import tomllib

import mpmath as mp

mp.mp.dps = 40


def section(el, materials):
    mat = materials[el["material"]]
    e, rho, nu = (mp.mpf(str(mat[k])) for k in ("E", "rho", "nu"))
    g = mp.mpf(str(mat["G"])) if "G" in mat else e / (2 * (1 + nu))
    od = mp.mpf(str(el["od"]))
    idia = mp.mpf(str(el.get("id", 0)))
    area = mp.pi * (od**2 - idia**2) / 4
    j = mp.pi * (od**4 - idia**4) / 64
    m = idia / od
    kappa = 6 * (1 + nu) * (1 + m**2) ** 2 / ((7 + 6 * nu) * (1 + m**2) ** 2 + (20 + 12 * nu) * m**2)
    if "kappa" in el:
        kappa = mp.mpf(str(el["kappa"]))
    return dict(l=mp.mpf(str(el["length"])), E=e, rho=rho, G=g, A=area, J=j, kappa=kappa)


def element_k(s, lam, omega, theory):
    """4x4 forward-convention dynamic stiffness (DOFs Z0, Psi0, Z1, Psi1) at whirl lam, spin omega."""
    m = s["rho"] * s["A"] * lam**2
    r = s["rho"] * s["J"] * (lam**2 - 2 * omega * lam)
    c = 1 / (s["kappa"] * s["G"] * s["A"])
    if theory in ("rayleigh", "euler-bernoulli"):
        c = mp.mpf(0)
    if theory in ("shear", "euler-bernoulli"):
        r = mp.mpf(0)
    ej = s["E"] * s["J"]
    # y = (Z, Psi, Q, M): Z' = Psi + c Q, Psi' = M / EJ, Q' = -m Z, M' = -r Psi - Q.
    a = mp.matrix([[0, 1, c, 0], [0, 0, 0, 1 / ej], [-m, 0, 0, 0], [0, -r, -1, 0]])
    t = mp.expm(a * s["l"])
    t11 = t[0:2, 0:2]
    t12 = t[0:2, 2:4]
    t21 = t[2:4, 0:2]
    t22 = t[2:4, 2:4]
    t12i = mp.inverse(t12)
    k = mp.zeros(4, 4)
    blocks = [
        [t12i * t11, -t12i],
        [t21 - t22 * t12i * t11, t22 * t12i],
    ]
    for bi in range(2):
        for bj in range(2):
            for i in range(2):
                for jj in range(2):
                    k[2 * bi + i, 2 * bj + jj] = blocks[bi][bj][i, jj]
    return k, mp.det(t12)


def global_det(rotor, secs, lam, omega):
    """(det K, det K times the elements' clamped-clamped determinants) at whirl lam, spin omega."""
    theory = rotor.get("beam", "timoshenko")
    n = len(secs) + 1
    size = 4 * n  # per node (X, a, Y, b)
    kg = mp.zeros(size, size)
    pole_free = mp.mpf(1)
    for e, s in enumerate(secs):
        kf, df = element_k(s, lam, omega, theory)
        kb, db = element_k(s, -lam, omega, theory)
        pole_free *= df * db
        k11 = (kf + kb) / 2
        k12 = (kf - kb) * mp.mpc(0, 0.5)
        # element DOFs (X0, a0, X1, a1) and (Y0, b0, Y1, b1) -> global (X, a, Y, b) per node
        xs = [4 * e, 4 * e + 1, 4 * e + 4, 4 * e + 5]
        ys = [4 * e + 2, 4 * e + 3, 4 * e + 6, 4 * e + 7]
        for i in range(4):
            for j in range(4):
                kg[xs[i], xs[j]] += k11[i, j]
                kg[ys[i], ys[j]] += k11[i, j]
                kg[xs[i], ys[j]] += k12[i, j]
                kg[ys[i], xs[j]] -= k12[i, j]
    for d in rotor.get("disk", []):
        b = 4 * d["node"]
        mass, jd, ip = (mp.mpf(str(d[k])) for k in ("mass", "Jd", "Ip"))
        kg[b, b] -= mass * lam**2
        kg[b + 2, b + 2] -= mass * lam**2
        kg[b + 1, b + 1] -= jd * lam**2
        kg[b + 3, b + 3] -= jd * lam**2
        kg[b + 1, b + 3] += mp.mpc(0, 1) * ip * omega * lam
        kg[b + 3, b + 1] -= mp.mpc(0, 1) * ip * omega * lam
    for brg in rotor.get("bearing", []):
        b = 4 * brg["node"]
        for (p, q), key in {(0, 0): "kxx", (0, 2): "kxy", (2, 0): "kyx", (2, 2): "kyy"}.items():
            kg[b + p, b + q] += mp.mpf(str(brg.get(key, 0)))
    # Rigid supports: their DOFs are removed (pinned: X, Y; clamped: also both slopes).
    fixed = set()
    for sup in rotor.get("support", []):
        b = 4 * sup["node"]
        fixed |= {b, b + 2} | ({b + 1, b + 3} if sup.get("kind", "pinned") == "clamped" else set())
    if fixed:
        free = [i for i in range(size) if i not in fixed]
        kg = mp.matrix([[kg[i, j] for j in free] for i in free])
    det = mp.det(kg)
    return mp.re(det), mp.re(det) * pole_free


def main():
    path = sys.argv[1]
    with open(path, "rb") as f:
        rotor = tomllib.load(f)
    for el in rotor["shaft"]:
        if "beam" in el or isinstance(el.get("od"), list):
            raise SystemExit("per-element beam theories and tapered elements are not handled")
    if any("speeds" in b for b in rotor.get("bearing", [])):
        raise SystemExit("speed-dependent bearings are not handled")
    secs = [section(el, rotor["materials"]) for el in rotor["shaft"]]
    args = sys.argv[2:]
    spin = None
    if args[0] == "--spin":
        spin, args = mp.mpf(args[1]), args[2:]

    def fn(w):
        # Synchronous (critical speeds: whirl = spin = w) or whirl speeds w at a fixed spin.
        return global_det(rotor, secs, w, w if spin is None else spin)[1]

    # The determinant scales like the entries' product; normalise for the secant's sake.
    if args[0] == "--scan":
        mp.mp.dps = 20
        top, steps = mp.mpf(args[1]), int(args[2])
        grid = [top * (k + 1) / steps for k in range(steps)]
        values = [fn(w) for w in grid]
        brackets = [
            [mp.nstr(a, 12), mp.nstr(b, 12)]
            for a, b, fa, fb in zip(grid, grid[1:], values, values[1:])
            if fa * fb < 0
        ]
        print(json.dumps({"rotor": path, "scan_max": str(top), "steps": steps, "first_sign": int(mp.sign(values[0])), "sign_changes": brackets}, indent=1))
        return
    roots = []
    for w0 in args:
        w0 = mp.mpf(w0)
        f = fn
        root = mp.findroot(f, (w0 * (1 - mp.mpf("1e-7")), w0 * (1 + mp.mpf("1e-7"))), solver="secant", tol=mp.mpf("1e-60"))
        h = abs(root) * mp.mpf("1e-25")
        lo, hi = f(root - h), f(root + h)
        if not (lo * hi < 0):
            raise SystemExit(f"no sign change of the pole-free determinant around {root}")
        roots.append(mp.nstr(root, 30))
    key = "critical_speeds" if spin is None else "whirl_speeds"
    out = {"rotor": path, "digits": mp.mp.dps, key: roots}
    if spin is not None:
        out["spin"] = str(spin)
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()

"""Tolerance study of the Nelson-McVaugh rotor on Dask: 2,000 variants (bearing stiffness and
damping +-20 %, disk mass and inertias +-5 %, uniform, seeded), the first 4 critical speeds
and the peak unbalance response at the disk of each, mapped over a dask.distributed cluster.

    python examples/python/tolerance_study.py                      # LocalCluster, 2 workers
    python examples/python/tolerance_study.py --workers 4 --variants 500
    python examples/python/tolerance_study.py --scheduler tcp://10.0.0.5:8786   # a real cluster

Without --scheduler it starts a LocalCluster on this machine's loopback (127.0.0.1), one
thread a worker and RAYON_NUM_THREADS=1 in each worker (the workers are the parallelism, not
rayon's threads). With --scheduler it connects to a running cluster instead (`dask scheduler`
on one host, `dask worker tcp://HOST:8786 --nthreads 1` on each, with `pip install ./dsm-python`
and RAYON_NUM_THREADS=1 there); nothing else changes. The rotors travel pickled (as their rotor
file text), the results as small tuples.

Prints the 5th, 50th and 95th percentiles of each critical speed and of the peak response,
and writes a histogram of the first critical speed and of the peak response (SVG).
"""

import argparse
import logging
import os
import pathlib
import time

import numpy as np

import dsm

ROTOR = pathlib.Path(__file__).resolve().parents[2] / "rotors" / "nelson-mcvaugh.toml"
BEARINGS = (10, 14)  # the bearing nodes of the rotor file
DISK = 4
SPEEDS = np.linspace(500.0, 4000.0, 351)  # [rad/s], the response sweep of each variant
BATCH = 20  # variants a Dask task


def factors(count, seed):
    """Per variant: bearing stiffness and damping factors (+-20 %), disk mass and inertia
    factors (+-5 %), each drawn independently, uniform."""
    rng = np.random.default_rng(seed)
    return np.column_stack([
        rng.uniform(0.8, 1.2, count),   # stiffness
        rng.uniform(0.8, 1.2, count),   # damping
        rng.uniform(0.95, 1.05, count),  # disk mass
        rng.uniform(0.95, 1.05, count),  # disk inertias
    ])


def evaluate(rotor, f):
    """One variant: the 4 lowest critical speeds [rad/s] and the peak major semi-axis at the
    disk [m] over SPEEDS."""
    ks, cs, ms, js = f
    v = rotor
    for node in BEARINGS:
        b = rotor.bearing(node)
        v = v.with_bearing(node, **{k: b[k] * (ks if k[0] == "k" else cs) for k in b})
    d = {"mass": 1.401 * ms, "jd": 0.00136 * js, "ip": 0.00203 * js}
    v = v.with_disk(DISK, **d)
    critical = v.critical_speeds(count=4, direction="both").speed
    peak = float(np.max(v.unbalance_response(SPEEDS, nodes=[DISK]).a))
    return tuple(critical) + (peak,)


def evaluate_batch(rotor, batch):
    """Several variants in one task (fewer, larger tasks: less scheduling a variant)."""
    return [evaluate(rotor, f) for f in batch]


def histogram_svg(path, panels):
    """A small SVG of one histogram a panel: (title, values, unit)."""
    w, h, pad = 420, 300, 50
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w * len(panels)}" height="{h}" '
             'font-family="sans-serif" font-size="13">',
             f'<rect width="{w * len(panels)}" height="{h}" fill="white"/>']
    for p, (title, values, unit) in enumerate(panels):
        counts, edges = np.histogram(values, bins=30)
        x0, y0, pw, ph = p * w + pad, h - pad, w - 2.2 * pad, h - 2 * pad
        top = counts.max()
        for c, lo in zip(counts, range(len(counts))):
            bw = pw / len(counts)
            bh = ph * c / top
            parts.append(f'<rect x="{x0 + lo * bw:.1f}" y="{y0 - bh:.1f}" width="{bw - 1:.1f}" '
                         f'height="{bh:.1f}" fill="#4477aa"/>')
        parts.append(f'<line x1="{x0}" y1="{y0}" x2="{x0 + pw}" y2="{y0}" stroke="black"/>')
        parts.append(f'<line x1="{x0}" y1="{y0}" x2="{x0}" y2="{y0 - ph}" stroke="black"/>')
        for frac in (0.0, 0.5, 1.0):
            v = edges[0] + frac * (edges[-1] - edges[0])
            parts.append(f'<text x="{x0 + frac * pw:.1f}" y="{y0 + 18}" text-anchor="middle">{v:.4g}</text>')
        parts.append(f'<text x="{x0 - 8}" y="{y0 - ph + 5:.1f}" text-anchor="end">{top}</text>')
        parts.append(f'<text x="{x0 - 8}" y="{y0 + 5}" text-anchor="end">0</text>')
        ym = y0 - ph / 2
        parts.append(f'<text x="{x0 - 30}" y="{ym:.1f}" text-anchor="middle" '
                     f'transform="rotate(-90 {x0 - 30} {ym:.1f})">variants</text>')
        parts.append(f'<text x="{x0 + pw / 2:.1f}" y="{y0 + 38}" text-anchor="middle">{unit}</text>')
        parts.append(f'<text x="{x0 + pw / 2:.1f}" y="{pad - 20}" text-anchor="middle" '
                     f'font-weight="bold">{title}</text>')
    parts.append("</svg>")
    pathlib.Path(path).write_text("\n".join(parts) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--variants", type=int, default=2000)
    ap.add_argument("--seed", type=int, default=2024)
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster workers (ignored with --scheduler)")
    ap.add_argument("--scheduler", help="address of a running Dask scheduler, e.g. tcp://10.0.0.5:8786")
    ap.add_argument("--svg", default="tolerance_study.svg", help="histogram file (SVG)")
    ap.add_argument("--serial", action="store_true", help="no Dask: a plain loop (for comparison)")
    args = ap.parse_args()

    rotor = dsm.Rotor.from_file(ROTOR)
    f = factors(args.variants, args.seed)
    t0 = time.perf_counter()
    if args.serial:
        rows = [evaluate(rotor, x) for x in f]
    else:
        from dask.distributed import Client, LocalCluster

        if args.scheduler:
            client, cluster = Client(args.scheduler), None
        else:
            os.environ["RAYON_NUM_THREADS"] = "1"  # the workers inherit it
            cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, host="127.0.0.1",
                                   dashboard_address=None, processes=True,
                                   silence_logs=logging.CRITICAL)
            client = Client(cluster)
        try:
            r = client.scatter(rotor, broadcast=True)
            batches = [f[i:i + BATCH] for i in range(0, len(f), BATCH)]
            done = client.gather(client.map(evaluate_batch, [r] * len(batches), batches))
            rows = [row for batch in done for row in batch]
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    elapsed = time.perf_counter() - t0
    data = np.array(rows)
    print(f"{args.variants} variants in {elapsed:.2f} s")
    print(f"{'quantity':<24} {'p5':>12} {'p50':>12} {'p95':>12}")
    names = [f"critical speed {k} [rad/s]" for k in range(1, 5)] + ["peak a at disk [m]"]
    for name, col in zip(names, data.T):
        p5, p50, p95 = np.percentile(col, [5, 50, 95])
        print(f"{name:<24} {p5:>12.6g} {p50:>12.6g} {p95:>12.6g}")
    histogram_svg(args.svg, [
        ("First critical speed", data[:, 0], "rad/s"),
        ("Peak response at the disk", data[:, 4], "major semi-axis a [m]"),
    ])
    print(f"histogram: {args.svg}")


if __name__ == "__main__":
    main()

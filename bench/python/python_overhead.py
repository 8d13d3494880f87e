"""Calling dsm through Python against the Rust library (a benchmark, not a test).

1. A 10,000-point unbalance sweep of Nelson-McVaugh (speeds 10 + 0.3 i rad/s, every node):
   `rotor.unbalance_response(speeds)` (the library's sweep_parallel, the GIL released, x and y
   copied into numpy arrays) against the library alone (`sweep_once ROTOR par`, the
   dsm-runtime example, same speeds), alternated ROUNDS times, medians.
2. The fixed overhead of one call: `unbalance_response([w], nodes=[4])` against the same
   one-point `sweep_parallel` call in Rust (`sweep_call ROTOR 1`, set-up included in both).
3. The Dask study: examples/python/tolerance_study.py with 1 and 2 LocalCluster workers.

    cargo build --release -p dsm-runtime --example sweep_once --example sweep_call
    python bench/python/python_overhead.py [--rounds 7] [--variants 2000]
"""

import argparse
import os
import pathlib
import re
import statistics
import subprocess
import sys
import time

import numpy as np

import dsm

REPO = pathlib.Path(__file__).resolve().parents[2]
ROTOR = REPO / "rotors" / "nelson-mcvaugh.toml"


def example(name, *args):
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
    exe = target / "release" / "examples" / name
    out = subprocess.run([str(exe), str(ROTOR), *map(str, args)], check=True, capture_output=True, text=True)
    return float(re.match(r"([0-9.]+) ", out.stdout).group(1))


def rust_sweep_ms(reps):
    return example("sweep_once", "par", reps)


def python_sweep_ms(rotor, speeds, reps):
    t = time.perf_counter()
    for _ in range(reps):
        rotor.unbalance_response(speeds)
    return (time.perf_counter() - t) * 1e3 / reps


def per_call_us(f, n):
    t = time.perf_counter()
    for _ in range(n):
        f()
    return (time.perf_counter() - t) * 1e6 / n


def study_seconds(workers, variants):
    script = REPO / "examples" / "python" / "tolerance_study.py"
    out = subprocess.run([sys.executable, str(script), "--workers", str(workers), "--variants", str(variants),
                          "--svg", os.devnull], check=True, capture_output=True, text=True)
    return float(re.search(r"variants in ([0-9.]+) s", out.stdout).group(1))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rounds", type=int, default=7)
    ap.add_argument("--reps", type=int, default=10)
    ap.add_argument("--variants", type=int, default=2000)
    args = ap.parse_args()
    rotor = dsm.Rotor.from_file(ROTOR)
    speeds = 10.0 + 0.3 * np.arange(10_000)
    rotor.unbalance_response(speeds)  # warm-up
    rust, py = [], []
    for _ in range(args.rounds):
        rust.append(rust_sweep_ms(args.reps))
        py.append(python_sweep_ms(rotor, speeds, args.reps))
    r, p = statistics.median(rust), statistics.median(py)
    print(f"10000-point sweep: library {r:.2f} ms, Python {p:.2f} ms, overhead {100 * (p / r - 1):+.1f} % "
          f"(medians of {args.rounds} alternated rounds of {args.reps})")
    rust_one, py_one = [], []
    for _ in range(args.rounds):
        rust_one.append(example("sweep_call", 1, 2000))
        py_one.append(per_call_us(lambda: rotor.unbalance_response([1000.0], nodes=[4]), 2000))
    r1, p1 = statistics.median(rust_one), statistics.median(py_one)
    print(f"1-point sweep call: library {r1:.1f} us, Python {p1:.1f} us, fixed overhead {p1 - r1:.1f} us")
    crit = statistics.median(per_call_us(lambda: rotor.critical_speeds(count=1, direction="both"), 200)
                             for _ in range(5))
    print(f"critical_speeds(count=1) through the command line's JSON: {crit:.1f} us a call")
    if args.variants:
        one_w = study_seconds(1, args.variants)
        two_w = study_seconds(2, args.variants)
        print(f"Dask study of {args.variants} variants: 1 worker {one_w:.2f} s, 2 workers {two_w:.2f} s, "
              f"speed-up {one_w / two_w:.2f}x")


if __name__ == "__main__":
    main()

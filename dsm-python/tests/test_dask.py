"""A Dask map of 50 rotor variants on a two-worker LocalCluster (loopback only, started and
stopped here) equals the serial loop exactly."""

import os
import sys

import numpy as np
import pytest

import dsm
from conftest import rotor_file

distributed = pytest.importorskip("dask.distributed")


def variant(rotor, k):
    """Variant k: bearing stiffness and disk mass scaled by seeded factors; the first 4
    critical speeds and the peak response at the disk."""
    rng = np.random.default_rng(1000 + k)
    s, m = rng.uniform(0.8, 1.2), rng.uniform(0.95, 1.05)
    b = rotor.bearing(10)
    v = rotor.with_bearing(10, kxx=b["kxx"] * s, kyy=b["kyy"] * s).with_disk(4, mass=1.401 * m)
    c = v.critical_speeds(count=4, direction="both")
    r = v.unbalance_response(np.linspace(500.0, 3000.0, 101), nodes=[4])
    return c.speed.tolist(), float(np.max(r.a)), c


def test_dask_map_equals_the_serial_loop():
    import cloudpickle

    cloudpickle.register_pickle_by_value(sys.modules[__name__])
    rotor = dsm.Rotor.from_file(rotor_file("nelson-mcvaugh.toml"))
    serial = [variant(rotor, k) for k in range(50)]
    os.environ["RAYON_NUM_THREADS"] = "1"  # inherited by the worker processes
    with distributed.LocalCluster(
        n_workers=2,
        threads_per_worker=1,
        host="127.0.0.1",
        dashboard_address=None,
        processes=True,
    ) as cluster, distributed.Client(cluster) as client:
        assert all(a.startswith("tcp://127.0.0.1:") for a in client.scheduler_info()["workers"])
        assert len(client.scheduler_info()["workers"]) == 2
        r = client.scatter(rotor, broadcast=True)
        futures = client.map(variant, [r] * 50, range(50))
        parallel = client.gather(futures)
    for (cs, peak, c), (ps, ppeak, pc) in zip(serial, parallel):
        assert cs == ps and peak == ppeak and c == pc

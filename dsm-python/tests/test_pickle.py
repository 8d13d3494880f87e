"""Rotors and results pickle through their rotor file / JSON form and come back exactly."""

import pickle

import numpy as np
import pytest

import dsm
from conftest import rotor_file


@pytest.fixture(scope="module")
def nm():
    return dsm.Rotor.from_file(rotor_file("nelson-mcvaugh.toml"))


def roundtrip(x):
    return pickle.loads(pickle.dumps(x))


def test_rotor_round_trips_exactly(nm):
    edited = nm.with_bearing(10, kxx=3.1e7 * 1.0123456789).with_disk(4, mass=1.401 * 0.97, ip=0.00203 * 1.03)
    back = roundtrip(edited)
    assert back == edited and back != nm
    assert back.bearing(10) == edited.bearing(10)
    assert back.critical_speeds(count=4, direction="both").to_json() == edited.critical_speeds(count=4, direction="both").to_json()


def test_every_result_round_trips_exactly(nm):
    fig4 = dsm.Rotor.from_file(rotor_file("raffa-vatta-fig4.toml"))
    results = [
        nm.critical_speeds(count=4, direction="both"),
        nm.whirl_speeds(1000.0, count=3),
        nm.campbell((0.0, 2000.0, 5), count=3),
        fig4.mode_shape(critical="1f", points=4),
        nm.damped(1000.0, count=2),
        nm.stability((0.0, 3000.0, 4), count=2),
        nm.ucs((1e5, 1e9, 5)),
        nm.separation(4, (100.0, 5000.0, 200), (1000.0, 2000.0)),
        nm.level1(analysis=rotor_file("nelson-mcvaugh.analysis.toml")),
        dsm.Rotor.from_file(rotor_file("motor-pump-train.toml")).torsional(count=3),
    ]
    for r in results:
        back = roundtrip(r)
        assert type(back) is type(r) and back == r and back.to_dict() == r.to_dict()
        for k, v in vars(r).items():
            if isinstance(v, np.ndarray):
                assert np.array_equal(v, getattr(back, k), equal_nan=v.dtype.kind in "fc"), (r, k)


def test_response_round_trips_exactly(nm):
    r = nm.unbalance_response(np.linspace(10.0, 4000.0, 333))
    back = roundtrip(r)
    assert back == r
    for k in ("speeds", "x", "y", "a", "b", "angle", "residual"):
        assert np.array_equal(getattr(back, k), getattr(r, k)), k
    assert back.to_json() == r.to_json()

"""The analyses of real machines from Python: static sag, FRFs, axial modes and bearing
coefficients give the command line's documents byte for byte, and their arrays read them."""

import math

import dsm
from conftest import cli, rotor_file


def test_static_deflection_is_the_command_line_document():
    f = rotor_file("nelson-mcvaugh.toml")
    got = dsm.Rotor.from_file(f).static_deflection(stations=4)
    assert got.to_json() == cli("static", f, "--stations", "4", "--json")
    assert len(got.node) == dsm.Rotor.from_file(f).node_count
    # Under gravity in -y the reactions carry the weight: they push up.
    assert sum(r["fy"] for r in got.reactions) > 0.0
    assert got.y.min() < 0.0


def test_frf_is_the_command_line_document_and_complex():
    f = rotor_file("nelson-mcvaugh.toml")
    got = dsm.Rotor.from_file(f).frf(1000.0, "2:x", "2:x", (10.0, 3000.0, 25))
    assert got.to_json() == cli(
        "frf", f, "--spin", "1000", "--input", "2:x", "--output", "2:x",
        "--frequencies", "10:3000:25", "--json",
    )
    assert got.h.dtype == complex and got.h.shape == (25,)
    assert all(math.isclose(abs(h), m, rel_tol=1e-12) for h, m in zip(got.h, got.magnitude))


def test_axial_modes_and_bearing_coefficients():
    train = rotor_file("motor-pump-train.toml")
    axial = dsm.Rotor.from_file(train).axial(count=3)
    assert axial.to_json() == cli("axial", train, "--count", "3", "--json")
    assert (axial.frequency[1:] > axial.frequency[:-1]).all()
    journal = rotor_file("kikuchi-journal.toml")
    b = dsm.Rotor.from_file(journal).bearing_coefficients(1, (100.0, 1000.0, 4))
    assert b.to_json() == cli("bearing", journal, "--node", "1", "--speeds", "100:1000:4", "--json")
    assert b.k.shape == (4, 2, 2)
    assert ((b.eccentricity_ratio > 0) & (b.eccentricity_ratio < 1)).all()

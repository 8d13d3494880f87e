"""From Python, the paper's numbers are the Rust library's to the bit: Table 1's ten forward
critical speeds and Table 2's a/e, b/e as `dsm paper --json` gives them, and a 10,000-point
sweep as `dsm response --json` gives it."""

import math

import numpy as np

import dsm
from conftest import cli, cli_json, rotor_file


def test_table1_forward_critical_speeds_are_the_rust_results(tmp_path):
    rotor = dsm.Rotor.from_file(rotor_file("raffa-vatta-fig4.toml"))
    got = rotor.critical_speeds(count=10, direction="forward")
    paper = cli_json("paper", "--json", "--out", str(tmp_path))["table1"]
    want = [row["dsm"] for row in paper]
    assert len(want) == 10
    assert got.speed.tolist() == want
    assert (got.whirl == "forward").all() and got.index.tolist() == list(range(1, 11))
    # The document is the command line's, byte for byte.
    f = rotor_file("raffa-vatta-fig4.toml")
    assert got.to_json() == cli("critical", f, "--count", "10", "--direction", "forward", "--json")
    # And close to the paper's 40-digit reference (tests/data/reference), which is not the code.
    assert abs(got.speed[0] / 69.829_723_137_777_3 - 1) < 1e-12


# Table 2's lengths of the last element [m] (src/cli/paper.rs: TABLE2), by total length [mm].
TABLE2_LAST = {358.1: 0.0127, 355.6: 0.0102, 355.0: 0.0096}


def test_table2_semi_axes_are_the_rust_results(tmp_path):
    base = dsm.Rotor.from_file(rotor_file("nelson-mcvaugh-rayleigh.toml"))
    last = base.node_count - 2
    e = 1.0e-4
    rows = cli_json("paper", "--json", "--out", str(tmp_path))["table2"]
    assert len(rows) == 6
    for row in rows:
        rotor = base.with_element(last, TABLE2_LAST[row["length"]])
        w = row["rpm"] * math.pi / 30.0
        r = rotor.unbalance_response([w], nodes=[4])
        assert r.a[0, 0] / e == row["a_e"], row
        assert r.b[0, 0] / e == row["b_e"], row


def test_a_10000_point_sweep_is_the_library_sweep():
    f = rotor_file("nelson-mcvaugh.toml")
    rotor = dsm.Rotor.from_file(f)
    speeds = dsm.grid(10.0, 4000.0, 10_000)
    got = rotor.unbalance_response(speeds, nodes=[4, 10])
    text = cli("response", f, "--speeds", "10:4000:10000", "--node", "4", "--node", "10", "--json")
    # The same speeds, the same document, the same arrays.
    assert got.to_json() == text
    want = dsm.UnbalanceResponse.from_json(text)
    assert np.array_equal(got.speeds, speeds)
    for key in ("speeds", "x", "y", "a", "b", "angle", "residual"):
        assert np.array_equal(getattr(got, key), getattr(want, key)), key
    assert np.array_equal(got.whirl, want.whirl)
    assert got.x.shape == (10_000, 2) and got.x.dtype == complex
    assert got == want


def test_grid_is_the_command_line_grid():
    rotor = dsm.Rotor.from_file(rotor_file("raffa-vatta-fig4.toml"))
    c = rotor.campbell((0.0, 1234.5, 37), count=2)
    assert c.spins.tolist() == dsm.grid(0.0, 1234.5, 37).tolist()
    assert c.speeds.shape == (len(c.curve["index"]), 37)

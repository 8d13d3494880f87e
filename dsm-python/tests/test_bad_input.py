"""The repository's bad-input corpus (the rotor-file cases of tests/cli_bad_input.rs, edits
of the Fig. 4 rotor file) through the binding: every case raises the typed exception with the
command line's one-line message, never a crash or a panic."""

import pathlib
import re

import pytest

import dsm
from conftest import REPO, rotor_file

STR = r'"((?:[^"\\]|\\.)*)"'
CASE = re.compile(r"\(\s*" + STR + r",\s*" + STR + r",\s*" + STR + r",\s*&\[(.*?)\],?\s*\)", re.S)


def unescape(s):
    return re.sub(r'\\(.)', lambda m: {"n": "\n", "t": "\t"}.get(m.group(1), m.group(1)), s)


def corpus():
    src = (REPO / "tests" / "cli_bad_input.rs").read_text()
    cases = []
    for name, old, new, needles in CASE.findall(src):
        cases.append((name, unescape(old), unescape(new), [unescape(n) for n in re.findall(STR, needles)]))
    return cases


CASES = corpus()
FIG4 = pathlib.Path(rotor_file("raffa-vatta-fig4.toml")).read_text()


def test_the_corpus_is_there():
    assert len(CASES) >= 14, [c[0] for c in CASES]


@pytest.mark.parametrize("name,old,new,needles", CASES, ids=[c[0] for c in CASES])
def test_bad_rotor_file_raises_rotor_file_error(name, old, new, needles, tmp_path):
    assert old in FIG4, name
    text = FIG4.replace(old, new, 1)
    path = tmp_path / f"{name}.toml"
    path.write_text(text)
    for read in (lambda: dsm.Rotor.from_file(path), lambda: dsm.Rotor.from_toml(text, str(path))):
        with pytest.raises(dsm.RotorFileError) as e:
            read()
        message = str(e.value)
        assert isinstance(e.value, ValueError)
        assert "\n" not in message and str(path) in message
        for n in needles:
            assert n in message, (name, n, message)


def test_bad_arguments_and_solver_failures_are_typed():
    rotor = dsm.Rotor.from_file(rotor_file("raffa-vatta-fig4.toml"))
    for call in (
        lambda: rotor.critical_speeds(max=-5.0),
        lambda: rotor.critical_speeds(count=0),
        lambda: rotor.whirl_speeds(float("nan"), count=3),
        lambda: rotor.campbell((100.0, 0.0, 5)),
        lambda: rotor.unbalance_response([100.0], nodes=[7]),
        lambda: rotor.with_bearing(1, kzz=1.0),
        lambda: rotor.with_disk(0, mass=1.0),
        lambda: rotor.with_element(5, 0.1),
        lambda: rotor.mode_shape(critical="9z"),
    ):
        with pytest.raises(dsm.InputError) as e:
            call()
        assert "\n" not in str(e.value) and str(e.value)
    with pytest.raises(OSError):
        dsm.Rotor.from_file(REPO / "no-such-rotor.toml") if False else open(REPO / "no-such-rotor.toml")
    with pytest.raises(dsm.RotorFileError, match="no-such-rotor.toml"):
        dsm.Rotor.from_file(REPO / "no-such-rotor.toml")


def test_build_in_code_is_checked_like_a_file():
    steel = dsm.Material(E=2.06e11, rho=7800.0, nu=0.3)
    parts = dict(
        elements=[dsm.Element(0.6, 0.02, steel), dsm.Element(0.3, 0.02, steel)],
        supports=[dsm.Support(0), dsm.Support(1)],
        disks=[dsm.Disk(2, mass=15.4017, jd=0.24065, ip=0.48130)],
        unbalances=[dsm.Unbalance(2, me=1.0e-4)],
    )
    built = dsm.Rotor.build("raffa-vatta-fig4", beam="timoshenko", **parts)
    fig4 = dsm.Rotor.from_file(rotor_file("raffa-vatta-fig4.toml"))
    assert built.critical_speeds(count=10).to_json() == fig4.critical_speeds(count=10).to_json()
    with pytest.raises(dsm.RotorFileError, match="shaft"):
        dsm.Rotor.build("bad", elements=[dsm.Element(-0.6, 0.02, steel)], supports=[dsm.Support(0)])


def test_from_ross_says_what_it_needs():
    try:
        import ross  # noqa: F401
    except ImportError:
        with pytest.raises(ImportError, match="ross-rotordynamics"):
            dsm.Rotor.from_ross(object())
    else:
        pytest.skip("ROSS is installed")
    text = (REPO / "tests" / "data" / "ross" / "rotor_example.toml").read_text()
    rotor = dsm.Rotor.from_ross_toml(text, "rotor_example.toml")
    assert rotor.node_count > 2
    with pytest.raises(dsm.RossImportError):
        dsm.Rotor.from_ross_toml("[ShaftElement_0]\nL = 'x'\n", "bad.toml")

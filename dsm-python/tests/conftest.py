"""Shared fixtures: the repository's rotor files and the `dsm` binary (the Rust results the
binding is compared with, bit for bit)."""

import json
import os
import pathlib
import shutil
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


def rotor_file(name):
    return str(REPO / "rotors" / name)


def dsm_binary():
    """The command line: $DSM_BIN, else target/release/dsm of the repository (or of
    $CARGO_TARGET_DIR), else `dsm` on PATH."""
    candidates = [os.environ.get("DSM_BIN")]
    if os.environ.get("CARGO_TARGET_DIR"):
        candidates.append(os.path.join(os.environ["CARGO_TARGET_DIR"], "release", "dsm"))
    candidates += [str(REPO / "target" / "release" / "dsm"), shutil.which("dsm")]
    for c in candidates:
        if c and os.path.isfile(c) and os.access(c, os.X_OK):
            return c
    pytest.fail("the dsm binary is needed (cargo build --release, or set DSM_BIN)")


def cli(*args):
    """Runs the dsm binary; returns its stdout (text)."""
    out = subprocess.run([dsm_binary(), *args], check=True, capture_output=True, text=True)
    return out.stdout


def cli_json(*args):
    return json.loads(cli(*args))

"""The exceptions of ``dsm``: one class a kind of failure, the command line's one-line message."""

import contextlib

from . import _dsm


class DsmError(Exception):
    """Every failure ``dsm`` reports. ``str(e)`` is the command line's one-line message."""


class InputError(DsmError, ValueError):
    """Bad input: an argument out of range, a rotor an analysis cannot take (the command
    line's exit code 2)."""


class RotorFileError(InputError):
    """A rotor file (or TOML text, or rotor built in code) that does not read: the message
    names the file, line, key and value."""


class RossImportError(RotorFileError):
    """A ROSS rotor that dsm cannot represent exactly: the message names the ROSS table, key
    and value."""


class SolverError(DsmError, RuntimeError):
    """A numerical failure on valid input (the command line's exit code 1)."""


class InternalError(DsmError, RuntimeError):
    """A bug in dsm (a Rust panic, caught before it reaches Python). Please report it."""


_KINDS = {
    "rotor-file": RotorFileError,
    "ross": RossImportError,
    "input": InputError,
    "solver": SolverError,
    "io": OSError,
    "internal": InternalError,
}


@contextlib.contextmanager
def translated():
    """Turns the compiled module's internal failure into the public exception of its kind."""
    try:
        yield
    except _dsm._Failure as e:
        kind, message = e.args
        raise _KINDS.get(kind, DsmError)(message) from None

"""Shared fixtures of the Python tests (run by CTest: tests/python/CMakeLists.txt sets
SKINSIM_SOURCE_DIR, SKINSIM_EXE and PYTHONPATH=build/python)."""

import os
import subprocess

import pytest

ROOT = os.environ.get("SKINSIM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
RECTANGLE = os.path.join(ROOT, "scenarios", "paper", "rectangle.yaml")


@pytest.fixture
def root():
    return ROOT


@pytest.fixture
def rectangle():
    return RECTANGLE


@pytest.fixture
def skinsim_exe():
    exe = os.environ.get("SKINSIM_EXE")
    if not exe:
        pytest.skip("SKINSIM_EXE is not set (run through ctest)")
    return exe


def cli_trace_hash(exe, folder):
    """`skinsim trace hash FOLDER`'s trace_sha256 line."""
    _, out, _ = cli(exe, "trace", "hash", str(folder))
    (line,) = [l for l in out.splitlines() if l.startswith("trace_sha256 ")]
    return line.split()[1]


def cli(exe, *args, check=True):
    """Runs the skinsim command; returns (exit code, stdout, stderr)."""
    p = subprocess.run([exe, *args], capture_output=True, text=True)
    if check and p.returncode not in (0, 1):
        raise AssertionError(f"skinsim {' '.join(args)}: exit {p.returncode}\n{p.stderr}")
    return p.returncode, p.stdout, p.stderr

"""Shared fixtures of the module's tests: the repository root and the program, which the tests
run with an argument list (never a shell) to compare the module's results with its outputs."""
import os
import subprocess

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def run_cli(*args, cwd=ROOT):
    """(exit code, stdout, stderr) of `skateproof ARGS...`."""
    exe = os.environ["SKATEPROOF_EXE"]
    p = subprocess.run([exe, *args], capture_output=True, text=True, cwd=cwd, timeout=600)
    return p.returncode, p.stdout, p.stderr


def without_seconds(x):
    """x without its wall-time keys ("seconds"), the one thing two runs may differ in."""
    if isinstance(x, dict):
        return {k: without_seconds(v) for k, v in x.items() if k != "seconds"}
    if isinstance(x, list):
        return [without_seconds(v) for v in x]
    return x


@pytest.fixture(autouse=True)
def _at_root(monkeypatch):
    monkeypatch.chdir(ROOT)

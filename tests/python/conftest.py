"""Fixtures of the Python module's tests (run by ctest: tests/CMakeLists.txt, label python).

The module comes from the build tree (PYTHONPATH=<build>/python) and the command line from
APIBRM_BIN, so every test can compare a Python call with the CLI on the same input.
"""
import csv
import json
import os
import subprocess

import pytest


def g12(x):
    """A number as the CLI prints it (fmt: %.12g), '' for NaN as csv_number does."""
    return "" if x != x else "%.12g" % x


@pytest.fixture(scope="session")
def apibrm():
    import apibrm as module
    return module


@pytest.fixture(scope="session")
def cli_bin():
    path = os.environ.get("APIBRM_BIN")
    if not path:
        pytest.skip("APIBRM_BIN is not set (ctest sets it)")
    return path


@pytest.fixture
def cli(cli_bin, tmp_path):
    """cli(*args, ok=True) runs the apibrm binary in tmp_path; returns the CompletedProcess."""
    def run(*args, ok=True):
        p = subprocess.run([cli_bin, *map(str, args)], cwd=tmp_path, capture_output=True, text=True)
        if ok and p.returncode != 0:
            raise AssertionError(f"apibrm {' '.join(map(str, args))} exited {p.returncode}: {p.stderr}")
        return p
    return run


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def read_json(path):
    with open(path) as f:
        return json.load(f)

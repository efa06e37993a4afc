"""Shared fixtures of the Python package's tests: the CLI (the oracle), the source data, helpers."""
import json
import os
import subprocess

import numpy as np
import pytest

DATA = os.environ.get("PMLOCI_TEST_DATA", os.path.join(os.path.dirname(__file__), "..", "..", "data"))
CLI = os.environ.get("PMLOCI_CLI")


def data(relative):
    return os.path.join(DATA, relative)


PROTOTYPE = data("mechanisms/prototype_table_3_1.json")
FIGURE = data("mechanisms/figure_b207_r300.json")


def run_cli_text(*args):
    """Runs the pmloci CLI; returns its standard output (asserts exit code 0)."""
    if not CLI:
        pytest.skip("PMLOCI_CLI is not set (run through ctest)")
    r = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, f"pmloci {' '.join(map(str, args))}: {r.returncode}\n{r.stderr}"
    return r.stdout


def run_cli(*args):
    """Runs the pmloci CLI and returns its parsed JSON standard output."""
    return json.loads(run_cli_text(*args))


def pose_text(row):
    return ",".join(repr(float(v)) for v in row)


@pytest.fixture(scope="session")
def poses_mm_deg():
    """Poses of the prototype around its workspace centre [mm, deg], a few unreachable."""
    rng = np.random.default_rng(14)
    n = 40
    p = np.column_stack([rng.uniform(-120, 120, n), rng.uniform(-120, 120, n), rng.uniform(150, 450, n),
                         rng.uniform(-30, 30, n), rng.uniform(-30, 30, n), rng.uniform(-30, 30, n)])
    p[0] = [0, 0, 300, 15, 0, 0]
    p[1] = [0, 0, 2000, 0, 0, 0]  # too long for every leg
    return p

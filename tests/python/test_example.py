"""python/examples/dexterity_map.py: runs in a fresh interpreter, writes its figure, and its map
equals `pmloci dexterity` node by node (oracle: the CLI's dexterity.csv, same grid)."""
import csv
import os
import subprocess
import sys

import numpy as np
import pytest

from conftest import data, run_cli_text

EXAMPLE = os.path.join(os.environ.get("PMLOCI_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", "..")),
                       "python", "examples", "dexterity_map.py")


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))[1:]
    return np.array([[float(r[0]), float(r[1]), float(r[2]) if r[2] else np.nan] for r in rows])


def test_example_reproduces_the_cli_map(tmp_path):
    pytest.importorskip("matplotlib")
    out, ours = tmp_path / "fig.png", tmp_path / "ours.csv"
    r = subprocess.run([sys.executable, EXAMPLE, "--out", str(out), "--csv", str(ours)],
                       capture_output=True, text=True, timeout=300, env=os.environ.copy())
    assert r.returncode == 0, r.stderr
    assert "mean dexterity" in r.stdout
    assert out.stat().st_size > 10000 and out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    run_cli_text("dexterity", data("mechanisms/optimum_1_constant_orientation_table_3_2.json"), "--out",
                 tmp_path / "cli")
    a, b = read_csv(ours), read_csv(tmp_path / "cli" / "dexterity.csv")
    assert a.shape == b.shape == (101 * 101, 3)
    np.testing.assert_allclose(a[:, :2], b[:, :2], rtol=0, atol=1e-9)
    assert (np.isnan(a[:, 2]) == np.isnan(b[:, 2])).all()
    np.testing.assert_allclose(a[:, 2], b[:, 2], rtol=1e-9, atol=1e-12)

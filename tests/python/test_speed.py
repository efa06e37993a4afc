"""Vectorised IK + Jacobians over 1e5 poses against the C++ loop of the same calls
(tests/bench BM_IkAndJacobians: solve_ik + jacobians per pose). Measured and printed, one run;
the only assertion is a very generous bound (no flaky timing test)."""
import json
import os
import subprocess
import time

import numpy as np
import pytest

import pmloci
from conftest import PROTOTYPE


def test_vectorised_ik_jacobians_speed(capsys):
    m = pmloci.load_mechanism(PROTOTYPE)
    rng = np.random.default_rng(5)
    n = 100_000
    poses = np.column_stack([rng.uniform(-80, 80, n), rng.uniform(-80, 80, n), rng.uniform(250, 350, n),
                             rng.uniform(-15, 15, (n, 3))])
    best = float("inf")
    for _ in range(3):
        t = time.perf_counter()
        r = pmloci.jacobians(m, poses)
        best = min(best, time.perf_counter() - t)
    assert r["reachable"].mean() > 0.9
    py_ns = best / n * 1e9
    bench = os.environ.get("PMLOCI_BENCH")
    if not bench or not os.path.exists(bench):
        with capsys.disabled():
            print(f"\npmloci.jacobians: {py_ns:.0f} ns/pose over {n} poses (C++ benchmark not built)")
        return
    out = subprocess.run([bench, "--benchmark_filter=^BM_IkAndJacobians$", "--benchmark_format=json",
                          "--benchmark_min_time=0.5"], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    b = json.loads(out.stdout)["benchmarks"][0]
    cpp_ns = b["real_time"] * {"ns": 1, "us": 1e3, "ms": 1e6}[b["time_unit"]]
    ratio = cpp_ns / py_ns
    with capsys.disabled():
        print(f"\npmloci.jacobians: {py_ns:.0f} ns/pose over {n} poses; C++ loop (BM_IkAndJacobians) "
              f"{cpp_ns:.0f} ns/pose; Python/C++ speed ratio {ratio:.2f}")
    assert ratio > 0.1  # generous: a Python loop per pose would be far below this

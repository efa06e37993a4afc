"""`pmloci derive`'s SymPy file parses in SymPy as written and equals the derived tables.

Usage: /usr/bin/python3 check_sympy_output.py PMLOCI MECHANISM.json WORKDIR

Oracle: the exact coefficient tables of DIR/<stem>.loci.json (rationals). The SymPy file writes
each case as its content factors times the primitive part; its product is compared with the
table exactly (SymPy Rationals) at rational points of the three unit circles (half-angle
tangents t: c = (1 - t^2) / (1 + t^2), s = 2 t / (1 + t^2)) and rational x, y, z.
"""
import json
import os
import random
import subprocess
import sys
from fractions import Fraction

import sympy

pmloci, mechanism, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)
run = subprocess.run([pmloci, "derive", mechanism, "--out", work, "--force"], check=True,
                     capture_output=True, text=True)
# The summary: one line per case with its factors and the irreducibility of the primitive part.
for case in (1, 2):
    assert "case %d: det_basis = " % case in run.stdout, run.stdout
assert "proven irreducible" in run.stdout, run.stdout
stem = os.path.splitext(os.path.basename(mechanism))[0]
namespace = {}
with open(os.path.join(work, stem + "_type2.py")) as f:
    exec(f.read(), namespace)  # parses as written
with open(os.path.join(work, stem + ".loci.json")) as f:
    tables = json.load(f)

names = ["x", "y", "z", "cphi", "sphi", "ctheta", "stheta", "cpsi", "spsi"]
symbols = [namespace[n] for n in names]
rng = random.Random(7)
for case in (1, 2):
    det = namespace["det_case%d" % case]
    assert isinstance(det, sympy.Expr), det
    terms = tables["case%d" % case]["terms"]
    for _ in range(4):
        point = [Fraction(rng.randint(-9, 9), rng.randint(1, 9)) for _ in range(3)]
        for _ in range(3):
            t = Fraction(rng.randint(-9, 9), rng.randint(1, 9))
            point += [(1 - t * t) / (1 + t * t), 2 * t / (1 + t * t)]
        table_value = Fraction(0)
        for term in terms:
            v = Fraction(term["rational"])
            for e, p in zip(term["exponents"], point):
                v *= p ** e
            table_value += v
        value = det.subs({s: sympy.Rational(p.numerator, p.denominator)
                          for s, p in zip(symbols, point)})
        assert sympy.Rational(table_value.numerator, table_value.denominator) == value, \
            (case, point, table_value, value)
print("sympy output equals the tables of", stem)

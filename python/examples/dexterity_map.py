#!/usr/bin/env python3
"""Fig. 3.9 of the thesis as in the report: the dexterity index of the first optimum of Table 3.2
on an (x, y) grid at z = 200 mm, orientation (phi, theta, psi) = (15, 0, 0) deg, +-300 mm, 101 x 101
nodes -- the same map as `pmloci dexterity data/mechanisms/optimum_1_constant_orientation_table_3_2.json`
(data/figures/dexterity_optimum_1.png). One vectorised call computes the 10201 nodes.

Usage: dexterity_map.py [--out FIG.png] [--csv FILE.csv]
(from the build tree: PYTHONPATH=<build>/python /usr/bin/python3 python/examples/dexterity_map.py)
"""
import argparse

import numpy as np

import pmloci


def dexterity_grid(mechanism, z=200.0, orientation=(15.0, 0.0, 0.0), half_width=300.0, n=101):
    """Dexterity (section 3.5) at the n x n nodes of [-w, w]^2 at height z, in the file's units (mm, deg)."""
    x = np.linspace(-half_width, half_width, n)
    y = np.linspace(-half_width, half_width, n)
    X, Y = np.meshgrid(x, y, indexing="ij")
    poses = np.column_stack([X.ravel(), Y.ravel(), np.full(X.size, z), np.tile(orientation, (X.size, 1))])
    return x, y, pmloci.dexterity(mechanism, poses).reshape(n, n)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="dexterity_optimum_1.png", help="figure file (PNG)")
    parser.add_argument("--csv", help="also write x[mm],y[mm],dexterity")
    args = parser.parse_args()

    m = pmloci.load_mechanism(pmloci.data_path("mechanisms/optimum_1_constant_orientation_table_3_2.json"))
    x, y, d = dexterity_grid(m)
    reachable = ~np.isnan(d)
    print(f"{m.name}: {reachable.sum()} reachable nodes of {d.size}, mean dexterity "
          f"{np.nanmean(d):.4f} [1] (z = 200 mm, (15, 0, 0) deg)")
    if args.csv:
        with open(args.csv, "w") as f:
            f.write("x[mm],y[mm],dexterity\n")
            for i in range(len(x)):
                for j in range(len(y)):
                    f.write(f"{x[i]!r},{y[j]!r},{'' if np.isnan(d[i, j]) else repr(float(d[i, j]))}\n")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 5.6))
    mesh = ax.pcolormesh(x, y, d.T, shading="nearest", cmap="viridis", vmin=0)
    fig.colorbar(mesh, ax=ax, label="dexterity σ_min/σ_max [1]")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_aspect("equal")
    ax.set_title(f"{m.name}\nz = 200 mm, (φ, θ, ψ) = (15°, 0°, 0°)", fontsize=9)
    fig.tight_layout()
    fig.savefig(args.out, dpi=100, metadata={"Software": None})
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()

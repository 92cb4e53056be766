"""A sweep's Parquet table, read and plotted: rms e against the switching gain k_f, one line
per slope c, from the bundled gain-grid sweep.

    smc-cosim sweep gain-grid
    python examples/sweep_table.py [results/sweeps/gain-grid/runs.parquet] [OUT.png]
"""

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pyarrow.parquet as pq  # noqa: E402

table = Path(sys.argv[1] if len(sys.argv) > 1 else "results/sweeps/gain-grid/runs.parquet")
out = Path(sys.argv[2] if len(sys.argv) > 2 else table.with_name("rms_e_by_k_f.png"))
rows = [row for row in pq.read_table(table).to_pylist() if row["status"] == "ok"]
figure, axes = plt.subplots(figsize=(7, 4.5), layout="constrained")
for c in sorted({row["controller.c"] for row in rows}):
    mine = sorted((row["controller.k_f"], row["e_rms"]) for row in rows if row["controller.c"] == c)
    axes.loglog(*zip(*mine, strict=True), marker="o", markersize=3, label=f"c = {c:g}")
axes.set_xlabel("k_f (N.m)")
axes.set_ylabel("rms e after 2 s (rad)")
axes.legend(fontsize=7, ncol=3)
axes.grid(True, which="both", alpha=0.3)
figure.savefig(out, dpi=110)
best = min(rows, key=lambda row: row["e_rms"])
print(f"{len(rows)} runs; the smallest rms e, {best['e_rms']:.3g} rad, at c = {best['controller.c']:g}, "
      f"k_f = {best['controller.k_f']:g}; {out}")

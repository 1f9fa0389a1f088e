#!/usr/bin/python3
"""Velocity sweep of the seed's first sample calculation (rod into 6061-T651; Figure 3.2):
runs options/problems/forrestal_rod.opts at each impact velocity with friction mu and at a few
velocities with mu = 0, collects the depth of penetration that sabot prints, and writes a CSV table
and a PNG beside Forrestal's cavity-expansion curves (tests/reference/). Run from anywhere:
    /usr/bin/python3 scripts/forrestal_sweep.py [--coarse] [--np 2] [--out run/forrestal]
--coarse uses the 0.73 mm variant (-da_grid_x 38 -da_grid_y 400, about a minute a run on one core); the default is the seed's 0.4 mm cells."""
import argparse
import concurrent.futures as cf
import csv
import os
import re
import subprocess
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


def run(v, mu, coarse, extra):
    args = [os.path.join(ROOT, "build", "sabot"), "-options_file", "options/problems/forrestal_rod.opts",
            "-rod_velocity", f"0,{-v},0", "-sabot_slide_friction", str(mu)] + extra
    if coarse:
        args += ["-da_grid_x", "38", "-da_grid_y", "400"]
    t0 = time.time()
    p = subprocess.run(args, cwd=ROOT, env=ENV, capture_output=True, text=True)
    m = re.search(r"depth of penetration ([-0-9.eE+]+) m .* velocity ([-0-9.eE+]+) m/s, mass ([-0-9.eE+]+) kg, length ([-0-9.eE+]+) m", p.stdout)
    if p.returncode != 0 or not m:
        return dict(velocity=v, mu=mu, depth_mm=float("nan"), seconds=time.time() - t0, status="failed")
    return dict(velocity=v, mu=mu, depth_mm=1e3 * float(m.group(1)), residual_velocity=float(m.group(2)),
                mass_kg=float(m.group(3)), length_mm=1e3 * float(m.group(4)), seconds=round(time.time() - t0, 1), status="ok")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--coarse", action="store_true")
    ap.add_argument("--np", type=int, default=2, help="runs at a time (one rank each)")
    ap.add_argument("--mu", type=float, default=0.06)
    ap.add_argument("--velocities", default="400,600,800,959,1000,1200,1300")
    ap.add_argument("--frictionless", default="600,959,1200", help="velocities also run with mu = 0")
    ap.add_argument("--out", default="run/forrestal")
    ap.add_argument("--plot-only", action="store_true", help="re-plot the table OUT.csv of an earlier sweep")
    ap.add_argument("extra", nargs="*", help="further sabot options")
    a = ap.parse_args()
    jobs = [(float(v), a.mu) for v in a.velocities.split(",")] + [(float(v), 0.0) for v in a.frictionless.split(",") if v]
    os.makedirs(os.path.dirname(os.path.join(ROOT, a.out)) or ".", exist_ok=True)
    out = os.path.join(ROOT, a.out)
    if a.plot_only:  # re-plot an existing table
        with open(out + ".csv") as f:
            rows = [dict(r, velocity=float(r["velocity"]), mu=float(r["mu"]), depth_mm=float(r["depth_mm"])) for r in csv.DictReader(f)]
    else:
        with cf.ThreadPoolExecutor(a.np) as ex:
            rows = list(ex.map(lambda j: run(j[0], j[1], a.coarse, a.extra), jobs))
        with open(out + ".csv", "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=["velocity", "mu", "depth_mm", "residual_velocity", "mass_kg", "length_mm", "seconds", "status"])
            w.writeheader()
            for r in rows:
                w.writerow(r)
                print(r)
    import numpy as np
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    with open(os.path.join(ROOT, "tests/reference/forrestal_1991_cavity_expansion.csv")) as f:
        lines = [ln.strip().split(",") for ln in f if ln.strip() and not ln.startswith("#")]
    ref = np.array([[float(v) for v in ln] for ln in lines[1:]])
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.plot(ref[:, 0], ref[:, 1], "k-", label="cavity expansion, A=4.50, B=1.13")
    ax.plot(ref[:, 0], ref[:, 2], "k--", label="cavity expansion, A=4.56, B=1.5")
    for mu, mk in ((a.mu, "o"), (0.0, "s")):
        sel = [r for r in rows if r["mu"] == mu and r["status"] == "ok"]
        if sel:
            ax.plot([r["velocity"] for r in sel], [r["depth_mm"] for r in sel], mk, label=f"sabot, mu = {mu:g}" + (" (coarse)" if a.coarse else ""))
    ax.set_xlabel("impact velocity (m/s)")
    ax.set_ylabel("depth of penetration (mm)")
    ax.set_title("Steel rod into 6061-T651 aluminum (seed Fig. 3.2)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out + ".png", dpi=120)
    print("wrote", out + ".csv", out + ".png")


if __name__ == "__main__":
    main()

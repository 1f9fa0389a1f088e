#!/usr/bin/python3
"""scripts/sabot_pictures.py turns a run into paper-style PNGs (issue 6). Two tiny runs:

* r-z: the seed's rod into aluminium (options/problems/forrestal_rod.opts) on 16 x 80 cells to
  10 us, written as a time series (3 dumps) and a final state, with the history CSV;
* 3D: a 13 mm-class steel-density sphere (seed_sphere_steel_density.opts, r = 4 mm) at 45 degrees
  and 2 km/s into an aluminium slab (seed_plate_aluminum.opts), 16 x 14 x 7 cells to 2 us, with a
  symmetry plane at z = 0.

The script runs on each; the PNGs are read back with matplotlib and judged by their pixels:
1. every PNG it prints exists, and each map has more than 8 distinct colours (a blank or one-colour
   picture fails; the maps blend material colours by volume fraction, so mixed cells add colours);
2. the penetrator's own colour (pure steel cells are drawn in exactly PENETRATOR_COLOUR) appears in
   the initial and final maps, and the target's colour too;
3. the r-z picture shows the whole cross-section: the rod's pixels (red-dominated) span a box
   whose height / width is about L / D = 71.12 / 7.11 = 10 (a picture of r >= 0 only gives about
   20); accepted 6 .. 14 (the coarse cells, 1.1 mm radially, round the width by up to a cell a side);
4. with a final-state file and no --track, one map (final) is drawn and the penetrator comes
   from the run's -sabot_track (the file's 'track' attribute): steel, drawn in its colour;
5. the 3D run gives the three cuts and the oblique view, each with the penetrator colour;
6. a missing file or an unknown --track material fails with exit status 2 and a message naming
   the problem (the file name; the materials there are).
"""
import os
import subprocess
import sys
import time

import numpy as np
from scipy import ndimage

import sabot_run as sr

T0 = time.time()
C = sr.Checks()
SCRIPT = os.path.join(sr.ROOT, "scripts", "sabot_pictures.py")
sys.path.insert(0, os.path.join(sr.ROOT, "scripts"))
import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.colors as mcolors  # noqa: E402
import matplotlib.image as mimage  # noqa: E402
import sabot_pictures as sp  # noqa: E402

PEN = np.array(mcolors.to_rgb(sp.PENETRATOR_COLOUR))
TARGET = np.array(mcolors.to_rgb(sp.OTHER_COLOURS[0]))
OUT = sr.tmpfile("pictures")


def pictures(args):
    p = subprocess.run([sys.executable, SCRIPT] + args + ["--dpi", "80"], capture_output=True,
                       text=True)
    return p, [ln.strip() for ln in p.stdout.splitlines() if ln.strip().endswith(".png")]


def rgb(path):
    a = mimage.imread(path)
    return a[..., :3] if a.ndim == 3 else np.repeat(a[..., None], 3, axis=2)


def ncolours(img):
    q = np.round(img * 255).astype(np.int32).reshape(-1, 3)
    return len(np.unique(q[:, 0] * 65536 + q[:, 1] * 256 + q[:, 2]))


def count_colour(img, c, tol=2.5 / 255):
    return int(np.all(np.abs(img - c) <= tol, axis=-1).sum())


def judge_map(path, what, min_pen=20):
    ok = os.path.exists(path)
    C.check(ok, f"{what}: {os.path.basename(path)} written")
    if not ok:
        return None
    img = rgb(path)
    n, npen, ntar = ncolours(img), count_colour(img, PEN), count_colour(img, TARGET)
    C.check(n > 8, f"{what}: {n} distinct colours > 8")
    C.check(npen >= min_pen, f"{what}: {npen} pixels of the penetrator colour >= {min_pen}")
    C.check(ntar >= min_pen, f"{what}: {ntar} pixels of the target colour >= {min_pen}")
    return img


# ---- r-z rod: time series + final state + history -------------------------------------------
series = sr.tmpfile("rod.h5")
rod = sr.opts_file("options/problems/forrestal_rod.opts") + [
    "-da_grid_x", "16", "-da_grid_y", "80", "-sabot_max_time", "1e-5",
    "-sabot_view", "hdf5:" + series, "-sabot_view_interval", "5e-6"]
d, _ = sr.run(rod, name="rod", history=True)
p, files = pictures([series, "--history", d.history, "--out", OUT])
C.check(p.returncode == 0, f"r-z: the script ran (rc {p.returncode}) {p.stderr.strip()[-300:]}")
names = sorted(os.path.basename(f) for f in files)
C.check(names == ["rod_final.png", "rod_history.png", "rod_initial.png"],
        f"r-z: initial, final and history pictures listed ({names})")
for f in files:
    if f.endswith("_history.png"):
        C.check(os.path.exists(f) and ncolours(rgb(f)) > 8, "r-z: history picture has > 8 colours")
        continue
    img = judge_map(f, "r-z " + os.path.basename(f))
    if img is not None and f.endswith("_initial.png"):
        red = (img[..., 0] > img[..., 1] + 0.25) & (img[..., 0] > img[..., 2] + 0.25)
        lab, n = ndimage.label(red)  # the largest red blob is the rod (not the legend's patch)
        if n:
            sizes = ndimage.sum(red, lab, index=np.arange(1, n + 1))
            rows, cols = np.nonzero(lab == 1 + int(np.argmax(sizes)))
            hw = (np.ptp(rows) + 1) / (np.ptp(cols) + 1)
            C.check(6 <= hw <= 14, f"r-z initial: rod pixel box height/width {hw:.2f} in 6..14 "
                                   f"(L/D = 10: mirrored to the whole cross-section)")
        else:
            C.check(False, "r-z initial: rod pixels found")

final = d.path  # the final-state file sabot_run wrote, no --track
p, files = pictures([final, "--out", OUT])
maps = [f for f in files if not f.endswith("_history.png")]
C.check(p.returncode == 0 and len(maps) == 1 and maps[0].endswith("_final.png"),
        f"final-state file: one map, the final one ({files}; rc {p.returncode})")
if maps:
    judge_map(maps[0], "final-state file, penetrator from the file's track attribute")

# ---- 3D sphere into a slab ------------------------------------------------------------------
s3 = sr.tmpfile("sphere3d.h5")
sphere = [
    "-sabot_dim", "3", "-sabot_geometry", "planar",
    "-da_grid_x", "16", "-da_grid_y", "14", "-da_grid_z", "7",
    "-sabot_xmin", "-0.012", "-sabot_xmax", "0.012", "-sabot_ymin", "-0.010", "-sabot_ymax", "0.011",
    "-sabot_zmin", "0", "-sabot_zmax", "0.0105", "-sabot_bc_zlo", "reflect",
    "-sabot_max_time", "2e-6", "-sabot_materials", "sphere,plate",
    "-prefix_push", "sphere_", "-options_file",
    os.path.join(sr.ROOT, "options/materials/seed_sphere_steel_density.opts"), "-prefix_pop",
    "-prefix_push", "plate_", "-options_file",
    os.path.join(sr.ROOT, "options/materials/seed_plate_aluminum.opts"), "-prefix_pop",
    "-sabot_bodies", "slab,ball",
    "-slab_shape", "box", "-slab_lo", "-1,-1,-1", "-slab_hi", "1,0,1", "-slab_material", "plate",
    "-ball_shape", "sphere", "-ball_material", "sphere", "-ball_center", "-0.004,0.0045,0",
    "-ball_radius", "0.004", "-ball_velocity", "1414,-1414,0",
    "-sabot_track", "sphere", "-sabot_track_direction", "0,-1,0", "-sabot_track_surface", "0",
    "-sabot_view", "hdf5:" + s3, "-sabot_view_interval", "1e-6"]
d3, _ = sr.run(sphere, name="sphere3d", history=True)
p, files = pictures([s3, "--history", d3.history, "--out", OUT])
C.check(p.returncode == 0, f"3D: the script ran (rc {p.returncode}) {p.stderr.strip()[-300:]}")
names = sorted(os.path.basename(f) for f in files)
C.check(names == ["sphere3d_final.png", "sphere3d_history.png", "sphere3d_initial.png",
                  "sphere3d_penetrator_3d.png"],
        f"3D: initial, final, oblique and history pictures listed ({names})")
for f in files:
    if f.endswith("_initial.png") or f.endswith("_final.png"):
        judge_map(f, "3D " + os.path.basename(f))
    elif f.endswith("_penetrator_3d.png"):
        img = rgb(f)
        # the voxel faces are shaded, so look for red-dominated pixels, not the exact colour
        red = int(((img[..., 0] > img[..., 1] + 0.25) & (img[..., 0] > img[..., 2] + 0.25)).sum())
        C.check(red > 200, f"3D oblique view: {red} red-dominated (penetrator) pixels > 200")
p, files = pictures([s3, "--out", OUT, "--plane", "z=0", "--zoom", "-8,8,-6,8"])
C.check(p.returncode == 0 and any(f.endswith("_final.png") for f in files),
        f"3D with --plane z=0 and --zoom ran (rc {p.returncode}) {p.stderr.strip()[-300:]}")

# ---- bad input ------------------------------------------------------------------------------
missing = sr.tmpfile("no_such_run.h5")
p, files = pictures([missing])
C.check(p.returncode == 2 and "no such file" in p.stderr and missing in p.stderr and not files,
        f"missing file: exit 2 with a message naming it ({p.returncode}: {p.stderr.strip()})")
p, files = pictures([series, "--track", "copper", "--out", OUT])
C.check(p.returncode == 2 and "copper" in p.stderr and "steel" in p.stderr,
        f"unknown --track: exit 2 naming the materials ({p.returncode}: {p.stderr.strip()})")

print(f"elapsed {time.time() - T0:.1f} s")
C.finish()

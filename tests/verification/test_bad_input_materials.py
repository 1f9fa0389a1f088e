#!/usr/bin/python3
"""Bad material and body input stops before any work is done: a clear message naming the option,
a non-zero exit code, no crash, and no output file left behind (the pattern of test_bad_input.py,
which this file does not change).

Base problem (valid; it must run, or every case below would fail for the wrong reason): 2D planar,
20 x 10 cells on [0, 2 cm] x [0, 1 cm], 5 steps, materials air (air.opts) and cu
(copper_ofhc.opts), bodies: gas (all, air at 1.2 kg/m^3, 1e5 Pa) and rod (a flat-nosed copper rod,
tail centre (2, 5) mm, axis +x, radius 2 mm, length 10 mm), with both a final-state and a
time-series output requested. Each case changes one thing:
  * unknown material named by a body (-rod_material unobtanium): message names -rod_material and
    the value;
  * a body with no material (a third body 'extra' without -extra_material): names -extra_material;
  * a rod entirely outside the grid (tail centre at x = 5 cm): names the body and "outside the grid";
  * a rod entirely outside the grid although its axis-aligned bounding box overlaps it (a thin rod
    across the corner at (0, 0): axis (1, -1), tail centre (-3, 1) mm, length 5.66 mm, radius 0.5 mm;
    the rod's axis passes 1.41 mm from the corner, so no point of it is in the grid). It must be
    refused like the previous case. When this test was written it was accepted silently (rc 0,
    vf_cu = 0 everywhere): the "outside the grid" check in src/setup/body.cpp (SabotInitialize)
    compares the body's bounding box with the grid, and nothing checks that a body covers any
    cell at all. The same holds for a sphere whose bounding box, but not the sphere, touches the
    grid (centre (-1, -1) mm, radius 1.4 mm), the second case of this kind.
  * inconsistent material parameters: Mie-Gruneisen -cu_eos_c0 -3940 (names -cu_eos_c0 and "> 0"),
    -cu_eos_s -1.489 (names -cu_eos_s and ">= 0"), -cu_eos_rho0 0 (names -cu_eos_rho0 and "> 0");
    stiffened gas -air_eos_type stiffened_gas with -air_eos_p_inf -1e5 (names -air_eos_p_inf and
    ">= 0") and with -air_eos_gamma 1 (names -air_eos_gamma and "> 1"); the polynomial (JH-2) EOS
    -cu_eos_type polynomial without -cu_eos_K1, with -cu_eos_K3 -1e9 (names -cu_eos_K3 and ">= 0")
    and with -cu_eos_K2 -1e11 and no K3 (names -cu_eos_K2 and the condition K2^2 < 3 K1 K3 that
    keeps the sound speed real).
  * the unknown-material case also on 2 ranks (every rank must stop, not hang or crash).
Run: cd /work/main && SABOT=build/sabot /usr/bin/python3 tests/verification/test_bad_input_materials.py
"""
import os
import time

import numpy as np

import sabot_run as sr

T0 = time.time()
C = sr.Checks()
BASE = ["-sabot_dim", "2", "-da_grid_x", "20", "-da_grid_y", "10", "-sabot_xmin", "0", "-sabot_xmax", "0.02",
        "-sabot_ymin", "0", "-sabot_ymax", "0.01", "-sabot_max_steps", "5", "-sabot_materials", "air,cu",
        "-prefix_push", "air_", "-options_file", "options/materials/air.opts", "-prefix_pop",
        "-prefix_push", "cu_", "-options_file", "options/materials/copper_ofhc.opts", "-prefix_pop",
        "-sabot_bodies", "gas,rod",
        "-gas_shape", "all", "-gas_material", "air", "-gas_density", "1.2", "-gas_pressure", "1e5",
        "-rod_shape", "rod", "-rod_material", "cu", "-rod_center", "0.002,0.005,0", "-rod_axis", "1,0,0",
        "-rod_radius", "0.002", "-rod_length", "0.01", "-rod_nose", "flat"]


def attempt(name, extra, nranks=1):
    out = sr.tmpfile(f"badmat-{name}-n{nranks}.h5")
    series = sr.tmpfile(f"badmat-{name}-series.h5")
    for f in (out, series):
        if os.path.exists(f):
            os.remove(f)
    d, p = sr.run(BASE + ["-sabot_view", "hdf5:" + series] + extra, nranks=nranks, name="badmat-" + name, check=False)
    return d, p, [f for f in (out, series) if os.path.exists(f)]


def bad(name, extra, must_contain, nranks=1):
    d, p, left = attempt(name, extra, nranks)
    text = p.stdout + p.stderr
    crashed = any(s in text for s in ("Segmentation", "SIGSEGV", "Caught signal", "signal 11"))
    msg = [ln.split("PETSC ERROR:", 1)[1].strip() for ln in text.splitlines() if "PETSC ERROR:" in ln]
    msg = [m for m in msg if m and not m.startswith("---") and "Missing or incorrect" not in m][:1]
    C.check(p.returncode != 0, f"{name}: non-zero exit ({p.returncode})" + ("" if p.returncode else " -- accepted"))
    C.check(not crashed, f"{name}: no crash or signal in the output")
    missing = [m for m in must_contain if m not in text]
    C.check(not missing, f"{name}: message names {must_contain}" + (f" (missing {missing})" if missing else "")
            + (f": '{msg[0][:160]}'" if msg else ""))
    C.check(not left, f"{name}: no output file left ({[os.path.basename(f) for f in left]})")
    return d


# the base problem is valid
d, p, left = attempt("valid", [])
C.check(p.returncode == 0 and d is not None and d.step == 5 and float(np.max(d.fields["vf_cu"])) > 0.99,
        f"base problem runs (rc {p.returncode}) and inserts the rod (max vf_cu "
        f"{float(np.max(d.fields['vf_cu'])) if d is not None else float('nan'):.3f})")

bad("unknown_material", ["-rod_material", "unobtanium"], ["-rod_material", "unobtanium", "-sabot_materials"])
bad("unknown_material_2ranks", ["-rod_material", "unobtanium"], ["-rod_material", "unobtanium"], nranks=2)
bad("body_without_material", ["-sabot_bodies", "gas,rod,extra", "-extra_shape", "box", "-extra_lo", "0.01,0,-1",
                              "-extra_hi", "0.015,0.005,1"], ["-extra_material"])
bad("rod_outside", ["-rod_center", "0.05,0.005,0"], ["'rod'", "outside the grid"])
dd = bad("rod_outside_bbox_overlaps", ["-rod_center", "-0.003,0.001,0", "-rod_axis", "1,-1,0", "-rod_radius", "0.0005",
                                       "-rod_length", "0.005657"], ["'rod'", "outside the grid"])
if dd is not None:
    print(f"  rod_outside_bbox_overlaps was accepted: max vf_cu = {float(np.max(dd.fields['vf_cu'])):.3g} (the rod covers no cell)")
dd = bad("sphere_outside_bbox_overlaps", ["-rod_shape", "sphere", "-rod_center", "-0.001,-0.001,0", "-rod_radius", "0.0014",
                                          "-rod_axis", "1,0,0", "-rod_length", "0.01", "-rod_nose", "flat"],
         ["'rod'", "outside the grid"])
if dd is not None:
    print(f"  sphere_outside_bbox_overlaps was accepted: max vf_cu = {float(np.max(dd.fields['vf_cu'])):.3g}")
bad("mg_negative_c0", ["-cu_eos_c0", "-3940"], ["-cu_eos_c0", "> 0"])
bad("mg_negative_s", ["-cu_eos_s", "-1.489"], ["-cu_eos_s", ">= 0"])
bad("mg_zero_rho0", ["-cu_eos_rho0", "0"], ["-cu_eos_rho0", "> 0"])
bad("sg_negative_p_inf", ["-air_eos_type", "stiffened_gas", "-air_eos_gamma", "1.4", "-air_eos_p_inf", "-1e5"],
    ["-air_eos_p_inf", ">= 0"])
bad("sg_gamma_one", ["-air_eos_type", "stiffened_gas", "-air_eos_gamma", "1", "-air_eos_p_inf", "0"],
    ["-air_eos_gamma", "> 1"])
bad("poly_no_K1", ["-cu_eos_type", "polynomial"], ["Missing required option -cu_eos_K1"])
bad("poly_negative_K3", ["-cu_eos_type", "polynomial", "-cu_eos_K1", "140e9", "-cu_eos_K3", "-1e9"], ["-cu_eos_K3", ">= 0"])
bad("poly_K2_too_negative", ["-cu_eos_type", "polynomial", "-cu_eos_K1", "140e9", "-cu_eos_K2", "-1e11"],
    ["-cu_eos_K2", "K2^2 < 3 K1 K3", "sound speed"])
print(f"  runtime {time.time() - T0:.1f} s")
C.finish()

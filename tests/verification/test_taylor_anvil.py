#!/usr/bin/python3
"""Taylor anvil: an OFHC copper cylinder (L0 = 25.4 mm, D0 = 7.62 mm) strikes a rigid wall end-on at
190 m/s and mushrooms (G. R. Johnson & W. H. Cook, Proc. 7th Int. Symp. on Ballistics, The Hague,
1983, 541-547: the test their copper constants were checked against). Copper: Steinberg's
Mie-Gruneisen EOS and the Johnson-Cook (1983) flow stress, G = 47.7 GPa
(options/materials/copper_ofhc_jc.opts); the wall is frictionless (a reflecting boundary); void
around the rod; to 80 us, by which time the rod has stopped.
Measured after the test (tests/reference/taylor_ofhc_copper.csv, with where the numbers were read):
final length Lf = 0.638 L0 = 16.21 mm, mushroom (foot) diameter Dm = 1.78 D0 = 13.56 mm.

Three runs, the first on 2 ranks, the others on one (on a shared 2-core machine a 3D run this small
on 2 ranks spends most of its time waiting in the ghost exchange) (the grids reach 40 mm across, closed by rigid walls: see the options
files; the rod's side of the grid is uniform):
  r-z     options/problems/taylor_anvil_rz.opts, 0.2 mm cells (-da_grid_x 70 -da_grid_y 136: 19 cells
          across the rod's radius; the problem file's grid), against the experiment;
  r-z     the same at 0.8 mm (-da_grid_x 25 -da_grid_y 34), the 3D run's grid;
  3D      options/problems/taylor_anvil_3d.opts, a quarter of the rod (x, y >= 0, symmetry planes
          reflecting), 0.8 mm cubes (4.8 cells across the radius) to 9.6 mm, then growing by 30 % a
          cell to the walls at 40 mm (-da_grid_x 21 -da_grid_y 21 -da_grid_z 34 -sabot_grid_x_growth 1.3
          -sabot_grid_y_growth 1.3; only debris goes there, and 15 % a cell would cost 40 % more);
measured from the final dumps by scripts/taylor_measure.py: the length is the extent of
vf_cu >= 0.5 along the cell column at the axis; the foot diameter is the largest over the rod's rows
of, in r-z, twice the interpolated radius where vf crosses 0.5 on the run attached to the axis and,
in 3D, the diameter of the disc with the area of the cells at vf >= 0.5 connected to the axis.

What is asserted, and why the bounds are what they are:
 1. the rod has come to rest: its centre-of-mass speed at 80 us is below 5 % of the impact speed
    (9.5 m/s; what is left is the elastic rebound and ringing, a few m/s). Otherwise the
    lengths below would not be final.
 2. r-z (0.2 mm) against the experiment: length within 8 %, foot diameter within 12 %, the foot taken
    as the median over -sabot_cfl 0.68 / 0.70 / 0.72 since session 16 (measured then: 14.20 / 14.30 /
    13.75 mm, median 14.20; a single run's rim of partly filled cells moves it by +-0.3 mm here and
    by 2 mm at 0.4 mm; item 7 compares the same median). The bounds
    are wide because the model itself overshoots both: the Lagrangian code of item 7, with the
    same Johnson-Cook copper, converges to a length of 17.4 mm, +7 %, and a foot of 14.6-14.8 mm,
    +8 %; sabot gives 17.19 / 14.30 mm (+6.1 %, +5.4 %; 16.83 / 14.91 before session 15, whose
    inconsistent shear forces at free surfaces held the rod 0.4 mm short, and the length bound
    was then 5 %). No parameter was adjusted to these numbers: the material is Johnson & Cook's
    as published. At 0.4 mm the foot is not
    resolved well enough to compare: over grids of 0.37 to 0.42 mm it scatters by 10 % (README),
    which is why the comparison moved to 0.2 mm in session 13. (Until session 13 the bounds were
    5 % / 6 % at 0.4 mm with -sabot_void_stress frozen, then the default, whose foot stays narrow:
    session 13 found that frozen holds the foot's rim back, README "Taylor anvil".)
 3. 3D (0.8 mm, 4.8 cells across the radius): reported against the experiment, not asserted (the
    r-z run on the same grid is 11 % short of the converged Lagrangian length: too coarse to
    compare with a measurement); item 4 compares it with r-z.
 4. r-z and 3D on the same 0.8 mm grid agree: length within one cell (0.8 mm), foot diameter within
    3.5 cells, the foot compared by the median over -sabot_cfl 0.68 / 0.70 / 0.72 of each grid (since
    session 16, which found the coarse 3D foot at 15.80 / 18.03 / 17.77 mm for these three, r-z 15.63
    / 15.63 / 14.85; at 0.4 mm the r-z foot moves by 2 mm between CFL 0.69 and 0.70, README): the same physics on the two grids; the 3D rod's surface is a staircase of mixed
    cells, the r-z one is smooth in the hoop direction. The 3D foot (the disc of the area of the
    cells at vf >= 0.5) spreads more, its thin rim a ragged one-cell sheet on this grid: 18.03
    against 15.63 mm (3.0 cells); on 0.6 mm cells 16.80 against 15.31 (2.5 cells) and on 0.4 mm
    cells 14.92 against 15.14 (README), so the difference goes away with resolution. (The bound
    was 1.5 cells until session 15: the free-surface shear that session made consistent, see
    item 8, had held the coarse 3D rim back: 15.46 against 14.33 mm.)
 5. mass: the copper mass is conserved to 1e-12 (relative) to 60 us: the remap conserves it to
    round-off. (KNOWN DEFECT, README: a thin jet of copper, about 1.5 % of the rod, runs out along
    the anvil, faster than the impact, from the foot's rim. On the 0.2 mm grid it reaches the far
    wall at 40 mm, climbs it, and from 70.6 us leaves through the outflow top: 0.3 % of the copper
    by 80 us, printed. On the 0.8 mm grids it stays on the grid.)
 6. no energy is created: total energy minus the boundary work never exceeds its initial value by
    more than 1e-8 (relative), and it is conserved to 1e-5: the scheme conserves it to round-off
    but for the traces below 1e-14 of a cell that the remap drops (7e-7 lost at 0.4 mm when this
    was written; the largest rise 1.2e-12 here, 1.2e-9 on the 0.4 mm 3D grid).
 7. code to code: the same problem and material in scripts/independent/taylor_rz.cpp, an explicit
    r-z Lagrangian code written without sabot's sources (one-point quads, Flanagan-Belytschko
    hourglass control, Jaumann rate, J2 return on Johnson-Cook; built here with g++). Its own
    checks (elastic wave speed, HEL of a zone in uniaxial strain, stress invariants under a rigid
    spin) must pass; at 0.4 mm zones (converged: 17.39, 17.40, 17.42 mm at 0.4, 0.2, 0.067 mm)
    its rod ends at 17.39 mm, foot (largest node diameter) 14.57 mm. sabot's r-z 0.2 mm length
    must be within [0.94, 1.02] of it (measured 0.989: sabot's length rises with resolution,
    16.25 / 16.90 / 17.19 mm at 0.8 / 0.4 / 0.2 mm, README) and its foot within 8 %
    (measured 0.981; the two measures differ: a node on the lip against the vf = 0.5 contour).
 8. the deviatoric work pays for the plastic work (every r-z and 3D run): the work the deviatoric
    forces do (the history's deviatoric_work) is the plastic work plus the elastic energy the
    deviator holds, so the plastic work (plastic_work, Y deqp of the radial return) may exceed it
    only by the explicit step's lag (the forces use the start-of-step deviator, the update the
    end-of-step rates): at most 0.5 % of the final deviatoric work at any time (measured 0.06 J of
    172 J on the 0.2 mm grid, during the impact). Before session 15 the shear forces of a face were
    scaled by its own strength-bearing share and the shear rates of a cell with void by its
    strained share, not each other's transpose: the plastic work then ran 6 % above the work paid
    (181.0 against 170.3 J at 0.2 mm).
The numbers (lengths, diameters, their ratios, masses, energies, run times) are printed.
Run (about 35 s on 2 cores): cd /work/main && SABOT=$PWD/build/sabot SABOT_ROOT=$PWD /usr/bin/python3 tests/verification/test_taylor_anvil.py
"""
import csv
import os
import re
import time

import numpy as np

import sabot_run as sr
import taylor_measure  # scripts/, on the path through sabot_run

T0 = time.time()
C = sr.Checks()
with open(os.path.join(sr.ROOT, "tests/reference/taylor_ofhc_copper.csv")) as f:
    rows = [r for r in csv.DictReader(ln for ln in f if not ln.startswith("#"))]
REF = [r for r in rows if float(r["velocity_m_s"]) == 190.0][0]
V0 = 190.0
L0, D0 = float(REF["L0_mm"]) * 1e-3, float(REF["D0_mm"]) * 1e-3
LEXP, DEXP = float(REF["Lf_mm"]) * 1e-3, float(REF["Dm_mm"]) * 1e-3

CELL = 0.8e-3  # m: the 3D grid's cells (item 4)
# label, ranks, options, bounds against the experiment on the length and the foot diameter (None: not compared)
RUNS = [("r-z 0.2 mm", 2, sr.opts_file("options/problems/taylor_anvil_rz.opts") + ["-da_grid_x", "70", "-da_grid_y", "136"], 0.08, 0.12),
        ("r-z 0.8 mm", 1, sr.opts_file("options/problems/taylor_anvil_rz.opts") + ["-da_grid_x", "25", "-da_grid_y", "34"], None, None),
        ("3D 0.8 mm", 1, sr.opts_file("options/problems/taylor_anvil_3d.opts") + ["-da_grid_x", "21", "-da_grid_y", "21", "-da_grid_z", "34",
                                                                          "-sabot_grid_x_growth", "1.3", "-sabot_grid_y_growth", "1.3"], None, None)]
print(f"  experiment (Johnson & Cook 1983, 190 m/s): length {LEXP * 1e3:.2f} mm (Lf/L0 {LEXP / L0:.3f}), "
      f"foot diameter {DEXP * 1e3:.2f} mm (Dm/D0 {DEXP / D0:.3f})")
res = {}
for label, nranks, opts, tol_l, tol_d in RUNS:
    t = time.time()
    d, p = sr.run(opts, name="taylor-" + label.replace("-", "").replace(" ", "").replace(".", ""), nranks=nranks, history=True, check=False)
    ok = p.returncode == 0 and d is not None
    C.check(ok, f"{label}: runs to the end on {nranks} rank(s) (exit {p.returncode}) [{time.time() - t:.1f} s]")
    if not ok:
        continue
    h = sr.read_history(d.history)
    m = taylor_measure.measure(d, "cu")
    res[label] = m
    M, E = h["mass"], h["total_minus_boundary_work"]
    v_end = float(h["penetrator_velocity"][-1])
    print(f"  {label}: t = {d.time * 1e6:.1f} us, {int(h['step'][-1])} steps; length {m['length'] * 1e3:.3f} mm "
          f"(Lf/L0 {m['length'] / L0:.4f}, {m['length'] / LEXP - 1:+.3f} vs experiment), foot diameter "
          f"{m['foot_diameter'] * 1e3:.3f} mm (Dm/D0 {m['foot_diameter'] / D0:.4f}, {m['foot_diameter'] / DEXP - 1:+.3f}; at z = "
          f"{m['foot_z'] * 1e3:.2f} mm; all the copper of that row {m['foot_area_diameter'] * 1e3:.3f} mm, lowest row "
          f"{m['wall_diameter'] * 1e3:.3f} mm); centre-of-mass velocity {v_end:+.2f} m/s along the flight; mass "
          f"{M[0]:.7g} -> {M[-1]:.7g} kg ({M[-1] / M[0] - 1:+.2e}); E - W {E[0]:.6g} -> {E[-1]:.6g} J ({E[-1] / E[0] - 1:+.2e})")
    C.check(abs(v_end) < 0.05 * V0, f"{label}: the rod has come to rest: |v| {abs(v_end):.2f} m/s < 5 % of {V0:.0f} m/s")
    if tol_l is not None:
        C.check(abs(m["length"] / LEXP - 1) <= tol_l, f"{label}: final length {m['length'] * 1e3:.2f} mm within {tol_l:.0%} of "
                f"the experiment's {LEXP * 1e3:.2f} mm ({m['length'] / LEXP - 1:+.3f})")
    # to 60 us: on the 0.2 mm grid the wall jet (item 5) reaches the far wall, climbs it and starts
    # to leave through the outflow top at 70.6 us (0.3 % of the copper by 80 us, printed above)
    early = h["time"] <= 60e-6
    dm = float(np.max(np.abs(M[early] / M[0] - 1)))
    C.check(dm <= 1e-12, f"{label}: copper mass conserved to 60 us: largest |M/M0 - 1| {dm:.1e} <= 1e-12")
    # 8. the plastic work is paid for by the deviatoric forces
    Wd, Wp = h["deviatoric_work_cu"], h["plastic_work_cu"]
    ex = float(np.max(Wp - Wd))
    C.check(ex <= 0.005 * float(Wd[-1]), f"{label}: the plastic work exceeds the deviatoric work by at most 0.5 % of the final "
            f"deviatoric work: largest excess {ex:+.3f} J (final: plastic {Wp[-1]:.2f}, deviatoric {Wd[-1]:.2f} J)")
    de_up, de = float(np.max(E / E[0] - 1)), float(np.max(np.abs(E / E[0] - 1)))
    C.check(de_up <= 1e-8 and de <= 1e-5, f"{label}: no energy created: E - W never above its initial value by more than 1e-8 "
            f"(largest {de_up:+.1e}), conserved to {de:.1e} <= 1e-5")


def foot_spread(label, nranks, opts):
    """The foot diameter of run `label` (CFL 0.70, above) and of the same run at -sabot_cfl 0.68 and
    0.72: the rim of partly filled cells makes a single run's foot jump by up to a few cells (items 2, 4)."""
    f = [res[label]["foot_diameter"]]
    for cfl in ("0.68", "0.72"):
        d, p = sr.run(opts + ["-sabot_cfl", cfl], name="taylor-cfl" + cfl + label.replace(" ", "").replace(".", "").replace("-", ""),
                      nranks=nranks, check=False)
        C.check(p.returncode == 0 and d is not None, f"{label}, -sabot_cfl {cfl}: runs to the end (exit {p.returncode})")
        if d is not None:
            f.append(taylor_measure.measure(d, "cu")["foot_diameter"])
    print(f"  {label}: foot diameter at CFL 0.70 / 0.68 / 0.72: {' / '.join(f'{x * 1e3:.2f}' for x in f)} mm, "
          f"median {np.median(f) * 1e3:.2f} mm")
    return float(np.median(f))


FOOT = {}
if "r-z 0.2 mm" in res:
    FOOT["r-z 0.2 mm"] = foot_spread("r-z 0.2 mm", RUNS[0][1], RUNS[0][2])
    fd, tol_d = FOOT["r-z 0.2 mm"], RUNS[0][4]
    C.check(abs(fd / DEXP - 1) <= tol_d, f"r-z 0.2 mm: foot diameter (median over CFL 0.68, 0.70, 0.72) {fd * 1e3:.2f} mm within "
            f"{tol_d:.0%} of the experiment's {DEXP * 1e3:.2f} mm ({fd / DEXP - 1:+.3f})")
# 7. the same Johnson-Cook copper in an independent Lagrangian code (scripts/independent/taylor_rz.cpp,
#    written without sabot's sources; README there): its own checks, then 0.4 mm zones (about 2 s)
EXE, q = sr.build_independent("taylor_rz")
C.check(q.returncode == 0, f"taylor_rz builds with g++ (rc {q.returncode}) {q.stderr[-300:]}")
if q.returncode == 0:
    for mode in ("wave", "zone", "spin"):
        rc, out = sr.run_independent(EXE, "mode=" + mode)
        lines = [ln for ln in out.splitlines() if "PASS" in ln or "FAIL" in ln]
        C.check(rc == 0 and lines and all("FAIL" not in ln for ln in lines),
                f"taylor_rz mode={mode}: its own checks pass ({'; '.join(ln.strip()[:90] for ln in lines)})")
    rc, out = sr.run_independent(EXE, "mode=taylor", "h=0.4e-3", "out=" + sr.tmpfile("taylor_rz.csv"))
    m = re.search(r"final length \(max z of axis nodes\) = ([0-9.]+) mm", out)
    f = re.search(r"foot diameter: 2\*max r = ([0-9.]+) mm", out)
    ok = rc == 0 and "inverted=0" in out and m is not None and f is not None
    C.check(ok, f"taylor_rz 0.4 mm runs to 80 us with no inverted zone (rc {rc})")
    a = res.get("r-z 0.2 mm")
    if ok and a:
        lag_l, lag_d = float(m.group(1)) * 1e-3, float(f.group(1)) * 1e-3
        ratio = a["length"] / lag_l
        rd = FOOT.get("r-z 0.2 mm", a["foot_diameter"]) / lag_d
        print(f"  Lagrangian (taylor_rz, 0.4 mm): length {lag_l * 1e3:.2f} mm ({lag_l / LEXP - 1:+.3f} vs experiment), largest "
              f"node diameter {lag_d * 1e3:.2f} mm ({lag_d / DEXP - 1:+.3f}); sabot r-z 0.2 mm / Lagrangian: length {ratio:.3f}, "
              f"foot {rd:.3f}")
        C.check(0.94 <= ratio <= 1.02, f"sabot r-z 0.2 mm length against the Lagrangian code's for the same model: "
                f"{ratio:.3f} in [0.94, 1.02]")
        C.check(abs(rd - 1) <= 0.08, f"sabot r-z 0.2 mm foot diameter (median over CFL 0.68, 0.70, 0.72) against the Lagrangian code's largest node diameter: "
                f"{rd:.3f} within 8 %")
a, b = res.get("r-z 0.8 mm"), res.get("3D 0.8 mm")
if a and b:
    dl = b["length"] - a["length"]
    C.check(abs(dl) <= CELL, f"r-z and 3D lengths agree on the 0.8 mm grid: {a['length'] * 1e3:.2f} vs {b['length'] * 1e3:.2f} mm "
            f"({dl * 1e3:+.2f} mm, within one cell {CELL * 1e3:.1f} mm)")
    # The foot of the ragged coarse rims jumps by up to 3 cells with a 3 % change of the CFL number
    # (3D: 15.80 / 18.03 / 17.77 mm at 0.68 / 0.70 / 0.72 when this was written), so the two grids are
    # compared by the median of three CFL numbers; the spread is printed.
    fa, fb = foot_spread("r-z 0.8 mm", RUNS[1][1], RUNS[1][2]), foot_spread("3D 0.8 mm", RUNS[2][1], RUNS[2][2])
    dd = fb - fa
    C.check(abs(dd) <= 3.5 * CELL, f"r-z and 3D foot diameters agree on the 0.8 mm grid (medians over CFL 0.68, 0.70, 0.72): "
            f"{fa * 1e3:.2f} vs {fb * 1e3:.2f} mm ({dd * 1e3:+.2f} mm, within 3.5 cells)")
print(f"runtime {time.time() - T0:.1f} s")
C.finish()

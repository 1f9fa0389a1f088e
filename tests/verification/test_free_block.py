#!/usr/bin/python3
"""A free elastic block that holds a shear stress: its stress can give back no more than it stored.

Problem: an elastic copper body (Mie-Gruneisen EOS, G = 47.7 GPa, options/materials/copper_ofhc_jc.opts
with -cu_strength_type elastic) at rest in void, with a uniform initial deviatoric stress, 20 us:
1. 2D planar: a 10 mm square on 0.5 mm cells, s_xy = 50 MPa;
2. 3D: a 10 mm cube on 1 mm cells, s_xy, s_yz, s_zx = 50, 30, 20 MPa;
3. r-z: a cylinder of radius 5 mm and length 10 mm on 0.5 mm cells, s_rr, s_zz, s_rz = 30, -30, 30 MPa.
Each face of the body is suddenly traction-free, so the body rings: elastic waves run from its
surfaces, the stress partly relaxes, and the energy the deviator held moves to kinetic energy and back.

Exact bounds (energy conservation of linear elasticity with zero initial velocity):
  E0 = V s:s / (4 G), the elastic energy of the deviator at the start (the pressure is 0).
  * the kinetic energy never exceeds E0 (the pressure that the ringing makes only takes from it);
  * the deviatoric work, the energy the deviator gives to the flow (minus the history's
    deviatoric_work column), never exceeds E0: a stress cannot do more work than it stored;
  * the momentum stays 0 (in r-z the axial component): the shear forces act between pairs of faces
    equally and oppositely; to 1e-12 of M v_ref, v_ref = sqrt(2 E0 / M);
  * total energy (no boundary work: nothing reaches the grid's sides) to 1e-6 of E0 and never above
    its start by more than 1e-12 of E0.
The bounds are physics, not tolerances: the scheme meets them with margin (printed: KE at most
0.57-0.76 E0, the work 0.75-0.85 E0 when written).

What failed them, before session 15 (-sabot_shear_face_share -sabot_shear_strained, measured):
the shear forces of a face were scaled by its own strength-bearing share, so the two faces a grid
corner joins took its shear unequally (momentum not conserved, and the forces not the transpose of
the shear rates), and the stress update scaled the shear rates of a cell with void by its strained
share where the forces were not scaled. Both let a cell's shear stress do work its update never
saw: the kinetic energy rose to 10.4 E0 in 2D (27.3 J against 2.62), 5.4 E0 in 3D and 33 E0 in r-z,
the deviator gave 12.0, 6.4 and 35 E0, growing without bound, and the 2D momentum reached
0.43 kg m/s (1e-15 now).

Run: cd /work/main && SABOT=$PWD/build/sabot SABOT_ROOT=$PWD /usr/bin/python3 tests/verification/test_free_block.py
"""
import time

import numpy as np

import sabot_run as sr
from sabot_run import Checks, opts_file, run

T0 = time.time()
C = Checks()
G = 4.77e10  # Pa, copper_ofhc_jc.opts
MAT = (["-sabot_materials", "cu", "-prefix_push", "cu_"] + opts_file("options/materials/copper_ofhc_jc.opts")
       + ["-prefix_pop", "-cu_strength_type", "elastic", "-sabot_allow_unused", "-sabot_max_time", "2e-5"])


def box(dim, n, ext):
    o = ["-sabot_dim", str(dim)]
    for a, (lo, hi) in zip("xyz", ext):
        o += [f"-da_grid_{a}", str(n[a]), f"-sabot_{a}min", repr(lo), f"-sabot_{a}max", repr(hi),
              f"-sabot_bc_{a}lo", "outflow", f"-sabot_bc_{a}hi", "outflow"]
    return o


CASES = [
    ("2D planar", box(2, {"x": 40, "y": 40}, [(-0.01, 0.01)] * 2)
     + ["-sabot_bodies", "blk", "-blk_shape", "box", "-blk_material", "cu", "-blk_lo", "-0.005,-0.005",
        "-blk_hi", "0.005,0.005"], [0, 0, 0, 5e7, 0, 0], 1e-4, ("momentum_x", "momentum_y")),
    ("3D", box(3, {"x": 20, "y": 20, "z": 20}, [(-0.01, 0.01)] * 3)
     + ["-sabot_bodies", "blk", "-blk_shape", "box", "-blk_material", "cu", "-blk_lo", "-0.005,-0.005,-0.005",
        "-blk_hi", "0.005,0.005,0.005"], [0, 0, 0, 5e7, 3e7, 2e7], 1e-6, ("momentum_x", "momentum_y", "momentum_z")),
    ("r-z", box(2, {"x": 20, "y": 40}, [(0, 0.01), (-0.01, 0.01)]) + ["-sabot_geometry", "axisymmetric", "-sabot_bc_xlo", "reflect"]
     + ["-sabot_bodies", "blk", "-blk_shape", "cylinder", "-blk_material", "cu", "-blk_center", "0,-0.005,0",
        "-blk_axis", "0,1,0", "-blk_radius", "0.005", "-blk_length", "0.01"], [3e7, -3e7, 0, 3e7, 0, 0],
     np.pi * 0.005 ** 2 * 0.01, ("momentum_y",)),
]

for label, opts, s, vol, moms in CASES:
    t = time.time()
    d, _ = run(opts + MAT + ["-blk_stress_deviator", ",".join(repr(x) for x in s)], name="free-" + label.replace(" ", ""),
               history=True)
    h = sr.read_history(d.history)
    ss = s[0] ** 2 + s[1] ** 2 + s[2] ** 2 + 2 * (s[3] ** 2 + s[4] ** 2 + s[5] ** 2)
    E0 = vol * ss / (4 * G)
    M = float(h["mass"][0])
    vref = np.sqrt(2 * E0 / M)
    ke, given = float(h["kinetic"].max()), float(-h["deviatoric_work_cu"].min())
    E = h["total_minus_boundary_work"]
    print(f"  {label}: {int(h['step'][-1])} steps, {time.time() - t:.1f} s; E0 = {E0:.4g} J; largest KE {ke:.4g} J "
          f"({ke / E0:.3f} E0), largest work given by the deviator {given:.4g} J ({given / E0:.3f} E0); final KE "
          f"{h['kinetic'][-1] / E0:.3f} E0")
    C.check(ke <= E0, f"{label}: the kinetic energy never exceeds the deviator's initial elastic energy: {ke / E0:.3f} E0 <= E0")
    C.check(given <= E0, f"{label}: the deviator gives the flow at most what it stored: {given / E0:.3f} E0 <= E0")
    C.check(ke >= 0.1 * E0, f"{label}: the body rings (largest KE {ke / E0:.3f} E0 >= 0.1 E0: the test is not trivial)")
    for m in moms:
        p = float(np.abs(h[m]).max())
        C.check(p <= 1e-12 * M * vref, f"{label}: {m} stays 0: largest |p| {p:.2e} <= 1e-12 M v_ref ({M * vref:.3g} kg m/s)")
    de, up = float(np.abs(E - E[0]).max()), float((E - E[0]).max())
    C.check(de <= 1e-6 * E0 and up <= 1e-12 * E0,
            f"{label}: energy conserved: largest |E - E(0)| {de / E0:.1e} E0 <= 1e-6 E0, never above E(0) by more than "
            f"1e-12 E0 ({up / E0:+.1e})")
    if label == "2D planar":
        drift_default = de
# -sabot_ke_fix_emptied (off by default): the kinetic energy the remap loses at a face whose one cell
# the sweep empties goes to the other cell instead of being dropped with the emptied one (README,
# Known defects). The 2D block's whole energy drift is that loss (3.2e-8 J of 2.6 J when this was
# written, 1.5e-9 J with the option); it must fall at least tenfold, with the body as above.
label, opts, s, vol, moms = CASES[0]
d, _ = run(opts + MAT + ["-blk_stress_deviator", ",".join(repr(x) for x in s), "-sabot_ke_fix_emptied"], name="free-2D-emptied",
           history=True)
h = sr.read_history(d.history)
E = h["total_minus_boundary_work"]
de_opt = float(np.abs(E - E[0]).max())
C.check(de_opt <= 0.1 * drift_default, f"2D planar, -sabot_ke_fix_emptied: energy drift {de_opt:.2e} J <= 0.1 x the default's "
        f"{drift_default:.2e} J")
E0 = vol * 2 * s[3] ** 2 / (4 * G)
M = float(h["mass"][0])
pmax = max(float(np.abs(h[m]).max()) for m in moms)
C.check(float(h["kinetic"].max()) <= E0 and pmax <= 1e-12 * M * np.sqrt(2 * E0 / M),
        f"2D planar, -sabot_ke_fix_emptied: largest KE {h['kinetic'].max() / E0:.3f} E0 <= E0, momentum {pmax:.1e} kg m/s "
        f"<= 1e-12 M v_ref")
print(f"runtime {time.time() - T0:.1f} s")
C.finish()

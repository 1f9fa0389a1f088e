#!/usr/bin/python3
"""-sabot_elastic_matrix: a mixed cell of an elastic (never yielding) material and a plastic one
yields at the plastic material's flow stress over (1 - f_e), f_e the elastic share of its
strength-bearing volume, instead of staying elastic.

Why: the cell carries one deviator for all its strength-bearing materials (the seed's homogenized
flow, src/material/constitutive.cpp). By default an elastic material anywhere in the cell makes the
whole cell elastic, so a 2 % trace of the elastic rod's steel in an aluminium cell lets that cell
carry GPa of shear. In the rod problem such trace cells at the nose's shoulder are where a steel
collar starts (README, "Rod into 6061-T651"). With the option the plastic matrix yields, stiffened by
the inclusions it holds: Y_cell = Y_p / (1 - f_e), which is Y_p for a trace, and grows without bound
as the cell fills with the elastic material (a cell nearly all elastic stays nearly elastic).

Set-up (1D, uniaxial strain): an elastic steel slab (rho 8000, K 170.8 GPa, G 78.85 GPa) moving at
+50 m/s meets an elastic-perfectly plastic aluminium slab (rho 2700, K 78.4 GPa, G 30.1 GPa,
Y 300 MPa) moving at -131 m/s (about the acoustic impedance match, so the interface stays nearly at
rest). The interface lies inside cell 100 (-sabot_subcell 16: steel 5/16 of it). Run to 0.6 us: the
waves are 2.5-3.5 mm away from the interface; the interface cell is compressed by about 1 %.

Checks:
 1. with the option, the interface cell has yielded (its aluminium carries plastic strain) and its
    von Mises stress does not exceed Y / (1 - f_e) (to 1e-9), f_e from its dumped volume fractions
    (it has partly unloaded since, as the aluminium next to the impact plane has);
 2. with the option, the largest von Mises stress of the pure aluminium cells is Y (to 1e-6), no cell holding aluminium exceeds its Y / (1 - f_e), and the elastic steel carries
    no plastic strain anywhere;
 3. without the option, the same cell is elastic: its von Mises stress exceeds Y / (1 - f_e) by
    more than 40 % (else this set-up does not exercise the option);
 4. with the option, 1 and 2 ranks bitwise.
"""
import time

import numpy as np

import sabot_run as sr

T0 = time.time()
C = sr.Checks()
Y = 3e8
BASE = [
    "-sabot_dim", "1", "-da_grid_x", "200", "-sabot_xmin", "0", "-sabot_xmax", "0.02",
    "-sabot_bc_xlo", "outflow", "-sabot_bc_xhi", "outflow", "-sabot_max_time", "6e-7",
    "-sabot_subcell", "16",
    "-sabot_materials", "steel,al",
    "-prefix_push", "steel_", "-options_file", "options/materials/seed_rod_steel.opts", "-prefix_pop",
    "-al_eos_type", "linear_elastic", "-al_eos_rho0", "2700", "-al_eos_bulk_modulus", "7.84314e10",
    "-al_strength_type", "elastic_plastic", "-al_yield_stress", str(Y), "-al_shear_modulus", "3.008e10",
    "-sabot_bodies", "a,b",
    "-a_shape", "box", "-a_lo", "-1,-1,-1", "-a_hi", "0.0100313,1,1", "-a_material", "steel",
    "-a_velocity", "50,0,0",
    "-b_shape", "box", "-b_lo", "0.0100313,-1,-1", "-b_hi", "1,1,1", "-b_material", "al",
    "-b_velocity", "-131,0,0",
]


def cells(d):
    vs, va, vm = d["vf_steel"], d["vf_al"], d["von_mises"]
    mixed = np.where((vs > 0.05) & (va > 0.05))[0]
    return vs, va, vm, mixed


don, _ = sr.run(BASE + ["-sabot_elastic_matrix"], name="em-on")
doff, _ = sr.run(BASE, name="em-off")
vs, va, vm, mixed = cells(don)
C.check(len(mixed) >= 1, f"the interface makes mixed cells: {list(mixed)}")
for i in mixed:
    fe = vs[i] / (vs[i] + va[i])
    Yc = Y / (1 - fe)
    print(f"  cell {i}: steel {vs[i]:.4f}, al {va[i]:.4f}, f_e {fe:.4f}; von Mises with the option {vm[i]:.6g} Pa, "
          f"Y/(1 - f_e) {Yc:.6g} Pa; without {doff['von_mises'][i]:.6g} Pa")
i = mixed[np.argmax(va[mixed])]  # the cell with the most aluminium: the interface cell
fe = vs[i] / (vs[i] + va[i])
Yc = Y / (1 - fe)
eq_al, eq_st = don["eqps_al"], don["eqps_steel"]
C.check(eq_al[i] > 0 and vm[i] <= Yc * (1 + 1e-9), f"option on: the interface cell {i} has yielded (eqps_al {eq_al[i]:.3g}) and its "
        f"von Mises {vm[i]:.6g} Pa does not exceed Y/(1 - f_e) = {Yc:.6g} Pa")
pure_al = va > 1 - 1e-12
vmax = vm[pure_al].max()
C.check(abs(vmax / Y - 1) < 1e-6, f"option on: the pure aluminium cells reach their yield surface and stay on it: max von Mises "
        f"{vmax:.7g} Pa (Y {Y:.7g}; relative {vmax / Y - 1:+.1e})")
C.check(np.all(eq_st == 0), f"option on: the elastic steel carries no plastic strain (max eqps_steel {eq_st.max():.3g})")
al_any = va > 1e-12
fe_all = np.where(al_any, vs / np.maximum(vs + va, 1e-300), 1.0)
lim = np.full(len(vs), np.inf)
lim[al_any] = Y / (1 - fe_all[al_any])
C.check(np.all(vm[al_any] <= lim[al_any] * (1 + 1e-9)), "option on: no cell holding aluminium exceeds its Y/(1 - f_e)")
voff = doff["von_mises"][i]
C.check(voff > 1.4 * Yc, f"option off: the interface cell stays elastic, von Mises {voff:.4g} Pa > 1.4 Y/(1 - f_e) = {1.4 * Yc:.4g} Pa")
d2, _ = sr.run(BASE + ["-sabot_elastic_matrix"], nranks=2, name="em-on")
diff = sr.differing_fields(don, d2)
C.check(not diff, f"option on: 1 and 2 ranks bitwise identical (differing: {diff})")
print(f"runtime {time.time() - T0:.1f} s")
C.finish()

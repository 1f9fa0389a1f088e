#!/usr/bin/python3
"""Global conservation of mass, momentum and total energy, from the per-step history (-sabot_history).

Problems (ideal gas gamma = 1.4, background rho = 1, p = 1 at rest unless stated):
1. Closed box, 2D planar [0,1]^2, 40 x 40, all walls reflect; an off-centre over-pressured disc
   (a sphere body in 2D: centre (0.37, 0.58), radius 0.15, rho = 2, p = 10) moving at (0.6, -0.4);
   300 steps (to t ~ 1.56 s: the blast wave reflects off every wall several times).
   Exact: no mass or energy crosses a reflecting wall (zero normal velocity: no volume flux, no
   pdV work), so mass and total (kinetic + internal) energy are constant; momentum is not (the walls
   push back) and is not checked.
   * mass to 1e-12 relative: the remap moves mass between cells with the same flux added to one
     and subtracted from the other, so the sum changes only by round-off (~1e-16 per cell per
     step, summed over 1600 cells and 300 steps in the worst case of no cancellation: ~1e-11; it
     cancels statistically, ~1e-14 measured).
   * total energy to 1e-10 relative with the default -sabot_ke_fix: the Lagrangian step conserves
     kinetic + internal energy exactly in exact arithmetic (the same p* + q accelerates the faces
     and does the pdV work), the remap conserves internal energy and momentum, and the kinetic
     energy it loses (remapping momentum rather than kinetic energy) is returned to the internal
     energy. So the drift is round-off, accumulated like the mass but through more operations;
     1e-10 is still far below any truncation error (the ke_fix-off drift below is ~1e-2).
   * with -sabot_ke_fix 0 the total energy must drift by more than 1e-8: the remap then dissipates
     kinetic energy at truncation level (O(h) at the shocks), which is what the fix is for. The test
     fails if that drift is not visible (the option would then be doing nothing).
   * the boundary work column must be 0 (no moving boundary), printed.
2. Periodic box, 2D, 40 x 40, the same disc moving at (0.6, -0.4) on a background moving at
   (0.25, 0.15), all boundaries periodic: mass 1e-12 relative, each momentum component to 1e-12
   relative to the initial |momentum| (the exact momentum is constant: no walls, the pressure forces
   on a face cancel between its two cells), total energy 1e-10 relative (reasons as above).
3. Periodic box, 3D, 16^3 on [0,1]^3, a sphere (centre (0.4, 0.55, 0.45), radius 0.2, rho 2, p 10)
   moving at (0.5, -0.3, 0.4) on a background moving at (0.1, 0.2, -0.15), 150 steps: mass,
   momentum (x, y, z) and energy with the same tolerances.
4. Closed box, 2D r-z (axisymmetric: x = r in [0, 1], y = z in [0, 1], the axis and the walls
   reflect), the same disc (a sphere about (0.37, 0.58) would cross the axis, so its centre is put
   on it: (0, 0.58), a blast that converges nowhere but diverges in r and z), 300 steps, with the
   viscosity's two forms: -sabot_q_tensor 1 (no hoop component on the r axis: work q_r Abar du_r,
   force the exact transpose) and 0 (q times the volume change). Mass 1e-12, total energy 1e-10
   relative, for the same reasons as in 1: each form's force on a face is the transpose of its
   work, so the Lagrangian step keeps kinetic + internal energy exactly. The two runs must differ
   (the option must do something): the final internal energies by more than 1e-9 relative.
5. The closed boxes of 1 and 4 with Noh's artificial heat flux (-sabot_heat_flux 0.2): mass 1e-12,
   energy 1e-10, the ledger as below (the conduction takes from one cell the heat it gives the
   other), and a final internal energy that differs from the run without by more than 1e-9.
In the closed boxes (1 and 4) the history's energy ledger must also account for the internal
energy's change: pressure work + viscous heat + remap heat (+ deviatoric work, friction heat and
inflow energy, zero here) equal to internal(t) - internal(0), to 1e-10 of the total energy.
Every history row (step 0 included) is compared with the initial one. Each run's exit status is a
check of its own: when this test was written, every run periodic in x stopped with a PETSc error
while writing its final state (src/io/output.cpp WriteFields: DMLocalToGlobal with INSERT_VALUES is
refused by PETSc 3.18 for a DMDA periodic in x unless every direction has more than one process).
The history is complete by then, so conservation is still checked from it.
"""
import time

import numpy as np

from sabot_run import Checks, ledger_residual, read_history, run, tmpfile

T0 = time.time()
C = Checks()
GAS = ["-sabot_materials", "gas", "-prefix_push", "gas_", "-options_file", "options/materials/ideal_gas_1.4.opts",
       "-prefix_pop"]


def box2d(bc, bgvel="0,0,0", steps=300):
    o = ["-sabot_dim", "2", "-da_grid_x", "40", "-da_grid_y", "40",
         "-sabot_xmin", "0", "-sabot_xmax", "1", "-sabot_ymin", "0", "-sabot_ymax", "1",
         "-sabot_max_time", "100", "-sabot_max_steps", str(steps)] + GAS + [
        "-sabot_bodies", "bg,disc",
        "-bg_shape", "all", "-bg_material", "gas", "-bg_density", "1", "-bg_pressure", "1", "-bg_velocity", bgvel,
        "-disc_shape", "sphere", "-disc_center", "0.37,0.58,0", "-disc_radius", "0.15", "-disc_material", "gas",
        "-disc_density", "2", "-disc_pressure", "10", "-disc_velocity", "0.6,-0.4,0"]
    for a in "xy":
        for side in ("lo", "hi"):
            o += [f"-sabot_bc_{a}{side}", bc]
    return o


def box3d(steps=150):
    o = ["-sabot_dim", "3", "-da_grid_x", "16", "-da_grid_y", "16", "-da_grid_z", "16",
         "-sabot_xmin", "0", "-sabot_xmax", "1", "-sabot_ymin", "0", "-sabot_ymax", "1",
         "-sabot_zmin", "0", "-sabot_zmax", "1",
         "-sabot_max_time", "100", "-sabot_max_steps", str(steps)] + GAS + [
        "-sabot_bodies", "bg,ball",
        "-bg_shape", "all", "-bg_material", "gas", "-bg_density", "1", "-bg_pressure", "1",
        "-bg_velocity", "0.1,0.2,-0.15",
        "-ball_shape", "sphere", "-ball_center", "0.4,0.55,0.45", "-ball_radius", "0.2", "-ball_material", "gas",
        "-ball_density", "2", "-ball_pressure", "10", "-ball_velocity", "0.5,-0.3,0.4"]
    for a in "xyz":
        for side in ("lo", "hi"):
            o += [f"-sabot_bc_{a}{side}", "periodic"]
    return o


def history(opts, name, steps):
    """Run and read the history. A run that fails after its last step (e.g. while writing the final
    state) is a FAIL of its own, but its history is complete and is still checked."""
    d, p = run(opts, name=name, history=True, check=False)
    err = [ln.split("ERROR:", 1)[1].strip() for ln in (p.stdout + p.stderr).splitlines()
           if "ERROR:" in ln and "-----" not in ln][:2]
    C.check(p.returncode == 0, f"{name}: sabot exit status {p.returncode}" + (f" ({' / '.join(err)})" if err else ""))
    path = d.history if d is not None else tmpfile(f"{name}-n1.csv")
    h = read_history(path)
    C.check(len(h) == steps + 1, f"{name}: {len(h)} history rows ({steps} steps + the initial state)")
    return d, h


def rel_drift(h, col):
    v = h[col]
    return float(np.abs(v - v[0]).max() / abs(v[0]))


def momentum_drift(h, comps):
    p0 = np.sqrt(sum(h[f"momentum_{c}"][0] ** 2 for c in comps))
    return p0, {c: float(np.abs(h[f"momentum_{c}"] - h[f"momentum_{c}"][0]).max() / p0) for c in comps}


# 1. closed box
d, h = history(box2d("reflect"), "closed", 300)
print(f"  (info) closed box: t = {h['time'][-1]:.4g} s after 300 steps")
dm, dE = rel_drift(h, "mass"), rel_drift(h, "total")
C.check(dm <= 1e-12, f"closed box: max |M - M0|/M0 = {dm:.3e} <= 1e-12")
C.check(dE <= 1e-10, f"closed box, ke_fix on: max |E - E0|/E0 = {dE:.3e} <= 1e-10")
bw = float(np.abs(h["boundary_work"]).max())
C.check(bw == 0.0, f"closed box: boundary work = {bw:.3e} (0: reflecting walls do no work)")
kin = h["kinetic"]
print(f"  (info) kinetic energy {kin[0]:.4e} -> max {kin.max():.4e} -> {kin[-1]:.4e}; internal {h['internal'][0]:.6e}")


def ledger_rel(h):
    """The history's energy ledger must account for every change of the internal energy: in a closed
    box of one material (no void, no strength) sie changes only by the pressure's and the
    viscosity's work in the Lagrangian step and by the remap's kinetic-energy fix (the remap's
    advection moves internal energy between cells, conserving it). Largest |residual| over the
    rows, relative to the total energy."""
    return ledger_residual(h) / abs(h["total"][0])


lr = ledger_rel(h)
C.check(lr <= 1e-10, f"closed box: the energy ledger (pressure work + viscous heat + remap heat) accounts for the internal "
        f"energy's change to {lr:.3e} of the total <= 1e-10 (viscous {h['viscous_heat_gas'][-1]:.4g}, remap "
        f"{h['remap_heat_gas'][-1]:.4g}, pressure {h['pressure_work_gas'][-1]:+.4g} J/m)")
_, h0 = history(box2d("reflect") + ["-sabot_ke_fix", "0"], "closed-nofix", 300)
dE0 = rel_drift(h0, "total")
dm0 = rel_drift(h0, "mass")
C.check(dE0 > 1e-8, f"closed box, ke_fix off: max |E - E0|/E0 = {dE0:.3e} > 1e-8 "
        f"(final {h0['total'][-1] / h0['total'][0] - 1:+.3e}; mass still {dm0:.2e})")

# 2. periodic 2D
d, h = history(box2d("periodic", bgvel="0.25,0.15,0"), "per2", 300)
dm, dE = rel_drift(h, "mass"), rel_drift(h, "total")
p0, dp = momentum_drift(h, "xy")
C.check(dm <= 1e-12, f"periodic 2D (t = {h['time'][-1]:.4g} s): max |M - M0|/M0 = {dm:.3e} <= 1e-12")
for c in "xy":
    C.check(dp[c] <= 1e-12, f"periodic 2D: max |P{c} - P{c}0|/|P0| = {dp[c]:.3e} <= 1e-12 (|P0| = {p0:.4g})")
C.check(dE <= 1e-10, f"periodic 2D: max |E - E0|/E0 = {dE:.3e} <= 1e-10")
_, h0 = history(box2d("periodic", bgvel="0.25,0.15,0") + ["-sabot_ke_fix", "0"], "per2-nofix", 300)
print(f"  (info) periodic 2D, ke_fix off: max |E - E0|/E0 = {rel_drift(h0, 'total'):.3e}")

# 3. periodic 3D
d, h = history(box3d(), "per3", 150)
dm, dE = rel_drift(h, "mass"), rel_drift(h, "total")
p0, dp = momentum_drift(h, "xyz")
C.check(dm <= 1e-12, f"periodic 3D (t = {h['time'][-1]:.4g} s): max |M - M0|/M0 = {dm:.3e} <= 1e-12")
for c in "xyz":
    C.check(dp[c] <= 1e-12, f"periodic 3D: max |P{c} - P{c}0|/|P0| = {dp[c]:.3e} <= 1e-12 (|P0| = {p0:.4g})")
C.check(dE <= 1e-10, f"periodic 3D: max |E - E0|/E0 = {dE:.3e} <= 1e-10")

# 4. closed box, r-z, both forms of the viscosity
def box_rz():
    o = box2d("reflect")
    o[o.index("-disc_center") + 1] = "0,0.58,0"
    o[o.index("-disc_velocity") + 1] = "0,-0.4,0"
    return o + ["-sabot_geometry", "axisymmetric"]


hq = {}
for qt in ("1", "0"):
    d, h = history(box_rz() + ["-sabot_q_tensor", qt], f"rz-qtensor{qt}", 300)
    dm, dE = rel_drift(h, "mass"), rel_drift(h, "total")
    C.check(dm <= 1e-12, f"closed r-z box, q_tensor {qt} (t = {h['time'][-1]:.4g} s): max |M - M0|/M0 = {dm:.3e} <= 1e-12")
    C.check(dE <= 1e-10, f"closed r-z box, q_tensor {qt}: max |E - E0|/E0 = {dE:.3e} <= 1e-10")
    lr = ledger_rel(h)
    C.check(lr <= 1e-10, f"closed r-z box, q_tensor {qt}: the energy ledger accounts for the internal energy's change "
            f"to {lr:.3e} of the total <= 1e-10 (viscous heat {h['viscous_heat_gas'][-1]:.4g})")
    hq[qt] = h
de = abs(hq["1"]["internal"][-1] - hq["0"]["internal"][-1]) / hq["0"]["internal"][-1]
C.check(de > 1e-9, f"closed r-z box: the two viscosity forms give different final internal energies "
        f"(relative difference {de:.3e} > 1e-9)")

# 5. Noh's artificial heat flux (-sabot_heat_flux): it moves internal energy between cells, so the
# closed boxes (planar and r-z) keep mass and energy as before, the ledger still accounts for the
# internal energy (the conduction adds and takes the same heat), and the run differs from one without
for label, opts in (("closed box", box2d("reflect")), ("closed r-z box", box_rz())):
    d, h = history(opts + ["-sabot_heat_flux", "0.2"], f"heat-{label.split()[1]}", 300)
    dm, dE, lr = rel_drift(h, "mass"), rel_drift(h, "total"), ledger_rel(h)
    C.check(dm <= 1e-12 and dE <= 1e-10, f"{label}, -sabot_heat_flux 0.2: mass drift {dm:.3e} <= 1e-12, energy drift {dE:.3e} <= 1e-10")
    C.check(lr <= 1e-10, f"{label}, -sabot_heat_flux 0.2: the ledger accounts for the internal energy to {lr:.3e} <= 1e-10")
    _, hn = history(opts, f"noheat-{label.split()[1]}", 300)
    de = abs(h["internal"][-1] - hn["internal"][-1]) / hn["internal"][-1]
    C.check(de > 1e-9, f"{label}: the heat flux changes the run (final internal energy {de:.3e} relative > 1e-9)")

print(f"runtime {time.time() - T0:.1f} s")
C.finish()

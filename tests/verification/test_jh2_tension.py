#!/usr/bin/python3
"""JH-2 tensile pressure limit through the driver: p >= -T (1 - D) (Johnson & Holmquist 1994).

Problem: 1D planar, 100 cells on [0, 10] mm, the ILLUSTRATIVE ceramic of
tests/verification/jh2_illustrative.opts (polynomial EOS rho0 = 3200 kg/m^3, K1 = 200 GPa, Gamma0 =
0; JH-2 strength with T = 0.37 GPa; not a cited material) at rest, pulled apart by its two faces
moving outward at 15 m/s (-sabot_bc_xlo velocity -15, -sabot_bc_xhi velocity +15) to t = 1.2 us,
dumped every 0.1 us. Each face sends a release of about K1 U / c_L ~ 0.25 GPa of tension (c_L =
sqrt((K1 + 4G/3) / rho0) ~ 12 km/s), below T; the two meet in the middle at ~0.42 us and add up to
about twice that, beyond T: there the limit binds, the ceramic yields and damages, and the floor
-T (1 - D) rises with the damage.

Checks:
 1. with the limit (the default): at every dump and in every cell, pressure_cer >= -T (1 - D) to
    round-off (1e-12 T), and pressure_cer = max(p_poly(density_cer), -T (1 - damage_cer)) within
    1e-12 of the largest |p| (Gamma0 = 0: p does not depend on sie; no bulking), i.e. the pressure
    is the EOS's or the floor of the cell's present damage, nothing else;
 2. the limit acts and the test could fail: some cells lie on the floor (p = -T (1 - D) with D < 1),
    the ceramic still holds real tension (min p < -T/2), and without the limit
    (-cer_jh_tension_limit 0) the same problem goes below -T somewhere (else nothing was tested);
 3. energy: total - boundary_work constant to 1e-10 of the largest |boundary_work| with and without
    the limit (the floor is the constitutive pressure: the faces are moved and the work p dV is done
    with the same floored pressure, so nothing is created or lost);
 4. 1 and 2 ranks bitwise identical with the limit (the floor is cell-local; the damage it reads is
    the owned cells'), and a restart from step 120 (on 2 ranks) ends bitwise where the straight run
    does (the floor is a function of the checkpointed state: density, energy, damage).
That the limit leaves problems without tension bitwise unchanged is checked with the compression
problem of test_jh2_bulking.py: -cer_jh_tension_limit 0 and 1 give identical final dumps. The
getter (on by default for johnson_holmquist only) is unit-tested in tests/unit/test_strength.cpp;
the refusal with -sabot_mixed_cell pressure_relax is in test_strength_bad_input.py.

Run: cd /work/main && SABOT=build/sabot /usr/bin/python3 tests/verification/test_jh2_tension.py
"""
import time

import numpy as np

import sabot_run as sr  # noqa: I001 (puts scripts/ on the path for sabot_h5)
import sabot_h5
from jh2_ceramic import T, block, p_poly

T0 = time.time()
C = sr.Checks()
U = 15.0                                                    # m/s, each face outward
PULL = block(100, 0.01, 1.2e-6) + ["-sabot_bc_xlo", "velocity", "-sabot_bc_xlo_velocity", str(-U),
                                    "-sabot_bc_xhi", "velocity", "-sabot_bc_xhi_velocity", str(U)]
OFF = ["-cer_jh_tension_limit", "0"]



def series(name, extra):
    path = sr.tmpfile(f"{name}-series.h5")
    d, _ = sr.run(PULL + extra + ["-sabot_view", "hdf5:" + path, "-sabot_view_interval", "1e-7"], name=name, history=True)
    dumps = [sabot_h5.open_dump(path, i) for i in sabot_h5.list_dumps(path)]
    return d, dumps


def energy_drift(d):
    h = sr.read_history(d.history)
    tmb = h["total_minus_boundary_work"]
    return float(np.max(np.abs(tmb - tmb[0]))), float(np.max(np.abs(h["boundary_work"])))


d_on, s_on = series("jh2t-on", [])
d_off, s_off = series("jh2t-off", OFF)
C.check(len(s_on) >= 10 and len(s_off) == len(s_on), f"time series of {len(s_on)} dumps (with) and {len(s_off)} (without)")

# 1. the floor, cell by cell, at every dump
worst, resid, pmax, on_floor, pmin_on = np.inf, 0.0, 0.0, 0, np.inf
for dd in s_on:
    p, D, rho = dd.fields["pressure_cer"], dd.fields["damage_cer"], dd.fields["density_cer"]
    floor = -T * (1 - np.clip(D, 0, 1))
    worst = min(worst, float(np.min(p - floor)))
    resid = max(resid, float(np.max(np.abs(p - np.maximum(p_poly(rho), floor)))))
    pmax = max(pmax, float(np.max(np.abs(p))))
    on_floor += int(np.sum((np.abs(p - floor) <= 1e-12 * T) & (D < 1) & (p_poly(rho) < floor)))
    pmin_on = min(pmin_on, float(np.min(p)))
C.check(worst >= -1e-12 * T, f"with the limit: pressure_cer >= -T (1 - D) in every cell of every dump (min p + T (1 - D) = {worst:.3e} Pa)")
C.check(resid <= 1e-12 * pmax, f"pressure_cer = max(p_poly(rho), -T (1 - D)): max residual {resid:.3e} Pa of max |p| {pmax:.4e}")

# 2. it acts, and the test can fail
C.check(on_floor > 0, f"the floor binds: {on_floor} cell-dumps lie on -T (1 - D) with the EOS below it")
C.check(pmin_on < -0.5 * T, f"the ceramic still holds tension: min pressure {pmin_on:.4e} Pa (T = {T:.3e})")
pmin_off = min(float(np.min(dd.fields["pressure_cer"])) for dd in s_off)
below = sum(int(np.sum(dd.fields["pressure_cer"] < -T * (1 - np.clip(dd.fields["damage_cer"], 0, 1)))) for dd in s_off)
C.check(pmin_off < -T, f"without the limit the tension goes below -T: min pressure {pmin_off:.4e} Pa = {pmin_off / T:.2f} T "
        f"({below} cell-dumps below -T (1 - D))")
Dmax_on, Dmax_off = float(np.max(d_on.fields["damage_cer"])), float(np.max(d_off.fields["damage_cer"]))
print(f"  final largest damage: {Dmax_on:.4f} with the limit, {Dmax_off:.4f} without")

# 3. energy
for name, d in (("with the limit", d_on), ("without", d_off)):
    drift, bw = energy_drift(d)
    C.check(drift <= 1e-10 * bw, f"{name}: total - boundary_work constant: drift {drift:.3e} J/m^2 of {bw:.4e} put in ({drift / bw:.1e})")

# 4. ranks
d2, _ = sr.run(PULL, nranks=2, name="jh2t-on")
diff = sr.differing_fields(d_on, d2)
C.check(not diff, f"with the limit: 1 and 2 ranks bitwise identical (differing: {diff})")
ckpt = sr.tmpfile("jh2t.ckpt.h5")
sr.run(PULL + ["-sabot_max_steps", "120", "-sabot_checkpoint", ckpt], name="jh2t-half")
dr, _ = sr.run(PULL + ["-sabot_restart", ckpt], nranks=2, name="jh2t-restart")
diff = sr.differing_fields(d_on, dr)
C.check(not diff and dr.step == d_on.step, f"restart at step 120 (1 -> 2 ranks) ends bitwise as the straight run, step {dr.step} "
        f"(differing: {diff})")

# no tension, no change: test_jh2_bulking's piston into the ceramic, with and without the limit
PISTON = block(200, 0.02, 1.2e-6) + ["-sabot_bc_xlo", "velocity", "-sabot_bc_xlo_velocity", "1500"]
da, _ = sr.run(PISTON, name="jh2t-piston-on")
db, _ = sr.run(PISTON + OFF, name="jh2t-piston-off")
diff = sr.differing_fields(da, db)
C.check(not diff and float(np.min(da.fields["pressure_cer"])) > -T,
        f"in compression (piston at 1500 m/s) the limit changes nothing: bitwise identical (differing: {diff}; min p {float(np.min(da.fields['pressure_cer'])):.3e} Pa)")
print(f"  runtime {time.time() - T0:.1f} s")
C.finish()

#!/usr/bin/python3
"""JH-2 bulking pressure through the driver (-<m>_jh_beta with -<m>_eos_type polynomial).

Problem: 1D planar, 200 cells on [0, 20] mm, the ILLUSTRATIVE ceramic of
tests/verification/jh2_illustrative.opts (polynomial EOS rho0 = 3200 kg/m^3, K1 = 200 GPa,
K2 = -100 GPa, K3 = 500 GPa, Gamma0 = 0; the JH-2 strength set of tests/unit/test_strength.cpp;
not a cited material) at rest, driven by a piston at 1500 m/s on the low-x face (-sabot_bc_xlo
velocity) to t = 1.2 us (the wave is then at ~15 mm): the elastic precursor exceeds the HEL, the
ceramic flows behind it and damages (D ~ 0.03 in the plateau).

What the formula itself must satisfy (the energy balance of Johnson & Holmquist 1994's formula, on a
prescribed damage path; dp only grows; beta = 0 gives none) is tested in the unit test
(tests/unit/test_strength.cpp, JohnsonHolmquist.BulkingEnergyBalanceOnADamagePath). Here, the
coupling in the code:
 1. beta = 0, given or not, is today's code: final dumps bitwise identical, no bulking_cer dataset;
 2. beta = 1: the dump has bulking_cer; it is >= 0 everywhere, exactly 0 where the ceramic has no
    damage (ahead of the wave), and > 0 wherever the damage exceeds 1e-3;
 3. the ceramic's pressure is its EOS pressure plus its bulking pressure: pressure_cer -
    p_poly(density_cer) - bulking_cer within 1e-12 of the largest |p| (round-off; Gamma0 = 0 so p
    does not depend on sie); the bulking is 1 % of the plateau pressure or more (it acts);
 4. energy: total - boundary_work constant to 1e-12 of the energy put in (the bulking pressure
    does its work through the ordinary p dV: nothing is created), with and without bulking;
 5. the state field travels like eqps and damage: 1 and 2 ranks give bitwise the same final state
    (its ghosts are exchanged), and a restart from a checkpoint at step 130 ends bitwise where the
    straight run does (the checkpoint holds bulk_cer); restarting a bulking checkpoint without
    -cer_jh_beta fails (the problem options differ);
 6. bulking is a JH-2 option that needs the polynomial EOS: -cer_jh_beta 0.5 with
    -cer_eos_type linear_elastic stops with a message naming both options (more bad input in
    test_strength_bad_input.py).
Numbers (plateau pressure with and without bulking, the largest bulking pressure and damage) are
printed.

Run: cd /work/main && SABOT=build/sabot /usr/bin/python3 tests/verification/test_jh2_bulking.py
"""
import os
import time

import numpy as np

import sabot_run as sr
from jh2_ceramic import block, p_poly

T0 = time.time()
C = sr.Checks()
BASE = block(200, 0.02, 1.2e-6) + ["-sabot_bc_xlo", "velocity", "-sabot_bc_xlo_velocity", "1500"]
BULK = ["-cer_jh_beta", "1"]



def energy_drift(d):
    h = sr.read_history(d.history)
    tmb = h["total_minus_boundary_work"]
    return float(np.max(np.abs(tmb - tmb[0]))), float(np.max(np.abs(h["boundary_work"])))


# 1. beta = 0 is today's behaviour
d0, _ = sr.run(BASE, name="jh2-none", history=True)
d0b, _ = sr.run(BASE + ["-cer_jh_beta", "0"], name="jh2-beta0")
diff = sr.differing_fields(d0, d0b)
C.check(not diff and "bulking_cer" not in d0b.fields,
        f"-cer_jh_beta 0 is the default: final dumps bitwise identical (differing: {diff}), no bulking_cer dataset")
C.check(float(np.max(d0.fields["damage_cer"])) > 0.01, f"the ceramic damages (max D {float(np.max(d0.fields['damage_cer'])):.4f})")

# 2.-3. beta = 1
d1, _ = sr.run(BASE + BULK, name="jh2-beta1", history=True)
F = d1.fields
dp, D = F.get("bulking_cer"), F["damage_cer"]
C.check(dp is not None, "beta = 1: the dump has bulking_cer")
if dp is None:
    C.finish()
C.check(float(np.min(dp)) >= 0, f"bulking pressure >= 0 (min {float(np.min(dp)):.3e} Pa)")
C.check(bool(np.all(dp[D == 0] == 0)) and int(np.sum(D == 0)) > 10,
        f"no bulking where there is no damage ({int(np.sum(D == 0))} undamaged cells; max dp there {float(np.max(dp[D == 0], initial=0)):.3e})")
C.check(bool(np.all(dp[D > 1e-3] > 0)), f"bulking wherever D > 1e-3 ({int(np.sum(D > 1e-3))} cells; min dp there "
        f"{float(np.min(dp[D > 1e-3])):.3e} Pa)")
pc = F["pressure_cer"]
resid = float(np.max(np.abs(pc - p_poly(F["density_cer"]) - dp)))
C.check(resid <= 1e-12 * float(np.max(np.abs(pc))), f"pressure_cer = p_poly(rho) + bulking_cer: max residual {resid:.3e} Pa "
        f"(max |p| {float(np.max(np.abs(pc))):.4e})")
plateau = slice(20, 100)   # 2-10 mm: behind the wave (at ~15 mm), away from the piston's start-up cells
p0, p1 = float(np.median(d0.fields["pressure_cer"][plateau])), float(np.median(pc[plateau]))
C.check(float(np.median(dp[plateau])) > 0.01 * p1,
        f"the bulking acts: median bulking {float(np.median(dp[plateau])):.4e} Pa in the plateau of {p1:.4e} Pa "
        f"(without: {p0:.4e} Pa; median D {float(np.median(D[plateau])):.4f}, without {float(np.median(d0.fields['damage_cer'][plateau])):.4f})")
print(f"  largest bulking pressure {float(np.max(dp)):.4e} Pa, largest damage {float(np.max(D)):.4f}")

# 4. energy
for name, d in (("beta = 0", d0), ("beta = 1", d1)):
    drift, bw = energy_drift(d)
    C.check(drift <= 1e-12 * bw, f"{name}: total - boundary_work constant: drift {drift:.3e} J/m^2 of {bw:.4e} put in")

# 5. ranks and restart
d2, _ = sr.run(BASE + BULK, nranks=2, name="jh2-beta1")
diff = sr.differing_fields(d1, d2)
C.check(not diff, f"beta = 1: 1 and 2 ranks bitwise identical (differing: {diff})")
ckpt = sr.tmpfile("jh2-beta1.ckpt.h5")
sr.run(BASE + BULK + ["-sabot_max_steps", "130", "-sabot_checkpoint", ckpt], name="jh2-half")
dr, _ = sr.run(BASE + BULK + ["-sabot_restart", ckpt], nranks=2, name="jh2-restart")
diff = sr.differing_fields(d1, dr)
C.check(not diff and dr.step == d1.step, f"restart at step 130 (1 -> 2 ranks) ends bitwise as the straight run, step {dr.step} "
        f"(differing: {diff})")
_, p = sr.run(BASE + ["-sabot_restart", ckpt], name="jh2-restart-nobulk", check=False)
C.check(p.returncode != 0 and "-<material>_jh_beta" in p.stdout + p.stderr,
        f"a bulking checkpoint restarted without -cer_jh_beta fails (exit {p.returncode}) with a message naming jh_beta")

# 6. bulking needs the polynomial EOS
_, p = sr.run(BASE + BULK[:1] + ["0.5", "-cer_eos_type", "linear_elastic", "-cer_eos_bulk_modulus", "200e9"], name="jh2-le", check=False)
text = p.stdout + p.stderr
want = ["-cer_jh_beta", "-cer_eos_type polynomial", "linear_elastic"]
C.check(p.returncode != 0 and all(w in text for w in want), f"-cer_jh_beta with linear_elastic: refused (exit {p.returncode}), message names {want}")
print(f"  runtime {time.time() - T0:.1f} s")
C.finish()

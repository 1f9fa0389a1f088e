"""The illustrative JH-2 ceramic of tests/verification/jh2_illustrative.opts (not a cited material),
shared by test_jh2_bulking and test_jh2_tension: its constants read from that file, the closed-form
polynomial pressure, and a 1D block of it filling the grid (material "cer", body "b")."""
import os

import numpy as np

import sabot_run as sr

OPTS = "tests/verification/jh2_illustrative.opts"


def _constants():
    vals = {}
    with open(os.path.join(sr.ROOT, OPTS)) as f:
        for ln in f:
            parts = ln.split()
            if len(parts) == 2 and parts[0].startswith("-") and not ln.startswith("#"):
                vals[parts[0][1:]] = parts[1]
    return (float(vals["eos_rho0"]), float(vals["eos_K1"]), float(vals["eos_K2"]), float(vals["eos_K3"]),
            float(vals["jh_T"]))


RHO0, K1, K2, K3, T = _constants()  # kg/m^3, Pa, Pa, Pa, Pa


def p_poly(rho):
    """p(rho) of the polynomial EOS with Gamma0 = 0: K1 mu + K2 mu^2 + K3 mu^3 in compression, K1 mu in tension."""
    mu = rho / RHO0 - 1
    return np.where(mu > 0, mu * (K1 + mu * (K2 + mu * K3)), K1 * mu)


def block(ncells, length, tmax):
    """Options for a 1D grid of ncells over [0, length] m filled with the ceramic at rest, to tmax s."""
    return (["-sabot_dim", "1", "-da_grid_x", str(ncells), "-sabot_xmin", "0", "-sabot_xmax", str(length),
             "-sabot_max_time", str(tmax), "-sabot_materials", "cer", "-prefix_push", "cer_"] + sr.opts_file(OPTS) +
            ["-prefix_pop", "-sabot_bodies", "b", "-b_shape", "all", "-b_material", "cer", "-b_density", str(RHO0)])

#!/usr/bin/python3
"""Bad input stops before any work is done, with a message that names the option and what is
allowed, a non-zero exit code, no crash, and no output file left behind; a physical failure stops
with the cell, the time and the state. Each case runs the Sod problem with one thing wrong."""
import os
import sabot_run as sr

C = sr.Checks()
SOD = sr.opts_file("options/problems/sod.opts")


def bad(name, extra, must_contain, nranks=1, base=SOD):
    out = sr.tmpfile(f"bad-{name}.h5")
    series = sr.tmpfile(f"bad-{name}-series.h5")
    args = base + ["-sabot_view", "hdf5:" + series] + extra
    d, p = sr.run(args, nranks=nranks, name="bad-" + name, check=False)
    text = p.stdout + p.stderr
    crashed = any(s in text for s in ("Segmentation", "signal", "SIGSEGV", "Caught signal"))
    C.check(p.returncode != 0, f"{name}: non-zero exit ({p.returncode})")
    C.check(not crashed, f"{name}: no crash or signal in the output")
    missing = [m for m in must_contain if m not in text]
    C.check(not missing, f"{name}: message names {must_contain}" + (f" (missing {missing})" if missing else ""))
    leftovers = [f for f in (out, series) if os.path.exists(f)]
    C.check(not leftovers, f"{name}: no output file left ({leftovers})")


bad("unknown_eos", ["-gas_eos_type", "ideal_gass"], ["-gas_eos_type", "ideal_gas", "stiffened_gas", "mie_gruneisen"])
bad("negative_density", ["-right_density", "-0.125"], ["-right_density", "> 0"])
bad("body_outside", ["-right_shape", "sphere", "-right_center", "5,0,0", "-right_radius", "0.1"], ["'right'", "outside the grid"])
bad("missing_materials", ["-sabot_materials", ""], ["-sabot_materials"], base=["-sabot_dim", "1", "-sabot_max_time", "0.1"])
bad("misspelt_option", ["-sabot_cfll", "0.5"], ["-sabot_cfll", "Unused"])
bad("bad_boundary", ["-sabot_bc_xlo", "wall"], ["-sabot_bc_xlo", "reflect", "outflow", "periodic"])
bad("bad_viewer", ["-sabot_view", "png:" + sr.tmpfile("bad.png")], ["-sabot_view", "hdf5", "vtk"])
bad("cfl_range", ["-sabot_cfl", "1.5"], ["-sabot_cfl", "(0, 1]"])
bad("heat_flux_range", ["-sabot_heat_flux", "0.5"], ["-sabot_heat_flux", "[0, 0.25]"])
bad("body_without_material", ["-sabot_bodies", "left,right,extra", "-extra_shape", "all"], ["-extra_material"])
bad("void_open_range", ["-sabot_void_open_fraction", "-0.1"], ["-sabot_void_open_fraction", "[0, 1]"])
bad("q_limiter_unknown", ["-sabot_q_limiter", "vanleer"], ["-sabot_q_limiter", "none", "christensen"])
bad("parallel_unknown_eos", ["-gas_eos_type", "tabular_x"], ["-gas_eos_type", "ideal_gas"], nranks=2)

# A physical failure: a violent collision with no artificial viscosity and a Courant number of 1
# drives a cell to a negative volume or a non-physical state; the run must stop and say where.
d, p = sr.run(SOD + ["-right_velocity", "-300,0,0", "-left_velocity", "300,0,0", "-sabot_q_quadratic", "0",
                     "-sabot_q_linear", "0", "-sabot_cfl", "1", "-sabot_predictor", "0"], name="phys-fail", check=False)
text = p.stdout + p.stderr
C.check(p.returncode != 0, f"physical failure: non-zero exit ({p.returncode})")
C.check("physical failure in the step ending at step" in text and "cell (" in text and "time" in text,
        "physical failure: message gives the step, time and cell")
C.finish()

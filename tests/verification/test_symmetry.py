#!/usr/bin/python3
"""Symmetry preservation: a symmetric problem must stay symmetric.

Problems: ideal gas gamma = 1.4, rho = 1, p = 1 at rest, with a high-pressure region (p = 10, same
density) of radius 0.3 centred at the origin; all walls reflect.
1. 2D planar, [-1,1]^2, 40 x 40, 100 steps (t ~ 0.82 s: the blast has reflected off the walls and
   re-converged, so the wall boundary conditions on all four sides are exercised).
2. 3D, [-1,1]^3, 16^3, 60 steps.
The initial state (sub-cell sampled volume fractions of a sphere centred on a grid vertex) has the
full symmetry of the square/cube: mirrors x -> -x, y -> -y (z -> -z) and the exchange of axes.

Mirror symmetry (asserted to 1e-12 relative to max |rho| and max |v|): every operation of the
scheme is mirror-equivariant in exact arithmetic. It is not bitwise in floating point: the cell
coordinates -1 + (i + 1/2) h are not exactly antisymmetric, sums are done in a fixed index order and
upwind choices depend on the sign of a flux, so the mirror images differ by round-off that grows
slowly with the step count (a few 1e-15 after 100 steps). 1e-12 is round-off with ample margin; a
sign or indexing error at a wall or in one sweep direction gives O(1e-3) or more. Checks:
rho(x,y) = rho(-x,y) = rho(x,-y); vx odd in x and even in y; vy odd in y and even in x (3D likewise
for each axis).

Transposition (exchange of axes, rho(x,y) = rho(y,x), vx(x,y) = vy(y,x)): NOT preserved to round-off,
and not expected to be, at any step count. The Lagrangian step is unsplit and symmetric, but the
remap is directionally split and alternates the sweep order (x then y on even steps, y then x on odd
steps). The transposed problem would be swept y-x, x-y, ...: after one step the two differ by the
commutator of the x and y remaps, O(dt^2) locally, and pairing the steps (Strang-like) cancels only
the leading part, so even after an even number of steps the asymmetry is a truncation error
(measured: ~1e-3 relative at 99, 100 and 101 steps, max norm, concentrated at the shocks). What must
hold is that it is a truncation error, i.e. that it vanishes under refinement: the L1 norm of
rho(x,y) - rho(y,x) at t = 0.4 s on 40^2 and 80^2 grids must fall by a factor >= 1.5 (a splitting
error of a first-order-accurate-at-shocks solution falls like h, i.e. a factor ~2; a transposition
bug, e.g. a wrong cell width or stride in one direction, does not fall). The values are printed.
In 3D the axis permutations are likewise only measured (printed), at the same level.

3. With -sabot_remap_symmetric each step's remap is the mean over every sweep order (2 in 2D, 6 in
3D), each from the same Lagrangian state, so the scheme is invariant under every exchange of axes
and the transposition symmetry must hold to round-off as the mirrors do. Problems: the gas blast
above (2D and 3D, all exchanges of axes), the blast with a second material in a sphere on the
diagonal (mixed cells: Youngs' interfaces and the per-material means), and an OFHC copper sphere
(Johnson-Cook strength) imploding into void at 200 m/s (the deviatoric stress, eqps and void).
Bounds: 1e-12 for the gases, as the mirrors. The copper implosion amplifies round-off (its mirror
symmetry is 5e-13 in 2D and 4e-12 in 3D with the option, 1.2e-8 in 3D without): 1e-9; without the
option its splitting error grows there to O(1) (0.6 of max rho in 2D), which is printed. Mass to
1e-12 and total energy to 1e-12 relative (the kinetic energy the mean velocity loses goes to the
internal energy; in the copper runs, whose remap loses the kinetic energy of the cells a sweep
empties with either order, with -sabot_ke_fix_emptied), and the 2D two-material run bitwise the same
on 1 and 3 ranks.
"""
import time

import numpy as np

from sabot_run import Checks, differing_fields, run

T0 = time.time()
C = Checks()
GAS = ["-sabot_materials", "gas", "-gas_eos_type", "ideal_gas", "-gas_eos_gamma", "1.4"]


def problem(dim, n, steps=None, tend=100.0):
    o = ["-sabot_dim", str(dim)]
    for a in "xyz"[:dim]:
        o += [f"-da_grid_{a}", str(n), f"-sabot_{a}min", "-1", f"-sabot_{a}max", "1",
              f"-sabot_bc_{a}lo", "reflect", f"-sabot_bc_{a}hi", "reflect"]
    o += ["-sabot_max_time", repr(tend)] + (["-sabot_max_steps", str(steps)] if steps is not None else [])
    return o + GAS + ["-sabot_bodies", "bg,hot",
                      "-bg_shape", "all", "-bg_material", "gas", "-bg_density", "1", "-bg_pressure", "1",
                      "-hot_shape", "sphere", "-hot_center", "0,0,0", "-hot_radius", "0.3", "-hot_material", "gas",
                      "-hot_density", "1", "-hot_pressure", "10"]


def rel(a, b, scale):
    return float(np.abs(a - b).max() / scale)


# 1. 2D
for steps in (99, 100, 101):
    d, _ = run(problem(2, 40, steps), name=f"sym2d-{steps}")
    r, vx, vy = d.fields["density"], d.fields["vx"], d.fields["vy"]  # (ny, nx)
    rs, vs = float(np.abs(r).max()), float(max(np.abs(vx).max(), np.abs(vy).max()))
    tr, tv = rel(r.T, r, rs), rel(vy.T, vx, vs)
    print(f"  (info) 2D, {steps} steps, t = {d.time:.4f} s: transpose asymmetry rho {tr:.3e}, vx vs vy^T {tv:.3e} "
          f"(relative to max rho {rs:.3f}, max |v| {vs:.3f})")
    if steps != 100:
        continue
    C.check(rel(r[:, ::-1], r, rs) <= 1e-12, f"2D: rho(x,y) vs rho(-x,y): {rel(r[:, ::-1], r, rs):.3e} <= 1e-12")
    C.check(rel(r[::-1, :], r, rs) <= 1e-12, f"2D: rho(x,y) vs rho(x,-y): {rel(r[::-1, :], r, rs):.3e} <= 1e-12")
    e = max(rel(-vx[:, ::-1], vx, vs), rel(vx[::-1, :], vx, vs))
    C.check(e <= 1e-12, f"2D: vx odd in x, even in y: {e:.3e} <= 1e-12")
    e = max(rel(-vy[::-1, :], vy, vs), rel(vy[:, ::-1], vy, vs))
    C.check(e <= 1e-12, f"2D: vy odd in y, even in x: {e:.3e} <= 1e-12")
    C.check(np.abs(vx).max() > 0.1, f"2D: the flow is not trivial (max |vx| = {np.abs(vx).max():.3f})")

# transposition asymmetry is a truncation (splitting) error: it must fall under refinement
l1t = {}
for n in (40, 80):
    d, _ = run(problem(2, n, tend=0.4), name=f"symref{n}")
    r = d.fields["density"]
    l1t[n] = float(np.abs(r.T - r).mean())
    print(f"  (info) 2D {n}^2 at t = {d.time:.3f} s ({d.step} steps): L1 |rho - rho^T| = {l1t[n]:.3e}, "
          f"max {np.abs(r.T - r).max():.3e}")
C.check(l1t[40] / l1t[80] >= 1.5,
        f"2D transpose asymmetry falls under refinement: L1 40^2 / 80^2 = {l1t[40]:.3e} / {l1t[80]:.3e} "
        f"= {l1t[40] / l1t[80]:.2f} >= 1.5")

# 2. 3D
d, _ = run(problem(3, 16, 60), name="sym3d")
r = d.fields["density"]  # (nz, ny, nx)
v = [d.fields["vx"], d.fields["vy"], d.fields["vz"]]
rs, vs = float(np.abs(r).max()), float(max(np.abs(a).max() for a in v))
print(f"  (info) 3D, {d.step} steps, t = {d.time:.4f} s, max rho {rs:.3f}, max |v| {vs:.3f}")
flip = {0: lambda a: a[:, :, ::-1], 1: lambda a: a[:, ::-1, :], 2: lambda a: a[::-1, :, :]}  # mirror x, y, z
for ax in range(3):
    name = "xyz"[ax]
    e = rel(flip[ax](r), r, rs)
    C.check(e <= 1e-12, f"3D: rho mirror {name} -> -{name}: {e:.3e} <= 1e-12")
    ev = 0.0
    for c in range(3):
        sign = -1.0 if c == ax else 1.0
        ev = max(ev, rel(sign * flip[ax](v[c]), v[c], vs))
    C.check(ev <= 1e-12, f"3D: velocity parity under mirror {name} (v{name} odd, others even): {ev:.3e} <= 1e-12")
# permutations of the axes: measured only (split remap, see the docstring)
pxy = rel(np.transpose(r, (0, 2, 1)), r, rs)
pyz = rel(np.transpose(r, (1, 0, 2)), r, rs)
pxz = rel(np.transpose(r, (2, 1, 0)), r, rs)
print(f"  (info) 3D axis-exchange asymmetry of rho: x<->y {pxy:.3e}, y<->z {pyz:.3e}, x<->z {pxz:.3e}")
vxy = rel(np.transpose(v[1], (0, 2, 1)), v[0], vs)
print(f"  (info) 3D vx(x,y,z) vs vy(y,x,z): {vxy:.3e}")

# 3. -sabot_remap_symmetric: the mean over every sweep order
SYM = ["-sabot_remap_symmetric"]


def exchanges(d, dim):
    """Largest relative change of rho and of the velocity field under each exchange of two axes."""
    r = d.fields["density"]
    v = [d.fields[f"v{a}"] for a in "xyz"[:dim]]
    rs, vs = float(np.abs(r).max()), float(max(np.abs(a).max() for a in v))
    out = {}
    if dim == 2:
        out["x<->y"] = (rel(r.T, r, rs), max(rel(v[1].T, v[0], vs), rel(v[0].T, v[1], vs)))
        return out
    for (p, q), perm in {(0, 1): (0, 2, 1), (1, 2): (1, 0, 2), (0, 2): (2, 1, 0)}.items():
        ev = max(rel(np.transpose(v[q], perm), v[p], vs), rel(np.transpose(v[p], perm), v[q], vs))
        out[f"{'xyz'[p]}<->{'xyz'[q]}"] = (rel(np.transpose(r, perm), r, rs), ev)
    return out


def drift(d, key):
    import csv
    rows = list(csv.DictReader(open(d.history)))
    a, b = float(rows[0][key]), float(rows[-1][key])
    return abs(b - a) / abs(a)


def conservation(d, ref, label, opts):
    for key in ("mass", "total"):
        e, eref = drift(d, key), drift(ref, key)
        if key == "total" and eref > 1e-12:
            # with void every remap loses the kinetic energy of the cells a sweep empties (README, Known
            # defects: 4.9e-10 / 1.2e-9 here with the alternating order, 4.9e-10 / 4.2e-9 with the mean
            # of the orders); -sabot_ke_fix_emptied gives it to the other cell, and then the mean must
            # conserve the energy to round-off as well
            de, _ = run(opts + SYM + ["-sabot_ke_fix_emptied"], name="symmetric-emptied", history=True)
            e2 = drift(de, key)
            print(f"  (info) {label}: total energy drift {e:.2e} (alternating order {eref:.2e}), the known leak at emptied cells")
            C.check(e2 <= 1e-12, f"{label}, -sabot_ke_fix_emptied: total energy drift {e2:.2e} <= 1e-12")
        else:
            C.check(e <= 1e-12, f"{label}: {key} drift {e:.2e} <= 1e-12 (alternating order {eref:.2e})")


def two_material(dim, n, steps):
    c = "0.6,0.6,0.6" if dim == 3 else "0.6,0.6,0"
    o = problem(dim, n, steps)
    o[o.index("-sabot_materials") + 1] = "gas,heavy"
    o[o.index("-sabot_bodies") + 1] = "bg,hot,blob"
    return o + ["-heavy_eos_type", "ideal_gas", "-heavy_eos_gamma", "1.67", "-blob_shape", "sphere", "-blob_center", c,
                "-blob_radius", "0.25", "-blob_material", "heavy", "-blob_density", "5", "-blob_pressure", "1"]


def copper(dim, n, steps):
    o = ["-sabot_dim", str(dim), "-sabot_max_steps", str(steps), "-sabot_max_time", "1"]
    for a in "xyz"[:dim]:
        o += [f"-da_grid_{a}", str(n), f"-sabot_{a}min", "-0.008", f"-sabot_{a}max", "0.008",
              f"-sabot_bc_{a}lo", "reflect", f"-sabot_bc_{a}hi", "reflect"]
    return o + ["-sabot_materials", "cu", "-prefix_push", "cu_", "-options_file", "options/materials/copper_ofhc_jc.opts",
                "-prefix_pop", "-sabot_bodies", "ball", "-ball_shape", "sphere", "-ball_center", "0,0,0",
                "-ball_radius", "0.005", "-ball_material", "cu", "-ball_radial_velocity", "-200"]


for label, opts, dim, tol in (("gas blast 2D 40^2, 100 steps", problem(2, 40, 100), 2, 1e-12),
                              ("gas blast 3D 16^3, 60 steps", problem(3, 16, 60), 3, 1e-12),
                              ("two gases 2D 40^2, 100 steps", two_material(2, 40, 100), 2, 1e-12),
                              ("two gases 3D 16^3, 60 steps", two_material(3, 16, 60), 3, 1e-12),
                              ("copper implosion 2D 40^2, 150 steps", copper(2, 40, 150), 2, 1e-9),
                              ("copper implosion 3D 16^3, 60 steps", copper(3, 16, 60), 3, 1e-9)):
    t0 = time.time()
    d, _ = run(opts + SYM, name="symmetric", history=True)
    t1 = time.time()
    ref, _ = run(opts, name="alternating", history=True)
    t2 = time.time()
    ex, exref = exchanges(d, dim), exchanges(ref, dim)
    C.check(min(max(a, b) for a, b in exref.values()) > 1e-5,
            f"{label}: the alternating order breaks the exchange symmetry by more than round-off "
            f"(smallest {min(max(a, b) for a, b in exref.values()):.2e} > 1e-5), so the option is seen to act")
    for k, (er, ev) in ex.items():
        C.check(max(er, ev) <= tol, f"{label}, -sabot_remap_symmetric: rho and velocity under {k}: {er:.2e}, {ev:.2e} <= {tol:g} "
                f"(alternating order: {exref[k][0]:.2e}, {exref[k][1]:.2e})")
    conservation(d, ref, f"{label}, -sabot_remap_symmetric", opts)
    if "eqps_cu" in d.fields:
        C.check(d.fields["eqps_cu"].max() > 0.1, f"{label}: the copper yields (max eqps {d.fields['eqps_cu'].max():.3f})")
    print(f"  (info) {label}: {d.step} steps in {t1 - t0:.2f} s with -sabot_remap_symmetric, {ref.step} in {t2 - t1:.2f} s without")

d1, _ = run(two_material(2, 40, 100) + SYM, name="sym-n1")
d3, _ = run(two_material(2, 40, 100) + SYM, nranks=3, name="sym-n3")
bad = differing_fields(d1, d3)
C.check(not bad, f"two gases 2D, -sabot_remap_symmetric: final fields bitwise equal on 1 and 3 ranks (differing: {bad or 'none'})")

print(f"runtime {time.time() - T0:.1f} s")
C.finish()

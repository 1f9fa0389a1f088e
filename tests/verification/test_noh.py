#!/usr/bin/python3
"""Noh (1987) implosion: planar (1D), cylindrical (2D planar quarter), spherical (2D r-z quarter and
3D octant), from options/problems/noh_*.opts.

Problem: ideal gas gamma = 5/3, rho0 = 1, p = 0 (sie = 0), velocity -1 towards the plane / axis /
centre, reflecting symmetry planes through the centre, outflow at the far sides, t = 0.6.
Exact (tests/exact/noh.py): a shock at R = (gamma-1)/2 t = 0.2; behind it gas at rest with
rho = 4^j (4, 16, 64 for j = 1, 2, 3), e = 1/2; ahead of it rho = (1 + t/r)^(j-1) (4^(j-1) at R).

Also (below): Noh's artificial heat flux (-sabot_heat_flux) on the 3D and r-z leads; 1D cylindrical and spherical runs with both forms of the viscosity on the radial axis
(-sabot_q_tensor), the r-z case with the tensor form, and the Cartesian cylindrical case with
Christensen's limiter (-sabot_q_limiter christensen), each against the default; and the order of
accuracy of the smooth convergent inflow ahead of the 1D shocks, with and without -sabot_swept_area.

Resolutions (each run well under the 90 s budget): 1D 200 cells, 2D 100^2, 3D 40^3 on [0,1]^d, i.e.
dx = 0.005, 0.01, 0.025 (40, 20 and 8 cells from the centre to the shock).

Measured quantities and why the tolerances are what they are
------------------------------------------------------------
* Plateau density: the mean over all cells with r in [0.06, 0.16].  r > 0.06 leaves out the
  start-up ("wall heating") region at the centre (the first cell in 1D, ~5 cells in 2D, 2 cells in
  3D); r < 0.16 stays >= 4 cells (1.6 cells in 3D, where the shock also sits ahead of 0.2) behind
  the shock.
  - j = 1: both states are uniform, so the only errors are the post-shock ringing of the
    q-captured shock (+-1 % cell to cell) and the wall heating, which the region leaves out:
    2 %.
  - j = 2, 3: the error is first order in dx and comes from the convergent pre-shock flow.  When
    the shock passes r (at t = 3r) the upstream density rho1 = (1 + t/r)^(j-1) has the gradient
    d ln rho1/dr = -(j-1) 0.75/r, so across a shock spread over w cells the upstream state the
    shock "sees" differs by (j-1) w dx 0.75/r, and the shocked gas (then at rest, so the error is
    frozen in) inherits that relative error.  With w = 2 (the planar shock width of this code)
    at the middle of the region (r = 0.11) that is (j-1) 13.6 dx/0.01 %, plus the 2 % of the
    planar case: 15.6 % (2D cylindrical), 29 % (r-z spherical), 70 % (3D, dx = 0.025 -- at 8
    cells to the shock the fixed-resolution bound says little; the convergence check below is the
    real test there).
  - Convergence: the plateau error must fall by a factor >= 1.5 when dx is halved (2D 50^2 ->
    100^2, 3D 20^3 -> 40^3): the scheme is first order at shocks (ratio 2), and a ratio well
    below that would mean an error that does not go away with resolution.
* Shock position: along radial line-outs (the axes and the diagonals), the outermost crossing of
  the density half way between the exact pre-shock value 4^(j-1) and that line-out's own plateau
  (median over r in [0.10, 0.17]); using its own plateau keeps the half-way level inside the jump
  where the plateau is low (on the 3D x axis it is ~34, below the exact half-way value 40).
  Bound: 2 cells (a shock spread over 2 cells puts its half-way point within ~1 cell either way)
  plus the lead that mass conservation demands from the measured plateau deficit delta: the swept
  mass needs a shocked volume larger by ~delta, i.e. a shock further out by R delta / j.
* Isotropy (2D cylindrical): the plateau along the x axis and along the diagonal within 5 % of
  each other (the grid-alignment part of the first-order error, a fraction of the 15.6 % budget),
  the shock positions within 1 cell of each other.

Run: cd /work/main && SABOT=build/sabot /usr/bin/python3 tests/verification/test_noh.py
"""
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sabot_run import Checks, differing_fields, opts_file, run  # noqa: E402
from exact import noh  # noqa: E402

GAMMA = 5.0 / 3.0
T = 0.6
R_EXACT = noh.shock_radius(T, GAMMA)          # 0.2
PLATEAU = (0.06, 0.16)
LINE_PLATEAU = (0.10, 0.17)

C = Checks()


def solve(prob, n, dim, extra=()):
    """Run options/problems/PROB.opts on n^dim cells, with further options extra."""
    opts = opts_file(f"options/problems/{prob}.opts") + ["-da_grid_x", str(n)]
    if dim > 1:
        opts += ["-da_grid_y", str(n)]
    if dim > 2:
        opts += ["-da_grid_z", str(n)]
    opts += list(extra)
    t0 = time.time()
    d, _ = run(opts, name="-".join([prob, str(n)] + [e.strip("-") for e in extra]))
    print(f"# {prob} {n}^{dim}{' ' + ' '.join(extra) if extra else ''}: {d.step} steps, {time.time() - t0:.1f} s")
    return d


def radius(d):
    rho = d.fields["density"]
    if rho.ndim == 1:
        return np.abs(d.x)
    if rho.ndim == 2:
        X, Y = np.meshgrid(d.x, d.y)
        return np.hypot(X, Y)
    Z, Y, X = np.meshgrid(d.z, d.y, d.x, indexing="ij")
    return np.sqrt(X * X + Y * Y + Z * Z)


def lineouts(d):
    """name -> (r, density) along the axes and diagonals through the centre."""
    rho, x = d.fields["density"], d.x
    n = len(x)
    if rho.ndim == 1:
        return {"x": (x, rho)}
    if rho.ndim == 2:
        return {"x axis (y=0 row)": (x, rho[0, :]), "y axis (x=0 column)": (d.y, rho[:, 0]),
                "diagonal": (np.sqrt(2) * x, rho[np.arange(n), np.arange(n)])}
    i = np.arange(n)
    return {"x axis": (x, rho[0, 0, :]), "face diagonal (y=z)": (np.sqrt(2) * x, rho[0, i, i]),
            "body diagonal": (np.sqrt(3) * x, rho[i, i, i])}


def shock_position(r, rho, j):
    """Outermost crossing of half way between the exact pre-shock density and the local plateau."""
    m = (r > LINE_PLATEAU[0]) & (r < LINE_PLATEAU[1])
    plateau = float(np.median(rho[m]))
    half = 0.5 * (plateau + 4.0 ** (j - 1))
    k = np.where(rho > half)[0].max()
    return r[k] + (half - rho[k]) * (r[k + 1] - r[k]) / (rho[k + 1] - rho[k]), plateau


def plateau_mean(d):
    r = radius(d)
    m = (r > PLATEAU[0]) & (r < PLATEAU[1])
    return float(d.fields["density"][m].mean())


def case(label, prob, n, dim, j, tol_plateau, coarse=None):
    """Plateau, shock position (and convergence from a run at n/2 when coarse is given)."""
    rho_s = 4.0 ** j
    d = solve(prob, n, dim)
    dx = d.x[1] - d.x[0]
    mean = plateau_mean(d)
    dev = abs(mean - rho_s) / rho_s
    C.check(dev <= tol_plateau,
            f"{label}: plateau density (cells with {PLATEAU[0]} < r < {PLATEAU[1]}) {mean:.3f}, "
            f"exact {rho_s:g}: deviation {100 * dev:.1f} % <= {100 * tol_plateau:.1f} %")
    if coarse is not None:
        dc = solve(prob, coarse, dim)
        mc = plateau_mean(dc)
        ratio = abs(mc - rho_s) / max(abs(mean - rho_s), 1e-12)
        C.check(ratio >= 1.5,
                f"{label}: plateau converges: error {abs(mc - rho_s):.3f} at {coarse}^{dim} -> "
                f"{abs(mean - rho_s):.3f} at {n}^{dim}, ratio {ratio:.2f} >= 1.5 (first order: 2)")
    deficit = max(0.0, (rho_s - mean) / rho_s)
    bound = 2.0 + R_EXACT * deficit / j / dx
    res = {}
    for name, (r, rho) in lineouts(d).items():
        Rn, pl = shock_position(r, rho, j)
        cells = (Rn - R_EXACT) / dx
        res[name] = (Rn, pl)
        C.check(abs(cells) <= bound,
                f"{label}, {name}: shock at r = {Rn:.4f} (line-out plateau {pl:.2f}), exact "
                f"{R_EXACT:.4f}: {cells:+.2f} cells, |.| <= {bound:.2f} (2 + R*deficit/j/dx, "
                f"deficit {100 * deficit:.1f} %)")
    return d, res


# ---- planar, 1D, 200 cells -------------------------------------------------------------------
d1, _ = case("planar 1D 200", "noh_planar", 200, 1, 1, 0.02)
r = d1.x
m = (r > PLATEAU[0]) & (r < PLATEAU[1])
p_s = noh.post_shock(GAMMA, 1)[2]
pdev = np.abs(d1.fields["pressure"][m].mean() - p_s) / p_s
C.check(pdev <= 0.02, f"planar 1D 200: plateau pressure {d1.fields['pressure'][m].mean():.4f}, exact "
        f"{p_s:.4f}: {100 * pdev:.2f} % <= 2 %")
umax = np.abs(d1.fields["vx"][m]).max()
C.check(umax <= 0.02, f"planar 1D 200: plateau at rest, max |u| {umax:.2e} <= 0.02 (2 % of u0)")
pre = (r > 0.25) & (r < 0.35)
C.check(np.abs(d1.fields["density"][pre] - 1).max() < 0.01,
        f"planar 1D 200: pre-shock state undisturbed, max |rho - 1| "
        f"{np.abs(d1.fields['density'][pre] - 1).max():.2e} < 0.01")
print(f"# planar 1D: wall-heating cell rho[0] = {d1.fields['density'][0]:.3f} (exact 4)")

# ---- cylindrical and spherical, 1D (-sabot_geometry cylindrical|spherical), 200 cells --------
# The same j = 2, 3 flows without a second grid direction: what is left is the radial axis. With
# -sabot_q_tensor the viscosity on a radial axis has no hoop component; with the scalar form (the
# default: q times the volume change, which includes the hoop convergence u/r) the shocked gas is overheated
# in proportion to the shock's width over its radius and the shock leads by more. Measured (session 16,
# with the swept area, the 1D default since then): cylindrical +1.25 / +0.57 cells, spherical +2.18 /
# +0.84 cells, scalar / tensor; before the swept area +1.44 / +0.75 and +2.59 / +1.08.
# Bounds: the one cell with the tensor form, and its lead at most 0.6 of the scalar form's, so
# the option is seen to act.
lead1d = {}
for geom, j in (("cylindrical", 2), ("spherical", 3)):
    for qt in ("1", "0"):
        d = solve("noh_planar", 200, 1, ["-sabot_geometry", geom, "-sabot_q_tensor", qt])
        dx = d.x[1] - d.x[0]
        Rn, pl = shock_position(d.x, d.fields["density"], j)
        lead1d[geom, qt] = (Rn - R_EXACT) / dx
        print(f"# 1D {geom}, q_tensor {qt}: plateau {plateau_mean(d):.3f} (exact {4 ** j}), "
              f"shock {lead1d[geom, qt]:+.2f} cells")
    C.check(abs(lead1d[geom, "1"]) <= 1.0,
            f"{geom} 1D 200 (-sabot_q_tensor): shock {lead1d[geom, '1']:+.2f} cells from the exact r = {R_EXACT}, |.| <= 1")
    C.check(abs(lead1d[geom, "1"]) <= 0.6 * abs(lead1d[geom, "0"]),
            f"{geom} 1D 200: the hoop-free viscosity's lead {lead1d[geom, '1']:+.2f} cells <= 0.6 x the scalar "
            f"form's {lead1d[geom, '0']:+.2f}")

# ---- the smooth convergent inflow ahead of the shock, 1D cylindrical and spherical -----------
# Ahead of the shock the exact flow is smooth: u = -1, rho = (1 + t/r)^(j-1). A second-order scheme's
# error there must fall 4 times when dx is halved. With the flux A u dt a radial face counts the volume
# of a slab of its own area, not the volume it sweeps between r and r + u dt (A u dt (1 + u dt/(2r)) in
# a cylinder, A u dt (1 + u dt/r + (u dt)^2/(3r^2)) in a sphere), an error of order dt/r in each step's
# volume change that piles up as density in a convergent flow: first order (measured when this was
# written, 200 -> 400 cells: spherical 8.0e-4 -> 4.1e-4, cylindrical 2.0e-4 -> 1.0e-4).
# -sabot_swept_area (the 1D default since session 16) pushes and sweeps with the face's mean area over
# the step (spherical 5.3e-6 -> 1.3e-6, cylindrical 1.2e-6 -> 3.2e-7). Asserted: the mean |rho/rho_exact - 1| over
# 0.3 < r < 0.6 at t = 0.3 falls by at least 3 from 200 to 400 cells with it and is below 2e-5 at 200
# cells (40 times under the old flux's); without it, the old first order (ratio below 2.5) is seen; and
# with it total energy minus the boundary work stays constant to 1e-12 (the forces push with the area
# the fluxes sweep with, so p dV is still their work).
def smooth_error(geom, j, n, extra=()):
    t = 0.3
    d = solve("noh_planar", n, 1, ["-sabot_geometry", geom, "-sabot_max_time", str(t)] + list(extra))
    r = np.abs(d.x)
    sel = (r > 0.3) & (r < 0.6)
    return float(np.mean(np.abs(d.fields["density"][sel] / (1 + t / r[sel]) ** (j - 1) - 1)))


for geom, j in (("cylindrical", 2), ("spherical", 3)):
    e200, e400 = smooth_error(geom, j, 200), smooth_error(geom, j, 400)
    o200, o400 = (smooth_error(geom, j, n, ["-sabot_swept_area", "0"]) for n in (200, 400))
    print(f"# 1D {geom} smooth inflow: error {e200:.2e} -> {e400:.2e} (swept area), {o200:.2e} -> {o400:.2e} (A u dt)")
    C.check(e200 / e400 >= 3.0 and e200 <= 2e-5,
            f"{geom} 1D smooth inflow: error {e200:.2e} at 200 cells <= 2e-5, falls {e200 / e400:.2f} x to 400 >= 3 (second order)")
    C.check(o200 / o400 < 2.5 and o200 >= 40 * e200,
            f"{geom} 1D smooth inflow with -sabot_swept_area 0: {o200:.2e} -> {o400:.2e}, ratio {o200 / o400:.2f} < 2.5 "
            f"(first order), {o200 / e200:.0f} x the swept area's")
dh, _ = run(opts_file("options/problems/noh_planar.opts") + ["-sabot_geometry", "spherical", "-da_grid_x", "200"],
            name="noh-sph-energy", history=True)
hist = np.genfromtxt(dh.history, delimiter=",", names=True)
drift = np.abs(hist["total_minus_boundary_work"] - hist["total_minus_boundary_work"][0]).max() / hist["total"][0]
C.check(drift <= 1e-12, f"spherical 1D 200 (swept area): total energy - boundary work constant to {drift:.1e} <= 1e-12 of E0")
# the swept area reads each face's start-of-step velocity, ghosts included: the same on 3 ranks, bitwise
d3, _ = run(opts_file("options/problems/noh_planar.opts") + ["-sabot_geometry", "spherical", "-da_grid_x", "200"],
            nranks=3, name="noh-sph-energy")
diff = differing_fields(dh, d3)
C.check(not diff, f"spherical 1D 200 (swept area): 3 ranks bitwise equal to 1 rank (differing: {diff or 'none'})")

# ---- cylindrical, 2D planar quarter, 100^2 ---------------------------------------------------
d2, res2 = case("cylindrical 2D 100^2", "noh_cylindrical", 100, 2, 2, 0.156, coarse=50)
dx2 = d2.x[1] - d2.x[0]
(Ra, pa), (Rd, pd) = res2["x axis (y=0 row)"], res2["diagonal"]
C.check(abs(pa - pd) / (0.5 * (pa + pd)) <= 0.05,
        f"cylindrical 2D isotropy: plateau x axis {pa:.3f} vs diagonal {pd:.3f}: "
        f"{100 * abs(pa - pd) / (0.5 * (pa + pd)):.1f} % <= 5 %")
C.check(abs(Ra - Rd) <= dx2,
        f"cylindrical 2D isotropy: shock x axis {Ra:.4f} vs diagonal {Rd:.4f}: "
        f"{abs(Ra - Rd) / dx2:.2f} cells <= 1")
ra, rb = res2["x axis (y=0 row)"][0], res2["y axis (x=0 column)"][0]
# x and y are equivalent; only the x-then-y splitting order tells them apart (far below a cell)
C.check(abs(ra - rb) < 0.05 * dx2, f"cylindrical 2D: x and y axes agree: shock {ra:.5f} vs {rb:.5f}, "
        f"{abs(ra - rb) / dx2:.1e} cells < 0.05")

# Christensen's limiter (-sabot_q_limiter christensen): on the Cartesian grid the converging inflow
# ahead of the shock compresses each cell along both axes (du_y = -dy/r on the x axis), which the
# unlimited q heats (cold gas: the exact sie ahead of the shock is 0). The limiter's psi is 1 where
# the velocity is linear in x, so that heating must fall to at most a fifth (measured when this was
# written: mean sie 3.6e-4 unlimited, 4.0e-5 limited, in the cells with 0.25 < r < 0.35; what is
# left comes from the remap, whose kinetic-energy fix heats any non-uniform flow).
def preshock_sie(d):
    r = radius(d)
    return float(d.fields["sie"][(r > 0.25) & (r < 0.35)].mean())


dlim = solve("noh_cylindrical", 100, 2, ["-sabot_q_limiter", "christensen"])
e_un, e_lim = preshock_sie(d2), preshock_sie(dlim)
C.check(e_lim <= 0.2 * e_un, f"cylindrical 2D 100^2: pre-shock heating (mean sie, 0.25 < r < 0.35) with "
        f"-sabot_q_limiter christensen {e_lim:.2e} <= 0.2 x unlimited {e_un:.2e}")

# ---- spherical, 2D r-z quarter, 100^2 --------------------------------------------------------
drz, _ = case("spherical r-z 100^2", "noh_spherical_rz", 100, 2, 3, 0.29, coarse=50)
# with -sabot_q_tensor (the r axis without the hoop part of q): the plateau deficit must shrink to
# at most 0.8 of the scalar form's (measured when this was written: 12.1 % against 16.0 %; the shock
# lead on the r axis +1.21 cells against +2.04, on the diagonal +1.17 against +1.25, on the z axis
# +1.74 against +1.69: there the convergence is in r, across the axis cell, which keeps the scalar form)
drzt = solve("noh_spherical_rz", 100, 2, ["-sabot_q_tensor"])
e_s, e_t = abs(plateau_mean(drz) - 64) / 64, abs(plateau_mean(drzt) - 64) / 64
C.check(e_t <= 0.8 * e_s, f"spherical r-z 100^2: plateau deficit with -sabot_q_tensor {100 * e_t:.1f} % <= 0.8 x "
        f"the scalar form's {100 * e_s:.1f} %")

# ---- spherical, 3D octant, 40^3 --------------------------------------------------------------
case("spherical 3D 40^3", "noh_spherical_3d", 40, 3, 3, 0.70, coarse=20)

# ---- Noh's artificial heat flux (-sabot_heat_flux) --------------------------------------------
# The shock leads most along the grid lines through the centre: the 3D x axis (a row between two
# symmetry planes) and the r-z z axis. There the start-up leaves hot, light gas (the x-axis row's
# plateau is about 34 at 40^3, the diagonal's 48), and mass conservation pushes the shock out. Noh's
# heat flux conducts that excess heat into the neighbours where the gas is compressed. Measured when
# this was written (c_h = 0.2): 3D 40^3 with Christensen's limiter, x axis +1.48 -> +1.16 cells (face
# diagonal +0.57 -> +0.56, body diagonal +0.63 -> +0.65); r-z 100^2 with the tensor q and the limiter,
# r axis / z axis / diagonal +0.98 / +1.34 / +0.86 (without the heat flux +1.16 / +1.60 / +1.14).
# Bounds: the 3D x-axis lead at most 0.85 of the run's without; in r-z the r axis and the diagonal
# within the one cell, the z axis (the axis column, README "Known defects") printed.
def leads(d, j):
    dx = d.x[1] - d.x[0]
    return {name: (shock_position(r, rho, j)[0] - R_EXACT) / dx for name, (r, rho) in lineouts(d).items()}


lim = ["-sabot_q_limiter", "christensen"]
l3 = leads(solve("noh_spherical_3d", 40, 3, lim), 3)
l3h = leads(solve("noh_spherical_3d", 40, 3, lim + ["-sabot_heat_flux", "0.2"]), 3)
print("# 3D 40^3 leads (cells), limiter / limiter + heat flux 0.2: " +
      ", ".join(f"{k} {l3[k]:+.2f} / {l3h[k]:+.2f}" for k in l3))
C.check(l3h["x axis"] <= 0.85 * l3["x axis"], f"spherical 3D 40^3 (-sabot_q_limiter christensen): x-axis lead with "
        f"-sabot_heat_flux 0.2 {l3h['x axis']:+.2f} cells <= 0.85 x without {l3['x axis']:+.2f}")
lrz = leads(solve("noh_spherical_rz", 100, 2, ["-sabot_q_tensor"] + lim + ["-sabot_heat_flux", "0.2"]), 3)
print("# r-z 100^2 leads with -sabot_q_tensor, the limiter and -sabot_heat_flux 0.2: " + ", ".join(f"{k} {v:+.2f}" for k, v in lrz.items()))
for k in ("x axis (y=0 row)", "diagonal"):
    C.check(abs(lrz[k]) <= 1.0, f"spherical r-z 100^2 (tensor q, limiter, heat flux 0.2), {k}: shock {lrz[k]:+.2f} cells, |.| <= 1")
# the heat flux reads the neighbours' energies and sound speeds: the same on 3 ranks, bitwise
h1 = solve("noh_spherical_3d", 20, 3, ["-sabot_heat_flux", "0.2"])
h3, _ = run(opts_file("options/problems/noh_spherical_3d.opts") + ["-da_grid_x", "20", "-da_grid_y", "20", "-da_grid_z", "20",
                                                                 "-sabot_heat_flux", "0.2"], nranks=3, name="noh3d-heat")
diff = differing_fields(h1, h3)
C.check(not diff, f"spherical 3D 20^3, -sabot_heat_flux 0.2: 3 ranks bitwise equal to 1 rank (differing: {diff or 'none'})")

C.finish()

#!/usr/bin/python3
"""Paper-style pictures of a sabot run: material maps of the first and last
state (like the seed's Figures 3.1, 3.3-3.5) and the time histories.

usage: sabot_pictures.py RUN.h5 [--history RUN.csv] [--out DIR]
                         [--plane AXIS=VALUE ...] [--track MATERIAL]
                         [--zoom XMIN,XMAX,YMIN,YMAX[,ZMIN,ZMAX]] [--dpi N]

RUN.h5 is a time series (groups dump_NNNNN, from -sabot_view hdf5:RUN.h5) or
a final-state file (-sabot_view_final).  Written into DIR (default: the
directory of RUN.h5), named after RUN.h5's basename:

  RUN_initial.png   material map of the first dump (time series only)
  RUN_final.png     material map of the last dump (or of the final state)
  RUN_penetrator_3d.png  (3D) oblique view of the penetrator, voxels at
                    coarse resolution, initial and final
  RUN_history.png   (with a history CSV) penetrator velocity and depth of
                    penetration against time (when tracked), and the
                    energies: kinetic, internal, total, boundary work

Material maps: each cell coloured by its volume fractions (a blend of the
material colours, void white), so pure cells show the material's own colour
and mixed cells the mixture; the tracked material (the penetrator) is outlined
by its vf = 0.5 contour.  2D r-z runs are mirrored about the axis to show the
whole cross-section; 3D runs show three orthogonal cuts through the
penetrator's centre of mass (or the --plane cuts given); 1D runs a line plot
of the volume fractions.  Graded grids are drawn on their face coordinates.

--track MATERIAL: the penetrator (default: the run's -sabot_track material,
    recorded in the file, else the material with the largest mass-averaged
    speed in the first state).
--history CSV: the -sabot_history file (default: RUN.csv beside RUN.h5 when
    it exists).
--plane AXIS=VALUE (3D, repeatable): cut(s) normal to AXIS (x, y or z) at
    VALUE, in mm unless a unit is given (5mm, 0.5cm, 0.01m).
--zoom: the window, in mm (or with units), 2D as XMIN,XMAX,YMIN,YMAX (r, z
    in r-z; the mirrored side is included when XMIN < 0); 3D with ZMIN,ZMAX
    too (four values leave z whole).
The paths written are printed, one per line.  Exit status 2 with a message
on bad input (missing or unreadable file, unknown material, bad option).
"""

import argparse
import os
import re
import sys

sys.dont_write_bytecode = True          # keep scripts/ free of __pycache__

import numpy as np                                  # noqa: E402
import matplotlib                                   # noqa: E402
matplotlib.use("Agg")
import matplotlib.ticker                            # noqa: E402
import matplotlib.pyplot as plt                     # noqa: E402
from matplotlib import colors as mcolors            # noqa: E402
from matplotlib.lines import Line2D                 # noqa: E402
from matplotlib.patches import Patch                # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sabot_h5                                     # noqa: E402

# The penetrator gets a strong colour of its own; the other materials take
# muted colours in order (targets light, like the seed's grey-shaded plots).
PENETRATOR_COLOUR = "#b2182b"
OTHER_COLOURS = ["#92a8c8", "#e3c16f", "#8fc08f", "#b89bd0", "#c8a07a",
                 "#7fc6c9", "#e59ac0", "#a0a0a0", "#cbd16a", "#f0a35e"]
VOID_RGB = np.array([1.0, 1.0, 1.0])
OUTLINE_KW = dict(colors="k", linewidths=1.0)
MM = 1e-3


def die(msg):
    sys.stderr.write("sabot_pictures: error: %s\n" % msg)
    sys.exit(2)


def parse_length_mm(s):
    """'5' -> 5 mm -> 0.005 m; '5mm', '0.5cm', '0.01m', '30um' as given."""
    m = re.match(r"^\s*([-+]?[0-9.]+(?:[eE][-+]?[0-9]+)?)\s*(mm|cm|um|m)?\s*$",
                 str(s))
    if not m:
        raise ValueError("bad length %r (a number in mm, or with a unit: "
                         "5mm, 0.5cm, 0.01m)" % s)
    return float(m.group(1)) * {"mm": 1e-3, "cm": 1e-2, "um": 1e-6,
                                "m": 1.0, None: 1e-3}[m.group(2)]


def time_label(t):
    return "t = %.1f \u00b5s" % (t * 1e6) if abs(t) < 1e-2 else \
        "t = %.4g ms" % (t * 1e3)


# --------------------------------------------------------------------------
# materials and their colours
# --------------------------------------------------------------------------
class Palette:
    def __init__(self, materials, track):
        self.materials = list(materials)
        self.track = track
        self.rgb = {}
        k = 0
        for m in self.materials:
            if m == track:
                self.rgb[m] = np.array(mcolors.to_rgb(PENETRATOR_COLOUR))
            else:
                self.rgb[m] = np.array(mcolors.to_rgb(
                    OTHER_COLOURS[k % len(OTHER_COLOURS)]))
                k += 1

    def blend(self, vfs):
        """RGB (..., 3) from {material: vf array}: sum vf_m colour_m plus the
        void fraction in white.  Fractions are clipped to [0, 1] and scaled
        down where they sum past 1 (round-off in the remap)."""
        shape = next(iter(vfs.values())).shape
        tot = np.zeros(shape)
        arrs = {}
        for m in self.materials:
            a = np.clip(np.nan_to_num(np.asarray(vfs[m], dtype=float)), 0, 1)
            arrs[m] = a
            tot += a
        scale = np.where(tot > 1.0, 1.0 / np.maximum(tot, 1e-300), 1.0)
        rgb = np.zeros(shape + (3,))
        for m in self.materials:
            rgb += (arrs[m] * scale)[..., None] * self.rgb[m]
        rgb += np.clip(1.0 - tot * scale, 0, 1)[..., None] * VOID_RGB
        return np.clip(rgb, 0, 1)

    def legend_handles(self, present):
        hs = []
        for m in self.materials:
            lab = m + (" (penetrator)" if m == self.track else "")
            if m not in present:
                lab += " (absent)"
            hs.append(Patch(facecolor=self.rgb[m], edgecolor="k",
                            linewidth=0.6, label=lab))
        hs.append(Patch(facecolor=VOID_RGB, edgecolor="k", linewidth=0.6,
                        label="void"))
        if self.track:
            hs.append(Line2D([], [], color="k", lw=1.0,
                             label="%s outline (vf = 0.5)" % self.track))
        return hs


def vf_fields(d):
    out = {}
    for m in d.materials:
        key = "vf_" + m
        if key not in d.fields:
            die("%s has no volume-fraction field %r (fields: %s)"
                % (d.path, key, ", ".join(sorted(d.fields))))
        out[m] = np.asarray(d.fields[key], dtype=float)
    return out


def cell_volumes(d):
    """Cell volumes (planar: products of the face spacings; r-z: per radian,
    r dr dz), shaped like a cell field."""
    dx = np.diff(d.xf)
    if d.dim == 1:
        return dx
    dy = np.diff(d.yf)
    if d.dim == 2:
        w = dx * (np.abs(d.x) if d.axisymmetric else 1.0)
        return dy[:, None] * w[None, :]
    dz = np.diff(d.zf)
    return dz[:, None, None] * dy[None, :, None] * dx[None, None, :]


def material_mass(d, m, vol):
    vf = np.nan_to_num(np.asarray(d.fields["vf_" + m], dtype=float))
    rho = d.fields.get("density_" + m)
    rho = np.nan_to_num(np.asarray(rho, dtype=float)) if rho is not None \
        else 1.0
    return vf * rho * vol


def recorded_track(path):
    """The material the run tracked (root attribute ``track``, written with
    -sabot_track), or None."""
    import h5py
    with h5py.File(path, "r") as f:
        v = f.attrs.get("track")
    if v is None:
        return None
    v = sabot_h5._scalar(v)
    return str(v) if v else None


def guess_track(d):
    """The material with the largest mass-averaged speed (the body that
    flies; a target at rest, or one set moving by the impact, averages far
    less); None when nothing moves (e.g. a shock tube)."""
    vol = cell_volumes(d)
    speed = np.zeros(d.shape)
    for c in ("vx", "vy", "vz"):
        if c in d.fields:
            speed += np.nan_to_num(np.asarray(d.fields[c], dtype=float)) ** 2
    speed = np.sqrt(speed)
    best, vbest = None, 0.0
    for m in d.materials:
        if "vf_" + m not in d.fields:
            continue
        w = material_mass(d, m, vol)
        if w.sum() > 0:
            v = float(np.sum(w * speed) / w.sum())
            if v > vbest:
                best, vbest = m, v
    return best


def centre_of_mass(d, m):
    """Centre of mass of material m (m), 3D; the domain centre if absent."""
    w = material_mass(d, m, cell_volumes(d))
    tot = w.sum()
    if not tot > 0:
        return [0.5 * (f[0] + f[-1]) for f in (d.xf, d.yf, d.zf)]
    return [float((w.sum(axis=(0, 1)) * d.x).sum() / tot),
            float((w.sum(axis=(0, 2)) * d.y).sum() / tot),
            float((w.sum(axis=(1, 2)) * d.z).sum() / tot)]


# --------------------------------------------------------------------------
# drawing
# --------------------------------------------------------------------------
def mesh_rgb(ax, xf, yf, rgb):
    """Quadrilateral mesh on faces xf (nx+1), yf (ny+1) with per-cell RGB
    colours (ny, nx, 3): true cell sizes on a graded grid."""
    pcm = ax.pcolormesh(np.asarray(xf) / MM, np.asarray(yf) / MM,
                        np.zeros(rgb.shape[:2]), shading="flat",
                        rasterized=True, antialiased=False, edgecolors="none")
    pcm.set_array(None)
    pcm.set_facecolor(np.concatenate(
        [rgb.reshape(-1, 3), np.ones((rgb.shape[0] * rgb.shape[1], 1))],
        axis=1))
    return pcm


def mirror_about_axis(xf, xc, arrays):
    """Full cross-section -r..r of an r-z field: faces, centres and arrays
    (ny, nx, ...) mirrored about r = 0.  Requires xf[0] == 0."""
    fx = np.concatenate([-xf[::-1], xf[1:]])
    cx = np.concatenate([-xc[::-1], xc])
    out = [np.concatenate([a[:, ::-1], a], axis=1) for a in arrays]
    return fx, cx, out


def draw_section(ax, pal, xf, yf, xc, yc, vfs, mirror=False):
    """Material map of one 2D section (arrays (ny, nx)) with the
    penetrator's vf = 0.5 outline."""
    mats = pal.materials
    arrays = [vfs[m] for m in mats]
    if mirror:
        if abs(xf[0]) > 1e-12 * max(1.0, abs(xf[-1])):
            # an annular r-z grid: draw the two halves apart
            draw_section(ax, pal, xf, yf, xc, yc, vfs)
            draw_section(ax, pal, -xf[::-1], yf, -xc[::-1], yc,
                         {m: v[:, ::-1] for m, v in vfs.items()})
            ax.set_xlim(-xf[-1] / MM, xf[-1] / MM)
            return
        xf, xc, arrays = mirror_about_axis(xf, xc, arrays)
        vfs = dict(zip(mats, arrays))
    mesh_rgb(ax, xf, yf, pal.blend(vfs))
    if pal.track and min(len(xc), len(yc)) > 1:
        v = np.nan_to_num(vfs[pal.track])
        if v.max() > 0.5 > v.min():
            ax.contour(xc / MM, yc / MM, v, levels=[0.5], **OUTLINE_KW)
    ax.set_xlim(xf[0] / MM, xf[-1] / MM)
    ax.set_ylim(yf[0] / MM, yf[-1] / MM)
    ax.set_aspect("equal")


def present_materials(vfs):
    return {m for m, v in vfs.items() if np.nanmax(v) > 1e-6}


def apply_zoom(ax, zoom, hi, vi):
    """zoom: list of metres (xmin,xmax,ymin,ymax[,zmin,zmax]); hi, vi: the
    indices (0 x, 1 y, 2 z) of the panel's horizontal and vertical axes."""
    if not zoom:
        return
    for idx, setter in ((hi, ax.set_xlim), (vi, ax.set_ylim)):
        if 2 * idx + 1 < len(zoom):
            setter(zoom[2 * idx] / MM, zoom[2 * idx + 1] / MM)


def figure_title(d, label):
    src = os.path.basename(d.path)
    return "%s state, %s   (%s, step %d)" % (label.capitalize(),
                                             time_label(d.time), src, d.step)


def picture_2d(d, pal, label, out, args):
    vfs = vf_fields(d)
    mirror = d.axisymmetric
    xn, yn = ("r", "z") if d.axisymmetric else ("x", "y")
    w = (d.xf[-1] - d.xf[0]) * (2 if mirror else 1)
    h = d.yf[-1] - d.yf[0]
    if args.zoom:
        w = (args.zoom[1] - args.zoom[0])
        h = (args.zoom[3] - args.zoom[2])
    aspect = h / max(w, 1e-30)
    ph = 7.0 if aspect >= 1 else max(2.5, 6.5 * aspect)
    pw = min(ph / aspect, 10.0)
    fig, ax = plt.subplots(figsize=(pw + 3.2, ph + 1.0))
    draw_section(ax, pal, d.xf, d.yf, d.x, d.y, vfs, mirror)
    apply_zoom(ax, args.zoom, 0, 1)
    ax.set_xlabel("%s [mm]" % xn)
    ax.set_ylabel("%s [mm]" % yn)
    if mirror:
        ax.axvline(0.0, color="k", lw=0.4, ls=":")
    ax.set_title(figure_title(d, label), fontsize=11)
    ax.legend(handles=pal.legend_handles(present_materials(vfs)),
              loc="upper left", bbox_to_anchor=(1.03, 1.0), title="material",
              fontsize=9, frameon=True)
    fig.savefig(out, dpi=args.dpi, bbox_inches="tight")
    plt.close(fig)
    return out


def picture_1d(d, pal, label, out, args):
    vfs = vf_fields(d)
    xn = "r" if d.geometry in ("cylindrical", "spherical") else "x"
    fig, (ax, axr) = plt.subplots(2, 1, sharex=True, figsize=(9, 5.5),
                                  gridspec_kw=dict(height_ratios=[1, 3]))
    rgb = pal.blend(vfs)[None, :, :]
    mesh_rgb(ax, d.xf, np.array([0.0, 1.0]), rgb)
    ax.set_yticks([])
    ax.set_ylabel("map")
    for m in pal.materials:
        axr.plot(d.x / MM, vfs[m], color=pal.rgb[m], lw=1.8,
                 label=m + (" (penetrator)" if m == pal.track else ""))
    axr.set_ylim(-0.05, 1.05)
    axr.set_ylabel("volume fraction")
    axr.set_xlabel("%s [mm]" % xn)
    axr.grid(True, alpha=0.3)
    axr.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), title="material")
    axr.set_xlim(d.xf[0] / MM, d.xf[-1] / MM)
    if args.zoom:
        axr.set_xlim(args.zoom[0] / MM, args.zoom[1] / MM)
    ax.set_title(figure_title(d, label), fontsize=11)
    fig.savefig(out, dpi=args.dpi, bbox_inches="tight")
    plt.close(fig)
    return out


# a 3D cut: (name of the normal, horizontal axis index, vertical axis index)
# laid out in third-angle projection: z-cut (x right, y up), x-cut (z right,
# y up), y-cut (x right, z up)
CUT_AXES = {"z": (0, 1), "x": (2, 1), "y": (0, 2)}


def cut_3d(d, axis, value, arr):
    """2D cut (vertical, horizontal) of a (nz, ny, nx) array normal to
    ``axis`` at the cell nearest ``value``; returns (C, k, actual)."""
    c = d.coords(axis)
    k = int(np.argmin(np.abs(c - value)))
    if axis == "z":
        C = arr[k]                  # (ny, nx): y vertical, x horizontal
    elif axis == "y":
        C = arr[:, k, :]            # (nz, nx): z vertical, x horizontal
    else:
        C = arr[:, :, k].T          # (ny, nz): y vertical, z horizontal
    return C, k, float(c[k])


def picture_3d(d, pal, label, out, args, cuts):
    vfs = vf_fields(d)
    names = "xyz"
    faces = [d.xf, d.yf, d.zf]
    centres = [d.x, d.y, d.z]
    panels = []
    for axis, value in cuts:
        hi, vi = CUT_AXES[axis]
        sec = {}
        for m, v in vfs.items():
            C, k, at = cut_3d(d, axis, value, v)
            sec[m] = C
        panels.append((axis, hi, vi, sec, k, at))

    def extent(i):
        if args.zoom and 2 * i + 1 < len(args.zoom):
            return args.zoom[2 * i + 1] - args.zoom[2 * i]
        return faces[i][-1] - faces[i][0]
    ws = np.array([extent(p[1]) for p in panels])
    hs = np.array([extent(p[2]) for p in panels])
    # panel widths in proportion to their extents on a common mm scale, as
    # far as a sane figure size allows
    mm_per_in = max(hs.max() / 4.5, ws.sum() / 16.0)
    pws = np.maximum(ws / mm_per_in, 1.2)
    fig = plt.figure(figsize=(pws.sum() + 1.1 * len(panels) + 0.5,
                              hs.max() / mm_per_in + 1.6))
    gs = fig.add_gridspec(1, len(panels), width_ratios=list(pws),
                          wspace=0.3, bottom=0.2, top=0.88)
    present = set()
    axes = []
    for j, (axis, hi, vi, sec, k, at) in enumerate(panels):
        ax = fig.add_subplot(gs[0, j])
        draw_section(ax, pal, faces[hi], faces[vi], centres[hi], centres[vi],
                     sec)
        apply_zoom(ax, args.zoom, hi, vi)
        ax.set_xlabel("%s [mm]" % names[hi])
        ax.set_ylabel("%s [mm]" % names[vi])
        ax.set_title("cut %s = %.2f mm" % (axis, at / MM), fontsize=10)
        present |= present_materials(sec)
        axes.append(ax)
    fig.canvas.draw()                   # the equal-aspect axes settle now
    top = max(a.get_tightbbox().transformed(
        fig.transFigure.inverted()).y1 for a in axes)
    bot = min(a.get_tightbbox().transformed(
        fig.transFigure.inverted()).y0 for a in axes)
    fig.legend(handles=pal.legend_handles(present), loc="upper center",
               bbox_to_anchor=(0.5, bot - 0.01), ncol=4, fontsize=9,
               frameon=False)
    fig.suptitle(figure_title(d, label), fontsize=11, y=top + 0.01,
                 va="bottom")
    fig.savefig(out, dpi=args.dpi, bbox_inches="tight")
    plt.close(fig)
    return out


def coarse_blocks(n, target):
    """Index boundaries that merge n cells into about ``target`` blocks."""
    f = max(1, int(np.ceil(n / float(target))))
    return np.arange(0, n, f).tolist() + [n]


def coarsen(arr, bz, by, bx):
    """Block means of a (nz, ny, nx) array on the given block boundaries."""
    a = np.add.reduceat(arr, bz[:-1], axis=0) / np.diff(bz)[:, None, None]
    a = np.add.reduceat(a, by[:-1], axis=1) / np.diff(by)[None, :, None]
    return np.add.reduceat(a, bx[:-1], axis=2) / np.diff(bx)[None, None, :]


def picture_penetrator_3d(states, pal, out, args, nmax=32):
    """Oblique view of each state: the penetrator as solid voxels and the
    other materials as faint ones (vf > 0.5 after block averaging to at most
    ``nmax`` blocks per axis), on the true (graded) face coordinates, in one
    window around the penetrator common to all states."""
    vols = [np.nan_to_num(np.asarray(d.fields["vf_" + pal.track], float))
            for _, d in states]
    idx = [np.argwhere(v > 0.01) for v in vols]
    idx = [i for i in idx if i.size]
    if not idx:
        return None
    idx = np.concatenate(idx)
    shape = np.array(vols[0].shape)
    lo, hi = idx.min(axis=0), idx.max(axis=0) + 1
    pad = np.maximum((hi - lo) // 3, 2)       # some target around it
    lo, hi = np.maximum(lo - pad, 0), np.minimum(hi + pad, shape)
    d0 = states[0][1]
    zf = d0.zf[lo[0]:hi[0] + 1]
    yf = d0.yf[lo[1]:hi[1] + 1]
    xf = d0.xf[lo[2]:hi[2] + 1]
    bz, by, bx = (coarse_blocks(int(n), nmax) for n in hi - lo)
    # plot axes (x, z, y): the grid's y (the flight direction of the
    # seed-like problems, as z in r-z) stands vertical
    X, Z, Y = np.meshgrid(xf[bx] / MM, zf[bz] / MM, yf[by] / MM,
                          indexing="ij")
    win = (slice(lo[0], hi[0]), slice(lo[1], hi[1]), slice(lo[2], hi[2]))

    def blocks(a):
        return np.transpose(coarsen(a[win], bz, by, bx) > 0.5, (2, 0, 1))
    others = [m for m in pal.materials if m != pal.track]
    fig = plt.figure(figsize=(6.0 * len(states), 6.0))
    for j, ((label, d), v) in enumerate(zip(states, vols)):
        ax = fig.add_subplot(1, len(states), j + 1, projection="3d")
        pen = blocks(v)
        rest = np.zeros(v.shape)
        for m in others:
            rest += np.nan_to_num(np.asarray(d.fields["vf_" + m], float))
        rest = blocks(rest) & ~pen
        colours = np.empty(pen.shape, dtype=object)
        colours[pen] = PENETRATOR_COLOUR
        if others:
            colours[rest] = mcolors.to_hex(pal.rgb[others[0]]) + "30"
        ax.voxels(X, Z, Y, pen | rest, facecolors=colours,
                  edgecolors=None, linewidth=0)
        ax.set_box_aspect([max(np.ptp(c), 1e-9) for c in (X, Z, Y)])
        ax.set_xlabel("x [mm]")
        ax.set_ylabel("z [mm]")
        ax.set_zlabel("y [mm]")
        for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
            axis.set_major_locator(matplotlib.ticker.MaxNLocator(5))
        ax.view_init(elev=22, azim=-55)
        ax.set_title("%s, %s" % (label, time_label(d.time)), fontsize=10)
    fig.suptitle("%s (solid) and %s (faint): cells with vf > 0.5, at most %d "
                 "blocks per axis   (%s)"
                 % (pal.track, ", ".join(others) or "nothing else", nmax,
                    os.path.basename(d0.path)), fontsize=11)
    fig.savefig(out, dpi=args.dpi, bbox_inches="tight", pad_inches=0.3)
    plt.close(fig)
    return out


# --------------------------------------------------------------------------
# time histories
# --------------------------------------------------------------------------
def read_csv(path):
    try:
        h = np.genfromtxt(path, delimiter=",", names=True)
    except Exception as e:                          # noqa: BLE001
        die("cannot read history CSV %s: %s" % (path, e))
    if h.dtype.names is None or "time" not in h.dtype.names:
        die("%s is not a sabot history CSV (no 'time' column)" % path)
    return np.atleast_1d(h)


def picture_history(path, track, out, args):
    h = read_csv(path)
    cols = h.dtype.names
    t = h["time"] * 1e6
    rows = []
    if "penetrator_velocity" in cols:
        rows.append("velocity")
    if "depth" in cols:
        rows.append("depth")
    energies = [c for c in ("kinetic", "internal", "total", "boundary_work",
                            "total_minus_boundary_work") if c in cols]
    if energies:
        rows.append("energy")
    if not rows:
        die("%s has none of the columns penetrator_velocity, depth, kinetic, "
            "internal, total, boundary_work" % path)
    fig, axes = plt.subplots(len(rows), 1, sharex=True,
                             figsize=(7.5, 2.6 * len(rows) + 0.8),
                             squeeze=False)
    axes = axes[:, 0]
    name = track or "penetrator"
    for ax, row in zip(axes, rows):
        if row == "velocity":
            ax.plot(t, h["penetrator_velocity"], color=PENETRATOR_COLOUR)
            ax.set_ylabel("%s velocity [m/s]\n(along the track direction)"
                          % name, fontsize=9)
        elif row == "depth":
            ax.plot(t, h["depth"] / MM, color="k")
            ax.set_ylabel("depth of penetration [mm]\n(nose, cell-resolved)",
                          fontsize=9)
        else:
            styles = {"kinetic": ("C0", "-"), "internal": ("C1", "-"),
                      "total": ("k", "-"), "boundary_work": ("C2", "--"),
                      "total_minus_boundary_work": ("0.5", ":")}
            labels = {"total_minus_boundary_work":
                      "total \u2212 boundary work",
                      "boundary_work": "boundary work"}
            big = max(np.nanmax(np.abs(h[c])) for c in energies)
            s, unit = (1e3, "kJ") if big >= 1e3 else (1.0, "J")
            if big >= 1e6:
                s, unit = 1e6, "MJ"
            for c in energies:
                col, ls = styles[c]
                ax.plot(t, h[c] / s, color=col, ls=ls, lw=1.4,
                        label=labels.get(c, c))
            ax.set_ylabel("energy [%s]" % unit)
            ax.legend(fontsize=8, loc="best")
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("time [\u00b5s]")
    axes[-1].set_xlim(t[0], t[-1] if t[-1] > t[0] else t[0] + 1)
    axes[0].set_title("Time histories   (%s)" % os.path.basename(path),
                      fontsize=11)
    fig.tight_layout()
    fig.savefig(out, dpi=args.dpi)
    plt.close(fig)
    return out


# --------------------------------------------------------------------------
def parse_args(argv):
    p = argparse.ArgumentParser(
        prog="sabot_pictures.py",
        description="Material maps (initial, final) and time histories of a "
                    "sabot run, as PNGs.",
        epilog="Lengths for --plane and --zoom are in mm unless a unit is "
               "given (5mm, 0.5cm, 0.01m).")
    p.add_argument("h5", metavar="RUN.h5",
                   help="time series (-sabot_view hdf5:) or final state")
    p.add_argument("--history", metavar="RUN.csv",
                   help="history CSV (default: RUN.csv beside RUN.h5, if "
                        "present)")
    p.add_argument("--out", metavar="DIR",
                   help="output directory (default: that of RUN.h5)")
    p.add_argument("--plane", action="append", default=[],
                   metavar="AXIS=VALUE",
                   help="3D: cut normal to AXIS at VALUE (repeatable; "
                        "default: three cuts through the penetrator's centre "
                        "of mass)")
    p.add_argument("--track", metavar="MATERIAL",
                   help="the penetrator (default: the run's -sabot_track "
                        "material, else the one moving fastest at first)")
    p.add_argument("--zoom", metavar="XMIN,XMAX,YMIN,YMAX[,ZMIN,ZMAX]",
                   help="window in mm")
    p.add_argument("--dpi", type=int, default=150)
    # a window starting below zero ("--zoom -30,30,...") is a value, not an
    # option: glue it to its flag before argparse sees it
    argv = list(argv)
    for i in range(len(argv) - 1, 0, -1):
        if argv[i - 1] in ("--zoom", "--plane") and \
                re.match(r"^-[0-9.]", argv[i]):
            argv[i - 1:i + 1] = [argv[i - 1] + "=" + argv[i]]
    a = p.parse_args(argv)
    planes = []
    for s in a.plane:
        m = re.match(r"^\s*([xyzXYZ])\s*=\s*(.+)$", s)
        if not m:
            die("--plane %r: expected AXIS=VALUE with AXIS x, y or z, e.g. "
                "--plane y=0" % s)
        try:
            planes.append((m.group(1).lower(), parse_length_mm(m.group(2))))
        except ValueError as e:
            die("--plane %r: %s" % (s, e))
    a.plane = planes
    if a.zoom:
        try:
            z = [parse_length_mm(v) for v in a.zoom.split(",")]
        except ValueError as e:
            die("--zoom %r: %s" % (a.zoom, e))
        if len(z) not in (2, 4, 6) or any(z[2 * i + 1] <= z[2 * i]
                                         for i in range(len(z) // 2)):
            die("--zoom %r: expected XMIN,XMAX[,YMIN,YMAX[,ZMIN,ZMAX]] in mm "
                "with each max above its min" % a.zoom)
        a.zoom = z
    if a.dpi < 20 or a.dpi > 1200:
        die("--dpi %d: expected 20..1200" % a.dpi)
    return a


def load_states(path):
    """[(label, Dump)]: first and last dumps of a series, else the final."""
    if not os.path.exists(path):
        die("no such file: %s (give the HDF5 file written by -sabot_view "
            "hdf5:FILE or -sabot_view_final hdf5:FILE)" % path)
    import h5py
    if not h5py.is_hdf5(path):
        die("%s is not an HDF5 file" % path)
    try:
        dumps = sabot_h5.list_dumps(path)
        if len(dumps) >= 2:
            return [("initial", sabot_h5.open_dump(path, dumps[0])),
                    ("final", sabot_h5.open_dump(path, dumps[-1]))]
        return [("final", sabot_h5.open_dump(path))]
    except (OSError, KeyError, ValueError) as e:
        die("cannot read %s: %s" % (path, e))


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    states = load_states(args.h5)
    first = states[0][1]
    if not first.materials:
        die("%s lists no materials (no 'materials' attribute, no vf_* "
            "fields)" % args.h5)
    for _, d in states:
        vf_fields(d)            # every state must carry the vf_* fields
    track = args.track
    if track is not None and track not in first.materials:
        die("--track %s: not a material of this run (materials: %s)"
            % (track, ", ".join(first.materials)))
    if track is None:
        track = recorded_track(args.h5)
        if track not in first.materials:
            track = None
    if track is None:
        track = guess_track(first)
    if args.plane and first.dim != 3:
        die("--plane is for 3D runs; this run is %dD" % first.dim)
    if args.zoom and first.dim == 1 and len(args.zoom) != 2:
        die("--zoom for a 1D run: XMIN,XMAX")
    if args.zoom and first.dim == 2 and len(args.zoom) != 4:
        die("--zoom for a 2D run: XMIN,XMAX,YMIN,YMAX")
    if args.zoom and first.dim == 3 and len(args.zoom) < 4:
        die("--zoom for a 3D run: XMIN,XMAX,YMIN,YMAX[,ZMIN,ZMAX]")

    outdir = args.out or os.path.dirname(os.path.abspath(args.h5))
    os.makedirs(outdir, exist_ok=True)
    base = os.path.splitext(os.path.basename(args.h5))[0]
    prefix = os.path.join(outdir, base)
    pal = Palette(first.materials, track)

    written = []
    for label, d in states:
        out = "%s_%s.png" % (prefix, label)
        if d.dim == 1:
            written.append(picture_1d(d, pal, label, out, args))
        elif d.dim == 2:
            written.append(picture_2d(d, pal, label, out, args))
        else:
            if args.plane:
                cuts = args.plane
            elif track:
                com = centre_of_mass(d, track)
                cuts = [("z", com[2]), ("x", com[0]), ("y", com[1])]
            else:
                cuts = [(a, 0.5 * (f[0] + f[-1])) for a, f in
                        (("z", d.zf), ("x", d.xf), ("y", d.yf))]
            written.append(picture_3d(d, pal, label, out, args, cuts))
    if first.dim == 3 and track:
        w = picture_penetrator_3d(states, pal, prefix + "_penetrator_3d.png",
                                  args)
        if w:
            written.append(w)

    hist = args.history
    if hist is None:
        cand = os.path.splitext(args.h5)[0] + ".csv"
        hist = cand if os.path.exists(cand) else None
    elif not os.path.exists(hist):
        die("no such history file: %s (the CSV of -sabot_history FILE)"
            % hist)
    if hist:
        written.append(picture_history(hist, track, prefix + "_history.png",
                                       args))
    for w in written:
        print(w)
    return 0


if __name__ == "__main__":
    sys.exit(main())

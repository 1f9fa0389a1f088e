/* Tensor-product grid axes: uniform or graded face positions, and the cell and face measures of the
   geometry (planar, r-z axisymmetric, 1D cylindrical or spherical). */
#include <sabot/sabotimpl.h>
#include <cmath>

const char *const SabotGeometries[] = {"planar", "axisymmetric", "cylindrical", "spherical", "SabotGeometry", "SABOT_GEOM_", NULL};

/* Length covered by n cells growing geometrically from h: h (g + g^2 + ... + g^n). */
static PetscReal GrownLength(PetscReal h, PetscReal g, PetscInt n)
{
  PetscReal L = 0, w = h;
  for (PetscInt k = 0; k < n; k++) {
    w *= g;
    L += w;
  }
  return L;
}

/* Growth factor such that n cells starting after a cell of size h cover exactly L (bisection). */
static PetscReal SolveGrowth(PetscReal h, PetscInt n, PetscReal L)
{
  PetscReal a = 0.5, b = 2.0;
  if (n == 0) return 1.0;
  while (GrownLength(h, b, n) < L) b *= 2;
  while (GrownLength(h, a, n) > L) a *= 0.5;
  for (int it = 0; it < 200; it++) {
    PetscReal m = 0.5 * (a + b);
    if (GrownLength(h, m, n) < L) a = m;
    else b = m;
  }
  return 0.5 * (a + b);
}

/* Cells of size h grown by g from the fine region to cover L: the count needed. */
static PetscInt CellsToCover(PetscReal h, PetscReal g, PetscReal L)
{
  PetscInt  n = 0;
  PetscReal w = h, c = 0;
  if (L <= 0) return 0;
  while (c < L * (1 - 1e-12)) {
    w *= g;
    c += w;
    n++;
  }
  return n;
}

/* n cells on [lo, hi]: uniform cells in the fine region [a, b], growing by about `growth` per cell
   outside it. The fine cell size is the largest that lets exactly n cells fill the axis; the growth
   on each side is then adjusted so the last face lands on the boundary. */
PetscErrorCode SabotGradedFaces(PetscInt n, PetscReal lo, PetscReal hi, PetscReal a, PetscReal b, PetscReal growth, PetscReal *xf)
{
  PetscInt nf = 0, nl = 0, nr = 0;

  PetscFunctionBegin;
  PetscCheck(lo <= a && a < b && b <= hi, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "Graded grid: the fine region [%g, %g] must lie inside the axis [%g, %g]", (double)a, (double)b, (double)lo, (double)hi);
  PetscCheck(growth >= 1.0, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "Graded grid: the growth factor must be >= 1, got %g", (double)growth);
  for (PetscInt m = 1; m <= n; m++) {
    PetscReal h  = (b - a) / m;
    PetscInt  cl = CellsToCover(h, growth, a - lo), cr = CellsToCover(h, growth, hi - b);
    if (m + cl + cr <= n) {
      nf = m;
      nl = cl;
      nr = cr;
    }
  }
  PetscCheck(nf > 0, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "Graded grid: %" PetscInt_FMT " cells cannot cover the axis with growth %g; use more cells or a larger growth", n, (double)growth);
  /* share the spare cells between the two sides in proportion to their lengths */
  PetscInt spare = n - nf - nl - nr;
  if (spare > 0) {
    PetscReal Ll = a - lo, Lr = hi - b;
    PetscInt  el = (Ll + Lr > 0) ? (PetscInt)std::lround(spare * Ll / (Ll + Lr)) : 0;
    if (Ll <= 0) el = 0;
    if (Lr <= 0) el = spare;
    nl += el;
    nr += spare - el;
    if (nl > 0 && a - lo <= 0) { nr += nl; nl = 0; }
    if (nr > 0 && hi - b <= 0) { nf += nr; nr = 0; }
  }
  PetscReal h = (b - a) / nf;
  PetscReal gl = SolveGrowth(h, nl, a - lo), gr = SolveGrowth(h, nr, hi - b);
  PetscInt  i  = 0;
  /* left part, from the fine region outwards */
  {
    PetscReal x = a, w = h;
    for (PetscInt k = 0; k < nl; k++) {
      w *= gl;
      x -= w;
      xf[nl - 1 - k] = x;
    }
    if (nl) xf[0] = lo;
    i = nl;
  }
  for (PetscInt k = 0; k <= nf; k++) xf[i + k] = a + (b - a) * k / nf;
  i += nf;
  {
    PetscReal x = b, w = h;
    for (PetscInt k = 1; k <= nr; k++) {
      w *= gr;
      x += w;
      xf[i + k] = x;
    }
    if (nr) xf[n] = hi;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Fill the geometric arrays of axis d, including SABOT_GHOST slots beyond each end. */
PetscErrorCode SabotAxisBuild(SabotAxis *ax, PetscInt d, SabotGeometry geom, MPI_Comm comm)
{
  const PetscInt g = SABOT_GHOST, n = ax->n, len = n + 2 * g + 1;
  const PetscBool periodic = (PetscBool)(ax->bc[0] == SABOT_BC_PERIODIC);
  std::vector<PetscReal> xf(n + 1);

  PetscFunctionBegin;
  PetscCheck(ax->hi > ax->lo, comm, PETSC_ERR_USER_INPUT, "Axis %" PetscInt_FMT ": the maximum (%g) must exceed the minimum (%g)", d, (double)ax->hi, (double)ax->lo);
  if (ax->fine[1] > ax->fine[0]) PetscCall(SabotGradedFaces(n, ax->lo, ax->hi, ax->fine[0], ax->fine[1], ax->growth, xf.data()));
  else
    for (PetscInt i = 0; i <= n; i++) xf[i] = ax->lo + (ax->hi - ax->lo) * i / n;
  ax->xf.assign(len, 0);
  ax->xc.assign(len, 0);
  ax->dx.assign(len, 0);
  ax->cm.assign(len, 0);
  ax->fa.assign(len, 0);
  for (PetscInt i = 0; i <= n; i++) ax->xf[i + g] = xf[i];
  for (PetscInt k = 1; k <= g; k++) { /* ghost faces: wrapped or mirrored */
    if (periodic) {
      ax->xf[g - k]         = xf[n - k] - (ax->hi - ax->lo);
      ax->xf[g + n + k]     = xf[k] + (ax->hi - ax->lo);
    } else {
      ax->xf[g - k]         = 2 * ax->lo - xf[k];
      ax->xf[g + n + k]     = 2 * ax->hi - xf[n - k];
    }
  }
  const PetscBool radial = (PetscBool)(d == 0 && geom != SABOT_GEOM_PLANAR);
  const PetscInt  power  = (geom == SABOT_GEOM_SPHERICAL) ? 3 : 2;
  PetscCheck(!radial || ax->lo >= 0, comm, PETSC_ERR_USER_INPUT, "In %s geometry the radial axis must start at r >= 0 (-sabot_xmin), got %g", SabotGeometries[geom], (double)ax->lo);
  /* measure of [a, b], a < b: its length, or on the radial axis its area / volume (signed r across the axis) */
  auto meas = [&](PetscReal a, PetscReal b) -> PetscReal {
    if (!radial) return b - a;
    if (power == 2) return PETSC_PI * PetscAbsReal(b * PetscAbsReal(b) - a * PetscAbsReal(a));
    return 4.0 / 3.0 * PETSC_PI * PetscAbsReal(b * b * b - a * a * a);
  };
  for (PetscInt s = 0; s < len - 1; s++) {
    PetscReal a = ax->xf[s], b = ax->xf[s + 1];
    ax->dx[s] = b - a;
    ax->xc[s] = 0.5 * (a + b);
    ax->cm[s] = meas(a, b);
  }
  ax->cvm.assign(len, 0);
  for (PetscInt s = 1; s < len - 1; s++) ax->cvm[s] = meas(ax->xc[s - 1], ax->xc[s]); /* between the centres of cells s-1 and s */
  for (PetscInt s = 0; s < len; s++) {
    PetscReal r = PetscAbsReal(ax->xf[s]);
    ax->fa[s]   = !radial ? 1.0 : (power == 2 ? 2 * PETSC_PI * r : 4 * PETSC_PI * r * r);
  }
  if (radial && !periodic) { /* ghost cells beyond r = lo > 0 mirror the first cells: keep their measure positive */
    for (PetscInt k = 1; k <= g; k++) {
      ax->cm[g - k] = ax->cm[g + k - 1];
      ax->fa[g - k] = ax->fa[g + k];
    }
  }
  /* the corner weights of -sabot_shear_corners volume: the measures of each cell's two halves,
     [xf, xc] and [xc, xf+], and cw(i) the upper half cell's share of face i's control volume */
  {
    std::vector<PetscReal> hlo(len, 0), hhi(len, 0);
    for (PetscInt s = 0; s < len - 1; s++) {
      hlo[s] = meas(ax->xf[s], ax->xc[s]);
      hhi[s] = meas(ax->xc[s], ax->xf[s + 1]);
    }
    if (radial && !periodic)
      for (PetscInt k = 1; k <= g; k++) { /* mirrored at both ends: the ghost's halves are the edge cells' halves swapped */
        hlo[g - k]         = hhi[g + k - 1];
        hhi[g - k]         = hlo[g + k - 1];
        hlo[g + n + k - 1] = hhi[g + n - k];
        hhi[g + n + k - 1] = hlo[g + n - k];
      }
    ax->wlo.assign(len, 0.5);
    ax->whi.assign(len, 0.5);
    if (radial)
      for (PetscInt s = 0; s < len - 1; s++) {
        const PetscReal t = hlo[s] + hhi[s];
        if (t > 0) {
          ax->wlo[s] = hlo[s] / t;
          ax->whi[s] = hhi[s] / t;
        }
      }
    ax->cw.assign(len, 0.5);
    for (PetscInt s = 1; s < len - 1; s++) {
      const PetscReal t = hhi[s - 1] + hlo[s];
      if (t > 0) ax->cw[s] = hlo[s] / t;
    }
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The deviatoric stress in the Lagrangian step (seed section 2.1; Wilkins 1964 on a staggered grid):
     forces   m_f du_d = dt [ A_d (s_dd,R - s_dd,L)                      normal stress across the face
                            + sum_e (A_e s_de)_upper - (A_e s_de)_lower   shear on the control volume's sides,
                                                                        s_de at the corners = mean of 4 cells
                            + V_f (s_rr - s_hoop)/r ]                  hoop stress on the radial faces (r-z, 1D)
     strain rate and spin at cell centres from the face velocities: normal rates across
     the cell, shear rates and spin as the mean of the four corner values, hoop rate u_r/r;
     work     dE = dt V phi s:D, to the strength-bearing materials in proportion to their volume.
   s is the deviator of the strength-bearing material; the cell carries phi s, phi the volume
   fraction of the strength-bearing materials (so a cell that is mostly void or fluid transmits
   little shear, as the seed's volume-fraction-weighted yield says). With -sabot_void_stress
   released the normal components are carried as strained * phi s, strained the share of the
   step's volume change the materials take (1 - the void's), as the pressure is. A corner's shear
   acts on the two faces it joins times the smaller of their strength-bearing shares S (the mean
   phi of a face's two half cells), and the shear rates take the same weights, so the pair stays
   each other's transpose, conserves momentum and leaves a free surface free of shear traction
   (-sabot_shear_face_share: each face's shear times its own S, the code before session 15); the
   normal and hoop forces act in full (-sabot_normal_share: all of them times S, before session 14). */

#include <sabot/sabotimpl.h>
#include <type_traits>

/* phi = sum of the strength-bearing materials' volume fractions, over the ghosted box, into out. */
static PetscErrorCode StrengthFraction(Sabot s, Vec out)
{
  const PetscInt nm = (PetscInt)s->mat.size();
  PetscScalar   *phi;
  PetscInt       lo[3], hi[3];

  PetscFunctionBegin;
  PetscCall(VecSet(out, 0.0));
  PetscCall(VecGetArray(out, &phi));
  SabotGhostedRange(s->box, lo, hi);
  for (PetscInt m = 0; m < nm; m++) {
    const PetscScalar *vf;
    if (!s->mat[m].has_strength) continue;
    PetscCall(VecGetArrayRead(s->f.vf[m], &vf));
    SabotForBox(s->box, lo, hi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) { phi[o] += vf[o]; });
    PetscCall(VecRestoreArrayRead(s->f.vf[m], &vf));
  }
  PetscCall(VecRestoreArray(out, &phi));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Slots of the hoop components that balance s_rr in radial geometries. */
static PetscInt HoopSlots(const Sabot s, PetscInt h[2])
{
  switch (s->geometry) {
  case SABOT_GEOM_AXISYMMETRIC:
    h[0] = 2;
    return 1;
  case SABOT_GEOM_CYLINDRICAL:
    h[0] = 1;
    return 1;
  case SABOT_GEOM_SPHERICAL:
    h[0] = 1;
    h[1] = 2;
    return 2;
  default:
    return 0;
  }
}

/* Component index of the shear pair (d, e), d != e. */
static inline PetscInt ShearSlot(PetscInt d, PetscInt e)
{
  const PetscInt a = PetscMin(d, e), b = PetscMax(d, e);
  return (a == 0 && b == 1) ? 3 : (a == 1 && b == 2 ? 4 : 5);
}

/* -sabot_shear_corners volume: the share of cell i's half towards its face i + a (a = 0 low, 1 high) in
   that face's control volume, i.e. the cell's weight at the corners on that side of it (along one axis) */
static inline PetscReal HalfShare(const SabotAxis &ax, PetscInt i, PetscInt a)
{
  return a ? 1 - ax.cw[i + 1 + SABOT_GHOST] : ax.cw[i + SABOT_GHOST];
}

/* Does the corner of d-face slot f towards see (the four cells f - sdd, f, f - sdd + see, f + see)
   touch a slip-layer cell? Such a corner carries no shear force and gives no shear rate. Every
   corner a cell's or a face's update tests lies within two cells of it, so each update first asks
   s->slide.slipnear (a slip-layer cell within two cells?), which is no for most of the grid. */
static inline bool SlipCorner(const PetscScalar *layer, PetscInt f, PetscInt sdd, PetscInt see)
{
  return layer[f - sdd] == 4 || layer[f] == 4 || layer[f - sdd + see] == 4 || layer[f + see] == 4;
}

/* The strength-bearing share S of every d-face's control volume (its two half cells), over the
   ghosted box (d-index from one inside its low end): (phi_L + phi_R) / 2, 0 on a face without mass,
   and on a non-periodic domain boundary face the inside cell's phi. Then the weight of each corner,
   the smaller S of the two d-faces it joins along e, min(S_d(f), S_d(f + e)), into
   s->corner_weight[3 d + e][f] (f the lower face; e-index up to one inside the box's high end). */
static PetscErrorCode FaceShares(Sabot s, const PetscScalar *phi, const PetscScalar *M)
{
  const SabotBox &b = s->box;
  PetscInt        glo[3], ghi[3];

  PetscFunctionBegin;
  SabotGhostedRange(b, glo, ghi);
  const size_t nloc = (size_t)b.gm[0] * b.gm[1] * b.gm[2];
  for (PetscInt d = 0; d < s->dim; d++) {
    const SabotAxis &ax = s->axis[d];
    const PetscInt   st = b.st[d];
    PetscInt         l[3] = {glo[0], glo[1], glo[2]};
    l[d]++;
    s->face_share[d].resize(nloc);
    PetscReal *S = s->face_share[d].data();
    SabotForBox(b, l, ghi, [&](PetscInt i, PetscInt j, PetscInt k, PetscInt f) {
      const PetscInt J[3] = {i, j, k};
      if (ax.bc[0] != SABOT_BC_PERIODIC && (J[d] == 0 || J[d] == ax.n)) {
        const PetscInt in = J[d] == 0 ? f : f - st;
        S[f]              = M[in] > 0 ? phi[in] : 0.0;
      } else S[f] = (0.5 * (M[f - st] + M[f]) > 0) ? 0.5 * (phi[f - st] + phi[f]) : 0.0;
    });
    for (PetscInt e = 0; e < s->dim; e++) {
      if (e == d) continue;
      const PetscInt se   = b.st[e];
      PetscInt       h[3] = {ghi[0], ghi[1], ghi[2]};
      h[e]--;
      s->corner_weight[3 * d + e].resize(nloc);
      PetscReal *W = s->corner_weight[3 * d + e].data();
      SabotForBox(b, l, h, [&](PetscInt, PetscInt, PetscInt, PetscInt f) { W[f] = PetscMin(S[f], S[f + se]); });
    }
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The corner weights FaceShares left, CW[3 d + e] (NULL for d = e, beyond the dimension, or with
   -sabot_shear_face_share, when the shear is weighted per face instead): returns whether they are used. */
static bool CornerWeights(const Sabot s, const PetscReal *CW[9])
{
  const bool cwt = !s->shear_face_share;
  for (PetscInt q = 0; q < 9; q++) CW[q] = NULL;
  if (cwt)
    for (PetscInt d = 0; d < s->dim; d++)
      for (PetscInt e = 0; e < s->dim; e++)
        if (e != d) CW[3 * d + e] = s->corner_weight[3 * d + e].data();
  return cwt;
}

PetscErrorCode SabotStressForces(Sabot s, PetscScalar *const u[], const PetscScalar *M, PetscReal dt)
{
  const SabotBox &b = s->box;
  const PetscInt  dim = s->dim, g = SABOT_GHOST;
  PetscInt        lo[3], hi[3], hs[2];
  const PetscInt  nh = HoopSlots(s, hs);
  const PetscScalar *sd[6] = {NULL, NULL, NULL, NULL, NULL, NULL}, *A[3];

  PetscFunctionBegin;
  if (!s->strength) PetscFunctionReturn(PETSC_SUCCESS);
  /* the cell deviators phi s, over the ghosted box, into scratch */
  PetscScalar       *cs[6] = {NULL, NULL, NULL, NULL, NULL, NULL};
  const PetscScalar *phi;
  {
    PetscInt glo[3], ghi[3];
    PetscCall(StrengthFraction(s, s->f.work[7]));
    /* released: the normal components scaled by the strained share of the step (SabotLagrangeStep's
       shares, frozen from the start-of-step velocities), which the pressure and viscosity carry too */
    const PetscBool    released = (PetscBool)(s->void_stress == SABOT_VOID_STRESS_RELEASED);
    const PetscScalar *ssh      = NULL;
    if (released) {
      PetscCall(SabotGhostCell(s, s->f.strained));
      PetscCall(VecGetArrayRead(s->f.strained, &ssh));
    }
    PetscCall(VecGetArrayRead(s->f.work[7], &phi));
    SabotGhostedRange(b, glo, ghi);
    for (PetscInt c = 0; c < 6; c++) {
      if (!s->f.s[c]) continue;
      const PetscScalar *a;
      PetscCall(VecGetArrayRead(s->f.s[c], &a));
      PetscCall(VecGetArray(s->f.work[8 + c], &cs[c])); /* work[8..13], one per component: free in the Lagrangian step */
      if (released && c < 3) SabotForBox(b, glo, ghi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) { cs[c][o] = phi[o] * ssh[o] * a[o]; });
      else SabotForBox(b, glo, ghi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) { cs[c][o] = phi[o] * a[o]; });
      PetscCall(VecRestoreArrayRead(s->f.s[c], &a));
      sd[c] = cs[c];
    }
    if (released) PetscCall(VecRestoreArrayRead(s->f.strained, &ssh));
  }
  for (PetscInt d = 0; d < dim; d++) PetscCall(VecGetArrayRead(s->f.work[d], &A[d]));
  /* the strength-bearing share of each face's control volume, S = (phi_L + phi_R) / 2 (on a domain
     boundary face the inside cell's phi; 0 on a face without mass), over the ghosted box: a
     corner's shear acts on the two faces it joins times the smaller of their shares (FaceShares) */
  if (!s->shear_face_share) PetscCall(FaceShares(s, phi, M));
  const PetscReal *CW[9]; /* [3 d + e] */
  const bool       cwt = CornerWeights(s, CW);
  const PetscScalar *layer = NULL;
  if (s->slide.layer && s->slide.on) PetscCall(VecGetArrayRead(s->slide.layer, &layer));
  /* a corner touching a slip-layer cell carries no shear (else the slip layer, one cell wide, would
     still pass half the shear of its neighbours through the corner means) */
  const char *near = layer ? s->slide.slipnear.data() : NULL;
  bool        sl   = false; /* the face being updated has a slip-layer cell within two cells */
  auto        open = [&](PetscInt f, PetscInt sdd, PetscInt see) -> PetscReal { return (sl && SlipCorner(layer, f, sdd, see)) ? 0.0 : 1.0; };
  const bool vol = s->shear_corners == SABOT_SHEAR_CORNERS_VOLUME;
  SabotOwnedRange(b, lo, hi);
  for (PetscInt d = 0; d < dim; d++) {
    const PetscInt st = b.st[d];
    SabotForBox(b, lo, hi, [&](PetscInt i, PetscInt j, PetscInt k, PetscInt o) {
      const PetscInt I[3] = {i, j, k};
      if (s->axis[d].bc[0] != SABOT_BC_PERIODIC && I[d] == 0) return;
      const PetscReal mf = SabotFaceMass(s->axis[d], I[d], M[o - st], M[o]);
      if (!(mf > 0)) return;
      PetscReal F = A[d][o] * (sd[d][o] - sd[d][o - st]), Fn = F, Fs = 0; /* all; normal and hoop; shear */
      sl          = layer && near[o];
      /* measure of the control volume across d, times the cell measures of the third direction */
      for (PetscInt e = 0; e < dim; e++) {
        if (e == d) continue;
        const PetscInt   c = ShearSlot(d, e), se = b.st[e];
        const SabotAxis &ae = s->axis[e];
        PetscReal        side = s->axis[d].cvm[I[d] + g];
        for (PetscInt t = 0; t < 3; t++)
          if (t != d && t != e) side *= s->axis[t].cm[I[t] + g];
        PetscReal up, dn;
        /* the corner's weight: the smaller share of the two d-faces it joins (1 with -sabot_shear_face_share) */
        const PetscReal cu = cwt ? CW[3 * d + e][o] : 1.0, cl = cwt ? CW[3 * d + e][o - se] : 1.0;
        if (vol) {
          /* each cell by its quarter's share of the corner's control volume, cw of the upper cell */
          const PetscReal wd = s->axis[d].cw[I[d] + g], wu = ae.cw[I[e] + 1 + g], wl = ae.cw[I[e] + g];
          up = open(o, st, se) * cu * ((1 - wu) * ((1 - wd) * sd[c][o - st] + wd * sd[c][o]) + wu * ((1 - wd) * sd[c][o - st + se] + wd * sd[c][o + se]));
          dn = open(o, st, -se) * cl * (wl * ((1 - wd) * sd[c][o - st] + wd * sd[c][o]) + (1 - wl) * ((1 - wd) * sd[c][o - st - se] + wd * sd[c][o - se]));
        } else {
          up = open(o, st, se) * cu * 0.25 * (sd[c][o - st] + sd[c][o] + sd[c][o - st + se] + sd[c][o + se]);
          dn = open(o, st, -se) * cl * 0.25 * (sd[c][o - st] + sd[c][o] + sd[c][o - st - se] + sd[c][o - se]);
        }
        const PetscReal fs = side * (ae.fa[I[e] + 1 + g] * up - ae.fa[I[e] + g] * dn);
        F += fs;
        Fs += fs;
      }
      if (d == 0 && nh) {
        const PetscReal r = s->axis[0].xf[I[0] + g];
        if (r > 0) {
          PetscReal vcv = s->axis[0].cvm[I[0] + g], h = 0;
          for (PetscInt t = 1; t < 3; t++) vcv *= s->axis[t].cm[I[t] + g];
          for (PetscInt q = 0; q < nh; q++) h += 0.5 * ((sd[0][o - st] - sd[hs[q]][o - st]) + (sd[0][o] - sd[hs[q]][o]));
          F += vcv * h / r;
          Fn += vcv * h / r;
        }
      }
      /* The shear: each corner pushes the two faces it joins equally and oppositely, times the
         smaller of their strength-bearing shares (cu, cl above): momentum is conserved, a face
         between a trace of solid and void is not driven by the shear of the full cells at its
         corners, and a corner between a face in the solid and one in void or fluid (share 0)
         carries no shear, so a free surface is free of shear traction. (-sabot_shear_face_share,
         before session 15: the face's own share times all its shear, which a corner's two faces
         then take unequally.) The normal and hoop forces come from the face's own two cells, phi s
         each, and act in full, as the pressure does: on a face between a full cell and void the
         traction is then -p + s_nn, zero at a free surface at rest (with the share, as before
         session 14 and with -sabot_normal_share, it was -p + s_nn / 2) */
      if (s->normal_share) u[d][o] += dt * 0.5 * (phi[o - st] + phi[o]) * F / mf;
      else if (!cwt) u[d][o] += dt * (0.5 * (phi[o - st] + phi[o]) * Fs + Fn) / mf;
      else u[d][o] += dt * (Fs + Fn) / mf;
    });
  }
  PetscCall(VecRestoreArrayRead(s->f.work[7], &phi));
  if (layer) PetscCall(VecRestoreArrayRead(s->slide.layer, &layer));
  for (PetscInt c = 0; c < 6; c++)
    if (cs[c]) PetscCall(VecRestoreArray(s->f.work[8 + c], &cs[c]));
  for (PetscInt d = 0; d < dim; d++) PetscCall(VecRestoreArrayRead(s->f.work[d], &A[d]));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* alpha = 1/2: from the time-centred velocities (the work s:D, which then balances the kinetic
   energy exactly); alpha = 1: from the end-of-step velocities (the stress update: with the
   deviator of the start of the step driving the faces, this is the stable leapfrog pairing, while
   time-centred rates there would make the elastic wave grow by (1 + (omega dt)^2 / 2) a step). */
PetscErrorCode SabotStrainRates(Sabot s, PetscReal alpha)
{
  const SabotBox &b = s->box;
  const PetscInt  dim = s->dim, g = SABOT_GHOST;
  PetscInt        lo[3], hi[3], hs[2];
  const PetscInt  nh = HoopSlots(s, hs);
  const PetscScalar *u[3], *u0[3];
  PetscScalar       *D[6] = {NULL, NULL, NULL, NULL, NULL, NULL}, *W[3] = {NULL, NULL, NULL};

  PetscFunctionBegin;
  if (!s->strength) PetscFunctionReturn(PETSC_SUCCESS);
  for (PetscInt d = 0; d < dim; d++) {
    PetscCall(VecGetArrayRead(s->f.u[d], &u[d]));
    PetscCall(VecGetArrayRead(s->f.u0[d], &u0[d]));
  }
  for (PetscInt c = 0; c < 6; c++)
    if (s->f.D[c]) PetscCall(VecGetArray(s->f.D[c], &D[c]));
  for (PetscInt c = 0; c < 3; c++)
    if (s->f.W[c]) PetscCall(VecGetArray(s->f.W[c], &W[c]));
  auto uh = [&](PetscInt d, PetscInt o) { return alpha * u[d][o] + (1 - alpha) * u0[d][o]; };
  /* cell masses: a face with no mass on either side (void) has no velocity to difference */
  PetscScalar *M;
  {
    const PetscInt nm = (PetscInt)s->mat.size();
    const PetscScalar *V;
    PetscInt           glo[3], ghi[3];
    PetscCall(VecSet(s->f.work[7], 0.0));
    PetscCall(VecGetArray(s->f.work[7], &M));
    PetscCall(VecGetArrayRead(s->f.vol, &V));
    SabotGhostedRange(b, glo, ghi);
    for (PetscInt m = 0; m < nm; m++) {
      const PetscScalar *vf, *rho;
      PetscCall(VecGetArrayRead(s->f.vf[m], &vf));
      PetscCall(VecGetArrayRead(s->f.rho[m], &rho));
      SabotForBox(b, glo, ghi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) { M[o] += vf[o] * rho[o] * V[o]; });
      PetscCall(VecRestoreArrayRead(s->f.vf[m], &vf));
      PetscCall(VecRestoreArrayRead(s->f.rho[m], &rho));
    }
    PetscCall(VecRestoreArrayRead(s->f.vol, &V));
  }
  auto massless = [&](PetscInt d, PetscInt o) { return !(M[o - b.st[d]] + M[o] > 0); };
  /* Silling's slip layer carries the sliding: a corner touching a slip-layer cell carries no shear
     force (SabotStressForces), and no shear rate reaches the cells around it either. Else the
     interface cells, one velocity for the rod's steel and the target beside it, would be sheared
     by half the sliding jump and their (rod-stiff) elastic stress would drag the rod along. The
     cell's shear rate is then the mean over all four corners with those corners' rates as 0 (below). */
  const PetscScalar *layer = NULL;
  if (s->slide.layer && s->slide.on && s->slide.rates) PetscCall(VecGetArrayRead(s->slide.layer, &layer));
  const char *near = layer ? s->slide.slipnear.data() : NULL;
  const bool  vol  = s->shear_corners == SABOT_SHEAR_CORNERS_VOLUME;
  /* the corner weights of SabotStressForces (its face shares): a corner's du_d/dx_e takes the
     smaller share of the two d-faces it differences, its du_e/dx_d that of the two e-faces, so the
     shear rate is the one whose work the forces do. The spin keeps every corner's full rate. */
  const PetscReal *CW[9]; /* [3 d + e]: the corner above d-face f along e */
  const bool       cwt = CornerWeights(s, CW);
  /* templated on the dimension (the corner loops unroll) */
  auto cell = [&](auto DIMC, PetscInt i, PetscInt j, PetscInt k, PetscInt o) {
    constexpr PetscInt DIM = decltype(DIMC)::value;
    const PetscInt     I[3] = {i, j, k};
    const bool         sl   = layer && layer[o] != 4 && near[o]; /* a corner test can succeed (a slip cell keeps all its corners) */
    for (PetscInt c = 0; c < 6; c++)
      if (D[c]) D[c][o] = 0;
    for (PetscInt d = 0; d < DIM; d++) D[d][o] = (uh(d, o + b.st[d]) - uh(d, o)) / s->axis[d].dx[I[d] + g];
    if (nh) {
      const PetscReal r = s->axis[0].xc[I[0] + g], ur = 0.5 * (uh(0, o) + uh(0, o + b.st[0]));
      for (PetscInt q = 0; q < nh; q++) D[hs[q]][o] = r > 0 ? ur / r : 0;
    }
    /* shear rate and spin: mean over the cell's four corners in the (d, e) plane */
    for (PetscInt d = 0; d < DIM; d++)
      for (PetscInt e = d + 1; e < DIM; e++) {
        const PetscInt   sd = b.st[d], se = b.st[e];
        const SabotAxis &ad = s->axis[d], &ae = s->axis[e];
        PetscReal        gam = 0, rot = 0, wc = 0;
        for (PetscInt a = 0; a < 2; a++)     /* d-face: low (a = 0) or high */
          for (PetscInt c = 0; c < 2; c++) { /* e-face: low (c = 0) or high */
            const PetscInt  od = o + a * sd, oe = o + c * se;
            if (sl && SlipCorner(layer, o + a * sd + (c - 1) * se, sd, se)) continue;
            /* the corner's weight: a quarter, or (volume) the cell's quarter's share of the cell */
            const PetscReal om = vol ? HalfShare(ad, I[d], a) * HalfShare(ae, I[e], c) : 0.25;
            wc += om;
            /* du_d/dx_e at the corner: the d-face values of the two cells across the e-face */
            const PetscInt  p1 = od + c * se, p0 = od + (c - 1) * se, q1 = oe + a * sd, q0 = oe + (a - 1) * sd;
            const PetscReal dude = (massless(d, p1) || massless(d, p0)) ? 0.0 : (uh(d, p1) - uh(d, p0)) / (ae.xc[I[e] + c + g] - ae.xc[I[e] + c - 1 + g]);
            /* du_e/dx_d at the corner: the e-face values of the two cells across the d-face */
            const PetscReal dedu = (massless(e, q1) || massless(e, q0)) ? 0.0 : (uh(e, q1) - uh(e, q0)) / (ad.xc[I[d] + a + g] - ad.xc[I[d] + a - 1 + g]);
            const PetscReal wde = cwt ? CW[3 * d + e][p0] : 1.0, wed = cwt ? CW[3 * e + d][q0] : 1.0; /* p1 = p0 + se, q1 = q0 + sd */
            if (s->shear_corners != SABOT_SHEAR_CORNERS_MEAN) {
              /* the transpose of SabotStressForces: the corner (P, Q) = (I[d] + a, I[e] + c) passes
                 the cell's s_de to the d-faces with weight cvm_d(P) fa_e(Q) and to the e-faces with
                 cvm_e(Q) fa_d(P) (the third direction's cm cancels against the cell's measure) */
              const PetscInt  P = I[d] + a + g, Q = I[e] + c + g;
              const PetscReal Vde = ad.cm[I[d] + g] * ae.cm[I[e] + g];
              const PetscReal w1  = ad.cvm[P] * ae.fa[Q] * (ae.xc[Q] - ae.xc[Q - 1]) / Vde;
              const PetscReal w2  = ae.cvm[Q] * ad.fa[P] * (ad.xc[P] - ad.xc[P - 1]) / Vde;
              gam += om * (w1 * wde * dude + w2 * wed * dedu);
            } else gam += om * (wde * dude + wed * dedu);
            rot += om * (dude - dedu);
          }
        /* the shear rate is the mean over all four corners with the slip corners' rates taken as 0:
           the rate whose work s:D the forces do (they leave those corners' stress out). The spin is
           that of the remaining corners. (-sabot_slide_rates_renormalize: the shear rate too, as
           before December 2026; the update then strains the cell by 1/wc more than the forces pay
           for, and the elastic rod's deviatoric work ran to -2.5 kJ on the 0.73 mm grid.) */
        if (wc > 0 && wc < 1) {
          if (s->slide.rates_renorm) gam /= wc;
          rot /= wc;
        }
        D[ShearSlot(d, e)][o] = 0.5 * gam;
        const PetscInt w      = (d == 0 && e == 1) ? 0 : (d == 1 && e == 2 ? 1 : 2);
        W[w][o]               = (w == 2) ? -0.5 * rot : 0.5 * rot; /* W_zx = -W_xz */
      }
  };
  SabotOwnedRange(b, lo, hi);
  if (dim == 3) SabotForBox(b, lo, hi, [&](PetscInt i, PetscInt j, PetscInt k, PetscInt o) { cell(std::integral_constant<PetscInt, 3>{}, i, j, k, o); });
  else if (dim == 2) SabotForBox(b, lo, hi, [&](PetscInt i, PetscInt j, PetscInt k, PetscInt o) { cell(std::integral_constant<PetscInt, 2>{}, i, j, k, o); });
  else SabotForBox(b, lo, hi, [&](PetscInt i, PetscInt j, PetscInt k, PetscInt o) { cell(std::integral_constant<PetscInt, 1>{}, i, j, k, o); });
  PetscCall(VecRestoreArray(s->f.work[7], &M));
  if (layer) PetscCall(VecRestoreArrayRead(s->slide.layer, &layer));
  for (PetscInt d = 0; d < dim; d++) {
    PetscCall(VecRestoreArrayRead(s->f.u[d], &u[d]));
    PetscCall(VecRestoreArrayRead(s->f.u0[d], &u0[d]));
  }
  for (PetscInt c = 0; c < 6; c++)
    if (s->f.D[c]) PetscCall(VecRestoreArray(s->f.D[c], &D[c]));
  for (PetscInt c = 0; c < 3; c++)
    if (s->f.W[c]) PetscCall(VecRestoreArray(s->f.W[c], &W[c]));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The work of the deviatoric forces, exactly: every term of SabotStressForces is a sum of
   contributions of single cells' phi s; the work a contribution does on its face over the step,
   F u_half dt, is taken from the internal energy of the cell it came from (and so total energy is
   conserved, whatever the face weights). Needs the cell deviators phi s and phi that
   SabotStressForces left in work[7..13], and the cell masses in work[6]. */
PetscErrorCode SabotStressWork(Sabot s, PetscReal dt)
{
  const SabotBox &b = s->box;
  const PetscInt  nm = (PetscInt)s->mat.size(), dim = s->dim, g = SABOT_GHOST;
  PetscInt        lo[3], hi[3], hs[2];
  const PetscInt  nh = HoopSlots(s, hs);
  const PetscScalar *phi, *M, *V, *A[3], *u[3], *u0[3], *sd[6] = {NULL, NULL, NULL, NULL, NULL, NULL};
  SabotMatState ms;
  auto         &vf = ms.vf, &rho = ms.rho, &sie = ms.sie;

  PetscFunctionBegin;
  if (!s->strength) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(VecGetArrayRead(s->f.work[7], &phi));
  PetscCall(VecGetArrayRead(s->f.work[6], &M));
  for (PetscInt c = 0; c < 6; c++)
    if (s->f.s[c]) PetscCall(VecGetArrayRead(s->f.work[8 + c], &sd[c]));
  for (PetscInt d = 0; d < dim; d++) {
    PetscCall(VecGetArrayRead(s->f.work[d], &A[d]));
    PetscCall(VecGetArrayRead(s->f.u[d], &u[d]));
    PetscCall(VecGetArrayRead(s->f.u0[d], &u0[d]));
  }
  PetscCall(VecGetArrayRead(s->f.vol, &V));
  PetscCall(SabotMatStateGet(s, &ms));
  const PetscScalar *layer = NULL;
  if (s->slide.layer && s->slide.on) PetscCall(VecGetArrayRead(s->slide.layer, &layer));
  const char *near = layer ? s->slide.slipnear.data() : NULL;
  /* Which faces the forces move: the owned d-faces with d-index 1..n-1 (any along a periodic
     direction) in rows inside the domain. The others are set by their boundary condition (a piston,
     an outflow face; a wall's is 0) or lie outside the domain (the ghost rows beyond a wall). */
  auto moved = [&](PetscInt d, const PetscInt J[3]) -> bool {
    for (PetscInt t = 0; t < dim; t++) {
      const SabotAxis &ax = s->axis[t];
      if (ax.bc[0] == SABOT_BC_PERIODIC) continue;
      if (t == d ? (J[t] <= 0 || J[t] >= ax.n) : (J[t] < 0 || J[t] >= ax.n)) return false;
    }
    return true;
  };
  /* The time-centred velocity of d-face slot f (index J), 0 where it has no mass; weighted (the
     shear forces; all of them with -sabot_normal_share) by the strength-bearing share of its half
     cells. On a domain boundary face the weight is the inside cell's phi (its control volume is the
     inside half cell); outside the domain, the ghosts' mean as inside. */
  auto drive = [&](PetscInt d, PetscInt f, const PetscInt J[3], bool weighted) -> PetscReal {
    const SabotAxis &ax = s->axis[d];
    if (ax.bc[0] != SABOT_BC_PERIODIC && (J[d] == 0 || J[d] == ax.n)) {
      const PetscInt in = J[d] == 0 ? f : f - b.st[d];
      if (!(M[in] > 0)) return 0.0;
      return weighted ? phi[in] * 0.5 * (u[d][f] + u0[d][f]) : 0.5 * (u[d][f] + u0[d][f]);
    }
    if (!(0.5 * (M[f - b.st[d]] + M[f]) > 0)) return 0.0;
    return weighted ? 0.5 * (phi[f - b.st[d]] + phi[f]) * 0.5 * (u[d][f] + u0[d][f]) : 0.5 * (u[d][f] + u0[d][f]);
  };
  /* drive() and moved() of every face the cells' forces reach, once per face (each face serves up
     to 4 dim cells' powers below): one layer inside the ghosted box, which the stencil stays in.
     The weighted velocity only with the per-face shear weight (-sabot_shear_face_share, implied by
     -sabot_normal_share), the unweighted one unless -sabot_normal_share. */
  const PetscReal *CW[9];
  const bool       cwt = CornerWeights(s, CW);
  {
    PetscInt l1[3], h1[3];
    SabotGhostedRange(b, l1, h1);
    for (PetscInt d = 0; d < dim; d++) {
      l1[d]++;
      h1[d]--;
    }
    const size_t nloc = (size_t)b.gm[0] * b.gm[1] * b.gm[2];
    for (PetscInt d = 0; d < dim; d++) {
      if (!cwt) s->face_drive[d].resize(nloc); /* only the box below is written and read */
      s->face_moved[d].resize(nloc);
      if (!s->normal_share) s->face_vel[d].resize(nloc);
      PetscReal *D  = cwt ? NULL : s->face_drive[d].data();
      PetscReal *Uv = s->normal_share ? NULL : s->face_vel[d].data();
      char      *Mv = s->face_moved[d].data();
      SabotForBox(b, l1, h1, [&](PetscInt i, PetscInt j, PetscInt k, PetscInt f) {
        const PetscInt J[3] = {i, j, k};
        if (D) D[f] = drive(d, f, J, true);
        if (Uv) Uv[f] = drive(d, f, J, false);
        Mv[f]               = moved(d, J) ? 1 : 0;
      });
    }
  }
  const PetscReal *Dd[3] = {NULL, NULL, NULL}; /* the weighted velocities (NULL with the corner weights) */
  if (!cwt)
    for (PetscInt d = 0; d < dim; d++) Dd[d] = s->face_drive[d].data();
  const char      *Md[3] = {s->face_moved[0].data(), dim > 1 ? s->face_moved[1].data() : NULL, dim > 2 ? s->face_moved[2].data() : NULL};
  const PetscReal *Dn[3] = {Dd[0], Dd[1], Dd[2]}; /* what the normal and hoop forces drive */
  if (!s->normal_share)
    for (PetscInt d = 0; d < dim; d++) Dn[d] = s->face_vel[d].data();
  /* the shear: the face's weighted velocity (-sabot_shear_face_share), or its velocity and each
     corner's weight CW, the smaller share of the two faces it joins (SabotStressForces) */
  const PetscReal *const *Ds = cwt ? Dn : Dd;
  /* The power of the stress phi s of cell o (index I) on the faces its forces reach (*W), on the
     faces the forces move (*Wm) and on the others (*Wo), W. Templated on the dimension (the loops
     unroll); the sums run in the same order in every dimension. */
  const bool vol = s->shear_corners == SABOT_SHEAR_CORNERS_VOLUME;
  auto       power = [&](auto DIMC, const PetscInt I[3], PetscInt o, PetscReal *W, PetscReal *Wm, PetscReal *Wo) {
    constexpr PetscInt DIM = decltype(DIMC)::value;
    const bool         sl  = layer && near[o]; /* as in SabotStressForces */
    auto               open = [&](PetscInt f, PetscInt sdd, PetscInt see) -> PetscReal { return (sl && SlipCorner(layer, f, sdd, see)) ? 0.0 : 1.0; };
    PetscReal          w0 = 0, wm = 0, wo = 0;
    auto               add = [&](PetscInt d, PetscInt f, PetscReal coef, bool normal = false) {
      const PetscReal p = coef * (normal ? Dn : Ds)[d][f];
      w0 += p;
      if (Md[d][f]) wm += p;
      else wo += p;
    };
    for (PetscInt d = 0; d < DIM; d++) {
      const PetscInt st = b.st[d];
      /* normal stress: pushes its low face (+) and its high face (-) */
      add(d, o, A[d][o] * sd[d][o], true);
      add(d, o + st, -A[d][o + st] * sd[d][o], true);
      /* shear: a quarter of each of the corner stresses of the faces around it */
      for (PetscInt e = 0; e < DIM; e++) {
        if (e == d) continue;
        const PetscInt   c = ShearSlot(d, e), se = b.st[e], t = 3 - d - e;
        const SabotAxis &ae = s->axis[e];
        const PetscReal  cmt = s->axis[t].cm[I[t] + g];
        /* the cell's weight in its corners (a, c): a quarter, or (volume) HalfShare along d times along e */
        for (PetscInt a = 0; a < 2; a++) { /* the d-face at d-index I[d] + a */
          /* measure of the control volume across d, times the cell measure of the third direction */
          const PetscReal side = s->axis[d].cvm[I[d] + a + g] * cmt, wd = vol ? HalfShare(s->axis[d], I[d], a) : 0;
          const PetscReal qu = (vol ? wd * HalfShare(ae, I[e], 1) : 0.25) * sd[c][o], ql = (vol ? wd * HalfShare(ae, I[e], 0) : 0.25) * sd[c][o];
          for (PetscInt r = -1; r <= 1; r++) { /* in the e-row I[e] + r */
            const PetscInt f = o + a * st + r * se, je = I[e] + r;
            PetscReal      w = 0;
            /* the corner weights: the face's upper corner joins it to f + se, its lower to f - se */
            const PetscReal cu = (cwt && r != 1) ? CW[3 * d + e][f] : 1.0, cl = (cwt && r != -1) ? CW[3 * d + e][f - se] : 1.0;
            if (vol) {
              /* c is in the face's upper corner (r = 0: the cell's upper corner; r = -1: its lower) */
              if (r == 0 || r == -1) w += open(f, st, se) * cu * ae.fa[je + 1 + g] * (r == 0 ? qu : ql);
              /* and in its lower corner (r = 0: the cell's lower corner; r = +1: its upper) */
              if (r == 0 || r == 1) w -= open(f, st, -se) * cl * ae.fa[je + g] * (r == 0 ? ql : qu);
              add(d, f, side * w);
            } else {
              if (r == 0 || r == -1) w += open(f, st, se) * cu * ae.fa[je + 1 + g]; /* c is in the face's upper corner (r = 0, -1) */
              if (r == 0 || r == 1) w -= open(f, st, -se) * cl * ae.fa[je + g];     /* and in its lower corner (r = 0, +1) */
              add(d, f, side * w * qu);
            }
          }
        }
      }
    }
    if (nh) { /* hoop: half of (s_rr - s_hoop)/r on each of the cell's two radial faces */
      PetscReal h = 0;
      for (PetscInt q = 0; q < nh; q++) h += sd[0][o] - sd[hs[q]][o];
      for (PetscInt a = 0; a < 2; a++) {
        const PetscReal r = s->axis[0].xf[I[0] + a + g];
        if (!(r > 0)) continue;
        PetscReal vcv = s->axis[0].cvm[I[0] + a + g];
        for (PetscInt t = 1; t < 3; t++) vcv *= s->axis[t].cm[I[t] + g];
        add(0, o + a * b.st[0], 0.5 * vcv * h / r, true);
      }
    }
    *W  = w0;
    *Wm = wm;
    *Wo = wo;
  };
  /* A cell whose deviator phi s is zero in every component (void, fluid) does no work: every term
     above is then +-0 (the face velocities are finite) and the sums stay +0, so it is skipped. */
  PetscInt nsd = 0;
  const PetscScalar *sdl[6];
  for (PetscInt c = 0; c < 6; c++)
    if (sd[c]) sdl[nsd++] = sd[c];
  auto stressed = [&](PetscInt o) {
    for (PetscInt c = 0; c < nsd; c++)
      if (sdl[c][o] != 0) return true;
    return false;
  };
  auto cellpower = [&](const PetscInt I[3], PetscInt o, PetscReal *W, PetscReal *Wm, PetscReal *Wo) {
    if (!stressed(o)) {
      *W = *Wm = *Wo = 0;
      return;
    }
    if (dim == 3) power(std::integral_constant<PetscInt, 3>{}, I, o, W, Wm, Wo);
    else if (dim == 2) power(std::integral_constant<PetscInt, 2>{}, I, o, W, Wm, Wo);
    else power(std::integral_constant<PetscInt, 1>{}, I, o, W, Wm, Wo);
  };
  /* Energy through the domain boundary (history's boundary_work): what a cell's stress does on the
     faces the forces do not move leaves the domain; what the stress of a ghost cell beyond a
     non-periodic boundary does on the faces they move (its share of their corner shear) enters. At
     a wall the two cancel (the shear ghosts are odd); at a piston or an outflow face they do not. */
  PetscReal bwork = 0; /* J */
  SabotOwnedRange(b, lo, hi);
  for (PetscInt d = 0; d < dim; d++) {
    const SabotAxis &ax = s->axis[d];
    if (ax.bc[0] == SABOT_BC_PERIODIC) continue;
    for (PetscInt side = 0; side < 2; side++) {
      if (side == 0 ? b.xs[d] != 0 : b.xs[d] + b.xm[d] != ax.n) continue;
      PetscInt gl[3] = {lo[0], lo[1], lo[2]}, gh[3] = {hi[0], hi[1], hi[2]};
      gl[d] = side == 0 ? -1 : ax.n;
      gh[d] = gl[d] + 1;
      SabotForBox(b, gl, gh, [&](PetscInt i, PetscInt j, PetscInt k, PetscInt o) {
        const PetscInt I[3] = {i, j, k};
        PetscReal      W, Wm, Wo;
        cellpower(I, o, &W, &Wm, &Wo);
        bwork += dt * Wm;
      });
    }
  }
  SabotForBox(b, lo, hi, [&](PetscInt i, PetscInt j, PetscInt k, PetscInt o) {
    const PetscInt I[3] = {i, j, k};
    PetscReal      W, Wm, Wo; /* power of this cell's stress on the faces, W */
    cellpower(I, o, &W, &Wm, &Wo);
    if (W == 0) return;
    const PetscReal dE = -dt * W; /* J: what the faces gained, this cell lost */
    bwork -= dt * Wo;             /* what the faces the forces do not move took left the domain */
    PetscReal       vs = 0;
    for (PetscInt m = 0; m < nm; m++)
      if (s->mat[m].has_strength) vs += vf[m][o];
    PetscReal Ms = 0, Mall = 0;
    for (PetscInt m = 0; m < nm; m++) {
      const PetscReal mm = rho[m][o] * vf[m][o] * V[o];
      Mall += mm;
      if (s->mat[m].has_strength) Ms += mm;
    }
    /* to the strength-bearing materials by volume (their share of the stress), else by mass */
    for (PetscInt m = 0; m < nm; m++) {
      const PetscReal mm = rho[m][o] * vf[m][o] * V[o];
      if (!(mm > 0)) continue;
      PetscReal de = 0;
      if (vs > 0 && Ms > 0) {
        if (s->mat[m].has_strength) de = dE * (vf[m][o] / vs);
      } else if (Mall > 0) de = dE * mm / Mall;
      sie[m][o] += de / mm;
      s->hist.ledger[SABOT_LEDGER_N * m + SABOT_LEDGER_DEVIATORIC] += de;
    }
  });
  s->hist.boundary_work += bwork;
  PetscCall(VecRestoreArrayRead(s->f.work[7], &phi));
  PetscCall(VecRestoreArrayRead(s->f.work[6], &M));
  if (layer) PetscCall(VecRestoreArrayRead(s->slide.layer, &layer));
  for (PetscInt c = 0; c < 6; c++)
    if (s->f.s[c]) PetscCall(VecRestoreArrayRead(s->f.work[8 + c], &sd[c]));
  for (PetscInt d = 0; d < dim; d++) {
    PetscCall(VecRestoreArrayRead(s->f.work[d], &A[d]));
    PetscCall(VecRestoreArrayRead(s->f.u[d], &u[d]));
    PetscCall(VecRestoreArrayRead(s->f.u0[d], &u0[d]));
  }
  PetscCall(VecRestoreArrayRead(s->f.vol, &V));
  PetscCall(SabotMatStateRestore(s, &ms));
  PetscFunctionReturn(PETSC_SUCCESS);
}

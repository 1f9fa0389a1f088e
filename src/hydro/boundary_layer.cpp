/* Silling's boundary layer algorithm (seed section 2.2; Silling 1992): sliding between a hard and
   a soft material is moved out of the mixed cells into cells of the soft material.
   Each step, for every hard/soft pair (a material is present in a cell above -sabot_slide_vf_min;
   the cell is on the hard side when its hard fraction is above -sabot_slide_hard_fraction, 0.5 by
   default, else on the soft side, where it may hold a trace of the hard material):
     interface cells      hard-side cells that hold the soft material too, or have a soft-side face
                          neighbour holding either material;
     hard boundary layer  hard-side cells within the layer width of an interface cell;
     soft boundary layer  soft-side cells holding the soft material within the layer width;
     slip layer           soft-side cells within the slip width: their deviatoric stress is set to
                          zero, so the sliding happens there (frictionless sliding), and their
                          material gains no plastic strain from it (material/constitutive.cpp skips
                          their strength update: the sliding is not plastic work). A trace of the
                          hard material there (the remap smears the penetrator's surface into the
                          next cells) slides with them: kept on the hard side, an elastic trace
                          sheared between the rod and the target would drag the two together;
     friction             at each interface cell: normal n = -grad(vf_hard)/|grad(vf_hard)| (hard to
                          soft); the locally averaged stress of each material over a (2k+1)^dim block
                          (the seed's 9 x 9 x 9 for k = 4) gives the compressive normal traction
                          p_n = -n.sigma.n; the relative velocity of the two materials, averaged over the
                          same block, gives the tangential direction t; the Coulomb traction mu p_n acts
                          on the interface area |grad vf_hard| V of the cell, against t on the hard
                          material and along t on the soft. That force is spread as a body force over
                          the cell's hard layer and, with the opposite sign, over its soft layer beyond
                          the slip layer (by volume: the slip layer, free of shear, would only be
                          dragged along), so momentum is conserved exactly; the work the friction forces do is
                          returned as heat to the cells that carry them, so total energy is too.
   The averaging block and the layers reach several cells away: a second DMDA with the same ownership
   and a wide stencil serves this stage only, so results do not depend on the decomposition. */
#include <sabot/sabotimpl.h>
#include <cmath>

const char *const SabotLayerNames[] = {"none", "interface", "hard", "soft", "slip"};

/* packed per cell: the scalars below, then dim velocity components, then the deviator components
   the problem has (s->slide.sslot), s->slide.nf in all */
enum { F_VFH, F_VFS, F_PH, F_PS, F_MH, F_MS, F_VOL, F_V0 };
enum { I_F0, I_VH = 3, I_VS, I_ON, I_NFIELD };

PetscErrorCode SabotSlideSetFromOptions(Sabot s)
{
  char     *hard[16], *soft[16];
  PetscInt  nh = 16, ns = 16;
  PetscBool fh, fs;

  PetscFunctionBegin;
  PetscOptionsBegin(s->comm, NULL, "Boundary layer algorithm (Silling)", "Sabot");
  PetscCall(PetscOptionsStringArray("-sabot_slide_hard", "Hard material(s) of the sliding pairs (e.g. the penetrator)", "Sabot", hard, &nh, &fh));
  PetscCall(PetscOptionsStringArray("-sabot_slide_soft", "Soft material(s) of the sliding pairs, one per hard material (e.g. the target)", "Sabot", soft, &ns, &fs));
  PetscCall(PetscOptionsReal("-sabot_slide_friction", "Coulomb friction coefficient mu across the sliding interface (0: frictionless)", "Sabot", s->slide.mu, &s->slide.mu, NULL));
  PetscCall(PetscOptionsReal("-sabot_slide_slip_width", "Slip-layer thickness w_sl, m (0: one cell of the finest size)", "Sabot", s->slide.slip_width, &s->slide.slip_width, NULL));
  PetscCall(PetscOptionsReal("-sabot_slide_layer_width", "Boundary-layer thickness (hard and soft), m (0: two cells of the finest size)", "Sabot", s->slide.layer_width, &s->slide.layer_width, NULL));
  PetscCall(PetscOptionsInt("-sabot_slide_average_cells", "Half-width k of the (2k+1)^dim averaging block for stresses and velocities (the seed: 4, i.e. 9 x 9 x 9)", "Sabot", s->slide.kavg, &s->slide.kavg, NULL));
  PetscCall(PetscOptionsReal("-sabot_slide_vf_min", "Smallest volume fraction that counts a material as present in a cell", "Sabot", s->slide.vf_min, &s->slide.vf_min, NULL));
  PetscCall(PetscOptionsReal("-sabot_slide_hard_fraction", "Hard-material volume fraction above which a cell belongs to the hard side (interface and hard layer); a cell with less (a trace beside the penetrator) sides with the soft material and can be in the slip layer (0: -sabot_slide_vf_min, every cell holding the hard material)", "Sabot", s->slide.hard_fraction, &s->slide.hard_fraction, NULL));
  PetscCall(PetscOptionsBool("-sabot_slide_remap_tangential", "In the remap, material crossing between the hard layers and the slip layer keeps the tangential velocity of the side it enters (experimental; 0: upwind, as everywhere else)", "Sabot", s->slide.remap_tangential, &s->slide.remap_tangential, NULL));
  PetscCall(PetscOptionsBool("-sabot_slide_slip_strain", "Run the strength update in the slip layer too, as before December 2026: its sliding then counts as plastic strain although the stress it returns to the yield surface is zeroed before it does any work (default 0: the slip layer keeps a zero deviator and gains no plastic strain)", "Sabot", s->slide.slip_strain, &s->slide.slip_strain, NULL));
  PetscCall(PetscOptionsBool("-sabot_slide_rates_renormalize", "With -sabot_slide_rates, take a cell's shear rate as the mean over the corners that remain, as before December 2026 (default 0: the mean over all four with the slip corners' rates as 0, the rate whose work the forces do)", "Sabot", s->slide.rates_renorm, &s->slide.rates_renorm, NULL));
  PetscCall(PetscOptionsBool("-sabot_slide_rates", "Keep the sliding out of the shear rates of the cells beside the slip layer (0: corner means across it, for comparison)", "Sabot", s->slide.rates, &s->slide.rates, NULL));
  PetscCall(PetscOptionsBool("-sabot_slide_soft_traction", "Take the friction's normal traction from the soft material's block-averaged n.sigma.n alone (0: the mean of both materials'; the hard one's average reaches into the penetrator, whose elastic ringing can cancel the target's compression)", "Sabot", s->slide.soft_traction, &s->slide.soft_traction, NULL));
  PetscCall(PetscOptionsBool("-sabot_slide", "Apply the boundary layer algorithm to the pairs (0: off, for comparison)", "Sabot", s->slide.on, &s->slide.on, NULL));
  PetscOptionsEnd();
  if (!fh && !fs) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCheck(fh && fs && nh == ns, s->comm, PETSC_ERR_USER_INPUT, "Give -sabot_slide_hard and -sabot_slide_soft with the same number of materials (got %" PetscInt_FMT " and %" PetscInt_FMT ")", fh ? nh : 0, fs ? ns : 0);
  PetscCheck(s->slide.mu >= 0, s->comm, PETSC_ERR_USER_INPUT, "-sabot_slide_friction must be >= 0, got %g", (double)s->slide.mu);
  PetscCheck(s->slide.slip_width >= 0 && s->slide.layer_width >= 0, s->comm, PETSC_ERR_USER_INPUT, "-sabot_slide_slip_width and -sabot_slide_layer_width must be > 0 m (or 0 for the default of one and two cells)");
  PetscCheck(s->slide.kavg >= 1 && s->slide.kavg <= 8, s->comm, PETSC_ERR_USER_INPUT, "-sabot_slide_average_cells must be in [1, 8], got %" PetscInt_FMT, s->slide.kavg);
  PetscCheck(s->slide.vf_min > 0 && s->slide.vf_min < 0.5, s->comm, PETSC_ERR_USER_INPUT, "-sabot_slide_vf_min must be in (0, 0.5)");
  PetscCheck(s->slide.hard_fraction == 0 || (s->slide.hard_fraction >= s->slide.vf_min && s->slide.hard_fraction < 1), s->comm, PETSC_ERR_USER_INPUT, "-sabot_slide_hard_fraction must be 0 or in [-sabot_slide_vf_min, 1) = [%g, 1), got %g", (double)s->slide.vf_min, (double)s->slide.hard_fraction);
  for (PetscInt k = 0; k < nh; k++) {
    PetscInt h, so;
    PetscCall(SabotFindMaterial(s, hard[k], &h));
    PetscCall(SabotFindMaterial(s, soft[k], &so));
    PetscCheck(h >= 0, s->comm, PETSC_ERR_USER_INPUT, "-sabot_slide_hard %s is not a material of -sabot_materials", hard[k]);
    PetscCheck(so >= 0, s->comm, PETSC_ERR_USER_INPUT, "-sabot_slide_soft %s is not a material of -sabot_materials", soft[k]);
    PetscCheck(h != so, s->comm, PETSC_ERR_USER_INPUT, "A sliding pair needs two different materials (got %s twice)", hard[k]);
    s->slide.pairs.push_back({h, so});
    PetscCall(PetscFree(hard[k]));
    PetscCall(PetscFree(soft[k]));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotSlideSetUp(Sabot s)
{
  PetscReal hmin = PETSC_MAX_REAL;

  PetscFunctionBegin;
  if (s->slide.pairs.empty()) {
    for (auto &B : s->body) PetscCheck(!B.slip_correction, s->comm, PETSC_ERR_USER_INPUT, "-%s_slip_correction needs the boundary layer algorithm (-sabot_slide_hard/-sabot_slide_soft)", B.name.c_str());
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  for (PetscInt d = 0; d < s->dim; d++)
    for (PetscInt i = 0; i < s->axis[d].n; i++) hmin = PetscMin(hmin, s->axis[d].dx[i + SABOT_GHOST]);
  if (s->slide.slip_width == 0) s->slide.slip_width = hmin;
  if (s->slide.layer_width == 0) s->slide.layer_width = 2 * hmin;
  PetscCheck(s->slide.slip_width < s->slide.layer_width, s->comm, PETSC_ERR_USER_INPUT, "The slip layer (-sabot_slide_slip_width %g m) must lie inside the boundary layer (-sabot_slide_layer_width %g m), which must be wider (the friction's reaction acts between them)", (double)s->slide.slip_width, (double)s->slide.layer_width);
  s->slide.klay = (PetscInt)PetscCeilReal(s->slide.layer_width / hmin - 1e-9) + 1;
  for (auto &B : s->body) /* seed EQ 1 */
    if (B.slip_correction) {
      PetscCheck(B.radius > 0, s->comm, PETSC_ERR_USER_INPUT, "-%s_slip_correction needs the body's -%s_radius", B.name.c_str(), B.name.c_str());
      const PetscReal f = PetscSqr((B.radius + 0.5 * s->slide.slip_width) / B.radius);
      /* more mass, same state: the density and the material's reference density rise together */
      B.density *= f;
      s->mat[B.material].density_scale = f;
      s->mat[B.material].rho0 *= f;
      PetscCall(PetscInfo(NULL, "Body %s: density raised by %g (seed EQ 1) to %g kg/m^3\n", B.name.c_str(), (double)f, (double)B.density));
    }
  const PetscInt w = PetscMax(s->slide.kavg, s->slide.klay);
  s->slide.nf = F_V0 + s->dim;
  for (PetscInt c = 0; c < 6; c++) s->slide.sslot[c] = s->f.s[c] ? s->slide.nf++ : -1;
  /* the block sums (BlockSums) take the components 0 .. n-1 from consecutive slots: the problem's
     are xx yy zz, + xy in 2D, all six in 3D */
  for (PetscInt c = 1; c < 6; c++) PetscCheck(s->slide.sslot[c] < 0 || s->slide.sslot[c - 1] == s->slide.sslot[c] - 1, PETSC_COMM_SELF, PETSC_ERR_PLIB, "Deviator components not packed in order");
  {
    const PetscInt nsl = s->slide.nf - (F_V0 + s->dim);
    PetscCheck(nsl == 0 || nsl == (s->dim == 1 ? 3 : s->dim == 2 ? 4 : 6), PETSC_COMM_SELF, PETSC_ERR_PLIB, "Unexpected number of deviator components");
  }
  const PetscInt F_NFIELD = s->slide.nf;
  /* a DMDA with the cell DMDA's ownership and the wide stencil this stage needs */
  {
    const PetscInt *lx, *ly, *lz;
    PetscInt        m, n, p, N[3];
    DMBoundaryType  bt[3];
    PetscCall(DMDAGetInfo(s->da, NULL, &N[0], &N[1], &N[2], &m, &n, &p, NULL, NULL, &bt[0], &bt[1], &bt[2], NULL));
    PetscCall(DMDAGetOwnershipRanges(s->da, &lx, &ly, &lz));
    for (PetscInt d = 0; d < s->dim; d++) {
      const PetscInt nr = d == 0 ? m : (d == 1 ? n : p);
      const PetscInt *l = d == 0 ? lx : (d == 1 ? ly : lz);
      for (PetscInt r = 0; r < nr; r++) PetscCheck(l[r] >= w, s->comm, PETSC_ERR_USER_INPUT, "The boundary layer algorithm reaches %" PetscInt_FMT " cells; every rank needs at least that many per direction (direction %" PetscInt_FMT " has a rank with %" PetscInt_FMT "): use fewer ranks", w, d, l[r]);
    }
    if (s->dim == 1) PetscCall(DMDACreate1d(s->comm, bt[0], N[0], F_NFIELD, w, lx, &s->slide.da));
    else if (s->dim == 2) PetscCall(DMDACreate2d(s->comm, bt[0], bt[1], DMDA_STENCIL_BOX, N[0], N[1], m, n, F_NFIELD, w, lx, ly, &s->slide.da));
    else PetscCall(DMDACreate3d(s->comm, bt[0], bt[1], bt[2], DMDA_STENCIL_BOX, N[0], N[1], N[2], m, n, p, F_NFIELD, w, lx, ly, lz, &s->slide.da));
    PetscCall(DMSetUp(s->slide.da));
    PetscCall(DMDACreateCompatibleDMDA(s->slide.da, I_NFIELD, &s->slide.dai));
  }
  PetscCall(SabotGhostScatterCreate(s->slide.da, &s->slide.ghost));
  PetscCall(SabotGhostScatterCreate(s->slide.dai, &s->slide.ghosti));
  PetscCall(DMCreateLocalVector(s->slide.da, &s->slide.l));
  PetscCall(VecSet(s->slide.l, 0)); /* once: the exchange never writes the slots beyond a non-periodic boundary */
  PetscCall(DMCreateLocalVector(s->slide.dai, &s->slide.li));
  PetscCall(VecSet(s->slide.li, 0)); /* once, as l: its physical-ghost slots must read as no interface; then
                                        only the interface cells' entries are set and reset */
  for (PetscInt d = 0; d < s->dim; d++) {
    PetscCall(DMCreateLocalVector(s->da, &s->slide.force[d]));
    PetscCall(VecSet(s->slide.force[d], 0));
  }
  PetscCall(DMCreateLocalVector(s->da, &s->slide.layer));
  PetscCall(VecSet(s->slide.layer, 0));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotSlideDestroy(Sabot s)
{
  PetscFunctionBegin;
  PetscCall(VecDestroy(&s->slide.l));
  PetscCall(VecDestroy(&s->slide.li));
  PetscCall(SabotGhostScatterDestroy(&s->slide.ghost));
  PetscCall(SabotGhostScatterDestroy(&s->slide.ghosti));
  for (PetscInt d = 0; d < 3; d++) PetscCall(VecDestroy(&s->slide.force[d]));
  PetscCall(VecDestroy(&s->slide.layer));
  PetscCall(DMDestroy(&s->slide.da));
  PetscCall(DMDestroy(&s->slide.dai));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The block sums of one interface cell (SabotSlideApply, 2.): per material (0 hard, 1 soft) its
   volume-weighted stress -p I + s, its volume, its mass-weighted velocity and its mass, over the
   wide-local cells [c0, c1] in the order k, j, i ascending (so the sums do not depend on the
   decomposition). DIM velocity components; the NSL deviator components 0 .. NSL-1 in consecutive
   slots from s0 (the others are 0, and their sums stay 0). */
template <int DIM, int NSL>
static void BlockSums(const PetscScalar *a, PetscInt nf, PetscInt s0, const PetscInt gm[3], const PetscInt c0[3], const PetscInt c1[3], PetscReal vmin, PetscReal sig[2][6], PetscReal vel[2][3], PetscReal wsum[2], PetscReal msum[2])
{
  /* two lanes at a time (GCC/Clang vector extension): each lane does the scalar code's operations
     in the scalar code's order, so the sums are the same numbers */
  typedef PetscReal v2 __attribute__((vector_size(16)));
  v2        S[2][3] = {}, U[2][2] = {};
  PetscReal W[2] = {0, 0}, Ms[2] = {0, 0};
  for (PetscInt c = c0[2]; c <= c1[2]; c++)
    for (PetscInt bb = c0[1]; bb <= c1[1]; bb++) {
      const PetscScalar *z = a + nf * (c0[0] + gm[0] * (bb + gm[1] * c));
      for (PetscInt aa = c0[0]; aa <= c1[0]; aa++, z += nf) {
        const PetscBool hh = (PetscBool)(z[F_VFH] > vmin), hs = (PetscBool)(z[F_VFS] > vmin);
        if (!hh && !hs) continue;
        /* the deviator (0 beyond NSL) and the velocity (0 beyond DIM), in lanes */
        const v2        d01 = {NSL > 0 ? z[s0] : 0.0, NSL > 1 ? z[s0 + 1] : 0.0};
        const v2        d23 = {NSL > 2 ? z[s0 + 2] : 0.0, NSL > 3 ? z[s0 + 3] : 0.0};
        const v2        d45 = {NSL > 4 ? z[s0 + 4] : 0.0, NSL > 5 ? z[s0 + 5] : 0.0};
        const v2        u01 = {z[F_V0], DIM > 1 ? z[F_V0 + 1] : 0.0};
        const v2        u2  = {DIM > 2 ? z[F_V0 + 2] : 0.0, 0.0};
        const PetscReal vol = z[F_VOL];
        for (PetscInt mm = 0; mm < 2; mm++) {
          if (!(mm ? hs : hh)) continue;
          const PetscReal wv = z[mm ? F_VFS : F_VFH] * vol, mass = z[mm ? F_MS : F_MH], pm = z[mm ? F_PS : F_PH];
          const v2        w2 = {wv, wv}, m2 = {mass, mass}, pp = {pm, pm}, p0 = {pm, 0.0};
          /* xx yy zz: wv (dev - p); the shear components: wv (dev - 0), the same number as wv dev */
          S[mm][0] += w2 * (d01 - pp);
          S[mm][1] += w2 * (d23 - p0);
          S[mm][2] += w2 * (d45 - (v2){0.0, 0.0});
          W[mm] += wv;
          U[mm][0] += m2 * u01;
          if (DIM > 2) U[mm][1] += m2 * u2;
          Ms[mm] += mass;
        }
      }
    }
  for (PetscInt mm = 0; mm < 2; mm++) {
    for (PetscInt cc = 0; cc < 6; cc++) sig[mm][cc] = S[mm][cc / 2][cc % 2];
    for (PetscInt d = 0; d < 3; d++) vel[mm][d] = d < DIM ? U[mm][d / 2][d % 2] : 0.0;
    wsum[mm] = W[mm];
    msum[mm] = Ms[mm];
  }
}

/* Classify the layers, zero the deviator in the slip layer and compute the friction body forces
   (N per cell) for the coming Lagrangian step. Needs the start-of-step state with ghosts. */
PetscErrorCode SabotSlideApply(Sabot s)
{
  const SabotBox &b = s->box;
  const PetscInt  dim = s->dim, g = SABOT_GHOST;
  PetscInt        lo[3], hi[3];

  PetscFunctionBegin;
  if (s->slide.pairs.empty() || !s->slide.on) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscLogEventBegin(SABOT_Slide, 0, 0, 0, 0));
  SabotOwnedRange(b, lo, hi);
  /* back to zero forces and no layers: a cell with a force has a layer class, so only the cells
     with a class need it; the ghost slots are all rewritten by the exchange at the end, or never */
  {
    PetscScalar *F[3], *lay;
    for (PetscInt d = 0; d < dim; d++) PetscCall(VecGetArray(s->slide.force[d], &F[d]));
    PetscCall(VecGetArray(s->slide.layer, &lay));
    SabotForBox(b, s->slide.mlo, s->slide.mhi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) {
      if (lay[o] == 0) return;
      lay[o] = 0;
      for (PetscInt d = 0; d < dim; d++) F[d][o] = 0;
    });
    for (PetscInt d = 0; d < 3; d++) { /* empty, until the pairs below mark their boxes */
      s->slide.mlo[d] = hi[d];
      s->slide.mhi[d] = lo[d];
    }
    for (PetscInt d = 0; d < dim; d++) PetscCall(VecRestoreArray(s->slide.force[d], &F[d]));
    PetscCall(VecRestoreArray(s->slide.layer, &lay));
  }
  const PetscInt K = s->slide.kavg, L = s->slide.klay;
  const PetscReal vmin = s->slide.vf_min, wsl = s->slide.slip_width, wl = s->slide.layer_width;
  /* a cell is on the hard side (interface, hard layer) when its hard fraction is above fh; a trace
     below that (hard material the remap smeared beside the penetrator, mostly void or soft) sides
     with the soft material */
  const PetscReal fh = s->slide.hard_fraction > 0 ? s->slide.hard_fraction : vmin;
  const PetscInt  F_NFIELD = s->slide.nf, *sslot = s->slide.sslot;
  for (auto &pr : s->slide.pairs) {
    const PetscInt H = pr[0], S = pr[1];
    PetscInt       hlo[3], hhi[3]; /* bounding box of the owned cells that hold the hard material */
    for (PetscInt d = 0; d < 3; d++) {
      hlo[d] = hi[d];
      hhi[d] = lo[d];
    }
    /* indexing of the wide local arrays */
    PetscInt gs[3] = {0, 0, 0}, gm[3] = {1, 1, 1};
    PetscCall(DMDAGetGhostCorners(s->slide.da, &gs[0], &gs[1], &gs[2], &gm[0], &gm[1], &gm[2]));
    auto wat = [&](PetscInt i, PetscInt j, PetscInt k) { return (i - gs[0]) + gm[0] * ((j - gs[1]) + gm[1] * (k - gs[2])); };
    /* 0. the bounding box of the owned cells that hold the hard material, and of all ranks' (gbox,
       its upper ends negated for the one MIN): every cell this stage reads lies within the reach w = max(K, L) of an interface cell,
       which holds the hard material, so only the cells within w of that global box are packed (a
       periodic direction: all of them, the reach wraps) */
    PetscInt plo[3], phi[3];         /* the owned cells packed */
    PetscInt ilo[3], ihi[3];         /* where interface cells can be: the global box (all of a periodic direction) */
    {
      const PetscScalar *vfh;
      PetscCall(VecGetArrayRead(s->f.vf[H], &vfh));
      SabotForBox(b, lo, hi, [&](PetscInt i, PetscInt j, PetscInt k, PetscInt o) {
        if (!(vfh[o] > vmin)) return;
        const PetscInt I[3] = {i, j, k};
        for (PetscInt d = 0; d < 3; d++) {
          hlo[d] = PetscMin(hlo[d], I[d]);
          hhi[d] = PetscMax(hhi[d], I[d] + 1);
        }
      });
      PetscCall(VecRestoreArrayRead(s->f.vf[H], &vfh));
      PetscInt box[6], gbox[6];
      for (PetscInt d = 0; d < 3; d++) {
        box[d]     = hlo[d] < hhi[d] ? hlo[d] : PETSC_MAX_INT;
        box[3 + d] = hlo[d] < hhi[d] ? -hhi[d] : PETSC_MAX_INT;
      }
      PetscCall(MPIU_Allreduce(box, gbox, 6, MPIU_INT, MPI_MIN, s->comm));
      const PetscInt w = PetscMax(K, L);
      for (PetscInt d = 0; d < 3; d++) {
        plo[d] = lo[d];
        phi[d] = hi[d];
        ilo[d] = PETSC_MIN_INT;
        ihi[d] = PETSC_MAX_INT;
        if (d >= dim || s->axis[d].bc[0] == SABOT_BC_PERIODIC) continue;
        if (gbox[d] == PETSC_MAX_INT) phi[d] = plo[d], ihi[d] = ilo[d] = 0; /* no hard material anywhere: nothing is read */
        else {
          plo[d] = PetscMax(lo[d], gbox[d] - w);
          phi[d] = PetscMax(plo[d], PetscMin(hi[d], -gbox[3 + d] + w));
          ilo[d] = gbox[d];
          ihi[d] = -gbox[3 + d];
        }
      }
    }
    /* 1. pack those owned cells into the wide DMDA's local vector and exchange its ghosts (physical
       ghosts stay empty; slots beyond the packed cells keep what they had, and are not read) */
    {
      PetscScalar       *a;
      const PetscScalar *vfh, *vfs, *ph, *ps, *rh, *rs, *V, *u[3], *sd[6] = {NULL, NULL, NULL, NULL, NULL, NULL};
      PetscInt           ns = 0, dslot[6];
      const PetscScalar *dsrc[6];
      PetscCall(VecGetArray(s->slide.l, &a));
      PetscCall(VecGetArrayRead(s->f.vf[H], &vfh));
      PetscCall(VecGetArrayRead(s->f.vf[S], &vfs));
      PetscCall(VecGetArrayRead(s->f.pm[H], &ph));
      PetscCall(VecGetArrayRead(s->f.pm[S], &ps));
      PetscCall(VecGetArrayRead(s->f.rho[H], &rh));
      PetscCall(VecGetArrayRead(s->f.rho[S], &rs));
      PetscCall(VecGetArrayRead(s->f.vol, &V));
      for (PetscInt d = 0; d < dim; d++) PetscCall(VecGetArrayRead(s->f.u[d], &u[d]));
      for (PetscInt c = 0; c < 6; c++)
        if (s->f.s[c]) PetscCall(VecGetArrayRead(s->f.s[c], &sd[c]));
      for (PetscInt c = 0; c < 6; c++)
        if (sslot[c] >= 0) {
          dslot[ns]  = sslot[c];
          dsrc[ns++] = sd[c];
        }
      SabotForBox(b, plo, phi, [&](PetscInt i, PetscInt j, PetscInt k, PetscInt o) {
        PetscScalar *x = a + F_NFIELD * wat(i, j, k);
        x[F_VFH] = vfh[o];
        x[F_VFS] = vfs[o];
        /* the rest is read only where the cell holds one of the two (then the material's slots) */
        if (!(vfh[o] > vmin) && !(vfs[o] > vmin)) return;
        x[F_PH]  = ph[o];
        x[F_PS]  = ps[o];
        x[F_MH]  = vfh[o] * rh[o] * V[o];
        x[F_MS]  = vfs[o] * rs[o] * V[o];
        x[F_VOL] = V[o];
        for (PetscInt d = 0; d < dim; d++) x[F_V0 + d] = 0.5 * (u[d][o] + u[d][o + b.st[d]]);
        for (PetscInt c = 0; c < ns; c++) x[dslot[c]] = dsrc[c][o];
      });
      PetscCall(SabotGhostScatterApply(s->slide.ghost, a));
      PetscCall(VecRestoreArray(s->slide.l, &a));
      PetscCall(VecRestoreArrayRead(s->f.vf[H], &vfh));
      PetscCall(VecRestoreArrayRead(s->f.vf[S], &vfs));
      PetscCall(VecRestoreArrayRead(s->f.pm[H], &ph));
      PetscCall(VecRestoreArrayRead(s->f.pm[S], &ps));
      PetscCall(VecRestoreArrayRead(s->f.rho[H], &rh));
      PetscCall(VecRestoreArrayRead(s->f.rho[S], &rs));
      PetscCall(VecRestoreArrayRead(s->f.vol, &V));
      for (PetscInt d = 0; d < dim; d++) PetscCall(VecRestoreArrayRead(s->f.u[d], &u[d]));
      for (PetscInt c = 0; c < 6; c++)
        if (s->f.s[c]) PetscCall(VecRestoreArrayRead(s->f.s[c], &sd[c]));
    }
    PetscInt ext[3] = {0, 0, 0};
    for (PetscInt d = 0; d < dim; d++) ext[d] = 1;
    /* the indices inside the domain along each direction, [dlo, dhi) (a periodic one: the whole
       wide box); the blocks below are clipped to them */
    PetscInt dlo[3], dhi[3];
    for (PetscInt d = 0; d < 3; d++) {
      const PetscBool wall = (PetscBool)(d < dim && s->axis[d].bc[0] != SABOT_BC_PERIODIC);
      dlo[d]               = wall ? 0 : gs[d];
      dhi[d]               = wall ? s->axis[d].n : gs[d] + gm[d];
    }
    auto inside = [&](PetscInt i, PetscInt j, PetscInt k) {
      const PetscInt I[3] = {i, j, k};
      for (PetscInt d = 0; d < dim; d++)
        if (I[d] < dlo[d] || I[d] >= dhi[d]) return false;
      return true;
    };
    /* cell centre and width along d for any index of the wide box (the axis arrays keep only
       SABOT_GHOST slots beyond the ends: wrap periodic indices by the period), tabulated once */
    std::vector<PetscReal> tab(2 * (gm[0] + gm[1] + gm[2]));
    const PetscReal       *xcw[3], *dxw[3];
    {
      PetscReal *t = tab.data();
      for (PetscInt d = 0; d < 3; d++) {
        for (PetscInt J = gs[d]; J < gs[d] + gm[d]; J++) {
          PetscReal xc = 0, dx = 1;
          if (d < dim) {
            const SabotAxis &ax = s->axis[d];
            if (J >= -g && J < ax.n + g) {
              xc = ax.xc[J + g];
              dx = ax.dx[J + g];
            } else {
              const PetscInt w = ((J % ax.n) + ax.n) % ax.n;
              xc               = ax.xc[w + g] + (ax.hi - ax.lo) * (PetscReal)((J - w) / ax.n);
              dx               = ax.dx[w + g];
            }
          }
          t[J - gs[d]]         = xc;
          t[gm[d] + J - gs[d]] = dx;
        }
        xcw[d] = t - gs[d];
        dxw[d] = t + gm[d] - gs[d];
        t += 2 * gm[d];
      }
    }
    /* half the smallest width of cell J */
    auto halfwidth = [&](const PetscInt J[3]) {
      PetscReal h = PETSC_MAX_REAL;
      for (PetscInt d = 0; d < dim; d++) h = PetscMin(h, dxw[d][J[d]]);
      return 0.5 * h;
    };
    /* the gap from interface cell I's centre to the near side of cell J: their centres' distance less
       half J's smallest width (halfwidth(J)). J is in a layer of width w when the gap is at most w,
       so the first row of cells next to the interface forms a slip layer of one cell's width. The
       block loops tabulate, along each direction of a block [c0, c1] around I, the squared centre
       offsets sq[d] (0 beyond dim) and the widths hw[d] (PETSC_MAX_REAL beyond dim), and add the
       squares in the order x, y, z */
    std::vector<PetscReal> geo(6 * (2 * PetscMax(K, L) + 1));
    PetscReal             *sq[3], *hw[3];
    for (PetscInt d = 0; d < 3; d++) {
      sq[d] = geo.data() + (2 * d) * (2 * PetscMax(K, L) + 1);
      hw[d] = geo.data() + (2 * d + 1) * (2 * PetscMax(K, L) + 1);
    }
    auto tabulate = [&](const PetscInt I[3], const PetscInt c0[3], const PetscInt c1[3]) {
      for (PetscInt d = 0; d < 3; d++)
        for (PetscInt J = c0[d]; J <= c1[d]; J++) {
          const PetscReal dx = xcw[d][I[d]] - xcw[d][J];
          sq[d][J - c0[d]]   = d < dim ? dx * dx : 0.0;
          hw[d][J - c0[d]]   = d < dim ? dxw[d][J] : PETSC_MAX_REAL;
        }
    };
    /* the block of half-width r around I, clipped to the domain: [c0, c1] per direction */
    auto block = [&](const PetscInt I[3], PetscInt r, PetscInt c0[3], PetscInt c1[3]) {
      for (PetscInt d = 0; d < 3; d++) {
        c0[d] = PetscMax(I[d] - r * ext[d], dlo[d]);
        c1[d] = PetscMin(I[d] + r * ext[d], dhi[d] - 1);
      }
    };
    /* the deviator components each averaged stress takes (0: none; the pressure still counts):
       0 .. nsl-1, in consecutive slots from slf[0] (SabotSlideSetUp) */
    PetscInt nsl = 0, slf[6];
    for (PetscInt c = 0; c < 6; c++)
      if (sslot[c] >= 0) slf[nsl++] = sslot[c];
    /* 2. interface cells (owned, among those holding the hard material): friction force and the
       volumes of the layers they serve */
    {
      const PetscScalar *a;
      PetscScalar       *q;
      PetscCall(VecGetArrayRead(s->slide.l, &a));
      PetscCall(VecGetArray(s->slide.li, &q));
      /* back to zero: only an interface cell has nonzero entries (owned slots; the exchange
         rewrites the ghost ones) */
      for (PetscInt w : s->slide.iface)
        for (PetscInt f = 0; f < I_NFIELD; f++) q[I_NFIELD * w + f] = 0;
      s->slide.iface.clear();
      SabotForBox(b, hlo, hhi, [&](PetscInt i, PetscInt j, PetscInt k, PetscInt) {
        PetscScalar       *y = q + I_NFIELD * wat(i, j, k);
        const PetscScalar *x = a + F_NFIELD * wat(i, j, k);
        if (!(x[F_VFH] > fh)) return;
        const PetscInt I[3] = {i, j, k};
        /* an interface cell is on the hard side and holds the soft material too, or has a face
           neighbour on the soft side that holds either (the two can meet on a cell face with no
           mixed cell between them: without this the soft cell beyond would get no slip layer and
           stick to the rod; and a neighbour holding only a trace of the hard material in void must
           become slip layer, else its trace, sheared between the rod and the target, drags them) */
        PetscBool contact = (PetscBool)(x[F_VFS] > vmin);
        for (PetscInt d = 0; d < dim && !contact; d++)
          for (PetscInt sgn = -1; sgn <= 1 && !contact; sgn += 2) {
            PetscInt J[3] = {i, j, k};
            J[d] += sgn;
            if (!inside(J[0], J[1], J[2])) continue;
            const PetscScalar *z = a + F_NFIELD * wat(J[0], J[1], J[2]);
            if (!(z[F_VFH] > fh) && (z[F_VFS] > vmin || z[F_VFH] > vmin)) contact = PETSC_TRUE; /* a soft-side neighbour */
          }
        if (!contact) return;
        y[I_ON]             = 1;
        s->slide.iface.push_back(wat(i, j, k));
        /* normal: -grad vf_hard by centred differences */
        PetscReal nrm[3] = {0, 0, 0}, gn = 0;
        for (PetscInt d = 0; d < dim; d++) {
          PetscInt Ip[3] = {i, j, k}, Im[3] = {i, j, k};
          Ip[d]++;
          Im[d]--;
          const PetscReal vp = inside(Ip[0], Ip[1], Ip[2]) ? a[F_NFIELD * wat(Ip[0], Ip[1], Ip[2]) + F_VFH] : x[F_VFH];
          const PetscReal vm = inside(Im[0], Im[1], Im[2]) ? a[F_NFIELD * wat(Im[0], Im[1], Im[2]) + F_VFH] : x[F_VFH];
          nrm[d] = -(vp - vm) / (s->axis[d].xc[I[d] + 1 + g] - s->axis[d].xc[I[d] - 1 + g]);
          gn += nrm[d] * nrm[d];
        }
        gn = PetscSqrtReal(gn);
        if (!(gn > 0)) return;
        for (PetscInt d = 0; d < dim; d++) nrm[d] /= gn;
        /* averages over the block: each material's stress (-p I + s), its mass-weighted velocity.
           Every sum runs over the block in the same order (k, j, i ascending); a component the
           problem lacks gets 0 terms, which leave it 0 */
        PetscReal sig[2][6] = {{0}}, vel[2][3] = {{0}}, wsum[2] = {0, 0}, msum[2] = {0, 0};
        PetscInt  c0[3], c1[3];
        block(I, K, c0, c1);
        {
          PetscInt w0[3], w1[3]; /* the block in wide-local indices */
          for (PetscInt d = 0; d < 3; d++) {
            w0[d] = c0[d] - gs[d];
            w1[d] = c1[d] - gs[d];
          }
          if (dim == 3 && nsl == 6) BlockSums<3, 6>(a, F_NFIELD, slf[0], gm, w0, w1, vmin, sig, vel, wsum, msum);
          else if (dim == 2 && nsl == 4) BlockSums<2, 4>(a, F_NFIELD, slf[0], gm, w0, w1, vmin, sig, vel, wsum, msum);
          else if (dim == 1 && nsl == 3) BlockSums<1, 3>(a, F_NFIELD, slf[0], gm, w0, w1, vmin, sig, vel, wsum, msum);
          else if (dim == 3 && nsl == 0) BlockSums<3, 0>(a, F_NFIELD, 0, gm, w0, w1, vmin, sig, vel, wsum, msum);
          else if (dim == 2 && nsl == 0) BlockSums<2, 0>(a, F_NFIELD, 0, gm, w0, w1, vmin, sig, vel, wsum, msum);
          else BlockSums<1, 0>(a, F_NFIELD, 0, gm, w0, w1, vmin, sig, vel, wsum, msum);
        }
        if (!(wsum[0] > 0 && wsum[1] > 0 && msum[0] > 0 && msum[1] > 0)) return;
        /* compressive normal traction: mean of the two materials' n.sigma.n, or with
           -sabot_slide_soft_traction the soft material's (index 1) alone */
        PetscReal       pn = 0;
        const PetscInt  m0 = s->slide.soft_traction ? 1 : 0;
        const PetscReal wn = s->slide.soft_traction ? 1.0 : 0.5;
        for (PetscInt mm = m0; mm < 2; mm++) {
          PetscReal Sg[3][3];
          for (PetscInt cc = 0; cc < 6; cc++) {
            const PetscInt p0 = SabotStressPairs[cc][0], p1 = SabotStressPairs[cc][1];
            Sg[p0][p1] = Sg[p1][p0] = sig[mm][cc] / wsum[mm];
          }
          for (PetscInt d = 0; d < 3; d++)
            for (PetscInt e = 0; e < 3; e++) pn -= wn * nrm[d] * Sg[d][e] * nrm[e];
        }
        PetscReal vt[3], vn = 0, vtn = 0;
        for (PetscInt d = 0; d < 3; d++) {
          vt[d] = vel[0][d] / msum[0] - vel[1][d] / msum[1];
          vn += vt[d] * nrm[d];
        }
        for (PetscInt d = 0; d < 3; d++) {
          vt[d] -= vn * nrm[d];
          vtn += vt[d] * vt[d];
        }
        vtn = PetscSqrtReal(vtn);
        /* layer volumes this interface cell serves */
        PetscReal VH = 0, VS = 0, MHl = 0, MSl = 0;
        block(I, L, c0, c1);
        tabulate(I, c0, c1);
        for (PetscInt c = c0[2]; c <= c1[2]; c++)
          for (PetscInt bb = c0[1]; bb <= c1[1]; bb++) {
            const PetscScalar *z    = a + F_NFIELD * wat(c0[0], bb, c);
            const PetscReal    yy   = sq[1][bb - c0[1]], zz = sq[2][c - c0[2]];
            const PetscReal    hrow = PetscMin(hw[1][bb - c0[1]], hw[2][c - c0[2]]);
            for (PetscInt aa = c0[0]; aa <= c1[0]; aa++, z += F_NFIELD) {
              const PetscBool hard = (PetscBool)(z[F_VFH] > fh);
              if (!hard && !(z[F_VFS] > vmin)) continue; /* no soft material on the soft side: in no layer that carries a force */
              const PetscReal gp = PetscSqrtReal(sq[0][aa - c0[0]] + yy + zz) - 0.5 * PetscMin(hw[0][aa - c0[0]], hrow); /* the gap */
              if (gp > wl) continue;
              if (hard) {
                VH += z[F_VOL];
                MHl += z[F_MH] + z[F_MS];
              } else if (gp > wsl) { /* the reaction goes to the soft layer beyond the slip layer */
                VS += z[F_VOL];
                MSl += z[F_MS];
              }
            }
          }
        y[I_VH] = VH;
        y[I_VS] = VS;
        if (!(pn > 0) || !(vtn > 0) || s->slide.mu == 0 || !(VH > 0) || !(VS > 0)) return; /* both layers carry it, or neither */
        /* Coulomb traction on the interface area in the cell; no more impulse than stops the sliding */
        /* the interface's area in the cell: the cell's volume over its thickness across the plane
           (exact for a plane crossing an axis-aligned cell; |grad vf| V would give half of it
           when the interface crosses a single row of cells) */
        PetscReal thick = 0;
        for (PetscInt d = 0; d < dim; d++) thick += PetscAbsReal(nrm[d]) * s->axis[d].dx[I[d] + g];
        const PetscReal area = x[F_VOL] / thick;
        PetscReal       Fm   = s->slide.mu * pn * area;
        /* the layers that carry the force: their reduced mass, shared with the other interface
           cells that reach them (about (2L+1)^(dim-1) of them), bounds the impulse */
        PetscReal share = 1;
        for (PetscInt d = 1; d < dim; d++) share *= 2 * L + 1;
        const PetscReal mred = (MHl > 0 && MSl > 0) ? MHl * MSl / (MHl + MSl) / share : 0.0;
        Fm                   = PetscMin(Fm, mred * vtn / s->dt);
        for (PetscInt d = 0; d < dim; d++) y[I_F0 + d] = -Fm * vt[d] / vtn; /* on the hard material */
      });
      PetscCall(VecRestoreArrayRead(s->slide.l, &a));
      PetscCall(SabotGhostScatterApply(s->slide.ghosti, q));
      PetscCall(VecRestoreArray(s->slide.li, &q));
    }
    /* 3. owned cells: layer class, slip-layer zero deviator, gathered body force */
    {
      const PetscScalar *a, *q;
      PetscScalar       *F[3], *lay, *sd[6] = {NULL, NULL, NULL, NULL, NULL, NULL};
      PetscCall(VecGetArrayRead(s->slide.l, &a));
      PetscCall(VecGetArrayRead(s->slide.li, &q));
      for (PetscInt d = 0; d < dim; d++) PetscCall(VecGetArray(s->slide.force[d], &F[d]));
      PetscCall(VecGetArray(s->slide.layer, &lay));
      for (PetscInt c = 0; c < 6; c++)
        if (s->f.s[c]) PetscCall(VecGetArray(s->f.s[c], &sd[c]));
      PetscScalar *al[6] = {NULL, NULL, NULL, NULL, NULL, NULL}, *vs[6] = {NULL, NULL, NULL, NULL, NULL, NULL};
      for (PetscInt c = 0; c < 6; c++) {
        if (s->f.alpha[c]) PetscCall(VecGetArray(s->f.alpha[c], &al[c]));
        if (s->f.stretch[c]) PetscCall(VecGetArray(s->f.stretch[c], &vs[c]));
      }
      /* the interface flags of the cells within the layer reach of the owned ones (on), and the
         owned cells with an interface cell within that reach (nr, a box of half-width L): each
         interface cell marks its box, so the (2L+1)^dim search below runs only near the
         interfaces (the rest of the target would find nothing), over the bounding box of the
         marked cells */
      const PetscInt ntot = gm[0] * gm[1] * gm[2];
      if ((PetscInt)s->slide.near.size() < 2 * ntot) s->slide.near.resize(2 * ntot);
      char    *nr = s->slide.near.data(), *on = nr + ntot;
      PetscInt olo[3], ohi[3], nlo[3], nhi[3], r[3] = {0, 0, 0}; /* owned range and marked box, wide-local indices */
      for (PetscInt d = 0; d < dim; d++) r[d] = L;
      for (PetscInt d = 0; d < 3; d++) {
        olo[d] = b.xs[d] - gs[d];
        ohi[d] = olo[d] + b.xm[d];
        nlo[d] = ohi[d];
        nhi[d] = olo[d];
      }
      PetscCall(PetscArrayzero(nr, 2 * ntot));
      /* and, per row of that reach, its interface cells in ascending i (rows from row0); they lie
         in the global box of the hard material, [slo, shi) in wide-local indices */
      PetscInt rlo[3], rhi[3], slo[3], shi[3];
      for (PetscInt d = 0; d < 3; d++) {
        rlo[d] = PetscMax(0, olo[d] - r[d]);
        rhi[d] = PetscMin(gm[d], ohi[d] + r[d]);
        slo[d] = ilo[d] == PETSC_MIN_INT ? rlo[d] : PetscMax(rlo[d], ilo[d] - gs[d]);
        shi[d] = ihi[d] == PETSC_MAX_INT ? rhi[d] : PetscMin(rhi[d], ihi[d] - gs[d]);
      }
      const PetscInt        nry = rhi[1] - rlo[1];
      std::vector<PetscInt> row0((size_t)(nry * (rhi[2] - rlo[2]) + 1)), ion;
      for (PetscInt kk = rlo[2]; kk < rhi[2]; kk++)
        for (PetscInt jj = rlo[1]; jj < rhi[1]; jj++) {
          row0[(jj - rlo[1]) + nry * (kk - rlo[2])] = (PetscInt)ion.size();
          if (kk < slo[2] || kk >= shi[2] || jj < slo[1] || jj >= shi[1]) continue;
          for (PetscInt ii = slo[0]; ii < shi[0]; ii++) {
            const PetscInt w = ii + gm[0] * (jj + gm[1] * kk);
            on[w]            = q[I_NFIELD * w + I_ON] != 0;
            if (!on[w]) continue;
            ion.push_back(ii);
            const PetscInt c[3] = {ii, jj, kk};
            PetscInt       mlo[3], mhi[3];
            for (PetscInt d = 0; d < 3; d++) {
              mlo[d] = PetscMax(olo[d], c[d] - r[d]);
              mhi[d] = PetscMin(ohi[d], c[d] + r[d] + 1);
              nlo[d] = PetscMin(nlo[d], mlo[d]);
              nhi[d] = PetscMax(nhi[d], mhi[d]);
            }
            for (PetscInt k2 = mlo[2]; k2 < mhi[2]; k2++)
              for (PetscInt j2 = mlo[1]; j2 < mhi[1]; j2++) memset(nr + mlo[0] + gm[0] * (j2 + gm[1] * k2), 1, mhi[0] - mlo[0]);
          }
        }
      row0.back() = (PetscInt)ion.size();
      PetscInt blo[3], bhi[3]; /* the marked box in the cell DMDA's global indices */
      for (PetscInt d = 0; d < 3; d++) {
        blo[d] = nlo[d] + gs[d];
        bhi[d] = PetscMax(nhi[d], nlo[d]) + gs[d];
      }
      for (PetscInt d = 0; d < 3; d++) { /* the union over the pairs: where forces and classes can be */
        s->slide.mlo[d] = PetscMin(s->slide.mlo[d], blo[d]);
        s->slide.mhi[d] = PetscMax(s->slide.mhi[d], bhi[d]);
      }
      SabotForBox(b, blo, bhi, [&](PetscInt i, PetscInt j, PetscInt k, PetscInt o) {
        const PetscInt     I[3] = {i, j, k};
        const PetscInt     wI   = wat(i, j, k);
        const PetscScalar *x    = a + F_NFIELD * wI;
        const PetscBool    hasH = (PetscBool)(x[F_VFH] > fh), hasS = (PetscBool)(x[F_VFS] > vmin);
        if (!hasS && !(x[F_VFH] > vmin)) return; /* neither material (fh >= vmin: a hard-side cell holds it) */
        if (!nr[wI]) return;
        const PetscReal hI = halfwidth(I), vol = x[F_VOL];
        /* the gap from J to I is gp(r2) = sqrt(r2) - hI (r2 their centres' squared distance), in
           floating point a non-decreasing function of r2. So the smallest gap is gp(the smallest
           r2), and the tests gp > w need the square root only for an r2 within a hair of
           (w + hI)^2 (gt): else the answer is plain, the same as the rounded gap's */
        auto gt = [&](PetscReal r2, PetscReal w) {
          const PetscReal t2 = (w + hI) * (w + hI);
          if (r2 > t2 * (1 + 1e-9)) return true;
          if (r2 < t2 * (1 - 1e-9)) return false;
          return PetscSqrtReal(r2) - hI > w;
        };
        PetscReal rmin = PETSC_MAX_REAL; /* the smallest r2 of an interface cell within the layer width */
        PetscInt  c0[3], c1[3];
        block(I, L, c0, c1);
        tabulate(I, c0, c1);
        for (PetscInt c = c0[2]; c <= c1[2]; c++) {
          const PetscInt *r0 = row0.data() + (c0[1] - gs[1] - rlo[1]) + nry * (c - gs[2] - rlo[2]);
          for (PetscInt bb = c0[1]; bb <= c1[1]; bb++, r0++) {
            const PetscInt pe = r0[1];
            for (PetscInt p = r0[0]; p < pe; p++) { /* the interface cells of the row, as the block's i runs */
              const PetscInt aa = ion[p] + gs[0];
              if (aa < c0[0]) continue;
              if (aa > c1[0]) break;
              const PetscScalar *y  = q + I_NFIELD * wat(aa, bb, c);
              const PetscReal    r2 = sq[0][aa - c0[0]] + sq[1][bb - c0[1]] + sq[2][c - c0[2]]; /* J = (aa, bb, c) */
              if (gt(r2, wl)) continue;
              rmin = PetscMin(rmin, r2);
              if (hasH) {
                if (y[I_VH] > 0)
                  for (PetscInt d = 0; d < dim; d++) F[d][o] += y[I_F0 + d] * vol / y[I_VH];
              } else if (hasS && y[I_VS] > 0 && gt(r2, wsl))
                for (PetscInt d = 0; d < dim; d++) F[d][o] -= y[I_F0 + d] * vol / y[I_VS];
            }
          }
        }
        if (rmin == PETSC_MAX_REAL) return;
        const PetscReal dmin2 = PetscSqrtReal(rmin) - hI; /* the smallest gap */
        PetscInt cls = 0;
        if (on[wI]) cls = 1;
        else if (hasH) cls = 2;
        else cls = (dmin2 <= wsl) ? 4 : (hasS ? 3 : 0); /* dmin2: the smallest gap, m; beyond the slip layer a trace alone is in no layer */
        if (lay[o] == 0 || cls == 4) lay[o] = cls;
        if (cls == 4)
          for (PetscInt c = 0; c < 6; c++) {
            if (sd[c]) sd[c][o] = 0; /* the slip layer carries no deviatoric stress */
            if (al[c]) al[c][o] = 0; /* nor a back stress */
            if (vs[c]) vs[c][o] = 0; /* and its material starts again from V = I */
          }
      });
      PetscCall(VecRestoreArrayRead(s->slide.l, &a));
      PetscCall(VecRestoreArrayRead(s->slide.li, &q));
      for (PetscInt d = 0; d < dim; d++) PetscCall(VecRestoreArray(s->slide.force[d], &F[d]));
      PetscCall(VecRestoreArray(s->slide.layer, &lay));
      for (PetscInt c = 0; c < 6; c++)
        if (s->f.s[c]) PetscCall(VecRestoreArray(s->f.s[c], &sd[c]));
      for (PetscInt c = 0; c < 6; c++) {
        if (s->f.alpha[c]) PetscCall(VecRestoreArray(s->f.alpha[c], &al[c]));
        if (s->f.stretch[c]) PetscCall(VecRestoreArray(s->f.stretch[c], &vs[c]));
      }
    }
  }
  /* the Lagrangian step reads the neighbours' forces and deviators */
  /* (SabotSlideForces reads a force across a face inside the domain only, never in a physical ghost) */
  for (PetscInt d = 0; d < dim; d++) PetscCall(SabotGhostCellExchange(s, s->slide.force[d]));
  PetscCall(SabotGhostCell(s, s->slide.layer)); /* the shear forces read the neighbours' class */
  /* the cells of the ghosted box with a slip-layer cell within two cells (a box of half-width 2),
     ghosts included: the corner tests of a cell's or face's update (stress.cpp) read only cells
     that near, so elsewhere they all fail */
  {
    const PetscScalar *lay;
    const PetscInt     ext[3] = {2, dim > 1 ? 2 : 0, dim > 2 ? 2 : 0};
    s->slide.slipnear.assign((size_t)b.n, 0);
    char *nr = s->slide.slipnear.data();
    PetscCall(VecGetArrayRead(s->slide.layer, &lay));
    for (PetscInt q = 0; q < b.n; q++) {
      if (lay[q] != 4) continue;
      const PetscInt Q[3] = {q % b.gm[0], (q / b.gm[0]) % b.gm[1], q / (b.gm[0] * b.gm[1])};
      PetscInt       m0[3], m1[3];
      for (PetscInt d = 0; d < 3; d++) {
        m0[d] = PetscMax(Q[d] - ext[d], 0);
        m1[d] = PetscMin(Q[d] + ext[d], b.gm[d] - 1);
      }
      for (PetscInt k = m0[2]; k <= m1[2]; k++)
        for (PetscInt j = m0[1]; j <= m1[1]; j++)
          for (PetscInt i = m0[0]; i <= m1[0]; i++) nr[i + b.gm[0] * (j + b.gm[1] * k)] = 1;
    }
    PetscCall(VecRestoreArrayRead(s->slide.layer, &lay));
  }
  for (PetscInt c = 0; c < 6; c++)
    if (s->f.s[c]) PetscCall(SabotGhostStress(s, c));
  PetscCall(PetscLogEventEnd(SABOT_Slide, 0, 0, 0, 0));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Face accelerations from the friction body forces: half of a cell's force to each of its d-faces. */
PetscErrorCode SabotSlideForces(Sabot s, PetscScalar *const u[], const PetscScalar *M, PetscReal dt)
{
  const SabotBox &b = s->box;
  PetscInt        lo[3], hi[3];

  PetscFunctionBegin;
  if (s->slide.pairs.empty() || !s->slide.on) PetscFunctionReturn(PETSC_SUCCESS);
  SabotOwnedRange(b, lo, hi);
  for (PetscInt d = 0; d < s->dim; d++) {
    const PetscScalar *F;
    const PetscInt     st = b.st[d];
    PetscCall(VecGetArrayRead(s->slide.force[d], &F));
    auto face = [&](PetscInt i, PetscInt j, PetscInt k, PetscInt o) {
      if (F[o - st] == 0 && F[o] == 0) return; /* adding a zero would change nothing but a -0 */
      const PetscInt I[3] = {i, j, k};
      if (s->axis[d].bc[0] != SABOT_BC_PERIODIC && I[d] == 0) return;
      const PetscReal mf = SabotFaceMass(s->axis[d], I[d], M[o - st], M[o]);
      if (mf > 0) u[d][o] += dt * 0.5 * (F[o - st] + F[o]) / mf;
    };
    /* the owned cells with a force lie in [mlo, mhi), so the faces with one in [mlo, mhi + 1) along
       d; the first owned plane of faces also reads the ghost cell below it, which another rank (or
       the periodic image) set */
    PetscInt flo[3], fhi[3], plo[3], phi[3];
    for (PetscInt e = 0; e < 3; e++) {
      flo[e] = PetscMax(lo[e], s->slide.mlo[e]);
      fhi[e] = PetscMin(hi[e], s->slide.mhi[e] + (e == d));
      plo[e] = lo[e];
      phi[e] = hi[e];
    }
    phi[d] = lo[d] + 1;
    flo[d] = PetscMax(flo[d], lo[d] + 1);
    SabotForBox(b, plo, phi, face);
    SabotForBox(b, flo, fhi, face);
    PetscCall(VecRestoreArrayRead(s->slide.force[d], &F));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The work of the friction forces, F . u_half dt per cell, back into internal energy (by mass). */
PetscErrorCode SabotSlideHeat(Sabot s, PetscReal dt)
{
  const SabotBox &b = s->box;
  const PetscInt  nm = (PetscInt)s->mat.size(), dim = s->dim;
  PetscInt        lo[3], hi[3];
  const PetscScalar *F[3], *u[3], *u0[3], *V;
  SabotMatState ms;
  auto         &vf = ms.vf, &rho = ms.rho, &sie = ms.sie;

  PetscFunctionBegin;
  if (s->slide.pairs.empty() || !s->slide.on) PetscFunctionReturn(PETSC_SUCCESS);
  for (PetscInt d = 0; d < dim; d++) {
    PetscCall(VecGetArrayRead(s->slide.force[d], &F[d]));
    PetscCall(VecGetArrayRead(s->f.u[d], &u[d]));
    PetscCall(VecGetArrayRead(s->f.u0[d], &u0[d]));
  }
  PetscCall(VecGetArrayRead(s->f.vol, &V));
  PetscCall(SabotMatStateGet(s, &ms));
  SabotOwnedRange(b, lo, hi);
  SabotForBox(b, s->slide.mlo, s->slide.mhi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) { /* the cells with a force */
    PetscReal w = 0, M = 0;
    PetscBool f = PETSC_FALSE;
    for (PetscInt d = 0; d < dim; d++) f = (PetscBool)(f || F[d][o] != 0);
    if (!f) return; /* no force, no work (for finite velocities) */
    for (PetscInt d = 0; d < dim; d++) w += F[d][o] * 0.25 * (u[d][o] + u0[d][o] + u[d][o + b.st[d]] + u0[d][o + b.st[d]]);
    if (w == 0) return;
    for (PetscInt m = 0; m < nm; m++) M += vf[m][o] * rho[m][o] * V[o];
    if (M > 0)
      for (PetscInt m = 0; m < nm; m++)
        if (rho[m][o] > 0) {
          sie[m][o] -= dt * w / M;
          s->hist.ledger[SABOT_LEDGER_N * m + SABOT_LEDGER_FRICTION] -= dt * w * vf[m][o] * rho[m][o] * V[o] / M;
        }
  });
  for (PetscInt d = 0; d < dim; d++) {
    PetscCall(VecRestoreArrayRead(s->slide.force[d], &F[d]));
    PetscCall(VecRestoreArrayRead(s->f.u[d], &u[d]));
    PetscCall(VecRestoreArrayRead(s->f.u0[d], &u0[d]));
  }
  PetscCall(VecRestoreArrayRead(s->f.vol, &V));
  PetscCall(SabotMatStateRestore(s, &ms));
  PetscFunctionReturn(PETSC_SUCCESS);
}

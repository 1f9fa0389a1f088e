/* -sabot_remap_symmetric: the remap of a step as the mean over every order of the directional
   sweeps (x y and y x in 2D, the six orders in 3D), each from the same Lagrangian state.

   A split remap is not symmetric under an exchange of two axes: the transposed problem is swept in
   the other order, and the two differ by the sweeps' commutator, a truncation error (1e-3 on the
   blast of test_symmetry, concentrated at the shocks). The mean over the orders is invariant under
   every permutation of the axes, so a problem with the symmetry of the square keeps it to
   round-off. It costs one remap per order.

   The mean is taken of the conserved quantities, so mass, momentum and energy are conserved as
   by one remap: per material its volume, mass, internal energy and the state variables that ride
   with its mass; the deviatoric stress (and back stress, stretch) weighted by the strength-bearing
   volume, as the remap carries it; each face's momentum over its control-volume mass. The mean
   velocity has less kinetic energy than the mean of the orders' (by the spread of the velocities);
   with -sabot_ke_fix that difference goes to the internal energy of the face's two cells, in
   proportion to their masses, as the remap's own kinetic-energy fix does. */
#include <sabot/sabotimpl.h>

#include <algorithm>

/* The mass-carried state variables of material m (eqps, damage, bulking), those present. */
static std::vector<Vec> MassCarried(Sabot s, size_t m)
{
  std::vector<Vec> q;
  if (s->strength)
    for (Vec v : {s->f.eqps[m], s->f.dmg[m], s->f.bulk[m]})
      if (v) q.push_back(v);
  return q;
}

/* The fields the remap changes, in a fixed order. */
static std::vector<Vec> RemapFields(Sabot s)
{
  std::vector<Vec> f;
  for (size_t m = 0; m < s->mat.size(); m++) {
    for (Vec v : {s->f.vf[m], s->f.rho[m], s->f.sie[m]}) f.push_back(v);
    for (Vec q : MassCarried(s, m)) f.push_back(q);
  }
  for (PetscInt c = 0; c < s->dim; c++) f.push_back(s->f.u[c]);
  if (s->strength)
    for (PetscInt c = 0; c < 18; c++)
      if (SabotRemapTensor(s, c)) f.push_back(SabotRemapTensor(s, c));
  return f;
}

PetscErrorCode SabotRemapSymmetricDestroy(Sabot s)
{
  PetscFunctionBegin;
  for (Vec &v : s->sym_save) PetscCall(VecDestroy(&v));
  s->sym_save.clear();
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotRemapSymmetric(Sabot s)
{
  const SabotBox  &b = s->box;
  const PetscInt   dim = s->dim, nm = (PetscInt)s->mat.size(), n = b.n;
  std::vector<Vec> fields = RemapFields(s);
  PetscInt         lo[3], hi[3], glo[3], ghi[3];

  PetscFunctionBegin;
  if (s->sym_save.size() != fields.size()) {
    PetscCall(SabotRemapSymmetricDestroy(s));
    s->sym_save.resize(fields.size());
    for (size_t i = 0; i < fields.size(); i++) PetscCall(VecDuplicate(fields[i], &s->sym_save[i]));
  }
  for (size_t i = 0; i < fields.size(); i++) PetscCall(VecCopy(fields[i], s->sym_save[i]));
  const std::vector<PetscReal> ledger0 = s->hist.ledger;
  const PetscReal              bw0     = s->hist.boundary_work;
  std::vector<PetscReal>       dledger(ledger0.size(), 0.0);
  PetscReal                    dbw = 0;

  /* the sums over the orders: per material volume fraction, mass and energy density and the
     mass-carried variables; the strength-bearing fraction and the tensors times it; the cells'
     total mass density (ghosted box); per face momentum, control-volume mass, kinetic energy and
     velocity */
  std::vector<std::vector<PetscReal>> AV(nm), AM(nm), AE(nm), AQ;
  std::vector<PetscInt>               qmat; /* the material of each AQ entry */
  for (PetscInt m = 0; m < nm; m++) {
    AV[m].assign(n, 0.0);
    AM[m].assign(n, 0.0);
    AE[m].assign(n, 0.0);
    for (size_t q = 0; q < MassCarried(s, m).size(); q++) {
      AQ.emplace_back(n, 0.0);
      qmat.push_back(m);
    }
  }
  std::vector<PetscReal>              AS(s->strength ? n : 0, 0.0), VS(s->strength ? n : 0), AMc(n, 0.0), Mc(n, 0.0);
  std::vector<std::vector<PetscReal>> AT(18);
  for (PetscInt c = 0; c < 18; c++)
    if (s->strength && SabotRemapTensor(s, c)) AT[c].assign(n, 0.0);
  std::vector<PetscReal> AP[3], AF[3], AK[3], AU[3];
  for (PetscInt c = 0; c < dim; c++) {
    AP[c].assign(n, 0.0);
    AF[c].assign(n, 0.0);
    AK[c].assign(n, 0.0);
    AU[c].assign(n, 0.0);
  }
  const PetscScalar *V;
  PetscCall(VecGetArrayRead(s->f.vol, &V));
  SabotOwnedRange(b, lo, hi);
  SabotGhostedRange(b, glo, ghi);

  PetscInt order[3] = {0, 1, 2}, norders = 0;
  do {
    if (norders > 0) {
      for (size_t i = 0; i < fields.size(); i++) PetscCall(VecCopy(s->sym_save[i], fields[i]));
      s->hist.ledger        = ledger0;
      s->hist.boundary_work = bw0;
    }
    PetscCall(SabotRemapSweeps(s, order));
    for (size_t i = 0; i < ledger0.size(); i++) dledger[i] += s->hist.ledger[i] - ledger0[i];
    dbw += s->hist.boundary_work - bw0;
    norders++;

    SabotMatState ms;
    PetscCall(SabotMatStateGet(s, &ms));
    SabotForBox(b, glo, ghi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) {
      PetscReal mm = 0;
      for (PetscInt m = 0; m < nm; m++) mm += ms.vf[m][o] * ms.rho[m][o];
      Mc[o] = mm * V[o];
      AMc[o] += Mc[o];
    });
    size_t iq = 0;
    for (PetscInt m = 0; m < nm; m++) {
      const PetscScalar *vf = ms.vf[m], *rho = ms.rho[m], *sie = ms.sie[m];
      SabotForBox(b, lo, hi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) {
        AV[m][o] += vf[o];
        AM[m][o] += vf[o] * rho[o];
        AE[m][o] += vf[o] * rho[o] * sie[o];
      });
      for (Vec qv : MassCarried(s, m)) {
        const PetscScalar *q;
        PetscCall(VecGetArrayRead(qv, &q));
        SabotForBox(b, lo, hi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) { AQ[iq][o] += vf[o] * rho[o] * q[o]; });
        PetscCall(VecRestoreArrayRead(qv, &q));
        iq++;
      }
    }
    if (s->strength) {
      SabotForBox(b, lo, hi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) {
        VS[o] = 0;
        for (PetscInt m = 0; m < nm; m++)
          if (s->mat[m].has_strength) VS[o] += ms.vf[m][o];
        AS[o] += VS[o];
      });
      for (PetscInt c = 0; c < 18; c++) {
        const Vec tv = SabotRemapTensor(s, c);
        if (!tv) continue;
        const PetscScalar *t;
        PetscCall(VecGetArrayRead(tv, &t));
        SabotForBox(b, lo, hi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) { AT[c][o] += VS[o] * t[o]; });
        PetscCall(VecRestoreArrayRead(tv, &t));
      }
    }
    PetscCall(SabotMatStateRestore(s, &ms));
    for (PetscInt c = 0; c < dim; c++) {
      const PetscScalar *u;
      PetscInt           fhi[3] = {hi[0], hi[1], hi[2]};
      fhi[c] += 1; /* the owned faces and the high face of the last owned cell */
      PetscCall(VecGetArrayRead(s->f.u[c], &u));
      SabotForBox(b, lo, fhi, [&](PetscInt i, PetscInt j, PetscInt k, PetscInt o) {
        const PetscInt  I[3] = {i, j, k};
        const PetscReal mf = SabotControlVolumeMass(s->axis[c], I[c], Mc.data(), o, b.st[c]); /* as RemapMomentum counts it */
        AP[c][o] += mf * u[o];
        AF[c][o] += mf;
        AK[c][o] += 0.5 * mf * u[o] * u[o];
        AU[c][o] += u[o];
      });
      PetscCall(VecRestoreArrayRead(s->f.u[c], &u));
    }
  } while (std::next_permutation(order, order + dim));

  /* the means */
  const PetscReal w = 1.0 / (PetscReal)norders;
  for (PetscReal &x : AMc) x *= w;
  {
    SabotMatState ms;
    PetscCall(SabotMatStateGet(s, &ms));
    size_t iq = 0;
    for (PetscInt m = 0; m < nm; m++) {
      SabotForBox(b, lo, hi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) {
        ms.vf[m][o]  = w * AV[m][o];
        ms.rho[m][o] = AV[m][o] > 0 ? AM[m][o] / AV[m][o] : 0.0;
        ms.sie[m][o] = AM[m][o] > 0 ? AE[m][o] / AM[m][o] : 0.0;
      });
      for (Vec qv : MassCarried(s, m)) {
        PetscScalar *q;
        PetscCall(VecGetArray(qv, &q));
        SabotForBox(b, lo, hi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) { q[o] = AM[m][o] > 0 ? AQ[iq][o] / AM[m][o] : 0.0; });
        PetscCall(VecRestoreArray(qv, &q));
        iq++;
      }
    }
    for (PetscInt c = 0; c < 18; c++) {
      const Vec tv = s->strength ? SabotRemapTensor(s, c) : NULL;
      if (!tv) continue;
      PetscScalar *t;
      PetscCall(VecGetArray(tv, &t));
      SabotForBox(b, lo, hi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) { t[o] = AS[o] > 0 ? AT[c][o] / AS[o] : 0.0; });
      PetscCall(VecRestoreArray(tv, &t));
    }
    /* the faces; the kinetic energy the mean loses, to the face's two cells by their masses */
    std::vector<PetscReal> dE(n, 0.0);
    for (PetscInt c = 0; c < dim; c++) {
      const SabotAxis &ax = s->axis[c];
      const PetscBool  wall = (PetscBool)(ax.bc[0] != SABOT_BC_PERIODIC);
      const PetscInt   st = b.st[c];
      PetscScalar     *u;
      PetscInt         fhi[3] = {hi[0], hi[1], hi[2]};
      fhi[c] += 1;
      PetscCall(VecGetArray(s->f.u[c], &u));
      SabotForBox(b, lo, fhi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) {
        u[o]     = AF[c][o] > 0 ? AP[c][o] / AF[c][o] : w * AU[c][o];
        AK[c][o] = PetscMax(w * (AK[c][o] - 0.5 * AF[c][o] * u[o] * u[o]), 0.0); /* the loss (>= 0 but for rounding) */
      });
      if (s->ke_fix)
        SabotForBox(b, lo, hi, [&](PetscInt i, PetscInt j, PetscInt k, PetscInt o) {
          const PetscInt  I[3] = {i, j, k}, ic = I[c];
          const PetscReal Ml = AMc[o - st] + AMc[o], Mr = AMc[o] + AMc[o + st];
          PetscReal       wl = Ml > 0 ? AMc[o] / Ml : 0.5, wr = Mr > 0 ? AMc[o] / Mr : 0.5;
          if (wall && ic == 0) wl = 1.0;
          if (wall && ic == ax.n - 1) wr = 1.0;
          dE[o] += wl * AK[c][o] + wr * AK[c][o + st];
        });
      PetscCall(SabotApplyVelocityBC(s, c, u));
      PetscCall(VecRestoreArray(s->f.u[c], &u));
    }
    PetscCall(SabotMatStateRestore(s, &ms));
    PetscCall(VecRestoreArrayRead(s->f.vol, &V));
    for (size_t i = 0; i < ledger0.size(); i++) s->hist.ledger[i] = ledger0[i] + w * dledger[i];
    s->hist.boundary_work = bw0 + w * dbw;
    const PetscBool none[3] = {PETSC_FALSE, PETSC_FALSE, PETSC_FALSE}; /* every direction swept: the cells' volume is V */
    if (s->ke_fix) PetscCall(SabotRemapHeat(s, dE.data(), none));
  }
  PetscCall(SabotGhostState(s));
  for (PetscInt c = 0; c < dim; c++) PetscCall(SabotGhostVelocity(s, c));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The Lagrangian step on the staggered grid (Herrmann & Bertholf 1983; seed section 2.1):
     artificial viscosity   q_d = rho (c_q du_d^2 + c_l c |du_d|) where du_d = u(i+1/2) - u(i-1/2) < 0,
     predictor              p* = p(rho(t + dt/2), e(t + dt/2)) from the start-of-step velocities,
     momentum               m_f (u' - u) = -dt A_f [(p* + q_d)_R - (p* + q_d)_L],  m_f = (M_L + M_R)/2,
     energy                 M_m de_m = -(p*_m + q_d) vf_m dV_d,  dV_d = dt [A u_half]_R - dt [A u_half]_L.
   The same p* + q drives the velocities and does the work, so kinetic plus internal energy is
   conserved exactly; the volume fluxes A u_half dt are kept for the remap.
   -sabot_q_tensor: on the radial axis (r-z, 1D cylindrical and spherical) q_r is a normal stress
   with no hoop component (Wilkins 1980, J. Comput. Phys. 36, 281; Noh 1987 on the excess shock
   heating of a scalar q in convergent flow): its work is q_r Abar (u_R - u_L) dt with the cell's
   mean cross-section Abar = V / dr, not q_r times the volume change dV_r = dt (A_R u_R - A_L u_L),
   which also counts the hoop convergence u/r; its force on a face is the transpose,
   -dt (Abar_R q_R - Abar_L q_L), so the energy stays exact (the cell on the axis keeps the scalar
   form, see qlo/qhi). Planar axes have A_R = A_L: unchanged. */
#include <sabot/sabotimpl.h>


/* q_d from the start-of-step velocities, and the CFL time step; also the collective check for a
   physical failure recorded by a kernel or visible in the state (NaN, negative density). */
PetscErrorCode SabotComputeTimeStep(Sabot s)
{
  const SabotBox &b = s->box;
  const PetscInt  dim = s->dim, nm = (PetscInt)s->mat.size();
  PetscInt        lo[3], hi[3];
  const PetscScalar *u[3], *cs, *p;
  PetscScalar       *q[3];
  std::vector<const PetscScalar *> vf(nm), rho(nm), sie(nm);
  PetscReal dtmin = PETSC_MAX_REAL;

  PetscFunctionBegin;
  PetscCall(PetscLogEventBegin(SABOT_TimeStep, 0, 0, 0, 0));
  for (PetscInt d = 0; d < dim; d++) {
    PetscCall(VecGetArrayRead(s->f.u[d], &u[d]));
    PetscCall(VecGetArray(s->f.q[d], &q[d]));
  }
  for (PetscInt m = 0; m < nm; m++) {
    PetscCall(VecGetArrayRead(s->f.vf[m], &vf[m]));
    PetscCall(VecGetArrayRead(s->f.rho[m], &rho[m]));
    PetscCall(VecGetArrayRead(s->f.sie[m], &sie[m]));
  }
  PetscCall(VecGetArrayRead(s->f.cs, &cs));
  PetscCall(VecGetArrayRead(s->f.p, &p));
  const PetscScalar *Gc = NULL;
  if (s->strength) PetscCall(VecGetArrayRead(s->f.G, &Gc));
  SabotOwnedRange(b, lo, hi);
  const PetscReal cq = s->q_quadratic, cl = s->q_linear;
  const PetscBool climit = (PetscBool)(s->q_limiter == SABOT_QLIMITER_CHRISTENSEN);
  PetscBool       bad = (PetscBool)(s->fail_msg[0] != 0);
  SabotForBox(b, lo, hi, [&](PetscInt i, PetscInt j, PetscInt k, PetscInt o) {
    const PetscInt I[3] = {i, j, k};
    PetscReal      r = 0;
    for (PetscInt m = 0; m < nm; m++) r += vf[m][o] * rho[m][o];
    for (PetscInt m = 0; m < nm && !bad; m++) {
      if (!(rho[m][o] >= 0) || !(sie[m][o] == sie[m][o]) || !(vf[m][o] >= 0)) {
        bad = PETSC_TRUE;
        s->fail_cell[0] = i; s->fail_cell[1] = j; s->fail_cell[2] = k;
        PetscCallVoid(PetscSNPrintf(s->fail_msg, sizeof(s->fail_msg), "invalid state of material %s: vf %g, density %g kg/m^3, sie %g J/kg, pressure %g Pa", s->mat[m].name.c_str(), (double)vf[m][o], (double)rho[m][o], (double)sie[m][o], (double)p[o]));
      }
    }
    /* longitudinal wave speed: c_L^2 = c^2 + (4/3) G / rho */
    const PetscReal cL = (Gc && r > 0) ? PetscSqrtReal(cs[o] * cs[o] + 4.0 / 3.0 * Gc[o] / r) : cs[o];
    for (PetscInt d = 0; d < dim; d++) {
      const PetscReal du = u[d][o + b.st[d]] - u[d][o];
      PetscReal       qq = du < 0 ? r * (cq * du * du - cl * cL * du) : 0.0;
      if (qq > 0 && climit) {
        /* Christensen (1990, "Godunov methods on a staggered mesh: an improved artificial viscosity",
           LLNL UCRL-JC-105269): q (1 - psi), psi = max(0, min((r_l + r_r)/2, 2 r_l, 2 r_r, 1)) with
           r_l, r_r the ratios of the neighbours' velocity gradients along d to this cell's; psi = 1
           (no q) where u is linear in x, as in uniform compression */
        const PetscInt  st = b.st[d], Ig = I[d] + SABOT_GHOST;
        const PetscReal *dx = s->axis[d].dx.data();
        const PetscReal g0 = du / dx[Ig], gl = (u[d][o] - u[d][o - st]) / dx[Ig - 1], gr = (u[d][o + 2 * st] - u[d][o + st]) / dx[Ig + 1];
        const PetscReal rl = gl / g0, rr = gr / g0;
        const PetscReal psi = PetscMax(0.0, PetscMin(PetscMin(0.5 * (rl + rr), 1.0), PetscMin(2 * rl, 2 * rr)));
        qq *= 1 - psi;
      }
      q[d][o]            = qq;
      const PetscReal ce = cL + (du < 0 ? 2 * (cq * (-du) + cl * cL) : 0.0);
      const PetscReal uc = PetscMax(PetscAbsReal(u[d][o]), PetscAbsReal(u[d][o + b.st[d]])); /* the faster face: it bounds the volume swept */
      const PetscReal h  = s->axis[d].dx[I[d] + SABOT_GHOST];
      if (ce + uc > 0) dtmin = PetscMin(dtmin, h / (ce + uc));
    }
  });
  for (PetscInt d = 0; d < dim; d++) {
    PetscCall(VecRestoreArrayRead(s->f.u[d], &u[d]));
    PetscCall(VecRestoreArray(s->f.q[d], &q[d]));
  }
  for (PetscInt m = 0; m < nm; m++) {
    PetscCall(VecRestoreArrayRead(s->f.vf[m], &vf[m]));
    PetscCall(VecRestoreArrayRead(s->f.rho[m], &rho[m]));
    PetscCall(VecRestoreArrayRead(s->f.sie[m], &sie[m]));
  }
  PetscCall(VecRestoreArrayRead(s->f.cs, &cs));
  PetscCall(VecRestoreArrayRead(s->f.p, &p));
  if (Gc) PetscCall(VecRestoreArrayRead(s->f.G, &Gc));

  /* one reduction: the smallest dt and whether any rank failed (MIN is exact, hence rank-independent) */
  PetscReal red[2] = {dtmin, bad ? -1.0 : 0.0}, gred[2];
  PetscCall(MPIU_Allreduce(red, gred, 2, MPIU_REAL, MPIU_MIN, s->comm));
  if (gred[1] < 0) {
    if (bad) {
      const SabotAxis *ax = s->axis;
      PetscReal x[3] = {0, 0, 0};
      for (PetscInt d = 0; d < s->dim; d++) x[d] = ax[d].xc[s->fail_cell[d] + SABOT_GHOST];
      PetscCall(PetscPrintf(PETSC_COMM_SELF, "[%d] sabot: physical failure in the step ending at step %" PetscInt_FMT ", time %.9g s, cell (%" PetscInt_FMT ",%" PetscInt_FMT ",%" PetscInt_FMT ") at (%g, %g, %g) m: %s\n", s->rank, s->step, (double)s->time, s->fail_cell[0], s->fail_cell[1], s->fail_cell[2], (double)x[0], (double)x[1], (double)x[2], s->fail_msg));
    }
    SETERRQ(s->comm, PETSC_ERR_NOT_CONVERGED, "Physical failure at step %" PetscInt_FMT ", time %g s (the cell, position and state are printed above); reduce -sabot_cfl or check the set-up", s->step, (double)s->time);
  }
  PetscCheck(gred[0] > 0 && gred[0] < PETSC_MAX_REAL, s->comm, PETSC_ERR_NOT_CONVERGED, "No finite time step at step %" PetscInt_FMT " (time %g s): every cell is at rest with zero sound speed?", s->step, (double)s->time);
  PetscReal dt = s->cfl * gred[0];
  if (s->step == 0 && s->dt_initial > 0) dt = PetscMin(dt, s->dt_initial);
  if (s->dt_prev > 0) dt = PetscMin(dt, s->dt_growth * s->dt_prev);
  dt = PetscMin(dt, s->dt_max);
  if (s->max_time > 0 && s->time + dt > s->max_time) dt = s->max_time - s->time;
  s->dt = dt;
  PetscCall(PetscLogEventEnd(SABOT_TimeStep, 0, 0, 0, 0));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotLagrangeStep(Sabot s)
{
  const SabotBox &b = s->box;
  const PetscInt  dim = s->dim, nm = (PetscInt)s->mat.size();
  const PetscReal dt = s->dt;
  PetscInt        lo[3], hi[3], glo[3], ghi[3];
  PetscScalar    *u[3], *u0[3], *q[3], *flux[3], *dv[3], *P, *V;
  const PetscScalar *A[3];
  std::vector<PetscScalar *> vf(nm), rho(nm), sie(nm), pm(nm);

  PetscFunctionBegin;
  PetscCall(PetscLogEventBegin(SABOT_Lagrange, 0, 0, 0, 0));
  if (s->heat_flux > 0) { /* the conduction reads the neighbours' energy and sound speed (the stress update heats the owned cells only) */
    for (PetscInt m = 0; m < nm; m++) PetscCall(SabotGhostCell(s, s->f.sie[m]));
    PetscCall(SabotGhostCell(s, s->f.cs));
  }
  for (PetscInt d = 0; d < dim; d++) PetscCall(VecCopy(s->f.u[d], s->f.u0[d]));
  SabotOwnedRange(b, lo, hi);
  SabotGhostedRange(b, glo, ghi);
  for (PetscInt d = 0; d < dim; d++) {
    PetscCall(VecGetArray(s->f.u[d], &u[d]));
    PetscCall(VecGetArray(s->f.u0[d], &u0[d]));
    PetscCall(VecGetArray(s->f.q[d], &q[d]));
    PetscCall(VecGetArray(s->f.flux[d], &flux[d]));
    PetscCall(VecGetArray(s->f.dv[d], &dv[d]));
    PetscCall(VecGetArrayRead(s->f.work[d], &A[d])); /* face areas */
  }
  for (PetscInt m = 0; m < nm; m++) {
    PetscCall(VecGetArray(s->f.vf[m], &vf[m]));
    PetscCall(VecGetArray(s->f.rho[m], &rho[m]));
    PetscCall(VecGetArray(s->f.sie[m], &sie[m]));
    PetscCall(VecGetArray(s->f.pm[m], &pm[m]));
  }
  PetscCall(VecGetArray(s->f.p, &P));
  PetscCall(VecGetArray(s->f.vol, &V));
  /* -sabot_swept_area: on the radial axis a face moving by d = u0 dt sweeps the volume between r and
     r + d, (A d) (1 + d/(2r)) (cylindrical, r-z) or (A d) (1 + d/r + d^2/(3 r^2)) (spherical), not
     A d: the flux A u dt is first order in dt/r there, and in a convergent flow the lost volume piles
     up as density (the Noh pre-shock flow gains 0.08 % at 200 cells, halving with dx). The mean area
     over the motion replaces A for the pressure and viscosity forces, the predictor and the volume
     fluxes alike, so the work p dV is still the forces' work exactly; with d from the start-of-step
     velocity the flux differs from the swept volume at u_half by O(dt^3). On by default in 1D cylindrical
     and spherical; in r-z an option (the split step's missing cross term d_r d_z keeps r-z first order). */
  const PetscScalar *Ageo0 = A[0];
  if (s->swept_area && s->geometry != SABOT_GEOM_PLANAR) {
    PetscInt nloc;
    PetscCall(VecGetLocalSize(s->f.work[0], &nloc));
    std::vector<PetscScalar> &Aswept = s->a_swept; /* kept between steps: no allocation per step */
    Aswept.assign(A[0], A[0] + nloc);
    const PetscBool sph = (PetscBool)(s->geometry == SABOT_GEOM_SPHERICAL);
    const PetscReal *xf = s->axis[0].xf.data();
    SabotForBox(b, glo, ghi, [&](PetscInt i, PetscInt, PetscInt, PetscInt o) {
      const PetscReal r = xf[i + SABOT_GHOST];
      if (r == 0) return;
      const PetscReal a = u0[0][o] * dt / r; /* d / r: signed, the same for a mirrored ghost face */
      Aswept[o] *= sph ? 1 + a + a * a / 3 : 1 + 0.5 * a;
    });
    A[0] = Aswept.data();
  }
  /* -sabot_q_tensor: the radial axis's viscosity has no hoop component. A cell's q acts on its low
     and high faces through qlo and qhi, and does the work -q (qhi u_hi - qlo u_lo) dt: both are
     Abar = V / dr (the cell's mean cross-section) away from the axis; the cell on r = 0 keeps the
     scalar form (its face areas), since its volume change is mostly hoop convergence and Abar there
     is only 1/2 (r-z, cylindrical) or 1/3 (spherical) of its outer face: a converging flow would
     crush it. Cell index Id along d. */
  const PetscBool qradial = (PetscBool)(s->q_tensor && s->geometry != SABOT_GEOM_PLANAR);
  auto qhoopless = [&](PetscInt d) { return qradial && d == 0; };
  auto onaxis    = [&](PetscInt d, PetscInt Id) { return s->axis[d].xf[Id + SABOT_GHOST] == 0 || s->axis[d].xf[Id + 1 + SABOT_GHOST] == 0; };
  auto qlo       = [&](PetscInt d, PetscInt Id, PetscInt o) { return onaxis(d, Id) ? A[d][o] : V[o] / s->axis[d].dx[Id + SABOT_GHOST]; };
  auto qhi       = [&](PetscInt d, PetscInt Id, PetscInt o) { return onaxis(d, Id) ? A[d][o + b.st[d]] : V[o] / s->axis[d].dx[Id + SABOT_GHOST]; };

  /* 1. shares of the volume change (void closes first, then equal strain or by compressibility),
        frozen for the step from the start-of-step velocities; the predictor's half-step states */
  {
    PetscScalar *rh, *eh;
    std::vector<PetscScalar *> sh(nm), cm(nm);
    PetscCall(VecGetArray(s->f.work[4], &rh));
    PetscCall(VecGetArray(s->f.work[5], &eh));
    for (PetscInt m = 0; m < nm; m++) {
      PetscCall(VecGetArray(s->f.share[m], &sh[m]));
      PetscCall(VecGetArray(s->f.csm[m], &cm[m]));
    }
    const SabotMixedCell mix = s->mixed_cell;
    const PetscReal      f0open = s->void_open;
    PetscScalar         *strained = NULL;
    if (s->f.strained) PetscCall(VecGetArray(s->f.strained, &strained));
    SabotForBox(b, lo, hi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) {
      PetscReal dvt = 0, vsum = 0, asum = 0;
      for (PetscInt d = 0; d < dim; d++) dvt += 0.5 * dt * (A[d][o + b.st[d]] * u[d][o + b.st[d]] - A[d][o] * u[d][o]);
      for (PetscInt m = 0; m < nm; m++) vsum += vf[m][o];
      const PetscReal vvoid = PetscMax(0.0, 1.0 - vsum) * V[o];
      PetscReal       wvoid = 0;
      /* compression: the void closes first; expansion: all to the void, or with -sabot_void_open_fraction
         f0 the share min(1, f_void / f0), so a trace of void inside a solid does not open freely */
      if (vvoid > 1e-9 * V[o]) wvoid = dvt < 0 ? PetscMin(1.0, vvoid / (-2 * dvt)) : (f0open > 0 ? PetscMin(1.0, vvoid / V[o] / f0open) : 1.0); /* at rest: the void decides too */
      for (PetscInt m = 0; m < nm; m++) {
        PetscReal a = vf[m][o];
        if (mix == SABOT_MIXED_COMPRESSIBILITY && a > 0) {
          const PetscReal k = rho[m][o] * cm[m][o] * cm[m][o];
          a = k > 0 ? a / k : 0;
        }
        sh[m][o] = a;
        asum += a;
      }
      for (PetscInt m = 0; m < nm; m++) sh[m][o] = asum > 0 ? (1 - wvoid) * sh[m][o] / asum : 0.0;
      /* in compression no material may take more than a tenth of its own volume in the step (a trace
         of a soft material next to a stiff one would otherwise take the whole cell's change): the
         excess goes to the others by volume fraction */
      if (mix == SABOT_MIXED_COMPRESSIBILITY && dvt < 0 && nm > 1) {
        PetscReal excess = 0, free_vf = 0;
        for (PetscInt m = 0; m < nm; m++) {
          const PetscReal cap = 0.1 * vf[m][o] * V[o] / (-2 * dvt);
          if (sh[m][o] > cap) {
            excess += sh[m][o] - cap;
            sh[m][o] = cap;
          } else if (vf[m][o] > 0) free_vf += vf[m][o];
        }
        if (excess > 0 && free_vf > 0)
          for (PetscInt m = 0; m < nm; m++) {
            const PetscReal cap = 0.1 * vf[m][o] * V[o] / (-2 * dvt);
            if (sh[m][o] < cap && vf[m][o] > 0) sh[m][o] += excess * vf[m][o] / free_vf;
          }
      }
    });
    for (PetscInt m = 0; m < nm && s->predictor; m++) {
      SabotForBox(b, lo, hi, [&](PetscInt i, PetscInt j, PetscInt k, PetscInt o) {
        const PetscInt  I[3] = {i, j, k};
        const PetscReal Mm = rho[m][o] * vf[m][o] * V[o];
        if (!(Mm > 0)) {
          rh[o] = eh[o] = 0;
          return;
        }
        PetscReal dvt = 0, de = 0;
        for (PetscInt d = 0; d < dim; d++) {
          const PetscReal dvd = 0.5 * dt * (A[d][o + b.st[d]] * u[d][o + b.st[d]] - A[d][o] * u[d][o]) * sh[m][o];
          dvt += dvd;
          if (qhoopless(d)) de -= pm[m][o] * dvd + q[d][o] * 0.5 * dt * (qhi(d, I[d], o) * u[d][o + b.st[d]] - qlo(d, I[d], o) * u[d][o]) * sh[m][o];
          else de -= (pm[m][o] + q[d][o]) * dvd;
        }
        rh[o] = Mm / (vf[m][o] * V[o] + dvt);
        eh[o] = sie[m][o] + de / Mm;
      });
      PetscCall(SabotEvaluateEOS(s, m, vf[m], rh, eh, pm[m], NULL));
    }
    /* the pressure and viscosity that drive the faces are those that do the work in step 4 */
    SabotForBox(b, lo, hi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) {
      PetscReal pp = 0, ss = 0;
      for (PetscInt m = 0; m < nm; m++) {
        pp += sh[m][o] * pm[m][o];
        ss += sh[m][o];
      }
      P[o] = pp;
      for (PetscInt d = 0; d < dim; d++) q[d][o] *= ss;
      if (strained) strained[o] = ss;
    });
    if (strained) PetscCall(VecRestoreArray(s->f.strained, &strained));
    PetscCall(VecRestoreArray(s->f.work[4], &rh));
    PetscCall(VecRestoreArray(s->f.work[5], &eh));
    for (PetscInt m = 0; m < nm; m++) {
      PetscCall(VecRestoreArray(s->f.share[m], &sh[m]));
      PetscCall(VecRestoreArray(s->f.csm[m], &cm[m]));
    }
  }
  for (PetscInt d = 0; d < dim; d++) PetscCall(VecRestoreArray(s->f.q[d], &q[d]));
  PetscCall(VecRestoreArray(s->f.p, &P));
  for (PetscInt m = 0; m < nm; m++) PetscCall(VecRestoreArray(s->f.pm[m], &pm[m]));
  /* p*, q and the per-material p* are needed one cell beyond the owned range */
  PetscCall(SabotGhostCell(s, s->f.p));
  for (PetscInt d = 0; d < dim; d++) PetscCall(SabotGhostCell(s, s->f.q[d]));
  PetscCall(VecGetArray(s->f.p, &P));
  for (PetscInt d = 0; d < dim; d++) PetscCall(VecGetArray(s->f.q[d], &q[d]));
  for (PetscInt m = 0; m < nm; m++) PetscCall(VecGetArray(s->f.pm[m], &pm[m]));

  /* 2. momentum: accelerate the owned interior faces */
  {
    PetscScalar *M;
    PetscCall(VecGetArray(s->f.work[6], &M));
    SabotForBox(b, glo, ghi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) {
      PetscReal mm = 0;
      for (PetscInt m = 0; m < nm; m++) mm += vf[m][o] * rho[m][o];
      M[o] = mm * V[o];
    });
    for (PetscInt d = 0; d < dim; d++) {
      const PetscInt st = b.st[d];
      SabotForBox(b, lo, hi, [&](PetscInt i, PetscInt j, PetscInt k, PetscInt o) {
        const PetscInt  I[3] = {i, j, k};
        const PetscReal mf   = SabotFaceMass(s->axis[d], I[d], M[o - st], M[o]);
        if (s->axis[d].bc[0] != SABOT_BC_PERIODIC && I[d] == 0) return; /* boundary face: set by its condition */
        if (!(mf > 0)) return;
        if (qhoopless(d)) u[d][o] = u0[d][o] - dt * (A[d][o] * (P[o] - P[o - st]) + (qlo(d, I[d], o) * q[d][o] - qhi(d, I[d] - 1, o - st) * q[d][o - st])) / mf;
        else u[d][o] = u0[d][o] - dt * A[d][o] * ((P[o] + q[d][o]) - (P[o - st] + q[d][o - st])) / mf;
      });
    }
    PetscCall(SabotStressForces(s, u, M, dt));
    PetscCall(SabotSlideForces(s, u, M, dt));
    for (PetscInt d = 0; d < dim; d++) PetscCall(SabotApplyVelocityBC(s, d, u[d]));
    PetscCall(VecRestoreArray(s->f.work[6], &M));
  }
  for (PetscInt d = 0; d < dim; d++) PetscCall(VecRestoreArray(s->f.u[d], &u[d]));
  for (PetscInt d = 0; d < dim; d++) PetscCall(SabotGhostVelocity(s, d));
  for (PetscInt d = 0; d < dim; d++) PetscCall(VecGetArray(s->f.u[d], &u[d]));

  /* 3. volume fluxes with the time-centred velocity, everywhere the ghosts allow */
  for (PetscInt d = 0; d < dim; d++) {
    SabotForBox(b, glo, ghi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) { flux[d][o] = dt * A[d][o] * 0.5 * (u0[d][o] + u[d][o]); });
    PetscInt h2[3] = {ghi[0], ghi[1], ghi[2]};
    h2[d]--;
    SabotForBox(b, glo, h2, [&](PetscInt, PetscInt, PetscInt, PetscInt o) { dv[d][o] = flux[d][o + b.st[d]] - flux[d][o]; });
  }
  /* work done on the domain through its boundary faces (pistons, outflow) */
  for (PetscInt d = 0; d < dim; d++) {
    const SabotAxis &ax = s->axis[d];
    if (ax.bc[0] == SABOT_BC_PERIODIC) continue;
    PetscInt l[3], h[3];
    SabotOwnedRange(b, l, h);
    if (b.xs[d] == 0) {
      h[d] = 1;
      SabotForBox(b, l, h, [&](PetscInt, PetscInt, PetscInt, PetscInt o) {
        if (qhoopless(d)) s->hist.boundary_work += P[o] * flux[d][o] + q[d][o] * qlo(d, 0, o) * dt * 0.5 * (u0[d][o] + u[d][o]);
        else s->hist.boundary_work += (P[o] + q[d][o]) * flux[d][o];
      });
    }
    SabotOwnedRange(b, l, h);
    if (b.xs[d] + b.xm[d] == ax.n) {
      l[d] = ax.n - 1;
      SabotForBox(b, l, h, [&](PetscInt, PetscInt, PetscInt, PetscInt o) {
        const PetscInt oh = o + b.st[d];
        if (qhoopless(d)) s->hist.boundary_work -= P[o] * flux[d][oh] + q[d][o] * qhi(d, ax.n - 1, o) * dt * 0.5 * (u0[d][oh] + u[d][oh]);
        else s->hist.boundary_work -= (P[o] + q[d][o]) * flux[d][oh];
      });
    }
  }

  /* deviatoric stress: strain rate and spin at the cell centres, and the work s:D */
  PetscCall(SabotStressWork(s, dt));      /* reads what SabotStressForces left in work[6..13] */
  PetscCall(SabotStrainRates(s, 1.0));
  PetscCall(SabotSlideHeat(s, dt));

  /* -sabot_heat_flux c_h: Noh's (1987, J. Comput. Phys. 72, 78, section 6) artificial heat flux. Across
     a d-face between two cells of one material, both full, where either cell is in compression along d
     (q_d > 0), the heat H = c_h rho (c + |du|) (e_L - e_R) A dt flows from the hotter cell, rho, c the
     two cells' means and |du| the larger compression of the two: a conduction kappa grad e with
     kappa = c_h rho (c + |du|) dx, which spreads the excess entropy a q leaves where a shock forms or
     meets a wall or an axis ("wall heating"). From the start-of-step state, so a face's heat is the
     same on both ranks; it moves energy between cells and conserves the total. Explicitly stable for
     c_h (c + |du|) dt / dx < 1/(2 dim), i.e. c_h <= 0.25 at the CFL numbers used here. */
  std::vector<PetscScalar> &Qin = s->heat_in;
  if (s->heat_flux > 0) {
    const PetscScalar *cs;
    const PetscReal    ch = s->heat_flux;
    Qin.assign(b.n, 0.0);
    PetscCall(VecGetArrayRead(s->f.cs, &cs));
    for (PetscInt d = 0; d < dim; d++) {
      const PetscInt  st = b.st[d], n = s->axis[d].n;
      const PetscBool wall = (PetscBool)(s->axis[d].bc[0] != SABOT_BC_PERIODIC);
      PetscInt        fhi[3] = {hi[0], hi[1], hi[2]};
      fhi[d] += 1; /* the owned cells' low faces and the last one's high face */
      SabotForBox(b, lo, fhi, [&](PetscInt i, PetscInt j, PetscInt k, PetscInt o) {
        const PetscInt I[3] = {i, j, k}, L = o - st;
        if (wall && (I[d] == 0 || I[d] == n)) return; /* no heat through the domain's boundary */
        if (!(q[d][o] > 0 || q[d][L] > 0)) return;
        PetscInt mm = -1;
        for (PetscInt m = 0; m < nm; m++)
          if (vf[m][o] == 1 && vf[m][L] == 1) mm = m;
        if (mm < 0) return;
        const PetscReal du = PetscMax(0.0, PetscMax(u0[d][o] - u0[d][o + st], u0[d][L] - u0[d][o]));
        const PetscReal H  = dt * A[d][o] * ch * 0.5 * (rho[mm][o] + rho[mm][L]) * (0.5 * (cs[o] + cs[L]) + du) * (sie[mm][L] - sie[mm][o]);
        Qin[o] += H;
        Qin[L] -= H;
      });
    }
    PetscCall(VecRestoreArrayRead(s->f.cs, &cs));
  }

  /* 4. energy, volume fraction and density of each material from its share of the volume change */
  {
    std::vector<const PetscScalar *> sh(nm);
    for (PetscInt m = 0; m < nm; m++) PetscCall(VecGetArrayRead(s->f.share[m], &sh[m]));
    SabotForBox(b, lo, hi, [&](PetscInt i, PetscInt j, PetscInt k, PetscInt o) {
      const PetscInt I[3] = {i, j, k};
      PetscReal dvt = 0, ss = 0, vtot = 0;
      for (PetscInt d = 0; d < dim; d++) dvt += dv[d][o];
      for (PetscInt m = 0; m < nm; m++) ss += sh[m][o];
      const PetscReal VL = V[o] + dvt;
      PetscReal       Vm[64];
      if (!(VL > 0) && !s->fail_msg[0]) {
        s->fail_cell[0] = i; s->fail_cell[1] = j; s->fail_cell[2] = k;
        PetscCallVoid(PetscSNPrintf(s->fail_msg, sizeof(s->fail_msg), "negative Lagrangian volume %g m^3 (cell volume %g m^3, dt %g s, pressure %g Pa)", (double)VL, (double)V[o], (double)dt, (double)P[o]));
      }
      for (PetscInt m = 0; m < nm; m++) {
        Vm[m] = 0;
        const PetscReal Mm = rho[m][o] * vf[m][o] * V[o];
        if (!(Mm > 0)) continue;
        PetscReal de = 0, dq_heat = 0, dp_work = 0;
        for (PetscInt d = 0; d < dim; d++) {
          const PetscReal qm = ss > 0 ? q[d][o] * sh[m][o] / ss : 0.0;
          if (qhoopless(d)) {
            const PetscReal dq = dt * 0.5 * (qhi(d, I[d], o) * (u0[d][o + b.st[d]] + u[d][o + b.st[d]]) - qlo(d, I[d], o) * (u0[d][o] + u[d][o]));
            de -= pm[m][o] * sh[m][o] * dv[d][o] + qm * dq;
            dq_heat -= qm * dq;
          } else {
            de -= (pm[m][o] * sh[m][o] + qm) * dv[d][o];
            dq_heat -= qm * dv[d][o];
          }
          dp_work -= pm[m][o] * sh[m][o] * dv[d][o];
        }
        if (s->heat_flux > 0 && vf[m][o] == 1) de += Qin[o]; /* -sabot_heat_flux: the cell is full of m */
        sie[m][o] += de / Mm;
        s->hist.ledger[SABOT_LEDGER_N * m + SABOT_LEDGER_VISCOUS] += dq_heat;
        s->hist.ledger[SABOT_LEDGER_N * m + SABOT_LEDGER_PRESSURE] += dp_work;
        Vm[m] = vf[m][o] * V[o] + sh[m][o] * dvt;
      }
      /* the shares were set from the start-of-step velocities: should a trace of material still be
         squeezed by more than half its volume, it keeps half and the others take the rest */
      {
        PetscReal excess = 0, other = 0;
        for (PetscInt m = 0; m < nm; m++) {
          if (!(rho[m][o] * vf[m][o] * V[o] > 0)) continue;
          if (Vm[m] < 0.5 * vf[m][o] * V[o] && dvt < 0) {
            excess += Vm[m] - 0.5 * vf[m][o] * V[o];
            Vm[m] = 0.5 * vf[m][o] * V[o];
          } else other += vf[m][o];
        }
        if (excess < 0 && other > 0)
          for (PetscInt m = 0; m < nm; m++)
            if (rho[m][o] * vf[m][o] * V[o] > 0 && Vm[m] > 0.5 * vf[m][o] * V[o]) Vm[m] += excess * vf[m][o] / other;
      }
      for (PetscInt m = 0; m < nm; m++) {
        const PetscReal Mm = rho[m][o] * vf[m][o] * V[o];
        if (!(Mm > 0)) continue;
        if (!(Vm[m] > 0) && !s->fail_msg[0]) {
          s->fail_cell[0] = i; s->fail_cell[1] = j; s->fail_cell[2] = k;
          PetscCallVoid(PetscSNPrintf(s->fail_msg, sizeof(s->fail_msg), "negative volume %g m^3 of material %s (volume fraction %g, dt %g s)", (double)Vm[m], s->mat[m].name.c_str(), (double)vf[m][o], (double)dt));
        }
        vtot += Vm[m];
      }
      const PetscReal f = vtot > VL ? VL / vtot : 1.0; /* void cannot go negative */
      for (PetscInt m = 0; m < nm; m++) {
        const PetscReal Mm = rho[m][o] * vf[m][o] * V[o];
        if (!(Mm > 0) || !(Vm[m] > 0)) continue;
        rho[m][o] = Mm / (f * Vm[m]);
        vf[m][o]  = f * Vm[m] / VL;
      }
    });
    for (PetscInt m = 0; m < nm; m++) PetscCall(VecRestoreArrayRead(s->f.share[m], &sh[m]));
  }

  for (PetscInt d = 0; d < dim; d++) {
    PetscCall(VecRestoreArray(s->f.u[d], &u[d]));
    PetscCall(VecRestoreArray(s->f.u0[d], &u0[d]));
    PetscCall(VecRestoreArray(s->f.q[d], &q[d]));
    PetscCall(VecRestoreArray(s->f.flux[d], &flux[d]));
    PetscCall(VecRestoreArray(s->f.dv[d], &dv[d]));
    if (d == 0) A[0] = Ageo0;
    PetscCall(VecRestoreArrayRead(s->f.work[d], &A[d]));
  }
  for (PetscInt m = 0; m < nm; m++) {
    PetscCall(VecRestoreArray(s->f.vf[m], &vf[m]));
    PetscCall(VecRestoreArray(s->f.rho[m], &rho[m]));
    PetscCall(VecRestoreArray(s->f.sie[m], &sie[m]));
    PetscCall(VecRestoreArray(s->f.pm[m], &pm[m]));
  }
  PetscCall(VecRestoreArray(s->f.p, &P));
  PetscCall(VecRestoreArray(s->f.vol, &V));
  PetscCall(SabotGhostState(s));
  PetscCall(PetscLogEventEnd(SABOT_Lagrange, 0, 0, 0, 0));
  PetscFunctionReturn(PETSC_SUCCESS);
}

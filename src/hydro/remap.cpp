/* Remap of the Lagrangian grid back onto the fixed grid, one direction at a time (the order
   alternates every step), with Van Leer's (1977) limited second-order upwind fluxes.
   Cells: each material's volume, mass and internal energy move with its own volume flux; the
   density and the specific energy are reconstructed in the donor and averaged over the swept
   region (Courant-number correction). Before the sweep a cell's volume is V + sum of the dV of the
   directions still to sweep; after it, that minus this direction's dV (CloverLeaf's pre/post
   volumes), so a uniform state stays uniform.
   Momentum: each velocity component is remapped on its own face control volume (half of each
   neighbouring cell), with mass fluxes averaged from the cell faces, so mass and momentum are
   conserved to round-off; the kinetic energy the remap removes is given back to the internal
   energy of the two cells of the control volume (-sabot_ke_fix), so total energy is too.
   Mixed donors: Youngs' (1982) piecewise-linear interfaces, nested in the order of
   -sabot_materials (material k's plane bounds materials 1..k, normal from the gradient of their
   summed volume fraction on the 3^dim stencil); the volume of each material inside the slab that
   the face sweeps is cut from the donor by those planes. In r-z the slab's material fractions are
   taken from the planar reconstruction and scaled to the true swept volume. */
#include <sabot/sabotimpl.h>
#include <sabot/plic.h>

/* Work vector slots (see SabotSetUp): 0..2 face areas, 3..13 remap scratch. */
enum { W_VFLUX = 3, W_MFLUX, W_EFLUX, W_MTOT, W_MPRE, W_H, W_HU, W_HK, W_KE };

/* Fraction (of the donor's volume) of each material in the slab of relative width nu swept
   through the donor's high (F > 0) or low d-face: Youngs' nested reconstruction. */
static void YoungsSlab(const Sabot s, PetscInt d, PetscInt o, const PetscInt J[3], PetscBool high, PetscReal nu, const std::vector<PetscScalar *> &vf, PetscReal frac[])
{
  const SabotBox &b = s->box;
  const PetscInt  dim = s->dim, nm = (PetscInt)s->mat.size(), g = SABOT_GHOST;
  PetscReal       C[27], Cacc = 0, Sprev = 0, lo[3] = {0, 0, 0}, hi[3] = {1, 1, 1};
  PetscInt        off[27], ns = 0, ext[3];

  for (PetscInt e = 0; e < 3; e++) ext[e] = e < dim ? 1 : 0;
  const PetscInt sst[3] = {1, 2 * ext[0] + 1, (2 * ext[0] + 1) * (2 * ext[1] + 1)}; /* strides in the stencil */
  for (PetscInt c = -ext[2]; c <= ext[2]; c++)
    for (PetscInt bb = -ext[1]; bb <= ext[1]; bb++)
      for (PetscInt a = -ext[0]; a <= ext[0]; a++) {
        off[ns] = o + a * b.st[0] + bb * b.st[1] + c * b.st[2];
        C[ns++] = 0;
      }
  if (high) lo[d] = 1 - nu;
  else hi[d] = nu;
  for (PetscInt m = 0; m < nm; m++) {
    for (PetscInt q = 0; q < ns; q++) C[q] += vf[m][off[q]];
    const PetscReal a = vf[m][o];
    if (a <= 0) {
      frac[m] = 0;
      continue;
    }
    Cacc += a;
    PetscReal S;
    if (Cacc >= 1 - 1e-12) S = nu; /* the materials so far fill the cell: the rest of the slab is theirs */
    else {
      /* Youngs' gradient: centred differences, (1,2,1) weights across the other directions */
      PetscReal n[3] = {0, 0, 0};
      for (PetscInt e = 0; e < dim; e++) {
        PetscReal num = 0, wsum = 0;
        PetscInt  q = 0;
        for (PetscInt c = -ext[2]; c <= ext[2]; c++)
          for (PetscInt bb = -ext[1]; bb <= ext[1]; bb++)
            for (PetscInt aa = -ext[0]; aa <= ext[0]; aa++, q++) {
              const PetscInt I[3] = {aa, bb, c};
              if (I[e] != 1) continue;
              PetscReal w = 1;
              for (PetscInt t = 0; t < dim; t++)
                if (t != e) w *= (I[t] == 0) ? 2 : 1;
              num += w * (C[q] - C[q - 2 * sst[e]]); /* the opposite neighbour across the donor */
              wsum += w;
            }
        const PetscReal dxc = s->axis[e].xc[J[e] + 1 + g] - s->axis[e].xc[J[e] - 1 + g];
        n[e]                = -s->axis[e].dx[J[e] + g] * num / (wsum * dxc); /* unit-box normal, out of the materials */
      }
      if (n[0] == 0 && n[1] == 0 && n[2] == 0) S = nu * Cacc; /* no direction to the interface: donor-cell share */
      else {
        const PetscReal alpha = SabotPlicAlpha(dim, n, Cacc);
        S                     = SabotPlicSubVolume(dim, n, alpha, lo, hi);
      }
    }
    S        = PetscMin(PetscMax(S, Sprev), nu);
    frac[m]  = PetscMin(S - Sprev, a);
    Sprev   += frac[m];
  }
}

static PetscErrorCode RemapMaterials(Sabot s, PetscInt d, const PetscBool remaining[3])
{
  const SabotBox  &b = s->box;
  const SabotAxis &ax = s->axis[d];
  const PetscInt   dim = s->dim, nm = (PetscInt)s->mat.size(), st = b.st[d], g = SABOT_GHOST;
  PetscInt         lo[3], hi[3], glo[3], ghi[3], flo[3], fhi[3];
  const PetscScalar *flux, *V, *dv[3];
  PetscScalar       *Fv, *Fm, *Fe, *MF, *Mpre;
  SabotMatState ms;
  auto         &vf = ms.vf, &rho = ms.rho, &sie = ms.sie;

  PetscFunctionBegin;
  SabotOwnedRange(b, lo, hi);
  SabotGhostedRange(b, glo, ghi);
  /* faces whose donor and its two neighbours lie in the ghosted box */
  for (PetscInt e = 0; e < 3; e++) { /* one layer in from the ghost edge across: Youngs' stencil */
    flo[e] = glo[e] + (e < dim ? 1 : 0);
    fhi[e] = ghi[e] - (e < dim ? 1 : 0);
  }
  flo[d] = glo[d] + 2;
  fhi[d] = ghi[d] - 1;
  PetscCall(VecGetArrayRead(s->f.flux[d], &flux));
  PetscCall(VecGetArrayRead(s->f.vol, &V));
  for (PetscInt e = 0; e < dim; e++) PetscCall(VecGetArrayRead(s->f.dv[e], &dv[e]));
  PetscCall(VecGetArray(s->f.work[W_VFLUX], &Fv));
  PetscCall(VecGetArray(s->f.work[W_MFLUX], &Fm));
  PetscCall(VecGetArray(s->f.work[W_EFLUX], &Fe));
  PetscCall(VecGetArray(s->f.work[W_MTOT], &MF));
  PetscCall(VecGetArray(s->f.work[W_MPRE], &Mpre));
  PetscCall(SabotMatStateGet(s, &ms));
  /* the cell volumes before the sweep, once per cell of the ghosted box (work[12], free until
     SabotRemap's energy fix) */
  PetscScalar *Vp;
  PetscCall(VecGetArray(s->f.work[W_KE + 1], &Vp));
  {
    const PetscScalar *rem[3];
    PetscInt           nrem = 0;
    for (PetscInt e = 0; e < dim; e++)
      if (remaining[e]) rem[nrem++] = dv[e];
    SabotForBox(b, glo, ghi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) {
      PetscReal v = V[o];
      for (PetscInt e = 0; e < nrem; e++) v += rem[e][o];
      Vp[o] = v;
    });
  }
  auto prevol = [&](PetscInt o) { return Vp[o]; };
  /* cell masses before the sweep (for the momentum control volumes) */
  SabotForBox(b, glo, ghi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) {
    PetscReal mm = 0;
    for (PetscInt m = 0; m < nm; m++) mm += vf[m][o] * rho[m][o];
    Mpre[o] = mm * prevol(o);
  });
  PetscCall(VecSet(s->f.work[W_MTOT], 0.0));
  const SabotLimiterType lim = s->limiter;
  const PetscReal *xc = ax.xc.data() + g, *hx = ax.dx.data() + g;
  /* volume fluxes of every material through the faces (pure donors: all of it; mixed: Youngs) */
  std::vector<PetscScalar *> Fvm(nm);
  for (PetscInt m = 0; m < nm; m++) PetscCall(VecGetArray(s->f.share[m], &Fvm[m])); /* share[] is free during the remap */
  {
    std::vector<PetscReal> frac(nm);
    SabotForBox(b, flo, fhi, [&](PetscInt i, PetscInt j, PetscInt k, PetscInt o) {
      const PetscReal F  = flux[o];
      const PetscInt  dn = F > 0 ? o - st : o;
      PetscInt        pure = -1, present = 0;
      PetscReal       vsum = 0;
      for (PetscInt m = 0; m < nm; m++) {
        Fvm[m][o] = 0;
        if (vf[m][dn] > 0) {
          present++;
          pure = m;
          vsum += vf[m][dn];
        }
      }
      if (F == 0 || present == 0) return;
      if (present == 1 && vsum >= 1 - 1e-12) {
        Fvm[pure][o] = F;
        return;
      }
      PetscInt J[3] = {i, j, k};
      if (F > 0) J[d]--;
      const PetscReal nu = PetscMin(PetscAbsReal(F) / prevol(dn), 1.0);
      if (s->youngs) YoungsSlab(s, d, dn, J, (PetscBool)(F > 0), nu, vf, frac.data());
      else
        for (PetscInt m = 0; m < nm; m++) frac[m] = nu * vf[m][dn]; /* donor cell */
      for (PetscInt m = 0; m < nm; m++) Fvm[m][o] = frac[m] / nu * F;
    });
  }
  /* donor-cell flux of a field carried by a face flux (first order; reads a copy of the field) */
  auto carry = [&](const PetscScalar *flx, const PetscScalar *q, PetscInt f) { return flx[f] * (flux[f] > 0 ? q[f - st] : q[f]); };
  /* -sabot_remap_state_order 2: the same flux with Van Leer's limited slope in the donor (index id
     along d), where the donor's two neighbours hold what carries q (has) and nu, the flux over the
     donor's content, is the Courant-number correction; else donor cell */
  auto carry2 = [&](const PetscScalar *flx, const PetscScalar *q, PetscInt f, PetscInt fI, auto has, auto content) {
    const PetscReal F = flx[f];
    if (s->state_order == 1 || F == 0) return carry(flx, q, f);
    const PetscInt  dn = flux[f] > 0 ? f - st : f, id = flux[f] > 0 ? fI - 1 : fI;
    const PetscReal sg = flux[f] > 0 ? 1.0 : -1.0;
    PetscReal       qd = q[dn];
    if (has(dn - st) && has(dn + st)) {
      const PetscReal c  = content(dn);
      const PetscReal nu = c > 0 ? PetscMin(PetscAbsReal(F) / c, 1.0) : 1.0;
      qd += 0.5 * sg * (1 - nu) * SabotLimitedDelta(lim, q[dn - st], q[dn], q[dn + st], xc[id - 1], xc[id], xc[id + 1], hx[id]);
    }
    return F * qd;
  };
  /* strength-bearing volume before the sweep, and its flux: the deviator rides with it */
  PetscScalar *FVS = NULL, *VSpre = NULL;
  if (s->strength) {
    PetscCall(VecGetArray(s->f.work[W_H], &FVS));
    PetscCall(VecGetArray(s->f.work[W_HK], &VSpre));
    SabotForBox(b, flo, fhi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) {
      PetscReal f = 0;
      for (PetscInt m = 0; m < nm; m++)
        if (s->mat[m].has_strength) f += Fvm[m][o];
      FVS[o] = f;
    });
    SabotForBox(b, glo, ghi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) { /* the ghosts too: the second-order fluxes read the donors' neighbours */
      PetscReal v = 0;
      for (PetscInt m = 0; m < nm; m++)
        if (s->mat[m].has_strength) v += vf[m][o];
      VSpre[o] = v * prevol(o);
    });
  }
  for (PetscInt m = 0; m < nm; m++) {
    PetscScalar *a = vf[m], *r = rho[m], *e = sie[m], *fvm = Fvm[m];
    /* mass and energy fluxes: limited slopes where the donor and its neighbours are pure */
    SabotForBox(b, flo, fhi, [&](PetscInt i, PetscInt j, PetscInt k, PetscInt o) {
      const PetscInt  I[3] = {i, j, k};
      const PetscReal F    = flux[o];
      const PetscInt  dn   = F > 0 ? o - st : o, id = F > 0 ? I[d] - 1 : I[d];
      const PetscReal sg   = F > 0 ? 1.0 : -1.0;
      const PetscReal fv   = fvm[o];
      if (fv == 0) {
        Fv[o] = Fm[o] = Fe[o] = 0;
        return;
      }
      const PetscReal Vd = a[dn] * prevol(dn), nu = PetscMin(PetscAbsReal(fv) / Vd, 1.0);
      PetscReal       dr = 0, de = 0;
      if (a[dn - st] > 0 && a[dn + st] > 0) {
        dr = SabotLimitedDelta(lim, r[dn - st], r[dn], r[dn + st], xc[id - 1], xc[id], xc[id + 1], hx[id]);
        de = SabotLimitedDelta(lim, e[dn - st], e[dn], e[dn + st], xc[id - 1], xc[id], xc[id + 1], hx[id]);
      }
      const PetscReal mflux = fv * (r[dn] + 0.5 * sg * (1 - nu) * dr);
      const PetscReal Md    = r[dn] * Vd, num = Md > 0 ? PetscMin(PetscAbsReal(mflux) / Md, 1.0) : 1.0;
      Fv[o] = fv;
      Fm[o] = mflux;
      Fe[o] = mflux * (e[dn] + 0.5 * sg * (1 - num) * de);
      MF[o] += mflux;
    });
    /* the material's state variables ride with its mass (before its mass is updated) */
    if (s->strength) {
      for (Vec qv : {s->f.eqps[m], s->f.dmg[m], s->f.bulk[m]}) {
        if (!qv) continue; /* no JH-2 bulking pressure */
        PetscScalar       *q;
        const PetscScalar *q0;
        PetscCall(VecCopy(qv, s->f.work[W_KE]));
        PetscCall(VecGetArray(qv, &q));
        PetscCall(VecGetArrayRead(s->f.work[W_KE], &q0));
        auto has  = [&](PetscInt c) { return a[c] > 0; };
        auto mass = [&](PetscInt c) { return r[c] * a[c] * prevol(c); };
        SabotForBox(b, lo, hi, [&](PetscInt i, PetscInt j, PetscInt k, PetscInt o) {
          const PetscInt  I[3] = {i, j, k};
          const PetscReal M0 = r[o] * a[o] * prevol(o), M1 = M0 + Fm[o] - Fm[o + st];
          q[o]               = M1 > 0 ? (q0[o] * M0 + carry2(Fm, q0, o, I[d], has, mass) - carry2(Fm, q0, o + st, I[d] + 1, has, mass)) / M1 : 0.0;
        });
        PetscCall(VecRestoreArray(qv, &q));
        PetscCall(VecRestoreArrayRead(s->f.work[W_KE], &q0));
      }
    }
    /* conservative update of the owned cells */
    SabotForBox(b, lo, hi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) {
      const PetscReal pre = prevol(o), post = pre - dv[d][o];
      const PetscReal Vm = a[o] * pre + Fv[o] - Fv[o + st];
      const PetscReal Mm = r[o] * a[o] * pre + Fm[o] - Fm[o + st];
      const PetscReal Em = e[o] * r[o] * a[o] * pre + Fe[o] - Fe[o + st];
      a[o] = Vm > 0 ? Vm / post : 0.0;
      r[o] = Vm > 0 ? Mm / Vm : 0.0;
      e[o] = Mm > 0 ? Em / Mm : 0.0;
    });
    /* energy carried across the domain boundary */
    if (ax.bc[0] != SABOT_BC_PERIODIC) {
      PetscInt l[3], h[3];
      SabotOwnedRange(b, l, h);
      if (b.xs[d] == 0) {
        h[d] = 1;
        SabotForBox(b, l, h, [&](PetscInt, PetscInt, PetscInt, PetscInt o) {
          s->hist.boundary_work += Fe[o];
          s->hist.ledger[SABOT_LEDGER_N * m + SABOT_LEDGER_INFLOW] += Fe[o];
        });
      }
      SabotOwnedRange(b, l, h);
      if (b.xs[d] + b.xm[d] == ax.n) {
        l[d] = ax.n;
        h[d] = ax.n + 1;
        SabotForBox(b, l, h, [&](PetscInt, PetscInt, PetscInt, PetscInt o) {
          s->hist.boundary_work -= Fe[o];
          s->hist.ledger[SABOT_LEDGER_N * m + SABOT_LEDGER_INFLOW] -= Fe[o];
        });
      }
    }
  }
  /* the deviatoric stress (and the back stress, the left stretch V - I): carried by the
     strength-bearing volume */
  if (s->strength) {
    /* the strength-bearing volume after the sweep, once per cell (work[13], free in the remap) */
    PetscScalar *VS;
    PetscCall(VecGetArray(s->f.work[W_KE + 2], &VS));
    SabotForBox(b, lo, hi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) {
      PetscReal v = 0;
      for (PetscInt m = 0; m < nm; m++)
        if (s->mat[m].has_strength) v += vf[m][o];
      VS[o] = v * (prevol(o) - dv[d][o]);
    });
    /* the strength-bearing volume before the sweep (VSpre, over the ghosted box) */
    auto svol = [&](PetscInt c) { return VSpre[c]; };
    auto shas = [&](PetscInt c) { return VSpre[c] > 0; };
    for (PetscInt c = 0; c < 18; c++) {
      const Vec tv = SabotRemapTensor(s, c);
      if (!tv) continue;
      PetscScalar       *sc;
      const PetscScalar *s0;
      PetscCall(VecCopy(tv, s->f.work[W_KE]));
      PetscCall(VecGetArray(tv, &sc));
      PetscCall(VecGetArrayRead(s->f.work[W_KE], &s0));
      SabotForBox(b, lo, hi, [&](PetscInt i, PetscInt j, PetscInt k, PetscInt o) {
        const PetscInt  I[3] = {i, j, k};
        const PetscReal v = VS[o];
        sc[o] = v > 1e-12 * V[o] ? (s0[o] * VSpre[o] + carry2(FVS, s0, o, I[d], shas, svol) - carry2(FVS, s0, o + st, I[d] + 1, shas, svol)) / v : 0.0;
      });
      PetscCall(VecRestoreArray(tv, &sc));
      PetscCall(VecRestoreArrayRead(s->f.work[W_KE], &s0));
    }
    PetscCall(VecRestoreArray(s->f.work[W_KE + 2], &VS));
    PetscCall(VecRestoreArray(s->f.work[W_H], &FVS));
    PetscCall(VecRestoreArray(s->f.work[W_HK], &VSpre));
  }
  for (PetscInt m = 0; m < nm; m++) PetscCall(VecRestoreArray(s->f.share[m], &Fvm[m]));
  /* the volume fractions may exceed one in sum by round-off only (or a full cell of one material
     by 1e-16): renormalise, and snap a full single-material cell to exactly one */
  SabotForBox(b, lo, hi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) {
    PetscReal sum0 = 0, sum = 0;
    for (PetscInt m = 0; m < nm; m++) sum0 += vf[m][o];
    for (PetscInt m = 0; m < nm; m++) /* a trace below 1e-14 of the cell is dropped (its mass is lost, at that level; its
                                         internal energy, which the remap's heat can make large per kilogram, goes to the ledger) */
      if (vf[m][o] > 0 && vf[m][o] < 1e-14) {
        s->hist.ledger[SABOT_LEDGER_N * m + SABOT_LEDGER_TRACE] -= vf[m][o] * rho[m][o] * V[o] * sie[m][o];
        vf[m][o] = rho[m][o] = sie[m][o] = 0;
      }
    for (PetscInt m = 0; m < nm; m++) sum += vf[m][o];
    /* a full cell stays full (dropping a trace must not make void), and no cell is over-full: the
       fractions are rescaled and the densities inversely, so every material keeps its mass */
    if (sum > 0 && (sum > 1 || sum0 > 1 - 1e-10))
      for (PetscInt m = 0; m < nm; m++) {
        vf[m][o] /= sum;
        rho[m][o] *= sum;
      }
  });
  PetscCall(VecRestoreArrayRead(s->f.flux[d], &flux));
  PetscCall(VecRestoreArrayRead(s->f.vol, &V));
  for (PetscInt e = 0; e < dim; e++) PetscCall(VecRestoreArrayRead(s->f.dv[e], &dv[e]));
  PetscCall(VecRestoreArray(s->f.work[W_VFLUX], &Fv));
  PetscCall(VecRestoreArray(s->f.work[W_MFLUX], &Fm));
  PetscCall(VecRestoreArray(s->f.work[W_EFLUX], &Fe));
  PetscCall(VecRestoreArray(s->f.work[W_MTOT], &MF));
  PetscCall(VecRestoreArray(s->f.work[W_MPRE], &Mpre));
  PetscCall(VecRestoreArray(s->f.work[W_KE + 1], &Vp));
  PetscCall(SabotMatStateRestore(s, &ms));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Remap velocity component c in sweep direction d on the c-face control volumes. */
static PetscErrorCode RemapMomentum(Sabot s, PetscInt d, PetscInt c, PetscScalar *dE)
{
  const SabotBox  &b = s->box;
  const SabotAxis &axc = s->axis[c], &axd = s->axis[d];
  const PetscInt   stc = b.st[c], std_ = b.st[d], g = SABOT_GHOST, nc = axc.n, nd = axd.n;
  const PetscBool  cwall = (PetscBool)(axc.bc[0] != SABOT_BC_PERIODIC), dwall = (PetscBool)(axd.bc[0] != SABOT_BC_PERIODIC);
  PetscInt         lo[3], hi[3];
  const PetscScalar *MF, *Mpre;
  PetscScalar       *u, *H, *HU, *HK, *KE;

  PetscFunctionBegin;
  PetscCall(VecGetArrayRead(s->f.work[W_MTOT], &MF));
  PetscCall(VecGetArrayRead(s->f.work[W_MPRE], &Mpre));
  PetscCall(VecGetArray(s->f.u[c], &u));
  PetscCall(VecGetArray(s->f.work[W_H], &H));
  PetscCall(VecGetArray(s->f.work[W_HU], &HU));
  PetscCall(VecGetArray(s->f.work[W_HK], &HK));
  PetscCall(VecGetArray(s->f.work[W_KE], &KE));
  const PetscScalar *lay = NULL;
  if (s->slide.layer && s->slide.on && s->slide.remap_tangential) PetscCall(VecGetArrayRead(s->slide.layer, &lay));

  /* face control-volume mass from the pre-sweep cell masses; boundary faces own half a cell */
  const PetscBool  cvm = axc.cv_measure;
  auto cvmass = [&](PetscInt ic, PetscInt o) { return SabotControlVolumeMass(axc, ic, Mpre, o, stc); };
  /* positions of the c-face values along d, and the width of their control volumes */
  const PetscReal *pos = (c == d) ? axd.xf.data() + g : axd.xc.data() + g;
  auto cvwidth = [&](PetscInt id) { return (c == d) ? axd.xc[id + g] - axd.xc[id - 1 + g] : axd.dx[id + g]; };

  /* 1. mass, momentum and kinetic-energy fluxes through the d-sides of the control volumes */
  SabotOwnedRange(b, lo, hi);
  hi[c] += 1;
  hi[d] += 1;
  SabotForBox(b, lo, hi, [&](PetscInt i, PetscInt j, PetscInt k, PetscInt o) {
    const PetscInt I[3] = {i, j, k}, ic = I[c], id = I[d];
    PetscReal      h;
    /* the side of a control volume inside a cell takes the flux that keeps each half cell's mass its
       share of the cell's (SabotFaceMass): at the centre of cell X (c == d), whi(X) times the flux
       through X's low face plus wlo(X) times that through its high face; across a d-face (c != d),
       each cell's flux times the share of its half in the control volume */
    if (c == d) {
      if (dwall && id == 0) h = MF[o];
      else if (dwall && id == nd + 1) h = MF[o - std_];
      else if (cvm) h = SabotHalfShare(axc, id - 1, true) * MF[o - stc] + SabotHalfShare(axc, id - 1, false) * MF[o];
      else h = 0.5 * (MF[o - stc] + MF[o]);
    } else h = SabotControlVolumeMass(axc, ic, MF, o, stc);
    H[o] = h;
    if (h == 0) {
      HU[o] = HK[o] = 0;
      return;
    }
    const PetscInt  dn = h > 0 ? o - std_ : o, jd = h > 0 ? id - 1 : id;
    const PetscReal sg = h > 0 ? 1.0 : -1.0;
    PetscInt        J[3] = {i, j, k};
    J[d]                 = jd;
    const PetscReal md   = cvmass(J[c], dn);
    const PetscReal nu   = md > 0 ? PetscMin(PetscAbsReal(h) / md, 1.0) : 1.0;
    /* a massless neighbour (void) has no velocity to speak of: no slope towards it */
    const PetscInt  cm_ = (c == d) ? 1 : 0;
    const PetscReal mlo = cvmass(J[c] - cm_, dn - std_), mhi = cvmass(J[c] + cm_, dn + std_);
    const PetscReal du  = (mlo > 0 && mhi > 0) ? SabotLimitedDelta(s->limiter, u[dn - std_], u[dn], u[dn + std_], pos[jd - 1], pos[jd], pos[jd + 1], cvwidth(jd)) : 0.0;
    PetscReal       uf   = u[dn] + 0.5 * sg * (1 - nu) * du;
    if (lay && c != d) {
      /* material crossing between the rod's layers (interface, hard) and the slip layer keeps the
         tangential velocity of the side it enters: it never had the other side's (one velocity per
         cell is a kinematic stand-in there); momentum stays conserved, the flux leaves one control
         volume and enters the other */
      auto rod  = [&](PetscInt q) { return lay[q] == 1 || lay[q] == 2; };
      auto slip = [&](PetscInt q) { return lay[q] == 4; };
      const PetscInt a0 = o - std_, a1 = o, b0 = o - std_ - stc, b1 = o - stc;
      if ((rod(a0) && slip(a1)) || (slip(a0) && rod(a1)) || (rod(b0) && slip(b1)) || (slip(b0) && rod(b1))) uf = u[h > 0 ? o : o - std_];
    }
    HU[o]                = h * uf;
    HK[o]                = h * 0.5 * uf * uf;
    /* kinetic energy carried across the domain boundary (an inflow piston, outflow), once per
       control volume: the boundary sides are d-index 0 and nd (nd + 1 for c = d: the outer side of
       the last face's half cell); along c != d, the c-faces owned here and the last wall face */
    if (dwall && (id == 0 || id == nd + (c == d ? 1 : 0)) && (c == d || ic < b.xs[c] + b.xm[c] || (cwall && ic == nc))) s->hist.boundary_work += id == 0 ? HK[o] : -HK[o];
  });

  /* 2. conservative update of the faces xs..xe in c (the last one redundantly, for the KE fix) */
  SabotOwnedRange(b, lo, hi);
  hi[c] += 1;
  SabotForBox(b, lo, hi, [&](PetscInt i, PetscInt j, PetscInt k, PetscInt o) {
    const PetscInt  I[3] = {i, j, k};
    const PetscReal m0 = cvmass(I[c], o), m1 = m0 + H[o] - H[o + std_];
    const PetscReal p1 = m0 * u[o] + HU[o] - HU[o + std_];
    KE[o]              = 0.5 * m0 * u[o] * u[o] + HK[o] - HK[o + std_];
    /* emptied by the flux bookkeeping while its cells still hold mass: keep the velocity (the next
       donor flux carries it); between two empty cells a face is void and stands still */
    const PetscReal scale = m0 + PetscAbsReal(H[o]) + PetscAbsReal(H[o + std_]);
    if (m1 > 1e-6 * scale) u[o] = p1 / m1; /* the conservative update */
    else if (m1 > 0) {
      /* a control volume that nearly empties (at a free surface) can be left with a round-off
         mass: then keep its velocity within those it held and took in (a local maximum principle) */
      PetscReal umin = u[o], umax = u[o];
      if (H[o] > 0) {
        umin = PetscMin(umin, HU[o] / H[o]);
        umax = PetscMax(umax, HU[o] / H[o]);
      }
      if (H[o + std_] < 0) {
        umin = PetscMin(umin, HU[o + std_] / H[o + std_]);
        umax = PetscMax(umax, HU[o + std_] / H[o + std_]);
      }
      u[o] = PetscMin(PetscMax(p1 / m1, umin), umax);
    } else if (!(cvmass(I[c], o) > 0)) u[o] = 0.0;
    H[o]               = m1; /* keep the new control-volume mass for the kinetic-energy balance */
  });
  PetscCall(SabotApplyVelocityBC(s, c, u));
  /* 3. kinetic energy lost by the remap, back to the internal energy of the two half cells */
  if (s->ke_fix) {
    SabotForBox(b, lo, hi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) { KE[o] -= 0.5 * H[o] * u[o] * u[o]; });
    SabotOwnedRange(b, lo, hi);
    SabotForBox(b, lo, hi, [&](PetscInt i, PetscInt j, PetscInt k, PetscInt o) {
      const PetscInt I[3] = {i, j, k}, ic = I[c];
      /* each face's loss to its two cells in proportion to their masses (so a cell holding a trace
         of material is not handed energy its mass cannot carry) */
      const PetscReal Ml = Mpre[o - stc] + Mpre[o], Mr = Mpre[o] + Mpre[o + stc];
      PetscReal       wl = Ml > 0 ? Mpre[o] / Ml : 0.5, wr = Mr > 0 ? Mpre[o] / Mr : 0.5;
      if (cwall && ic == 0) wl = 1.0;
      if (cwall && ic == nc - 1) wr = 1.0;
      if (s->ke_fix_emptied) {
        /* -sabot_ke_fix_emptied: a cell this sweep empties cannot hold heat (SabotRemap skips it);
           its share of a face's loss goes to the face's other cell */
        auto post = [&](PetscInt x) { /* left with more than a trace (RemapMaterials drops those below 1e-14) */
          const PetscReal mp = Mpre[x] + MF[x] - MF[x + std_];
          return mp > 1e-12 * (Mpre[x] + PetscAbsReal(MF[x]) + PetscAbsReal(MF[x + std_]));
        };
        const bool here = post(o);
        if (!here) wl = wr = 0.0;
        else {
          if (!(cwall && ic == 0) && !post(o - stc)) wl = 1.0;
          if (!(cwall && ic == nc - 1) && !post(o + stc)) wr = 1.0;
        }
      }
      dE[o] += wl * KE[o] + wr * KE[o + stc];
    });
  }
  PetscCall(VecRestoreArrayRead(s->f.work[W_MTOT], &MF));
  PetscCall(VecRestoreArrayRead(s->f.work[W_MPRE], &Mpre));
  PetscCall(VecRestoreArray(s->f.u[c], &u));
  PetscCall(VecRestoreArray(s->f.work[W_H], &H));
  PetscCall(VecRestoreArray(s->f.work[W_HU], &HU));
  PetscCall(VecRestoreArray(s->f.work[W_HK], &HK));
  PetscCall(VecRestoreArray(s->f.work[W_KE], &KE));
  if (lay) PetscCall(VecRestoreArrayRead(s->slide.layer, &lay));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The kinetic-energy fix's heat dE (J per cell, owned cells) to the cells' materials: the same
   specific energy to every material of the cell (a mass-weighted share), booked in the ledger. The
   cell's volume is V plus the dV of the directions still to sweep (remaining). */
PetscErrorCode SabotRemapHeat(Sabot s, const PetscScalar *dE, const PetscBool remaining[3])
{
  const SabotBox    &b = s->box;
  const PetscInt     dim = s->dim, nm = (PetscInt)s->mat.size();
  PetscInt           lo[3], hi[3];
  const PetscScalar *V, *dv[3];
  SabotMatState      ms;
  auto              &vf = ms.vf, &rho = ms.rho, &sie = ms.sie;

  PetscFunctionBegin;
  PetscCall(VecGetArrayRead(s->f.vol, &V));
  for (PetscInt e = 0; e < dim; e++) PetscCall(VecGetArrayRead(s->f.dv[e], &dv[e]));
  PetscCall(SabotMatStateGet(s, &ms));
  SabotOwnedRange(b, lo, hi);
  SabotForBox(b, lo, hi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) {
    PetscReal vol = V[o], M = 0;
    for (PetscInt e = 0; e < dim; e++)
      if (remaining[e]) vol += dv[e][o];
    for (PetscInt m = 0; m < nm; m++) M += vf[m][o] * rho[m][o];
    M *= vol;
    if (M > 0)
      for (PetscInt m = 0; m < nm; m++)
        if (rho[m][o] > 0) {
          sie[m][o] += dE[o] / M;
          s->hist.ledger[SABOT_LEDGER_N * m + SABOT_LEDGER_REMAP] += dE[o] * vf[m][o] * rho[m][o] * vol / M;
        }
  });
  PetscCall(VecRestoreArrayRead(s->f.vol, &V));
  for (PetscInt e = 0; e < dim; e++) PetscCall(VecRestoreArrayRead(s->f.dv[e], &dv[e]));
  PetscCall(SabotMatStateRestore(s, &ms));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* One remap: the sweeps in the given order of directions. */
PetscErrorCode SabotRemapSweeps(Sabot s, const PetscInt order[])
{
  const PetscInt dim = s->dim;
  PetscBool      remaining[3] = {PETSC_FALSE, PETSC_FALSE, PETSC_FALSE};

  PetscFunctionBegin;
  for (PetscInt e = 0; e < dim; e++) remaining[e] = PETSC_TRUE;
  for (PetscInt sweep = 0; sweep < dim; sweep++) {
    const PetscInt d = order[sweep];
    PetscCall(RemapMaterials(s, d, remaining));
    remaining[d] = PETSC_FALSE;
    PetscScalar *dE;
    PetscCall(VecSet(s->f.work[W_KE + 1], 0.0));
    PetscCall(VecGetArray(s->f.work[W_KE + 1], &dE));
    for (PetscInt c = 0; c < dim; c++) PetscCall(RemapMomentum(s, d, c, dE));
    if (s->ke_fix) PetscCall(SabotRemapHeat(s, dE, remaining));
    PetscCall(VecRestoreArray(s->f.work[W_KE + 1], &dE));
    PetscCall(SabotGhostState(s));
    for (PetscInt c = 0; c < dim; c++) PetscCall(SabotGhostVelocity(s, c));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The remap of a step: the sweep order alternates (x y z on even steps, z y x on odd ones), or with
   -sabot_remap_symmetric the mean over every order (remap_symmetric.cpp). */
PetscErrorCode SabotRemap(Sabot s)
{
  const PetscInt dim = s->dim;
  PetscInt       order[3];

  PetscFunctionBegin;
  PetscCall(PetscLogEventBegin(SABOT_Remap, 0, 0, 0, 0));
  if (s->remap_symmetric && dim > 1) PetscCall(SabotRemapSymmetric(s));
  else {
    for (PetscInt e = 0; e < dim; e++) order[e] = (s->step % 2 == 0) ? e : dim - 1 - e;
    PetscCall(SabotRemapSweeps(s, order));
  }
  PetscCall(PetscLogEventEnd(SABOT_Remap, 0, 0, 0, 0));
  PetscFunctionReturn(PETSC_SUCCESS);
}

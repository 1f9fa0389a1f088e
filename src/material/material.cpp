/* Materials: named option sets (-sabot_materials air,water; then -air_eos_type ... under the prefix
   "air_"), and the constitutive update at cell centres (seed section 2.1: EOS after the remap).
   Mixed cells: each material's EOS on its own density and energy; the cell pressure is the
   volume-fraction weighted sum, the cell sound speed the largest of the materials present. */
#include <sabot/sabotimpl.h>

PetscErrorCode SabotFindMaterial(Sabot s, const char name[], PetscInt *m)
{
  PetscFunctionBegin;
  *m = -1;
  for (size_t k = 0; k < s->mat.size(); k++)
    if (s->mat[k].name == name) *m = (PetscInt)k;
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotMaterialsSetFromOptions(Sabot s)
{
  char      *names[64];
  PetscInt   n = 64;
  PetscBool  flg;

  PetscFunctionBegin;
  PetscOptionsBegin(s->comm, NULL, "Materials", "Sabot");
  PetscCall(PetscOptionsStringArray("-sabot_materials", "Comma-separated material names; each reads its options under the prefix <name>_", "Sabot", names, &n, &flg));
  PetscOptionsEnd();
  PetscCheck(flg && n > 0, s->comm, PETSC_ERR_USER_INPUT, "Missing required option -sabot_materials (comma-separated material names, e.g. -sabot_materials air; each material then needs -<name>_eos_type)");
  s->mat.resize(n);
  for (PetscInt m = 0; m < n; m++) {
    SabotMaterial &mat = s->mat[m];
    char           prefix[128];
    mat.name = names[m];
    PetscCall(PetscFree(names[m]));
    for (PetscInt k = 0; k < m; k++) PetscCheck(s->mat[k].name != mat.name, s->comm, PETSC_ERR_USER_INPUT, "Material '%s' appears twice in -sabot_materials", mat.name.c_str());
    PetscCall(PetscSNPrintf(prefix, sizeof(prefix), "%s_", mat.name.c_str()));
    PetscCall(SabotEOSCreate(s->comm, &mat.eos));
    PetscCall(SabotEOSSetOptionsPrefix(mat.eos, prefix));
    PetscCall(SabotEOSSetFromOptions(mat.eos));
    PetscCall(SabotEOSGetReferenceDensity(mat.eos, &mat.rho0));
    PetscCall(SabotStrengthCreate(s->comm, &mat.strength));
    PetscCall(SabotStrengthSetOptionsPrefix(mat.strength, prefix));
    PetscCall(SabotStrengthSetFromOptions(mat.strength));
    PetscCall(SabotStrengthHasStrength(mat.strength, &mat.has_strength));
    if (mat.has_strength) s->strength = PETSC_TRUE;
    PetscCall(SabotStrengthGetKinematicHardening(mat.strength, &mat.Hk));
    if (mat.Hk > 0) s->kinematic = PETSC_TRUE;
    PetscCall(SabotStrengthGetBulkingFraction(mat.strength, &mat.jh_beta));
    if (mat.jh_beta > 0) { /* JH-2 bulking: Delta p needs the polynomial EOS's K1 */
      const char *etype;
      PetscCall(SabotEOSPolynomialGetK1(mat.eos, &mat.K1));
      PetscCall(SabotEOSGetType(mat.eos, &etype));
      PetscCheck(mat.K1 > 0, s->comm, PETSC_ERR_USER_INPUT, "-%sjh_beta %g (JH-2 bulking) needs -%seos_type polynomial (its K1), got -%seos_type %s", prefix, (double)mat.jh_beta, prefix, prefix, etype);
      PetscCheck(s->mixed_cell != SABOT_MIXED_PRESSURE_RELAX, s->comm, PETSC_ERR_USER_INPUT, "-%sjh_beta %g (JH-2 bulking) is not supported with -sabot_mixed_cell pressure_relax (the relaxation does not see the bulking pressure): use equal_strain or compressibility", prefix, (double)mat.jh_beta);
    }
    PetscCall(SabotStrengthGetTensionLimit(mat.strength, &mat.jh_tension, &mat.jh_T));
    PetscCheck(!mat.jh_tension || s->mixed_cell != SABOT_MIXED_PRESSURE_RELAX, s->comm, PETSC_ERR_USER_INPUT, "-%sstrength_type johnson_holmquist with its tensile pressure limit (-%sjh_tension_limit, default on) is not supported with -sabot_mixed_cell pressure_relax (the relaxation does not see the limit): use equal_strain or compressibility, or -%sjh_tension_limit 0", prefix, prefix, prefix);
    {
      const char *ftype;
      PetscBool   none;
      PetscCall(SabotFailureCreate(s->comm, &mat.failure));
      PetscCall(SabotFailureSetOptionsPrefix(mat.failure, prefix));
      PetscCall(SabotFailureSetFromOptions(mat.failure));
      PetscCall(SabotFailureGetType(mat.failure, &ftype));
      PetscCall(PetscStrcmp(ftype, "none", &none));
      if (none) PetscCall(SabotFailureDestroy(&mat.failure));
      else s->strength = PETSC_TRUE; /* damage and plastic strain fields are needed */
    }
    PetscOptionsBegin(s->comm, prefix, "Material thermal properties", "Sabot");
    PetscCall(PetscOptionsReal("-cv", "Specific heat at constant volume, J/(kg K) (0: no temperature)", "Sabot", mat.cv, &mat.cv, NULL));
    PetscCall(PetscOptionsReal("-T0", "Temperature at zero specific internal energy, K", "Sabot", mat.T0, &mat.T0, NULL));
    PetscOptionsEnd();
    PetscCheck(mat.cv >= 0, s->comm, PETSC_ERR_USER_INPUT, "-%scv must be >= 0 J/(kg K), got %g", prefix, (double)mat.cv);
    PetscCheck(mat.T0 >= 0, s->comm, PETSC_ERR_USER_INPUT, "-%sT0 must be >= 0 K (an absolute temperature), got %g", prefix, (double)mat.T0);
    {
      PetscReal Tm;
      PetscCall(SabotStrengthGetMeltTemperature(mat.strength, &Tm));
      PetscCheck(Tm <= 0 || Tm > mat.T0, s->comm, PETSC_ERR_USER_INPUT, "Material %s: the melt temperature of its strength model (%g K, e.g. -%sjc_Tmelt or -%ssg_Tm0) is not above its initial temperature -%sT0 (%g K)", mat.name.c_str(), (double)Tm, prefix, prefix, prefix, (double)mat.T0);
    }
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* p (and cs) of material m over the owned cells where it is present, batched a row at a time; p
   includes the material's JH-2 bulking pressure Delta p where it has one (cs is the EOS's: Delta p
   does not change with the density at fixed energy; its part in the (p / rho^2) dp/de term of a
   Gruneisen EOS is left out), and is floored at JH-2's tensile limit -T (1 - D), D the material's
   damage, where the model has one (johnson_holmquist, -<m>_jh_tension_limit).
   The floor changes the constitutive pressure, not the energy: every caller (the predictor's
   half-step pressure, the end-of-step update, hence the dumps) sees the floored p, and the
   Lagrangian step moves the faces and does the work -p dV on the material with that same p, so
   kinetic plus internal energy stays conserved exactly. What the floor changes is where the work
   goes: a material expanding on the floor gains T (1 - D) dV of internal energy where the EOS
   alone would store its larger tensile energy, and as D grows at a fixed state the pressure rises
   with no change of sie, so the tensile elastic energy then stays in sie as heat (with Gamma0 = 0
   it does not feed back into p). cs stays the EOS's: on the floor dp/drho = 0, so the EOS's
   sound speed bounds the true one and the time step stays safe. */
PetscErrorCode SabotEvaluateEOS(Sabot s, PetscInt m, const PetscScalar *vf, const PetscScalar *rho, const PetscScalar *sie, PetscScalar *p, PetscScalar *cs)
{
  const SabotBox &b = s->box;
  const PetscInt  nx = b.xm[0];
  if ((PetscInt)s->eos_idx.size() < nx) { /* once: the row buffers live in the object */
    s->eos_rho.resize(nx);
    s->eos_sie.resize(nx);
    s->eos_p.resize(nx);
    s->eos_cs.resize(nx);
    s->eos_idx.resize(nx);
  }
  std::vector<PetscReal> &r = s->eos_rho, &e = s->eos_sie, &pp = s->eos_p, &cc = s->eos_cs;
  std::vector<PetscInt>  &idx = s->eos_idx;
  const PetscScalar      *dpb = NULL; /* JH-2 bulking pressure, Pa */
  const PetscScalar      *dmg = NULL; /* damage of a material with the JH-2 tensile limit */

  PetscFunctionBegin;
  PetscCall(PetscLogEventBegin(SABOT_EOS, 0, 0, 0, 0));
  if ((PetscInt)s->f.bulk.size() > m && s->f.bulk[m]) PetscCall(VecGetArrayRead(s->f.bulk[m], &dpb));
  if (s->mat[m].jh_tension) {
    PetscCheck((PetscInt)s->f.dmg.size() > m && s->f.dmg[m], PETSC_COMM_SELF, PETSC_ERR_ORDER, "material %s: the JH-2 tensile limit needs the damage field (SabotSetUp first)", s->mat[m].name.c_str());
    PetscCall(VecGetArrayRead(s->f.dmg[m], &dmg));
  }
  for (PetscInt k = b.xs[2]; k < b.xs[2] + b.xm[2]; k++)
    for (PetscInt j = b.xs[1]; j < b.xs[1] + b.xm[1]; j++) {
      const PetscInt o0 = b.at(b.xs[0], j, k);
      PetscInt       n  = 0;
      for (PetscInt i = 0; i < nx; i++) {
        const PetscInt o = o0 + i;
        if (vf[o] > 0 && rho[o] > 0) {
          idx[n] = o;
          r[n]   = rho[o];
          e[n]   = sie[o];
          n++;
        } else {
          p[o] = 0;
          if (cs) cs[o] = 0;
        }
      }
      const PetscReal f = s->mat[m].density_scale; /* seed EQ 1: p(rho) = p_EOS(rho / f), c = c_EOS / sqrt(f) */
      if (f != 1)
        for (PetscInt l = 0; l < n; l++) r[l] /= f;
      PetscCall(SabotEOSEvaluate(s->mat[m].eos, n, r.data(), e.data(), pp.data(), cs ? cc.data() : NULL));
      if (f != 1 && cs)
        for (PetscInt l = 0; l < n; l++) cc[l] /= PetscSqrtReal(f);
      if (dpb)
        for (PetscInt l = 0; l < n; l++) pp[l] += dpb[idx[l]];
      if (dmg)
        for (PetscInt l = 0; l < n; l++) pp[l] = PetscMax(pp[l], SabotTensionFloor(s->mat[m], dmg[idx[l]]));
      for (PetscInt l = 0; l < n; l++) {
        p[idx[l]] = pp[l];
        if (cs) cs[idx[l]] = cc[l];
      }
    }
  if (dpb) PetscCall(VecRestoreArrayRead(s->f.bulk[m], &dpb));
  if (dmg) PetscCall(VecRestoreArrayRead(s->f.dmg[m], &dmg));
  PetscCall(PetscLogEventEnd(SABOT_EOS, 0, 0, 0, 0));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Cell pressure and sound speed from the materials' (owned cells). */
PetscErrorCode SabotCellTotals(Sabot s)
{
  const SabotBox &b = s->box;
  const PetscInt  nm = (PetscInt)s->mat.size();
  PetscInt        lo[3], hi[3];
  PetscScalar    *P, *CS;
  std::vector<const PetscScalar *> vf(nm), pm(nm), cm(nm);

  PetscFunctionBegin;
  PetscCall(VecGetArray(s->f.p, &P));
  PetscCall(VecGetArray(s->f.cs, &CS));
  for (PetscInt m = 0; m < nm; m++) {
    PetscCall(VecGetArrayRead(s->f.vf[m], &vf[m]));
    PetscCall(VecGetArrayRead(s->f.pm[m], &pm[m]));
    PetscCall(VecGetArrayRead(s->f.csm[m], &cm[m]));
  }
  SabotOwnedRange(b, lo, hi);
  SabotForBox(b, lo, hi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) {
    PetscReal pp = 0, cc = 0;
    PetscReal ctrace = 0;
    for (PetscInt m = 0; m < nm; m++) {
      pp += vf[m][o] * pm[m][o];
      if (vf[m][o] > 1e-8) cc = PetscMax(cc, cm[m][o]);
      else if (vf[m][o] > 0) ctrace = PetscMax(ctrace, cm[m][o]); /* a trace sets it only when alone */
    }
    if (cc == 0) cc = ctrace;
    P[o]  = pp;
    CS[o] = cc;
  });
  PetscCall(VecRestoreArray(s->f.p, &P));
  PetscCall(VecRestoreArray(s->f.cs, &CS));
  for (PetscInt m = 0; m < nm; m++) {
    PetscCall(VecRestoreArrayRead(s->f.vf[m], &vf[m]));
    PetscCall(VecRestoreArrayRead(s->f.pm[m], &pm[m]));
    PetscCall(VecRestoreArrayRead(s->f.csm[m], &cm[m]));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The constitutive update: every material's EOS, then the cell totals. */
PetscErrorCode SabotUpdateEOS(Sabot s)
{
  PetscFunctionBegin;
  for (size_t m = 0; m < s->mat.size(); m++) {
    const PetscScalar *vf, *rho, *sie;
    PetscScalar       *pm, *cs;
    PetscCall(VecGetArrayRead(s->f.vf[m], &vf));
    PetscCall(VecGetArrayRead(s->f.rho[m], &rho));
    PetscCall(VecGetArrayRead(s->f.sie[m], &sie));
    PetscCall(VecGetArray(s->f.pm[m], &pm));
    PetscCall(VecGetArray(s->f.csm[m], &cs));
    PetscCall(SabotEvaluateEOS(s, (PetscInt)m, vf, rho, sie, pm, cs));
    PetscCall(VecRestoreArrayRead(s->f.vf[m], &vf));
    PetscCall(VecRestoreArrayRead(s->f.rho[m], &rho));
    PetscCall(VecRestoreArrayRead(s->f.sie[m], &sie));
    PetscCall(VecRestoreArray(s->f.pm[m], &pm));
    PetscCall(VecRestoreArray(s->f.csm[m], &cs));
  }
  PetscCall(SabotCellTotals(s));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* "johnson_holmquist": the JH-2 ceramic model, G. R. Johnson & T. J. Holmquist, "An improved
   computational constitutive model for brittle materials", High-Pressure Science and Technology
   - 1993, AIP Conf. Proc. 309 (1994) 981-984. Normalized strengths (sigma* = sigma / sigma_HEL):
     intact     sigma_i* = A (P* + T*)^N (1 + C ln rate*)         (0 for P* + T* <= 0)
     fractured  sigma_f* = min(B (P*)^M (1 + C ln rate*), SFMAX)   (0 for P* <= 0)
     damaged    sigma*   = sigma_i* - D (sigma_i* - sigma_f*),      Y = sigma* sigma_HEL
     P* = p / P_HEL,  T* = T / P_HEL,  rate* = max(rate / (1 1/s), 1)  (as johnson_cook: rates
     below 1/s give no softening), sigma_HEL = (3/2)(HEL - P_HEL) from HEL = P_HEL + (2/3) sigma_HEL
     (uniaxial strain at the Hugoniot elastic limit).
   Damage (SabotStrengthUpdateDamage): D += deqps / eps_f,  eps_f = D1 (P* + T*)^D2, D in [0, 1];
     eps_f = 0 for P* + T* <= 0, so any plastic strain in that tension fails the cell (D = 1).
   G = -shear_modulus (constant).
   Bulking (SabotStrengthUpdateBulking, -jh_beta in [0, 1], default 0 = none): the elastic energy
   U = Y^2/(6 G) lost as damage grows, dU = U(D_t) - U(D_t+dt) at the same state, goes by the
   share beta into the pressure increment (Johnson & Holmquist 1994)
     Delta p_t+dt = -K1 mu + sqrt((K1 mu + Delta p_t)^2 + 2 beta K1 dU),
   applied where K1 mu + Delta p_t >= 0 only (in tension the root would flip the sign of the pressure),
   K1 of the polynomial EOS (eos/polynomial.cpp, the JH-2 pressure); the driver keeps Delta p per
   material and cell and adds it to the EOS pressure (material.cpp, constitutive.cpp).
   Tensile pressure limit (-jh_tension_limit, default on; Johnson & Holmquist 1994): the
   hydrostatic pressure may not fall below -T (1 - D): an intact material holds tension down to -T,
   a fully damaged one none. The model only reports it (SabotStrengthGetTensionLimit); the driver
   floors the material's pressure, EOS plus Delta p, where it is evaluated (SabotEvaluateEOS).
   Units: T, HEL, P_HEL, G, p Pa; rate 1/s; A, B, C, M, N, D1, D2, SFMAX, beta dimensionless. */
#include <sabot/strengthimpl.h>

typedef struct {
  PetscReal A, B, C, M, N;  /* dimensionless */
  PetscReal T;              /* maximum hydrostatic tensile pressure, Pa */
  PetscReal HEL, PHEL;      /* Hugoniot elastic limit and the pressure at it, Pa */
  PetscReal D1, D2;         /* damage constants */
  PetscReal SFMAX;          /* cap on sigma_f* (PETSC_MAX_REAL: none) */
  PetscReal beta;           /* bulking: share of the lost elastic energy that becomes pressure, [0, 1] */
  PetscBool tension_limit;  /* floor the pressure at -T (1 - D) */
  PetscBool A_set, B_set, C_set, M_set, N_set, T_set, HEL_set, PHEL_set, D1_set, D2_set;
} SabotStrength_JohnsonHolmquist;

static PetscErrorCode SabotStrengthSetFromOptions_JohnsonHolmquist(SabotStrength s, PetscOptionItems *PetscOptionsObject)
{
  SabotStrength_JohnsonHolmquist *d   = (SabotStrength_JohnsonHolmquist *)s->data;
  const char                     *pre = s->prefix ? s->prefix : "";
  PetscBool                       flg;

  PetscFunctionBegin;
  PetscOptionsHeadBegin(PetscOptionsObject, "Johnson-Holmquist (JH-2) strength options");
  PetscCall(SabotStrengthOptionsShearModulus(s, PetscOptionsObject));
  PetscCall(PetscOptionsReal("-jh_A", "Intact strength coefficient A (dimensionless, >= 0)", "SabotStrengthSetFromOptions", d->A, &d->A, &flg));
  d->A_set = (PetscBool)(d->A_set || flg);
  PetscCall(PetscOptionsReal("-jh_N", "Intact strength exponent N (dimensionless, >= 0)", "SabotStrengthSetFromOptions", d->N, &d->N, &flg));
  d->N_set = (PetscBool)(d->N_set || flg);
  PetscCall(PetscOptionsReal("-jh_B", "Fractured strength coefficient B (dimensionless, >= 0)", "SabotStrengthSetFromOptions", d->B, &d->B, &flg));
  d->B_set = (PetscBool)(d->B_set || flg);
  PetscCall(PetscOptionsReal("-jh_M", "Fractured strength exponent M (dimensionless, >= 0)", "SabotStrengthSetFromOptions", d->M, &d->M, &flg));
  d->M_set = (PetscBool)(d->M_set || flg);
  PetscCall(PetscOptionsReal("-jh_C", "Strain-rate coefficient C (dimensionless, >= 0; reference rate 1 1/s)", "SabotStrengthSetFromOptions", d->C, &d->C, &flg));
  d->C_set = (PetscBool)(d->C_set || flg);
  PetscCall(PetscOptionsReal("-jh_T", "Maximum hydrostatic tensile pressure T (Pa, >= 0)", "SabotStrengthSetFromOptions", d->T, &d->T, &flg));
  d->T_set = (PetscBool)(d->T_set || flg);
  PetscCall(PetscOptionsReal("-jh_HEL", "Hugoniot elastic limit HEL (Pa, > -jh_PHEL)", "SabotStrengthSetFromOptions", d->HEL, &d->HEL, &flg));
  d->HEL_set = (PetscBool)(d->HEL_set || flg);
  PetscCall(PetscOptionsReal("-jh_PHEL", "Pressure at the HEL, P_HEL (Pa, > 0)", "SabotStrengthSetFromOptions", d->PHEL, &d->PHEL, &flg));
  d->PHEL_set = (PetscBool)(d->PHEL_set || flg);
  PetscCall(PetscOptionsReal("-jh_D1", "Damage constant D1, eps_f = D1 (P* + T*)^D2 (dimensionless, > 0)", "SabotStrengthSetFromOptions", d->D1, &d->D1, &flg));
  d->D1_set = (PetscBool)(d->D1_set || flg);
  PetscCall(PetscOptionsReal("-jh_D2", "Damage exponent D2 (dimensionless, >= 0)", "SabotStrengthSetFromOptions", d->D2, &d->D2, &flg));
  d->D2_set = (PetscBool)(d->D2_set || flg);
  PetscCall(PetscOptionsReal("-jh_SFMAX", "Cap on the normalized fractured strength (dimensionless, > 0; default: no cap)", "SabotStrengthSetFromOptions", d->SFMAX, &d->SFMAX, NULL));
  PetscCall(PetscOptionsBool("-jh_tension_limit", "Tensile pressure limit: the hydrostatic pressure may not fall below -T (1 - D) (JH-2; turn off only for comparison)", "SabotStrengthSetFromOptions", d->tension_limit, &d->tension_limit, NULL));
  PetscCall(PetscOptionsReal("-jh_beta", "Bulking: share of the elastic energy lost to damage that becomes the pressure increment Delta p (dimensionless, in [0, 1]; 0: no bulking; needs -eos_type polynomial)", "SabotStrengthSetFromOptions", d->beta, &d->beta, NULL));
  PetscOptionsHeadEnd();
  PetscCall(SabotStrengthCheckShearModulus(s));
  PetscCall(SabotStrengthCheckRequired(s, d->A_set, "jh_A", "intact strength coefficient, >= 0"));
  PetscCall(SabotStrengthCheckRequired(s, d->N_set, "jh_N", "intact strength exponent, >= 0"));
  PetscCall(SabotStrengthCheckRequired(s, d->B_set, "jh_B", "fractured strength coefficient, >= 0"));
  PetscCall(SabotStrengthCheckRequired(s, d->M_set, "jh_M", "fractured strength exponent, >= 0"));
  PetscCall(SabotStrengthCheckRequired(s, d->C_set, "jh_C", "strain-rate coefficient, >= 0"));
  PetscCall(SabotStrengthCheckRequired(s, d->T_set, "jh_T", "maximum hydrostatic tensile pressure, Pa, >= 0"));
  PetscCall(SabotStrengthCheckRequired(s, d->HEL_set, "jh_HEL", "Hugoniot elastic limit, Pa, > P_HEL"));
  PetscCall(SabotStrengthCheckRequired(s, d->PHEL_set, "jh_PHEL", "pressure at the HEL, Pa, > 0"));
  PetscCall(SabotStrengthCheckRequired(s, d->D1_set, "jh_D1", "damage constant, > 0"));
  PetscCall(SabotStrengthCheckRequired(s, d->D2_set, "jh_D2", "damage exponent, >= 0"));
  PetscCheck(d->A >= 0.0, s->comm, PETSC_ERR_USER_INPUT, "-%sjh_A must be >= 0, got %g", pre, (double)d->A);
  PetscCheck(d->N >= 0.0, s->comm, PETSC_ERR_USER_INPUT, "-%sjh_N must be >= 0, got %g", pre, (double)d->N);
  PetscCheck(d->B >= 0.0, s->comm, PETSC_ERR_USER_INPUT, "-%sjh_B must be >= 0, got %g", pre, (double)d->B);
  PetscCheck(d->M >= 0.0, s->comm, PETSC_ERR_USER_INPUT, "-%sjh_M must be >= 0, got %g", pre, (double)d->M);
  PetscCheck(d->C >= 0.0, s->comm, PETSC_ERR_USER_INPUT, "-%sjh_C must be >= 0, got %g", pre, (double)d->C);
  PetscCheck(d->T >= 0.0, s->comm, PETSC_ERR_USER_INPUT, "-%sjh_T (maximum tensile pressure, Pa) must be >= 0, got %g", pre, (double)d->T);
  PetscCheck(d->PHEL > 0.0, s->comm, PETSC_ERR_USER_INPUT, "-%sjh_PHEL (pressure at the HEL, Pa) must be > 0, got %g", pre, (double)d->PHEL);
  PetscCheck(d->HEL > d->PHEL, s->comm, PETSC_ERR_USER_INPUT, "-%sjh_HEL (Hugoniot elastic limit, Pa) must be > -%sjh_PHEL = %g, got %g", pre, pre, (double)d->PHEL, (double)d->HEL);
  PetscCheck(d->D1 > 0.0, s->comm, PETSC_ERR_USER_INPUT, "-%sjh_D1 must be > 0, got %g", pre, (double)d->D1);
  PetscCheck(d->D2 >= 0.0, s->comm, PETSC_ERR_USER_INPUT, "-%sjh_D2 must be >= 0, got %g", pre, (double)d->D2);
  PetscCheck(d->SFMAX > 0.0, s->comm, PETSC_ERR_USER_INPUT, "-%sjh_SFMAX must be > 0, got %g", pre, (double)d->SFMAX);
  PetscCheck(d->beta >= 0.0 && d->beta <= 1.0, s->comm, PETSC_ERR_USER_INPUT, "-%sjh_beta (bulking fraction) must be in [0, 1], got %g", pre, (double)d->beta);
  s->beta          = d->beta;
  s->tension_limit = d->tension_limit;
  s->T_tension     = d->T;
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode SabotStrengthView_JohnsonHolmquist(SabotStrength s, PetscViewer viewer)
{
  SabotStrength_JohnsonHolmquist *d = (SabotStrength_JohnsonHolmquist *)s->data;

  PetscFunctionBegin;
  PetscCall(PetscViewerASCIIPrintf(viewer, "intact: A = %g, N = %g; fractured: B = %g, M = %g; C = %g (all -)\n", (double)d->A, (double)d->N, (double)d->B, (double)d->M, (double)d->C));
  if (d->SFMAX < PETSC_MAX_REAL) PetscCall(PetscViewerASCIIPrintf(viewer, "SFMAX = %g (-)\n", (double)d->SFMAX));
  else PetscCall(PetscViewerASCIIPrintf(viewer, "SFMAX = none (no cap)\n"));
  PetscCall(PetscViewerASCIIPrintf(viewer, "T = %g Pa, HEL = %g Pa, P_HEL = %g Pa, sigma_HEL = %g Pa\n", (double)d->T, (double)d->HEL, (double)d->PHEL, (double)(1.5 * (d->HEL - d->PHEL))));
  PetscCall(PetscViewerASCIIPrintf(viewer, "damage: D1 = %g, D2 = %g (-)\n", (double)d->D1, (double)d->D2));
  PetscCall(PetscViewerASCIIPrintf(viewer, "bulking: beta = %g (-)%s\n", (double)d->beta, d->beta > 0 ? "" : " (none)"));
  if (d->tension_limit) PetscCall(PetscViewerASCIIPrintf(viewer, "tensile pressure limit: p >= -T (1 - D), T = %g Pa\n", (double)d->T));
  else PetscCall(PetscViewerASCIIPrintf(viewer, "tensile pressure limit: off (-jh_tension_limit 0)\n"));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode SabotStrengthDestroy_JohnsonHolmquist(SabotStrength s)
{
  PetscFunctionBegin;
  PetscCall(PetscFree(s->data));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Y (Pa) at normalized pressure P = p / P_HEL, rate factor fr = 1 + C ln rate* and damage D. */
static inline PetscReal JHStrength(PetscReal A, PetscReal N, PetscReal B, PetscReal M, PetscReal SFMAX, PetscReal Tstar, PetscReal sHEL, PetscReal P, PetscReal fr, PetscReal dmg)
{
  const PetscReal PT = P + Tstar;
  const PetscReal si = PT > 0.0 ? A * PetscPowReal(PT, N) * fr : 0.0;
  const PetscReal sf = P > 0.0 ? PetscMin(B * PetscPowReal(P, M) * fr, SFMAX) : 0.0;
  const PetscReal D  = PetscMin(PetscMax(dmg, 0.0), 1.0);
  return PetscMax(si - D * (si - sf), 0.0) * sHEL;
}

static PetscErrorCode SabotStrengthEvaluate_JohnsonHolmquist(SabotStrength s, PetscInt n, const SabotStrengthState *state, PetscReal Y[], PetscReal G[])
{
  const SabotStrength_JohnsonHolmquist *d = (const SabotStrength_JohnsonHolmquist *)s->data;
  const PetscReal                       A = d->A, B = d->B, C = d->C, M = d->M, N = d->N, SFMAX = d->SFMAX, G0 = s->G;
  const PetscReal                       iPHEL = 1.0 / d->PHEL, Tstar = d->T / d->PHEL, sHEL = 1.5 * (d->HEL - d->PHEL);

  PetscFunctionBegin;
  SabotStrengthCheckState(s, n, state, p);
  SabotStrengthCheckState(s, n, state, rate);
  SabotStrengthCheckState(s, n, state, damage);
  if (n <= 0) PetscFunctionReturn(PETSC_SUCCESS);
  {
    const PetscReal *p = state->p, *rate = state->rate, *dmg = state->damage;
    for (PetscInt i = 0; i < n; ++i) {
      const PetscReal fr = 1.0 + C * PetscLogReal(PetscMax(rate[i], 1.0));
      Y[i]               = JHStrength(A, N, B, M, SFMAX, Tstar, sHEL, p[i] * iPHEL, fr, dmg[i]);
      G[i]               = G0;
    }
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode SabotStrengthUpdateDamage_JohnsonHolmquist(SabotStrength s, PetscInt n, const SabotStrengthState *state, const PetscReal deqps[], PetscReal damage[])
{
  const SabotStrength_JohnsonHolmquist *d = (const SabotStrength_JohnsonHolmquist *)s->data;
  const PetscReal                       D1 = d->D1, D2 = d->D2, iPHEL = 1.0 / d->PHEL, Tstar = d->T / d->PHEL;

  PetscFunctionBegin;
  SabotStrengthCheckState(s, n, state, p);
  if (n <= 0) PetscFunctionReturn(PETSC_SUCCESS);
  {
    const PetscReal *p = state->p;
    for (PetscInt i = 0; i < n; ++i) {
      const PetscReal de = deqps[i];
      if (!(de > 0.0)) continue;
      const PetscReal PT  = p[i] * iPHEL + Tstar;
      const PetscReal efp = PT > 0.0 ? D1 * PetscPowReal(PT, D2) : 0.0;
      damage[i]           = efp > 0.0 ? PetscMin(PetscMax(damage[i], 0.0) + de / efp, 1.0) : 1.0;
    }
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode SabotStrengthUpdateBulking_JohnsonHolmquist(SabotStrength s, PetscInt n, const SabotStrengthState *state, const PetscReal damage_new[], PetscReal K1, const PetscReal mu[], PetscReal dp[])
{
  const SabotStrength_JohnsonHolmquist *d = (const SabotStrength_JohnsonHolmquist *)s->data;
  const PetscReal                       A = d->A, B = d->B, C = d->C, M = d->M, N = d->N, SFMAX = d->SFMAX;
  const PetscReal                       iPHEL = 1.0 / d->PHEL, Tstar = d->T / d->PHEL, sHEL = 1.5 * (d->HEL - d->PHEL);
  const PetscReal                       i6G = 1.0 / (6.0 * s->G), b2K1 = 2.0 * d->beta * K1;

  PetscFunctionBegin;
  SabotStrengthCheckState(s, n, state, p);
  SabotStrengthCheckState(s, n, state, rate);
  SabotStrengthCheckState(s, n, state, damage);
  PetscCheck(n <= 0 || K1 > 0, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "JH-2 bulking needs K1 > 0 (the polynomial EOS's), got %g", (double)K1);
  if (n <= 0) PetscFunctionReturn(PETSC_SUCCESS);
  {
    const PetscReal *p = state->p, *rate = state->rate, *dmg = state->damage;
    for (PetscInt i = 0; i < n; ++i) {
      if (!(damage_new[i] > dmg[i])) continue;
      const PetscReal P  = p[i] * iPHEL;
      const PetscReal fr = 1.0 + C * PetscLogReal(PetscMax(rate[i], 1.0));
      const PetscReal Y0 = JHStrength(A, N, B, M, SFMAX, Tstar, sHEL, P, fr, dmg[i]);
      const PetscReal Y1 = JHStrength(A, N, B, M, SFMAX, Tstar, sHEL, P, fr, damage_new[i]);
      const PetscReal dU = (Y0 * Y0 - Y1 * Y1) * i6G; /* J/m^3 */
      if (!(dU > 0.0)) continue;
      const PetscReal x = K1 * mu[i] + dp[i];
      if (x < 0) continue; /* compression only: in tension the positive root would turn a tension -|x| into a compression of at least +|x| */
      dp[i] = PetscMax(-K1 * mu[i] + PetscSqrtReal(x * x + b2K1 * dU), dp[i]); /* >= in exact arithmetic; the max keeps round-off from lowering it */
    }
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PETSC_EXTERN PetscErrorCode SabotStrengthCreate_JohnsonHolmquist(SabotStrength s)
{
  SabotStrength_JohnsonHolmquist *d;

  PetscFunctionBegin;
  PetscCall(PetscNew(&d)); /* all but SFMAX (default: no cap), beta (0) and the tension limit (on) are required */
  d->SFMAX               = PETSC_MAX_REAL;
  d->tension_limit       = PETSC_TRUE; /* part of the model */
  s->data                = d;
  s->uses_G              = PETSC_TRUE;
  s->ops->setfromoptions = SabotStrengthSetFromOptions_JohnsonHolmquist;
  s->ops->view           = SabotStrengthView_JohnsonHolmquist;
  s->ops->destroy        = SabotStrengthDestroy_JohnsonHolmquist;
  s->ops->evaluate       = SabotStrengthEvaluate_JohnsonHolmquist;
  s->ops->updatedamage   = SabotStrengthUpdateDamage_JohnsonHolmquist;
  s->ops->updatebulking  = SabotStrengthUpdateBulking_JohnsonHolmquist;
  PetscFunctionReturn(PETSC_SUCCESS);
}

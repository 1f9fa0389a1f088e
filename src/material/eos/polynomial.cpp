/* Polynomial EOS, the pressure of the JH-2 ceramic model (G. R. Johnson & T. J. Holmquist, "An
   improved computational constitutive model for brittle materials", AIP Conf. Proc. 309 (1994)
   981-984; AUTODYN's "polynomial" EOS with T1 = K1, T2 = 0) with an optional Gruneisen
   thermal term:
     mu = rho/rho0 - 1
     compression (mu > 0):  p = K1 mu + K2 mu^2 + K3 mu^3 + Gamma0 rho0 e
     tension     (mu <= 0): p = K1 mu + Gamma0 rho0 e
   Sound speed c^2 = dp/drho|_e + (p / rho^2) dp/de|_rho
                   = (K1 + 2 K2 mu + 3 K3 mu^2) / rho0 + p Gamma0 rho0 / rho^2   (tension: K2 = K3 = 0).
   The cold stiffness dp/dmu = K1 + 2 K2 mu + 3 K3 mu^2 must stay positive for every mu >= 0, so
   that c^2 > 0 wherever p >= 0: K1 > 0, K3 >= 0, and K2 >= 0 or K2^2 < 3 K1 K3 (the quadratic has
   no root at mu > 0). The JH-2 bulking pressure Delta p (johnson_holmquist, -jh_beta) is added by
   the driver, not here. Gamma0 = 0 (default, as JH-2 itself) gives a purely mechanical p.
   Units: rho kg/m^3, e J/kg, p and K1, K2, K3 Pa, cs m/s; Gamma0 dimensionless. */
#include <sabot/eosimpl.h>

typedef struct {
  PetscReal rho0;       /* reference density, kg/m^3, > 0 */
  PetscReal K1, K2, K3; /* Pa; K1 the bulk modulus at rho0 */
  PetscReal gamma0;     /* Gruneisen parameter, dimensionless, >= 0 */
  PetscBool rho0_set, K1_set;
} SabotEOS_Polynomial;

/* cs is floored at SABOT_POLY_CS_FLOOR * sqrt(K1/rho0) so the time step stays finite in deep tension. */
static const PetscReal SABOT_POLY_CS_FLOOR = 1.0e-3;

static PetscErrorCode SabotEOSSetFromOptions_Polynomial(SabotEOS eos, PetscOptionItems *PetscOptionsObject)
{
  SabotEOS_Polynomial *d   = (SabotEOS_Polynomial *)eos->data;
  const char          *pre = eos->prefix ? eos->prefix : "";
  PetscBool            flg;

  PetscFunctionBegin;
  PetscOptionsHeadBegin(PetscOptionsObject, "Polynomial (JH-2) EOS options");
  PetscCall(PetscOptionsReal("-eos_rho0", "Reference density rho0, mu = rho/rho0 - 1 (kg/m^3, > 0)", "SabotEOSSetFromOptions", d->rho0, &d->rho0, &flg));
  d->rho0_set = (PetscBool)(d->rho0_set || flg);
  PetscCall(PetscOptionsReal("-eos_K1", "Bulk modulus K1, p = K1 mu + K2 mu^2 + K3 mu^3 in compression, K1 mu in tension (Pa, > 0)", "SabotEOSSetFromOptions", d->K1, &d->K1, &flg));
  d->K1_set = (PetscBool)(d->K1_set || flg);
  PetscCall(PetscOptionsReal("-eos_K2", "Second pressure coefficient K2 (Pa; default 0; K2 >= 0 or K2^2 < 3 K1 K3)", "SabotEOSSetFromOptions", d->K2, &d->K2, NULL));
  PetscCall(PetscOptionsReal("-eos_K3", "Third pressure coefficient K3 (Pa, >= 0; default 0)", "SabotEOSSetFromOptions", d->K3, &d->K3, NULL));
  PetscCall(PetscOptionsReal("-eos_gamma0", "Gruneisen parameter Gamma0, adds Gamma0 rho0 e (dimensionless, >= 0; default 0: p independent of e)", "SabotEOSSetFromOptions", d->gamma0, &d->gamma0, NULL));
  PetscOptionsHeadEnd();
  PetscCheck(d->rho0_set, eos->comm, PETSC_ERR_USER_INPUT, "Missing required option -%seos_rho0 (reference density, kg/m^3)", pre);
  PetscCheck(d->K1_set, eos->comm, PETSC_ERR_USER_INPUT, "Missing required option -%seos_K1 (bulk modulus K1, Pa)", pre);
  PetscCheck(d->rho0 > 0.0, eos->comm, PETSC_ERR_USER_INPUT, "-%seos_rho0 (reference density, kg/m^3) must be > 0, got %g", pre, (double)d->rho0);
  PetscCheck(d->K1 > 0.0, eos->comm, PETSC_ERR_USER_INPUT, "-%seos_K1 (bulk modulus K1, Pa) must be > 0, got %g", pre, (double)d->K1);
  PetscCheck(d->K3 >= 0.0, eos->comm, PETSC_ERR_USER_INPUT, "-%seos_K3 must be >= 0, got %g: with K3 < 0 the stiffness dp/dmu = K1 + 2 K2 mu + 3 K3 mu^2 turns negative in compression (imaginary sound speed)", pre, (double)d->K3);
  PetscCheck(d->K2 >= 0.0 || d->K2 * d->K2 < 3.0 * d->K1 * d->K3, eos->comm, PETSC_ERR_USER_INPUT, "-%seos_K2 = %g < 0 needs K2^2 < 3 K1 K3 (-%seos_K1 = %g, -%seos_K3 = %g): else the stiffness dp/dmu = K1 + 2 K2 mu + 3 K3 mu^2 vanishes at some mu > 0 (imaginary sound speed)", pre,
             (double)d->K2, pre, (double)d->K1, pre, (double)d->K3);
  PetscCheck(d->gamma0 >= 0.0, eos->comm, PETSC_ERR_USER_INPUT, "-%seos_gamma0 (Gruneisen parameter) must be >= 0, got %g", pre, (double)d->gamma0);
  eos->rho0 = d->rho0;
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode SabotEOSView_Polynomial(SabotEOS eos, PetscViewer viewer)
{
  SabotEOS_Polynomial *d = (SabotEOS_Polynomial *)eos->data;
  PetscBool            iascii;

  PetscFunctionBegin;
  PetscCall(PetscObjectTypeCompare((PetscObject)viewer, PETSCVIEWERASCII, &iascii));
  if (iascii) {
    PetscCall(PetscViewerASCIIPrintf(viewer, "rho0 = %g kg/m^3\n", (double)d->rho0));
    PetscCall(PetscViewerASCIIPrintf(viewer, "K1 = %g Pa, K2 = %g Pa, K3 = %g Pa\n", (double)d->K1, (double)d->K2, (double)d->K3));
    PetscCall(PetscViewerASCIIPrintf(viewer, "Gamma0 = %g (-)\n", (double)d->gamma0));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode SabotEOSDestroy_Polynomial(SabotEOS eos)
{
  PetscFunctionBegin;
  PetscCall(PetscFree(eos->data));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode SabotEOSEvaluate_Polynomial(SabotEOS eos, PetscInt n, const PetscReal rho[], const PetscReal sie[], PetscReal p[], PetscReal cs[])
{
  const SabotEOS_Polynomial *d       = (const SabotEOS_Polynomial *)eos->data;
  const PetscReal            rho0    = d->rho0, K1 = d->K1, K2 = d->K2, K3 = d->K3;
  const PetscReal            grho0   = d->gamma0 * rho0; /* kg/m^3 */
  const PetscReal            c2floor = SABOT_POLY_CS_FLOOR * SABOT_POLY_CS_FLOOR * K1 / rho0;

  PetscFunctionBegin;
  for (PetscInt i = 0; i < n; ++i) {
    const PetscReal mu = rho[i] / rho0 - 1.0;
    PetscReal       cold, dcold; /* p at e = 0 (Pa) and dp/dmu|_e (Pa) */
    if (mu > 0.0) {
      cold  = mu * (K1 + mu * (K2 + mu * K3));
      dcold = K1 + mu * (2.0 * K2 + 3.0 * K3 * mu);
    } else {
      cold  = K1 * mu;
      dcold = K1;
    }
    p[i] = cold + grho0 * sie[i];
    if (cs) {
      const PetscReal r = rho[i];
      cs[i]             = PetscSqrtReal(PetscMax(dcold / rho0 + p[i] * grho0 / (r * r), c2floor));
    }
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotEOSPolynomialGetK1(SabotEOS eos, PetscReal *K1)
{
  PetscBool match;

  PetscFunctionBegin;
  PetscCall(PetscStrcmp(eos->type_name, SABOTEOSPOLYNOMIAL, &match));
  *K1 = match ? ((SabotEOS_Polynomial *)eos->data)->K1 : 0.0;
  PetscFunctionReturn(PETSC_SUCCESS);
}

PETSC_EXTERN PetscErrorCode SabotEOSCreate_Polynomial(SabotEOS eos)
{
  SabotEOS_Polynomial *d;

  PetscFunctionBegin;
  PetscCall(PetscNew(&d)); /* rho0, K1 required; K2, K3, gamma0 default to 0 */
  eos->data                = d;
  eos->rho0                = 0.0; /* set in SetFromOptions */
  eos->ops->setfromoptions = SabotEOSSetFromOptions_Polynomial;
  eos->ops->view           = SabotEOSView_Polynomial;
  eos->ops->destroy        = SabotEOSDestroy_Polynomial;
  eos->ops->evaluate       = SabotEOSEvaluate_Polynomial;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* SabotStrength object: registry, life cycle and the option helpers shared by the models
   (compare SabotEOS in src/material/eos/eos.cpp and PetscLimiter in src/dm/dt/fv/interface/fv.c). */
#include <sabot/strengthimpl.h>

PetscFunctionList SabotStrengthList              = NULL;
static PetscBool  SabotStrengthRegisterAllCalled = PETSC_FALSE;

PETSC_EXTERN PetscErrorCode SabotStrengthCreate_None(SabotStrength);
PETSC_EXTERN PetscErrorCode SabotStrengthCreate_Elastic(SabotStrength);
PETSC_EXTERN PetscErrorCode SabotStrengthCreate_ElasticPlastic(SabotStrength);
PETSC_EXTERN PetscErrorCode SabotStrengthCreate_PowerLaw(SabotStrength);
PETSC_EXTERN PetscErrorCode SabotStrengthCreate_JohnsonCook(SabotStrength);
PETSC_EXTERN PetscErrorCode SabotStrengthCreate_ZerilliArmstrong(SabotStrength);
PETSC_EXTERN PetscErrorCode SabotStrengthCreate_SteinbergGuinan(SabotStrength);
PETSC_EXTERN PetscErrorCode SabotStrengthCreate_SteinbergLund(SabotStrength);
PETSC_EXTERN PetscErrorCode SabotStrengthCreate_MohrCoulomb(SabotStrength);
PETSC_EXTERN PetscErrorCode SabotStrengthCreate_JohnsonHolmquist(SabotStrength);

PetscErrorCode SabotStrengthRegister(const char name[], PetscErrorCode (*create)(SabotStrength))
{
  PetscFunctionBegin;
  PetscCall(PetscFunctionListAdd(&SabotStrengthList, name, create));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Frees the registry at PetscFinalize (so -malloc_dump stays clean) and allows a later
   PetscInitialize to register again. */
static PetscErrorCode SabotStrengthFinalizePackage(void)
{
  PetscFunctionBegin;
  PetscCall(PetscFunctionListDestroy(&SabotStrengthList));
  SabotStrengthRegisterAllCalled = PETSC_FALSE;
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotStrengthRegisterAll(void)
{
  PetscFunctionBegin;
  if (SabotStrengthRegisterAllCalled) PetscFunctionReturn(PETSC_SUCCESS);
  SabotStrengthRegisterAllCalled = PETSC_TRUE;
  PetscCall(PetscRegisterFinalize(SabotStrengthFinalizePackage));
  PetscCall(SabotStrengthRegister(SABOTSTRENGTHNONE, SabotStrengthCreate_None));
  PetscCall(SabotStrengthRegister(SABOTSTRENGTHELASTIC, SabotStrengthCreate_Elastic));
  PetscCall(SabotStrengthRegister(SABOTSTRENGTHELASTICPLASTIC, SabotStrengthCreate_ElasticPlastic));
  PetscCall(SabotStrengthRegister(SABOTSTRENGTHPOWERLAW, SabotStrengthCreate_PowerLaw));
  PetscCall(SabotStrengthRegister(SABOTSTRENGTHJOHNSONCOOK, SabotStrengthCreate_JohnsonCook));
  PetscCall(SabotStrengthRegister(SABOTSTRENGTHZERILLIARMSTRONG, SabotStrengthCreate_ZerilliArmstrong));
  PetscCall(SabotStrengthRegister(SABOTSTRENGTHSTEINBERGGUINAN, SabotStrengthCreate_SteinbergGuinan));
  PetscCall(SabotStrengthRegister(SABOTSTRENGTHSTEINBERGLUND, SabotStrengthCreate_SteinbergLund));
  PetscCall(SabotStrengthRegister(SABOTSTRENGTHMOHRCOULOMB, SabotStrengthCreate_MohrCoulomb));
  PetscCall(SabotStrengthRegister(SABOTSTRENGTHJOHNSONHOLMQUIST, SabotStrengthCreate_JohnsonHolmquist));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotStrengthCreate(MPI_Comm comm, SabotStrength *s)
{
  PetscFunctionBegin;
  PetscCall(SabotStrengthRegisterAll());
  PetscCall(PetscNew(s));
  (*s)->comm = comm;
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotStrengthSetOptionsPrefix(SabotStrength s, const char prefix[])
{
  PetscFunctionBegin;
  PetscCall(PetscFree(s->prefix));
  PetscCall(PetscStrallocpy(prefix, &s->prefix));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotStrengthSetType(SabotStrength s, const char type[])
{
  PetscErrorCode (*create)(SabotStrength);
  PetscBool match;

  PetscFunctionBegin;
  PetscCall(PetscStrcmp(s->type_name, type, &match));
  if (match) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscFunctionListFind(SabotStrengthList, type, &create));
  if (!create) {
    char list[PETSC_MAX_PATH_LEN];
    PetscCall(SabotFunctionListNames(SabotStrengthList, list, sizeof(list)));
    SETERRQ(s->comm, PETSC_ERR_USER_INPUT, "Unknown strength type '%s' for option -%sstrength_type; registered types: %s", type, s->prefix ? s->prefix : "", list);
  }
  if (s->ops->destroy) PetscCall((*s->ops->destroy)(s));
  PetscCall(PetscMemzero(s->ops, sizeof(struct _SabotStrengthOps)));
  s->data         = NULL;
  s->has_strength = PETSC_TRUE;
  s->uses_G       = PETSC_FALSE;
  s->Tmelt        = 0.0;
  s->beta         = 0.0;
  s->tension_limit = PETSC_FALSE;
  s->T_tension     = 0.0;
  PetscCall(PetscFree(s->type_name));
  PetscCall(PetscStrallocpy(type, &s->type_name));
  PetscCall((*create)(s));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotStrengthGetType(SabotStrength s, const char *type[])
{
  PetscFunctionBegin;
  *type = s->type_name;
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotStrengthSetFromOptions(SabotStrength s)
{
  char      type[256];
  PetscBool flg;
  char      names[1024] = "";

  PetscFunctionBegin;
  PetscCall(SabotFunctionListNames(SabotStrengthList, names, sizeof(names)));
  PetscOptionsBegin(s->comm, s->prefix, "Strength (yield) model", "SabotStrength");
  PetscCall(PetscOptionsString("-strength_type", names, "SabotStrengthSetType", s->type_name ? s->type_name : SABOTSTRENGTHNONE, type, sizeof(type), &flg));
  if (flg) PetscCall(SabotStrengthSetType(s, type));
  else if (!s->type_name) PetscCall(SabotStrengthSetType(s, SABOTSTRENGTHNONE));
  if (s->ops->setfromoptions) PetscCall((*s->ops->setfromoptions)(s, PetscOptionsObject));
  if (s->has_strength) { /* fluids ("none") do not read it, so it is reported unused there */
    PetscBool isel;
    PetscCall(PetscOptionsReal("-kinematic_hardening", "Linear kinematic (Prager) hardening: modulus H of the back stress, d alpha = (2/3) H d eps_p; the yield surface (the model's Y, isotropic) is centred on alpha (Pa, >= 0; 0: off)", "SabotStrengthSetFromOptions", s->Hk, &s->Hk, &flg));
    PetscCheck(s->Hk >= 0, s->comm, PETSC_ERR_USER_INPUT, "-%skinematic_hardening (back-stress modulus H, Pa) must be >= 0, got %g", s->prefix ? s->prefix : "", (double)s->Hk);
    PetscCall(PetscStrcmp(s->type_name, SABOTSTRENGTHELASTIC, &isel));
    PetscCheck(!isel || s->Hk == 0, s->comm, PETSC_ERR_USER_INPUT, "-%skinematic_hardening needs a model that yields: -%sstrength_type elastic never does", s->prefix ? s->prefix : "", s->prefix ? s->prefix : "");
  }
  PetscOptionsEnd();
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotStrengthView(SabotStrength s, PetscViewer viewer)
{
  PetscBool iascii;

  PetscFunctionBegin;
  PetscCall(PetscObjectTypeCompare((PetscObject)viewer, PETSCVIEWERASCII, &iascii));
  if (!iascii) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscViewerASCIIPrintf(viewer, "Strength %s\n", s->type_name ? s->type_name : "(type not set)"));
  PetscCall(PetscViewerASCIIPushTab(viewer));
  if (s->uses_G) PetscCall(PetscViewerASCIIPrintf(viewer, "G = %g Pa (shear modulus)\n", (double)s->G));
  if (s->Hk > 0) PetscCall(PetscViewerASCIIPrintf(viewer, "H = %g Pa (kinematic hardening, Prager)\n", (double)s->Hk));
  if (s->ops->view) PetscCall((*s->ops->view)(s, viewer));
  PetscCall(PetscViewerASCIIPopTab(viewer));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotStrengthDestroy(SabotStrength *s)
{
  PetscFunctionBegin;
  if (!*s) PetscFunctionReturn(PETSC_SUCCESS);
  if ((*s)->ops->destroy) PetscCall((*(*s)->ops->destroy)(*s));
  PetscCall(PetscFree((*s)->prefix));
  PetscCall(PetscFree((*s)->type_name));
  PetscCall(PetscFree(*s));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotStrengthEvaluate(SabotStrength s, PetscInt n, const SabotStrengthState *state, PetscReal Y[], PetscReal G[])
{
  PetscFunctionBegin;
  PetscCheck(s->ops->evaluate, PETSC_COMM_SELF, PETSC_ERR_ORDER, "SabotStrengthEvaluate: no strength type set (call SabotStrengthSetFromOptions or SabotStrengthSetType first)");
  PetscCall((*s->ops->evaluate)(s, n, state, Y, G));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotStrengthUpdateDamage(SabotStrength s, PetscInt n, const SabotStrengthState *state, const PetscReal deqps[], PetscReal damage[])
{
  PetscFunctionBegin;
  if (s->ops->updatedamage) PetscCall((*s->ops->updatedamage)(s, n, state, deqps, damage));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotStrengthGetBulkingFraction(SabotStrength s, PetscReal *beta)
{
  PetscFunctionBegin;
  *beta = s->ops->updatebulking ? s->beta : 0.0;
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotStrengthUpdateBulking(SabotStrength s, PetscInt n, const SabotStrengthState *state, const PetscReal damage_new[], PetscReal K1, const PetscReal mu[], PetscReal dp[])
{
  PetscFunctionBegin;
  if (s->ops->updatebulking && s->beta > 0) PetscCall((*s->ops->updatebulking)(s, n, state, damage_new, K1, mu, dp));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotStrengthGetTensionLimit(SabotStrength s, PetscBool *has, PetscReal *T)
{
  PetscFunctionBegin;
  *has = s->tension_limit;
  *T   = s->tension_limit ? s->T_tension : 0.0;
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotStrengthHasStrength(SabotStrength s, PetscBool *has)
{
  PetscFunctionBegin;
  *has = s->type_name ? s->has_strength : PETSC_FALSE;
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotStrengthGetKinematicHardening(SabotStrength s, PetscReal *H)
{
  PetscFunctionBegin;
  *H = s->has_strength ? s->Hk : 0.0;
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotStrengthGetMeltTemperature(SabotStrength s, PetscReal *Tmelt)
{
  PetscFunctionBegin;
  *Tmelt = s->Tmelt;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* ---- helpers for the model files ---- */

PetscErrorCode SabotStrengthOptionsShearModulus(SabotStrength s, PetscOptionItems *PetscOptionsObject)
{
  PetscBool flg;

  PetscFunctionBegin;
  PetscCall(PetscOptionsReal("-shear_modulus", "Shear modulus G (Pa, > 0)", "SabotStrengthSetFromOptions", s->G, &s->G, &flg));
  s->G_set = (PetscBool)(s->G_set || flg);
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotStrengthCheckShearModulus(SabotStrength s)
{
  const char *pre = s->prefix ? s->prefix : "";

  PetscFunctionBegin;
  PetscCall(SabotStrengthCheckRequired(s, s->G_set, "shear_modulus", "shear modulus G, Pa, > 0"));
  PetscCheck(s->G > 0.0, s->comm, PETSC_ERR_USER_INPUT, "-%sshear_modulus (shear modulus G, Pa) must be > 0, got %g", pre, (double)s->G);
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotStrengthCheckRequired(SabotStrength s, PetscBool set, const char name[], const char what[])
{
  const char *pre = s->prefix ? s->prefix : "";

  PetscFunctionBegin;
  PetscCheck(set, s->comm, PETSC_ERR_USER_INPUT, "Missing required option -%s%s (%s) for -%sstrength_type %s", pre, name, what, pre, s->type_name);
  PetscFunctionReturn(PETSC_SUCCESS);
}

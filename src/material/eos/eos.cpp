/* SabotEOS object: registry and life cycle (compare PetscLimiter in src/dm/dt/fv/interface/fv.c). */
#include <sabot/eosimpl.h>

PetscFunctionList SabotEOSList              = NULL;
static PetscBool  SabotEOSRegisterAllCalled = PETSC_FALSE;

PETSC_EXTERN PetscErrorCode SabotEOSCreate_IdealGas(SabotEOS);
PETSC_EXTERN PetscErrorCode SabotEOSCreate_StiffenedGas(SabotEOS);
PETSC_EXTERN PetscErrorCode SabotEOSCreate_MieGruneisen(SabotEOS);
PETSC_EXTERN PetscErrorCode SabotEOSCreate_LinearElastic(SabotEOS);
PETSC_EXTERN PetscErrorCode SabotEOSCreate_Polynomial(SabotEOS);

PetscErrorCode SabotEOSRegister(const char name[], PetscErrorCode (*create)(SabotEOS))
{
  PetscFunctionBegin;
  PetscCall(PetscFunctionListAdd(&SabotEOSList, name, create));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotEOSRegisterAll(void)
{
  PetscFunctionBegin;
  if (SabotEOSRegisterAllCalled) PetscFunctionReturn(PETSC_SUCCESS);
  SabotEOSRegisterAllCalled = PETSC_TRUE;
  PetscCall(SabotEOSRegister(SABOTEOSIDEALGAS, SabotEOSCreate_IdealGas));
  PetscCall(SabotEOSRegister(SABOTEOSSTIFFENEDGAS, SabotEOSCreate_StiffenedGas));
  PetscCall(SabotEOSRegister(SABOTEOSMIEGRUNEISEN, SabotEOSCreate_MieGruneisen));
  PetscCall(SabotEOSRegister(SABOTEOSLINEARELASTIC, SabotEOSCreate_LinearElastic));
  PetscCall(SabotEOSRegister(SABOTEOSPOLYNOMIAL, SabotEOSCreate_Polynomial));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotEOSCreate(MPI_Comm comm, SabotEOS *eos)
{
  PetscFunctionBegin;
  PetscCall(SabotEOSRegisterAll());
  PetscCall(PetscNew(eos));
  (*eos)->comm = comm;
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotEOSSetOptionsPrefix(SabotEOS eos, const char prefix[])
{
  PetscFunctionBegin;
  PetscCall(PetscFree(eos->prefix));
  PetscCall(PetscStrallocpy(prefix, &eos->prefix));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotEOSSetType(SabotEOS eos, const char type[])
{
  PetscErrorCode (*create)(SabotEOS);
  PetscBool match;

  PetscFunctionBegin;
  PetscCall(PetscStrcmp(eos->type_name, type, &match));
  if (match) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscFunctionListFind(SabotEOSList, type, &create));
  if (!create) {
    char list[PETSC_MAX_PATH_LEN];
    PetscCall(SabotFunctionListNames(SabotEOSList, list, sizeof(list)));
    SETERRQ(eos->comm, PETSC_ERR_USER_INPUT, "Unknown EOS type '%s' for option -%seos_type; registered types: %s", type, eos->prefix ? eos->prefix : "", list);
  }
  if (eos->ops->destroy) PetscCall((*eos->ops->destroy)(eos));
  PetscCall(PetscMemzero(eos->ops, sizeof(struct _SabotEOSOps)));
  eos->data = NULL;
  eos->rho0 = 0;
  PetscCall(PetscFree(eos->type_name));
  PetscCall(PetscStrallocpy(type, &eos->type_name));
  PetscCall((*create)(eos));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotEOSGetType(SabotEOS eos, const char *type[])
{
  PetscFunctionBegin;
  *type = eos->type_name;
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotEOSSetFromOptions(SabotEOS eos)
{
  char      type[256];
  PetscBool flg;
  char      names[1024] = "";

  PetscFunctionBegin;
  PetscCall(SabotFunctionListNames(SabotEOSList, names, sizeof(names)));
  PetscOptionsBegin(eos->comm, eos->prefix, "Equation of state", "SabotEOS");
  PetscCall(PetscOptionsString("-eos_type", "Equation of state model", "SabotEOSSetType", eos->type_name ? eos->type_name : "", type, sizeof(type), &flg));
  PetscCheck(flg || eos->type_name, eos->comm, PETSC_ERR_USER_INPUT, "Missing required option -%seos_type (one of: %s)", eos->prefix ? eos->prefix : "", names);
  if (flg) PetscCall(SabotEOSSetType(eos, type));
  if (eos->ops->setfromoptions) PetscCall((*eos->ops->setfromoptions)(eos, PetscOptionsObject));
  PetscOptionsEnd();
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotEOSView(SabotEOS eos, PetscViewer viewer)
{
  PetscFunctionBegin;
  PetscCall(PetscViewerASCIIPrintf(viewer, "EOS %s\n", eos->type_name));
  PetscCall(PetscViewerASCIIPushTab(viewer));
  if (eos->ops->view) PetscCall((*eos->ops->view)(eos, viewer));
  PetscCall(PetscViewerASCIIPopTab(viewer));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotEOSDestroy(SabotEOS *eos)
{
  PetscFunctionBegin;
  if (!*eos) PetscFunctionReturn(PETSC_SUCCESS);
  if ((*eos)->ops->destroy) PetscCall((*(*eos)->ops->destroy)(*eos));
  PetscCall(PetscFree((*eos)->prefix));
  PetscCall(PetscFree((*eos)->type_name));
  PetscCall(PetscFree(*eos));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotEOSEvaluate(SabotEOS eos, PetscInt n, const PetscReal rho[], const PetscReal sie[], PetscReal p[], PetscReal cs[])
{
  PetscFunctionBegin;
  PetscCall((*eos->ops->evaluate)(eos, n, rho, sie, p, cs));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotEOSGetReferenceDensity(SabotEOS eos, PetscReal *rho0)
{
  PetscFunctionBegin;
  *rho0 = eos->rho0;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* All our models are linear in e at fixed rho (p = f(rho) + g(rho) e), so two evaluations
   invert them exactly. A model that is not would need a Newton loop here. */
PetscErrorCode SabotEOSSolveEnergy(SabotEOS eos, PetscReal rho, PetscReal p, PetscReal *sie)
{
  PetscReal r[2] = {rho, rho}, e[2] = {0.0, 1.0e6}, pp[2];

  PetscFunctionBegin;
  PetscCall(SabotEOSEvaluate(eos, 2, r, e, pp, NULL));
  PetscCheck(pp[1] != pp[0], eos->comm, PETSC_ERR_USER_INPUT, "EOS %s (-%seos_type) gives a pressure independent of the internal energy: give a specific internal energy (sie) instead of a pressure", eos->type_name, eos->prefix ? eos->prefix : "");
  *sie = e[0] + (p - pp[0]) * (e[1] - e[0]) / (pp[1] - pp[0]);
  PetscFunctionReturn(PETSC_SUCCESS);
}

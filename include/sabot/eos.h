/* Equations of state: p(rho, e) and the sound speed, batched over n cells.
   Modelled on PetscLimiter: a registry of named types, Create/SetType/SetFromOptions/View/Destroy.
   Units: rho kg/m^3, sie J/kg, p Pa, cs m/s. */
#pragma once
#include <sabot/sys.h>
#include <petscviewer.h>

typedef struct _p_SabotEOS *SabotEOS;

#define SABOTEOSIDEALGAS     "ideal_gas"
#define SABOTEOSSTIFFENEDGAS "stiffened_gas"
#define SABOTEOSMIEGRUNEISEN "mie_gruneisen"
#define SABOTEOSLINEARELASTIC "linear_elastic"
#define SABOTEOSPOLYNOMIAL   "polynomial"     /* JH-2: K1 mu + K2 mu^2 + K3 mu^3 (+ Gamma0 rho0 e) */

PETSC_EXTERN PetscFunctionList SabotEOSList;
PETSC_EXTERN PetscErrorCode SabotEOSRegister(const char[], PetscErrorCode (*)(SabotEOS));
PETSC_EXTERN PetscErrorCode SabotEOSRegisterAll(void);

PETSC_EXTERN PetscErrorCode SabotEOSCreate(MPI_Comm, SabotEOS *);
PETSC_EXTERN PetscErrorCode SabotEOSSetOptionsPrefix(SabotEOS, const char[]);
PETSC_EXTERN PetscErrorCode SabotEOSSetType(SabotEOS, const char[]);
PETSC_EXTERN PetscErrorCode SabotEOSGetType(SabotEOS, const char *[]);
PETSC_EXTERN PetscErrorCode SabotEOSSetFromOptions(SabotEOS);
PETSC_EXTERN PetscErrorCode SabotEOSView(SabotEOS, PetscViewer);
PETSC_EXTERN PetscErrorCode SabotEOSDestroy(SabotEOS *);

/* p[i] = p(rho[i], sie[i]); cs[i] = sqrt(dp/drho at constant entropy), floored at a small
   positive value; cs may be NULL. No allocation, no MPI: safe inside kernels. */
PETSC_EXTERN PetscErrorCode SabotEOSEvaluate(SabotEOS, PetscInt n, const PetscReal rho[], const PetscReal sie[], PetscReal p[], PetscReal cs[]);
/* Reference (ambient) density rho0 of the model, kg/m^3; 0 when the model has none (gases). */
PETSC_EXTERN PetscErrorCode SabotEOSGetReferenceDensity(SabotEOS, PetscReal *);
/* Specific internal energy that gives pressure p at density rho (inverts p(rho, e)).
   Errors (PETSC_ERR_USER_INPUT) when p does not depend on e for this model. */
PETSC_EXTERN PetscErrorCode SabotEOSSolveEnergy(SabotEOS, PetscReal rho, PetscReal p, PetscReal *sie);
/* K1 (Pa) of a polynomial EOS, the stiffness the JH-2 bulking pressure uses; 0 for any other type. */
PETSC_EXTERN PetscErrorCode SabotEOSPolynomialGetK1(SabotEOS, PetscReal *);

/* Strength (yield) models: flow stress Y and shear modulus G, batched over n cells, for the J2
   radial return at cell centres (seed section 2.1). Modelled on SabotEOS / PetscLimiter.
   Units: Pa, K, 1/s; eqps is the equivalent plastic strain (dimensionless). */
#pragma once
#include <sabot/sys.h>
#include <petscviewer.h>

typedef struct _p_SabotStrength *SabotStrength;

#define SABOTSTRENGTHNONE             "none"              /* fluid: G = 0, Y = 0 */
#define SABOTSTRENGTHELASTIC          "elastic"           /* G, no yield */
#define SABOTSTRENGTHELASTICPLASTIC   "elastic_plastic"   /* constant Y */
#define SABOTSTRENGTHPOWERLAW         "power_law"         /* Y = A (1 + B eps)^n (seed EQ 2) */
#define SABOTSTRENGTHJOHNSONCOOK      "johnson_cook"
#define SABOTSTRENGTHZERILLIARMSTRONG "zerilli_armstrong" /* bcc and fcc forms */
#define SABOTSTRENGTHSTEINBERGGUINAN  "steinberg_guinan"
#define SABOTSTRENGTHSTEINBERGLUND    "steinberg_lund"
#define SABOTSTRENGTHMOHRCOULOMB      "mohr_coulomb"
#define SABOTSTRENGTHJOHNSONHOLMQUIST "johnson_holmquist" /* JH-2 ceramic, with damage */

/* The state a model may read, per cell (arrays of n; any the model does not need may be NULL). */
typedef struct {
  const PetscReal *rho;    /* density, kg/m^3 */
  const PetscReal *eqps;   /* equivalent plastic strain */
  const PetscReal *rate;   /* equivalent plastic strain rate (or total equivalent strain rate), 1/s */
  const PetscReal *T;      /* temperature, K */
  const PetscReal *p;      /* pressure, Pa (compression positive) */
  const PetscReal *damage; /* scalar damage in [0, 1] */
} SabotStrengthState;

PETSC_EXTERN PetscFunctionList SabotStrengthList;
PETSC_EXTERN PetscErrorCode SabotStrengthRegister(const char[], PetscErrorCode (*)(SabotStrength));
PETSC_EXTERN PetscErrorCode SabotStrengthRegisterAll(void);
PETSC_EXTERN PetscErrorCode SabotStrengthCreate(MPI_Comm, SabotStrength *);
PETSC_EXTERN PetscErrorCode SabotStrengthSetOptionsPrefix(SabotStrength, const char[]);
PETSC_EXTERN PetscErrorCode SabotStrengthSetType(SabotStrength, const char[]);
PETSC_EXTERN PetscErrorCode SabotStrengthGetType(SabotStrength, const char *[]);
PETSC_EXTERN PetscErrorCode SabotStrengthSetFromOptions(SabotStrength); /* -strength_type, default none */
PETSC_EXTERN PetscErrorCode SabotStrengthView(SabotStrength, PetscViewer);
PETSC_EXTERN PetscErrorCode SabotStrengthDestroy(SabotStrength *);
/* Y[i] (Pa; PETSC_MAX_REAL for elastic) and G[i] (Pa) for n cells. No allocation, no MPI. */
PETSC_EXTERN PetscErrorCode SabotStrengthEvaluate(SabotStrength, PetscInt n, const SabotStrengthState *, PetscReal Y[], PetscReal G[]);
/* Models with their own damage (johnson_holmquist) advance it from the plastic strain increment;
   a no-op for the others. */
PETSC_EXTERN PetscErrorCode SabotStrengthUpdateDamage(SabotStrength, PetscInt n, const SabotStrengthState *, const PetscReal deqps[], PetscReal damage[]);
/* JH-2 bulking (Johnson & Holmquist 1994, AIP Conf. Proc. 309, 981): the share beta
   (-<prefix>jh_beta, in [0, 1]; SabotStrengthGetBulkingFraction gives 0 for every other model) of
   the elastic energy U = Y^2/(6 G) that a damage step releases becomes a pressure increment dp:
     dU = U(Y at state->damage) - U(Y at damage_new), Y the model's strength at the cell's state,
     dp <- -K1 mu + sqrt((K1 mu + dp)^2 + 2 beta K1 dU)    where dU > 0 (else dp is kept),
   i.e. (K1 mu + dp)^2 / (2 K1), the energy of the linear pressure, rises by beta dU; dp never
   falls. K1 (Pa) is the polynomial EOS's, mu[i] = rho/rho0 - 1, dp[i] in/out (Pa). A no-op for
   models without bulking or with beta = 0. No allocation, no MPI. */
PETSC_EXTERN PetscErrorCode SabotStrengthGetBulkingFraction(SabotStrength, PetscReal *);
PETSC_EXTERN PetscErrorCode SabotStrengthUpdateBulking(SabotStrength, PetscInt n, const SabotStrengthState *, const PetscReal damage_new[], PetscReal K1, const PetscReal mu[], PetscReal dp[]);
/* JH-2 tensile pressure limit (Johnson & Holmquist 1994): the material's hydrostatic pressure may
   not fall below -T (1 - D), D its damage (intact: -T; fully damaged: no tension). has =
   PETSC_TRUE and T (Pa, -<prefix>jh_T) for johnson_holmquist unless -<prefix>jh_tension_limit 0;
   PETSC_FALSE and T = 0 for every other model. The driver applies it to the material's pressure
   (SabotEvaluateEOS). */
PETSC_EXTERN PetscErrorCode SabotStrengthGetTensionLimit(SabotStrength, PetscBool *has, PetscReal *T);
PETSC_EXTERN PetscErrorCode SabotStrengthHasStrength(SabotStrength, PetscBool *);
/* Linear kinematic hardening modulus H (Pa; 0: none), -<prefix>kinematic_hardening: the back
   stress alpha moves with the plastic strain, d alpha = (2/3) H dep, and the yield surface of the
   model's Y is centred on it (SabotRadialReturnKinematic). */
PETSC_EXTERN PetscErrorCode SabotStrengthGetKinematicHardening(SabotStrength, PetscReal *);
/* Melt temperature (K) the model uses, or 0 when it has none; for the input checks. */
PETSC_EXTERN PetscErrorCode SabotStrengthGetMeltTemperature(SabotStrength, PetscReal *);

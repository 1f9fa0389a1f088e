/* Implementation side of SabotStrength: what a model file fills in (compare eosimpl.h). */
#pragma once
#include <sabot/strength.h>

struct _SabotStrengthOps {
  PetscErrorCode (*setfromoptions)(SabotStrength, PetscOptionItems *);
  PetscErrorCode (*view)(SabotStrength, PetscViewer);
  PetscErrorCode (*destroy)(SabotStrength);
  /* Batched kernel: see SabotStrengthEvaluate. */
  PetscErrorCode (*evaluate)(SabotStrength, PetscInt, const SabotStrengthState *, PetscReal[], PetscReal[]);
  /* Optional (NULL: no damage of its own): see SabotStrengthUpdateDamage. */
  PetscErrorCode (*updatedamage)(SabotStrength, PetscInt, const SabotStrengthState *, const PetscReal[], PetscReal[]);
  /* Optional (NULL: no bulking): see SabotStrengthUpdateBulking. */
  PetscErrorCode (*updatebulking)(SabotStrength, PetscInt, const SabotStrengthState *, const PetscReal[], PetscReal, const PetscReal[], PetscReal[]);
};

struct _p_SabotStrength {
  MPI_Comm                 comm;
  char                    *prefix;    /* options prefix, e.g. "cu_" */
  char                    *type_name;
  struct _SabotStrengthOps ops[1];
  PetscBool                has_strength; /* PETSC_FALSE only for "none" */
  PetscReal                Tmelt;        /* melt temperature the model uses, K (0 if none) */
  PetscReal                beta;         /* JH-2 bulking fraction the model uses (0 if none) */
  PetscBool                tension_limit; /* JH-2 floor on the pressure p >= -T (1 - D) (PETSC_FALSE if none) */
  PetscReal                T_tension;     /* its T, Pa */
  /* The common constant shear modulus -shear_modulus (Pa), read by the models that set uses_G.
     Kept across SetType/SetFromOptions calls: it is a property of the material. */
  PetscBool                uses_G;
  PetscReal                G;
  PetscBool                G_set;
  /* -kinematic_hardening (Pa): modulus H of a linear (Prager) back stress, 0 = off; any yielding
     model. Kept across SetType like G. */
  PetscReal                Hk;
  void                    *data;        /* the model's parameters */
};

/* Shared option helpers for the model files (src/material/strength/strength.cpp). */
/* Reads -shear_modulus into s->G (call between PetscOptionsHeadBegin/End). */
PETSC_INTERN PetscErrorCode SabotStrengthOptionsShearModulus(SabotStrength, PetscOptionItems *);
/* After the options are read: -shear_modulus present and > 0. */
PETSC_INTERN PetscErrorCode SabotStrengthCheckShearModulus(SabotStrength);
/* PETSC_ERR_USER_INPUT "Missing required option -<prefix><name> (<what>) for -<prefix>strength_type <type>"
   unless set. */
PETSC_INTERN PetscErrorCode SabotStrengthCheckRequired(SabotStrength, PetscBool set, const char name[], const char what[]);

/* Inside an evaluate kernel, before the loop: the state array the model reads must be given. */
#define SabotStrengthCheckState(s, n, st, field) \
  PetscCheck((n) <= 0 || ((st) && (st)->field), PETSC_COMM_SELF, PETSC_ERR_ARG_NULL, "Strength model %s needs SabotStrengthState." #field " (got NULL)", (s)->type_name)

/* The Steinberg-Guinan shear modulus and melt curve, shared by steinberg_guinan.cpp and
   steinberg_lund.cpp (Steinberg, Cochran & Guinan, J. Appl. Phys. 51 (1980) 1498):
     G/G0 = 1 + A p eta^(-1/3) - B (T - 300),                  clipped at 0 (deep tension / hot)
     Tm   = Tm0 exp(2 a (1 - 1/eta)) eta^(2 (gamma0 - a - 1/3)), eta = rho/rho0
   A in 1/Pa, B in 1/K, p in Pa, T and Tm0 in K; a and gamma0 dimensionless. */
static inline PetscReal SabotStrengthSGShearRatio(PetscReal A, PetscReal B, PetscReal p, PetscReal eta, PetscReal T)
{
  return PetscMax(1.0 + A * p / PetscCbrtReal(eta) - B * (T - 300.0), 0.0);
}

static inline PetscReal SabotStrengthSGMelt(PetscReal Tm0, PetscReal a, PetscReal gamma0, PetscReal eta)
{
  return Tm0 * PetscExpReal(2.0 * a * (1.0 - 1.0 / eta)) * PetscPowReal(eta, 2.0 * (gamma0 - a - 1.0 / 3.0));
}

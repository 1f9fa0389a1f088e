/* Unit tests of the SabotEOS models: exact values, the Hugoniot, sound speed against a finite
   difference along an isentrope, energy inversion and option errors. SI units throughout. */
#include "petsc_test.h"
#include <sabot/eos.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>


namespace
{
/* Create a SabotEOS from options under prefix (see petsc_test.h). */
PetscErrorCode CreateFromOptions(const std::string &prefix, const Options &opts, SabotEOS *eos)
{
  return CreateFromOptionsWith(prefix, opts, eos, SabotEOSCreate, SabotEOSSetOptionsPrefix, SabotEOSSetFromOptions);
}

PetscReal RelErr(PetscReal a, PetscReal b)
{
  return std::fabs(a - b) / std::fmax(std::fabs(b), 1e-300);
}

/* Copper, Steinberg UCRL-MA-106439 table. */
const Options kCopper = {
  {"eos_type",   "mie_gruneisen"},
  {"eos_rho0",   "8930"         },
  {"eos_c0",     "3940"         },
  {"eos_s",      "1.489"        },
  {"eos_gamma0", "2.02"         },
};

/* p and cs at one state. */
void Eval(SabotEOS eos, PetscReal rho, PetscReal e, PetscReal *p, PetscReal *cs)
{
  EXPECT_PETSC_OK(SabotEOSEvaluate(eos, 1, &rho, &e, p, cs));
}

/* dp/drho along an isentrope by a centred difference: the isentrope de = -p dv = p drho / rho^2
   is stepped to first order from (rho, e); its h^2 error is common to both sides and cancels,
   so the difference is second-order accurate. Compared with cs^2 to 1e-5 relative. */
void CheckSoundSpeedFD(SabotEOS eos, PetscReal rho, PetscReal e)
{
  PetscReal p, cs, pp, pm, dummy;
  Eval(eos, rho, e, &p, &cs);
  const PetscReal h  = 1e-4 * rho;
  const PetscReal de = p / (rho * rho) * h;
  Eval(eos, rho + h, e + de, &pp, &dummy);
  Eval(eos, rho - h, e - de, &pm, &dummy);
  const PetscReal c2fd = (pp - pm) / (2 * h);
  EXPECT_GT(c2fd, 0.0) << "state rho=" << rho << " e=" << e;
  EXPECT_LT(RelErr(cs * cs, c2fd), 1e-5) << "state rho=" << rho << " e=" << e << " cs^2=" << cs * cs << " FD=" << c2fd;
}

/* SabotEOSSolveEnergy must return the e that gives p at rho. */
void CheckSolveEnergy(SabotEOS eos, PetscReal rho, PetscReal e)
{
  PetscReal p, e2, p2;
  Eval(eos, rho, e, &p, NULL);
  EXPECT_PETSC_OK(SabotEOSSolveEnergy(eos, rho, p, &e2));
  Eval(eos, rho, e2, &p2, NULL);
  EXPECT_LT(std::fabs(e2 - e), 1e-8 * std::fmax(std::fabs(e), 1.0)) << "rho=" << rho << " e=" << e;
  EXPECT_LT(std::fabs(p2 - p), 1e-8 * std::fmax(std::fabs(p), 1.0));
}

std::string ViewToString(SabotEOS eos) { return ViewToStringWith(eos, SabotEOSView, "eos"); }
} // namespace

TEST(IdealGas, PressureAndSoundSpeedExact)
{
  SabotEOS eos;
  EXPECT_PETSC_OK(CreateFromOptions("ig1_", {{"eos_type", "ideal_gas"}, {"eos_gamma", "1.4"}}, &eos));
  const PetscReal rho[3] = {1.2, 0.5, 10.0}, e[3] = {2.5e5, 1.0e6, 3.0e4};
  PetscReal       p[3], cs[3];
  EXPECT_PETSC_OK(SabotEOSEvaluate(eos, 3, rho, e, p, cs));
  for (int i = 0; i < 3; ++i) {
    const PetscReal pex = 0.4 * rho[i] * e[i];
    EXPECT_LT(RelErr(p[i], pex), 1e-14);
    EXPECT_LT(RelErr(cs[i], std::sqrt(1.4 * pex / rho[i])), 1e-14);
  }
  /* cs is optional */
  EXPECT_PETSC_OK(SabotEOSEvaluate(eos, 3, rho, e, p, NULL));
  EXPECT_LT(RelErr(p[0], 0.4 * 1.2 * 2.5e5), 1e-14);
  PetscReal rho0;
  EXPECT_PETSC_OK(SabotEOSGetReferenceDensity(eos, &rho0));
  EXPECT_EQ(rho0, 0.0);
  EXPECT_NE(ViewToString(eos).find("gamma = 1.4"), std::string::npos);
  EXPECT_PETSC_OK(SabotEOSDestroy(&eos));
}

TEST(IdealGas, DefaultGammaAndBadGamma)
{
  SabotEOS eos;
  EXPECT_PETSC_OK(CreateFromOptions("ig2_", {{"eos_type", "ideal_gas"}}, &eos));
  PetscReal rho = 2.0, e = 1.0e5, p;
  Eval(eos, rho, e, &p, NULL);
  EXPECT_LT(RelErr(p, 0.4 * rho * e), 1e-14);
  EXPECT_PETSC_OK(SabotEOSDestroy(&eos));

  EXPECT_EQ(CreateFromOptions("ig3_", {{"eos_type", "ideal_gas"}, {"eos_gamma", "0.9"}}, &eos), PETSC_ERR_USER_INPUT);
  EXPECT_NE(g_error_message.find("-ig3_eos_gamma"), std::string::npos) << g_error_message;
  EXPECT_PETSC_OK(SabotEOSDestroy(&eos));
}

TEST(StiffenedGas, PressureAndSoundSpeedExact)
{
  SabotEOS eos;
  EXPECT_PETSC_OK(CreateFromOptions("sg1_", {{"eos_type", "stiffened_gas"}, {"eos_gamma", "4.4"}, {"eos_p_inf", "6e8"}}, &eos));
  const PetscReal g = 4.4, pinf = 6e8;
  /* water at ~1 atm: e such that p = 1e5 Pa at rho = 1000 */
  const PetscReal rho = 1000.0, e = (1e5 + g * pinf) / ((g - 1) * rho);
  PetscReal       p, cs;
  Eval(eos, rho, e, &p, &cs);
  EXPECT_LT(RelErr(p, 1e5), 1e-8);
  EXPECT_LT(RelErr(cs, std::sqrt(g * (1e5 + pinf) / rho)), 1e-12); /* ~1625 m/s */
  EXPECT_NEAR(cs, 1624.9, 1.0);
  const std::string v = ViewToString(eos);
  EXPECT_NE(v.find("p_inf = 6e+08 Pa"), std::string::npos) << v;
  EXPECT_PETSC_OK(SabotEOSDestroy(&eos));
}

TEST(StiffenedGas, RequiredAndRangeChecks)
{
  SabotEOS eos;
  EXPECT_EQ(CreateFromOptions("sg2_", {{"eos_type", "stiffened_gas"}, {"eos_gamma", "4.4"}}, &eos), PETSC_ERR_USER_INPUT);
  EXPECT_NE(g_error_message.find("Missing required option -sg2_eos_p_inf"), std::string::npos) << g_error_message;
  EXPECT_PETSC_OK(SabotEOSDestroy(&eos));
  EXPECT_EQ(CreateFromOptions("sg3_", {{"eos_type", "stiffened_gas"}, {"eos_gamma", "4.4"}, {"eos_p_inf", "-1"}}, &eos), PETSC_ERR_USER_INPUT);
  EXPECT_NE(g_error_message.find("-sg3_eos_p_inf"), std::string::npos) << g_error_message;
  EXPECT_PETSC_OK(SabotEOSDestroy(&eos));
}

TEST(MieGruneisen, CopperOnHugoniot)
{
  SabotEOS eos;
  EXPECT_PETSC_OK(CreateFromOptions("cu1_", kCopper, &eos));
  const PetscReal rho0 = 8930, c0 = 3940, s = 1.489;
  PetscReal       r0;
  EXPECT_PETSC_OK(SabotEOSGetReferenceDensity(eos, &r0));
  EXPECT_EQ(r0, rho0);
  for (PetscReal up : {100.0, 500.0, 1500.0}) {
    const PetscReal Us = c0 + s * up, rho = rho0 * Us / (Us - up), e = 0.5 * up * up;
    PetscReal       p, cs;
    Eval(eos, rho, e, &p, &cs);
    EXPECT_LT(RelErr(p, rho0 * Us * up), 1e-10) << "up=" << up << " p=" << p;
    EXPECT_GT(cs, c0);
  }
  /* reference state: p = 0, cs = c0 sqrt(1 + 0) */
  PetscReal p, cs;
  Eval(eos, rho0, 0.0, &p, &cs);
  EXPECT_EQ(p, 0.0);
  EXPECT_LT(RelErr(cs, c0), 1e-14);
  const std::string v = ViewToString(eos);
  EXPECT_NE(v.find("c0 = 3940"), std::string::npos) << v;
  EXPECT_PETSC_OK(SabotEOSDestroy(&eos));
}

TEST(MieGruneisen, TensionBranchAndFloor)
{
  SabotEOS eos;
  EXPECT_PETSC_OK(CreateFromOptions("cu2_", kCopper, &eos));
  const PetscReal rho0 = 8930, c0 = 3940, g0 = 2.02;
  const PetscReal rho = 0.97 * rho0, e = 1e4;
  PetscReal       p, cs;
  Eval(eos, rho, e, &p, &cs);
  EXPECT_LT(RelErr(p, rho0 * c0 * c0 * (-0.03) + g0 * rho0 * e), 1e-12);
  /* deep tension with e = 0: c^2 = c0^2 (1 + Gamma0 rho0^2 mu / rho^2) < 0 -> floored at 1e-3 c0 */
  Eval(eos, 0.2 * rho0, 0.0, &p, &cs);
  EXPECT_LT(RelErr(cs, 1e-3 * c0), 1e-12);
  EXPECT_PETSC_OK(SabotEOSDestroy(&eos));
}

TEST(MieGruneisen, CompressionCapIsFiniteAndMonotone)
{
  SabotEOS eos;
  EXPECT_PETSC_OK(CreateFromOptions("cu3_", kCopper, &eos));
  const PetscReal rho0 = 8930, s = 1.489, mu_lim = 1 / (s - 1);
  PetscReal       pprev = -1, p, cs;
  for (PetscReal f : {0.5, 0.85, 0.9, 0.95, 1.0, 1.2, 2.0}) {
    Eval(eos, rho0 * (1 + f * mu_lim), 0.0, &p, &cs);
    EXPECT_TRUE(std::isfinite(p) && std::isfinite(cs)) << f;
    EXPECT_GT(p, pprev) << f;
    pprev = p;
  }
  EXPECT_PETSC_OK(SabotEOSDestroy(&eos));
}

TEST(MieGruneisen, OptionErrors)
{
  SabotEOS eos;
  Options  bad = kCopper;
  bad[2]       = {"eos_c0", "-5"};
  EXPECT_EQ(CreateFromOptions("cu4_", bad, &eos), PETSC_ERR_USER_INPUT);
  EXPECT_NE(g_error_message.find("-cu4_eos_c0 (bulk sound speed, m/s) must be > 0, got -5"), std::string::npos) << g_error_message;
  EXPECT_PETSC_OK(SabotEOSDestroy(&eos));

  Options missing(kCopper.begin() + 2, kCopper.end()); /* no type, no rho0 */
  missing.push_back({"eos_type", "mie_gruneisen"});
  EXPECT_EQ(CreateFromOptions("cu5_", missing, &eos), PETSC_ERR_USER_INPUT);
  EXPECT_NE(g_error_message.find("Missing required option -cu5_eos_rho0 (reference density, kg/m^3)"), std::string::npos) << g_error_message;
  EXPECT_PETSC_OK(SabotEOSDestroy(&eos));

  bad    = kCopper;
  bad[3] = {"eos_s", "-0.1"};
  EXPECT_EQ(CreateFromOptions("cu6_", bad, &eos), PETSC_ERR_USER_INPUT);
  EXPECT_NE(g_error_message.find("-cu6_eos_s"), std::string::npos) << g_error_message;
  EXPECT_PETSC_OK(SabotEOSDestroy(&eos));
}

TEST(MieGruneisen, SetFromOptionsTwiceKeepsRequiredValues)
{
  SabotEOS eos;
  EXPECT_PETSC_OK(CreateFromOptions("cu7_", kCopper, &eos)); /* options are cleared afterwards */
  EXPECT_PETSC_OK(SabotEOSSetFromOptions(eos));
  PetscReal r0;
  EXPECT_PETSC_OK(SabotEOSGetReferenceDensity(eos, &r0));
  EXPECT_EQ(r0, 8930.0);
  EXPECT_PETSC_OK(SabotEOSDestroy(&eos));
}

TEST(LinearElastic, PressureSoundSpeedAndChecks)
{
  SabotEOS eos;
  EXPECT_PETSC_OK(CreateFromOptions("al1_", {{"eos_type", "linear_elastic"}, {"eos_rho0", "2700"}, {"eos_bulk_modulus", "7.6e10"}}, &eos));
  PetscReal p, cs, r0, e;
  Eval(eos, 2727.0, 5e4, &p, &cs); /* gamma0 = 0: p independent of e */
  EXPECT_LT(RelErr(p, 7.6e10 * 0.01), 1e-12);
  EXPECT_LT(RelErr(cs, std::sqrt(7.6e10 / 2700)), 1e-14);
  EXPECT_PETSC_OK(SabotEOSGetReferenceDensity(eos, &r0));
  EXPECT_EQ(r0, 2700.0);
  /* p independent of e: SolveEnergy must refuse */
  EXPECT_EQ(Quietly([&] { return SabotEOSSolveEnergy(eos, 2727.0, 1e8, &e); }), PETSC_ERR_USER_INPUT);
  EXPECT_NE(g_error_message.find("independent of the internal energy"), std::string::npos) << g_error_message;
  EXPECT_PETSC_OK(SabotEOSDestroy(&eos));

  EXPECT_EQ(CreateFromOptions("al2_", {{"eos_type", "linear_elastic"}, {"eos_rho0", "2700"}}, &eos), PETSC_ERR_USER_INPUT);
  EXPECT_NE(g_error_message.find("Missing required option -al2_eos_bulk_modulus"), std::string::npos) << g_error_message;
  EXPECT_PETSC_OK(SabotEOSDestroy(&eos));
  EXPECT_EQ(CreateFromOptions("al3_", {{"eos_type", "linear_elastic"}, {"eos_rho0", "2700"}, {"eos_bulk_modulus", "0"}}, &eos), PETSC_ERR_USER_INPUT);
  EXPECT_NE(g_error_message.find("-al3_eos_bulk_modulus"), std::string::npos) << g_error_message;
  EXPECT_PETSC_OK(SabotEOSDestroy(&eos));
}

/* Polynomial (JH-2) EOS. Illustrative coefficients of a ceramic's magnitude, NOT a cited material:
   K2 < 0 with K3 > 0 exercises the allowed softening (K2^2 = 1e22 < 3 K1 K3 = 3e23 Pa^2). */
const Options kPoly = {
  {"eos_type",   "polynomial"},
  {"eos_rho0",   "3000"      },
  {"eos_K1",     "200e9"     },
  {"eos_K2",     "-100e9"    },
  {"eos_K3",     "500e9"     },
  {"eos_gamma0", "1.2"       },
};
const PetscReal kPolyRho0 = 3000, kPolyK1 = 200e9, kPolyK2 = -100e9, kPolyK3 = 500e9, kPolyG0 = 1.2;

TEST(Polynomial, PressureClosedFormInCompressionAndTension)
{
  SabotEOS eos;
  EXPECT_PETSC_OK(CreateFromOptions("po1_", kPoly, &eos));
  const PetscReal rho0 = kPolyRho0, K1 = kPolyK1, K2 = kPolyK2, K3 = kPolyK3, g0 = kPolyG0;
  for (PetscReal mu : {0.01, 0.1, 0.35, 1.0}) {
    for (PetscReal e : {0.0, 3e5}) {
      PetscReal p, cs;
      Eval(eos, rho0 * (1 + mu), e, &p, &cs);
      const PetscReal pex = K1 * mu + K2 * mu * mu + K3 * mu * mu * mu + g0 * rho0 * e;
      EXPECT_LT(RelErr(p, pex), 1e-12) << "mu=" << mu << " e=" << e;
      const PetscReal rho = rho0 * (1 + mu), c2 = (K1 + 2 * K2 * mu + 3 * K3 * mu * mu) / rho0 + pex * g0 * rho0 / (rho * rho);
      EXPECT_LT(RelErr(cs * cs, c2), 1e-12) << "mu=" << mu;
    }
  }
  /* tension: the linear branch only (K2, K3 do not act) */
  for (PetscReal mu : {-0.001, -0.05}) {
    PetscReal p, cs;
    const PetscReal e = 1e4, rho = rho0 * (1 + mu);
    Eval(eos, rho, e, &p, &cs);
    EXPECT_LT(RelErr(p, K1 * mu + g0 * rho0 * e), 1e-12) << "mu=" << mu;
    EXPECT_LT(RelErr(cs * cs, K1 / rho0 + p * g0 * rho0 / (rho * rho)), 1e-12) << "mu=" << mu;
  }
  /* reference state: p = 0 and c = sqrt(K1 / rho0) exactly */
  PetscReal p, cs, r0;
  Eval(eos, rho0, 0.0, &p, &cs);
  EXPECT_EQ(p, 0.0);
  EXPECT_LT(RelErr(cs, std::sqrt(K1 / rho0)), 1e-15);
  EXPECT_PETSC_OK(SabotEOSGetReferenceDensity(eos, &r0));
  EXPECT_EQ(r0, rho0);
  PetscReal K1got;
  EXPECT_PETSC_OK(SabotEOSPolynomialGetK1(eos, &K1got));
  EXPECT_EQ(K1got, K1);
  const std::string v = ViewToString(eos);
  EXPECT_NE(v.find("K1 = 2e+11 Pa, K2 = -1e+11 Pa, K3 = 5e+11 Pa"), std::string::npos) << v;
  /* deep tension at e = 0: c^2 = (K1/rho0)(1 + Gamma0 mu rho0^2/rho^2) < 0 at mu = -0.8 -> floored at 1e-3 sqrt(K1/rho0) */
  Eval(eos, 0.2 * rho0, 0.0, &p, &cs);
  EXPECT_LT(RelErr(cs, 1e-3 * std::sqrt(K1 / rho0)), 1e-12);
  EXPECT_PETSC_OK(SabotEOSDestroy(&eos));

  /* K2 = K3 = Gamma0 = 0 by default: the linear elastic EOS with K = K1, bitwise the same p here */
  EXPECT_PETSC_OK(CreateFromOptions("po2_", {{"eos_type", "polynomial"}, {"eos_rho0", "3000"}, {"eos_K1", "200e9"}}, &eos));
  Eval(eos, 3030.0, 1e5, &p, &cs);
  EXPECT_LT(RelErr(p, 200e9 * 0.01), 1e-12);
  EXPECT_LT(RelErr(cs, std::sqrt(200e9 / 3000)), 1e-14);
  /* Gamma0 = 0: p does not depend on e, SolveEnergy refuses as for linear_elastic */
  PetscReal e;
  EXPECT_EQ(Quietly([&] { return SabotEOSSolveEnergy(eos, 3030.0, 1e9, &e); }), PETSC_ERR_USER_INPUT);
  EXPECT_NE(g_error_message.find("independent of the internal energy"), std::string::npos) << g_error_message;
  EXPECT_NE(g_error_message.find("-po2_eos_type"), std::string::npos) << g_error_message;
  EXPECT_PETSC_OK(SabotEOSDestroy(&eos));

  /* other models have no K1 */
  EXPECT_PETSC_OK(CreateFromOptions("po3_", kCopper, &eos));
  EXPECT_PETSC_OK(SabotEOSPolynomialGetK1(eos, &K1got));
  EXPECT_EQ(K1got, 0.0);
  EXPECT_PETSC_OK(SabotEOSDestroy(&eos));
}

/* With K2 < 0 allowed only for K2^2 < 3 K1 K3, dp/dmu > 0 for every mu >= 0: the sound speed at e = 0
   stays above the floor on a fine scan through the stiffness minimum (mu* = -K2/(3 K3) = 0.0667). */
TEST(Polynomial, SoundSpeedStaysRealInCompression)
{
  SabotEOS eos;
  EXPECT_PETSC_OK(CreateFromOptions("po4_", kPoly, &eos));
  const PetscReal rho0 = kPolyRho0, K1 = kPolyK1, K2 = kPolyK2, K3 = kPolyK3;
  const PetscReal c2min = (K1 - K2 * K2 / (3 * K3)) / rho0; /* the cold stiffness at mu*, over rho0 */
  PetscReal       pprev = -1;
  for (int k = 0; k <= 400; ++k) {
    const PetscReal mu = 0.5 * k / 400.0;
    PetscReal       p, cs;
    Eval(eos, rho0 * (1 + mu), 0.0, &p, &cs);
    EXPECT_GE(cs * cs, c2min * (1 - 1e-12)) << "mu=" << mu;
    EXPECT_GT(p, pprev) << "mu=" << mu; /* p rises monotonically */
    pprev = p;
  }
  EXPECT_PETSC_OK(SabotEOSDestroy(&eos));
}

TEST(Polynomial, OptionErrors)
{
  SabotEOS eos;
  const std::vector<std::pair<Options, std::vector<std::string>>> cases = {
    {{{"eos_type", "polynomial"}, {"eos_rho0", "3000"}},                                                  {"Missing required option -pe_eos_K1"}         },
    {{{"eos_type", "polynomial"}, {"eos_K1", "200e9"}},                                                   {"Missing required option -pe_eos_rho0"}       },
    {{{"eos_type", "polynomial"}, {"eos_rho0", "0"}, {"eos_K1", "200e9"}},                                {"-pe_eos_rho0", "must be > 0, got 0"}         },
    {{{"eos_type", "polynomial"}, {"eos_rho0", "3000"}, {"eos_K1", "-1e9"}},                              {"-pe_eos_K1", "must be > 0, got -1e+09"}      },
    {{{"eos_type", "polynomial"}, {"eos_rho0", "3000"}, {"eos_K1", "200e9"}, {"eos_K3", "-1e9"}},         {"-pe_eos_K3", "must be >= 0", "sound speed"}  },
    {{{"eos_type", "polynomial"}, {"eos_rho0", "3000"}, {"eos_K1", "200e9"}, {"eos_K2", "-100e9"}},       {"-pe_eos_K2", "K2^2 < 3 K1 K3", "-pe_eos_K3"} },
    /* the boundary K2^2 = 3 K1 K3 (dp/dmu = 0 at mu = 1/3) is refused */
    {{{"eos_type", "polynomial"}, {"eos_rho0", "3000"}, {"eos_K1", "300e9"}, {"eos_K2", "-300e9"}, {"eos_K3", "100e9"}}, {"-pe_eos_K2", "K2^2 < 3 K1 K3"}},
    {{{"eos_type", "polynomial"}, {"eos_rho0", "3000"}, {"eos_K1", "200e9"}, {"eos_gamma0", "-0.5"}},     {"-pe_eos_gamma0", "must be >= 0"}             },
  };
  for (const auto &c : cases) {
    EXPECT_EQ(CreateFromOptions("pe_", c.first, &eos), PETSC_ERR_USER_INPUT);
    for (const auto &m : c.second) EXPECT_NE(g_error_message.find(m), std::string::npos) << "want '" << m << "' in: " << g_error_message;
    EXPECT_PETSC_OK(SabotEOSDestroy(&eos));
  }
}

TEST(AllModels, SoundSpeedMatchesIsentropeFiniteDifference)
{
  SabotEOS eos;
  EXPECT_PETSC_OK(CreateFromOptions("fd1_", {{"eos_type", "ideal_gas"}, {"eos_gamma", "1.67"}}, &eos));
  CheckSoundSpeedFD(eos, 1.2, 2.5e5);
  CheckSoundSpeedFD(eos, 1e-3, 1e7);
  EXPECT_PETSC_OK(SabotEOSDestroy(&eos));

  EXPECT_PETSC_OK(CreateFromOptions("fd2_", {{"eos_type", "stiffened_gas"}, {"eos_gamma", "4.4"}, {"eos_p_inf", "6e8"}}, &eos));
  CheckSoundSpeedFD(eos, 1000.0, 6.3e5);
  CheckSoundSpeedFD(eos, 1100.0, 8.0e5);
  EXPECT_PETSC_OK(SabotEOSDestroy(&eos));

  EXPECT_PETSC_OK(CreateFromOptions("fd3_", kCopper, &eos));
  const PetscReal rho0 = 8930, c0 = 3940, s = 1.489, up = 500, Us = c0 + s * up;
  CheckSoundSpeedFD(eos, rho0 * Us / (Us - up), 0.5 * up * up); /* on the Hugoniot */
  CheckSoundSpeedFD(eos, 1.3 * rho0, 2e5);                       /* off it */
  CheckSoundSpeedFD(eos, 0.97 * rho0, 1e4);                      /* tension branch */
  CheckSoundSpeedFD(eos, rho0 * (1 + 0.95 / (s - 1)), 1e5);      /* past the compression cap */
  EXPECT_PETSC_OK(SabotEOSDestroy(&eos));

  EXPECT_PETSC_OK(CreateFromOptions("fd4_", {{"eos_type", "linear_elastic"}, {"eos_rho0", "2700"}, {"eos_bulk_modulus", "7.6e10"}, {"eos_gamma0", "2.0"}}, &eos));
  CheckSoundSpeedFD(eos, 2750.0, 1e5);
  CheckSoundSpeedFD(eos, 2650.0, 1e4);
  EXPECT_PETSC_OK(SabotEOSDestroy(&eos));

  EXPECT_PETSC_OK(CreateFromOptions("fd5_", kPoly, &eos));
  CheckSoundSpeedFD(eos, 1.02 * kPolyRho0, 1e5);                          /* compression, before the stiffness minimum */
  CheckSoundSpeedFD(eos, 1.3 * kPolyRho0, 5e5);                           /* well past it, K3 dominant */
  CheckSoundSpeedFD(eos, 0.98 * kPolyRho0, 1e4);                          /* tension branch */
  EXPECT_PETSC_OK(SabotEOSDestroy(&eos));
}

TEST(AllModels, SolveEnergyInvertsPressure)
{
  SabotEOS eos;
  EXPECT_PETSC_OK(CreateFromOptions("se1_", {{"eos_type", "ideal_gas"}}, &eos));
  CheckSolveEnergy(eos, 1.2, 2.5e5);
  EXPECT_PETSC_OK(SabotEOSDestroy(&eos));
  EXPECT_PETSC_OK(CreateFromOptions("se2_", {{"eos_type", "stiffened_gas"}, {"eos_gamma", "4.4"}, {"eos_p_inf", "6e8"}}, &eos));
  CheckSolveEnergy(eos, 1000.0, 6.3e5);
  EXPECT_PETSC_OK(SabotEOSDestroy(&eos));
  EXPECT_PETSC_OK(CreateFromOptions("se3_", kCopper, &eos));
  CheckSolveEnergy(eos, 1.1 * 8930, 1.25e5);
  CheckSolveEnergy(eos, 0.95 * 8930, 3e3);
  EXPECT_PETSC_OK(SabotEOSDestroy(&eos));
  EXPECT_PETSC_OK(CreateFromOptions("se4_", {{"eos_type", "linear_elastic"}, {"eos_rho0", "2700"}, {"eos_bulk_modulus", "7.6e10"}, {"eos_gamma0", "2.0"}}, &eos));
  CheckSolveEnergy(eos, 2750.0, 1e5);
  EXPECT_PETSC_OK(SabotEOSDestroy(&eos));
  EXPECT_PETSC_OK(CreateFromOptions("se5_", kPoly, &eos));
  CheckSolveEnergy(eos, 1.2 * kPolyRho0, 2e5); /* compression */
  CheckSolveEnergy(eos, 0.97 * kPolyRho0, 5e3); /* tension */
  EXPECT_PETSC_OK(SabotEOSDestroy(&eos));
}

TEST(Registry, UnknownTypeListsRegisteredNames)
{
  SabotEOS eos;
  EXPECT_EQ(CreateFromOptions("t1_", {{"eos_type", "no_such_eos"}}, &eos), PETSC_ERR_USER_INPUT);
  EXPECT_NE(g_error_message.find("no_such_eos"), std::string::npos) << g_error_message;
  EXPECT_NE(g_error_message.find("-t1_eos_type"), std::string::npos) << g_error_message;
  for (const char *name : {SABOTEOSIDEALGAS, SABOTEOSSTIFFENEDGAS, SABOTEOSMIEGRUNEISEN, SABOTEOSLINEARELASTIC, SABOTEOSPOLYNOMIAL}) EXPECT_NE(g_error_message.find(name), std::string::npos) << name << " not in: " << g_error_message;
  EXPECT_PETSC_OK(SabotEOSDestroy(&eos));
}

TEST(Registry, MissingTypeIsAnError)
{
  SabotEOS eos;
  EXPECT_EQ(CreateFromOptions("t2_", {}, &eos), PETSC_ERR_USER_INPUT);
  EXPECT_NE(g_error_message.find("-t2_eos_type"), std::string::npos) << g_error_message;
  EXPECT_PETSC_OK(SabotEOSDestroy(&eos));
}

/* Unit tests of the SabotStrength models: the flow stress Y and shear modulus G against the
   closed-form formulas at chosen strain, rate, temperature and pressure (expected values computed
   here, independently of the model files), the bounds and cut-offs, JH-2 damage, and the option
   errors. SI units throughout (Pa, K, 1/s). */
#include "petsc_test.h"
#include <sabot/strength.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>


namespace
{
/* Create a SabotStrength from options under prefix (see petsc_test.h). */
PetscErrorCode CreateFromOptions(const std::string &prefix, const Options &opts, SabotStrength *s)
{
  return CreateFromOptionsWith(prefix, opts, s, SabotStrengthCreate, SabotStrengthSetOptionsPrefix, SabotStrengthSetFromOptions);
}

/* Expect SetFromOptions to fail with PETSC_ERR_USER_INPUT and a message containing each of want. */
void ExpectInputError(const std::string &prefix, const Options &opts, const std::vector<std::string> &want)
{
  SabotStrength s;
  EXPECT_EQ(CreateFromOptions(prefix, opts, &s), PETSC_ERR_USER_INPUT) << prefix;
  for (const auto &w : want) EXPECT_NE(g_error_message.find(w), std::string::npos) << "want '" << w << "' in: " << g_error_message;
  EXPECT_PETSC_OK(SabotStrengthDestroy(&s));
}

/* Options minus the one named, plus extra. */
Options Without(const Options &opts, const std::string &name, const Options &extra = {})
{
  Options out;
  for (const auto &o : opts)
    if (o.first != name) out.push_back(o);
  for (const auto &o : extra) out.push_back(o);
  return out;
}

/* Options with one value replaced. */
Options With(const Options &opts, const std::string &name, const std::string &value)
{
  Options out = Without(opts, name);
  out.push_back({name, value});
  return out;
}

PetscReal RelErr(PetscReal a, PetscReal b)
{
  return std::fabs(a - b) / std::fmax(std::fabs(b), 1e-300);
}

/* One cell. */
struct Cell {
  PetscReal rho = 0, eqps = 0, rate = 0, T = 300, p = 0, damage = 0;
};

void Eval(SabotStrength s, const Cell &c, PetscReal *Y, PetscReal *G)
{
  SabotStrengthState st = {&c.rho, &c.eqps, &c.rate, &c.T, &c.p, &c.damage};
  EXPECT_PETSC_OK(SabotStrengthEvaluate(s, 1, &st, Y, G));
}

PetscReal EvalY(SabotStrength s, const Cell &c)
{
  PetscReal Y = -1, G = -1;
  Eval(s, c, &Y, &G);
  return Y;
}

std::string ViewToString(SabotStrength s) { return ViewToStringWith(s, SabotStrengthView, "strength"); }

/* OFHC copper, Johnson & Cook (1983) via materials.md; G = 46 GPa (illustrative). */
const Options kJCCopper = {
  {"strength_type", "johnson_cook"},
  {"shear_modulus", "46e9"        },
  {"jc_A",          "90e6"        },
  {"jc_B",          "292e6"       },
  {"jc_n",          "0.31"        },
  {"jc_C",          "0.025"       },
  {"jc_m",          "1.09"        },
  {"jc_Tmelt",      "1356"        },
};

/* 6061-T651, the seed's EQ 2 (materials.md); G = E/(2(1 + nu)) = 30.08 GPa. */
const Options kPowerLaw = {
  {"strength_type", "power_law"},
  {"shear_modulus", "30.08e9"  },
  {"pl_A",          "276e6"    },
  {"pl_B",          "249.6"    },
  {"pl_n",          "0.051"    },
};

/* OFHC copper, Steinberg (1996) via materials.md (A = 2.83/Mbar = 2.83e-11/Pa); gamma0 = 2.02
   and a = 1.5 are Steinberg's copper melt-law values; rho0 = 8930. */
const Options kSGCopper = {
  {"strength_type", "steinberg_guinan"},
  {"sg_G0",         "47.7e9"          },
  {"sg_Y0",         "0.12e9"          },
  {"sg_Ymax",       "0.64e9"          },
  {"sg_beta",       "36"              },
  {"sg_n",          "0.45"            },
  {"sg_A",          "2.83e-11"        },
  {"sg_B",          "3.77e-4"         },
  {"sg_Tm0",        "1790"            },
  {"sg_gamma0",     "2.02"            },
  {"sg_melt_a",     "1.5"             },
  {"sg_rho0",       "8930"            },
};

/* Tantalum-like Steinberg-Lund set: illustrative values of the right magnitude, NOT a cited
   parameter set. Y_P = 0.82 GPa, U_k = 0.31 eV, C1 = 7.1e5 1/s, C2 = 0.012 Mbar us = 1.2e3 Pa s. */
const Options kSLTa = {
  {"strength_type", "steinberg_lund"},
  {"sl_G0",         "69e9"          },
  {"sl_A",          "1.45e-11"      },
  {"sl_B",          "1.3e-4"        },
  {"sl_rho0",       "16690"         },
  {"sl_Tm0",        "4340"          },
  {"sl_gamma0",     "1.67"          },
  {"sl_melt_a",     "1.3"           },
  {"sl_YA",         "0.375e9"       },
  {"sl_Ymax",       "1.1e9"         },
  {"sl_beta",       "10"            },
  {"sl_n",          "0.1"           },
  {"sl_YP",         "0.82e9"        },
  {"sl_Uk",         "0.31"          },
  {"sl_C1",         "7.1e5"         },
  {"sl_C2",         "1.2e3"         },
};

/* JH-2, SiC-like set: illustrative values of the right magnitude, NOT a cited parameter set
   (C is made non-zero so that the rate term is exercised). */
const Options kJH = {
  {"strength_type", "johnson_holmquist"},
  {"shear_modulus", "193e9"            },
  {"jh_A",          "0.96"             },
  {"jh_N",          "0.65"             },
  {"jh_B",          "0.35"             },
  {"jh_M",          "1.0"              },
  {"jh_C",          "0.009"            },
  {"jh_T",          "0.37e9"           },
  {"jh_HEL",        "14.567e9"         },
  {"jh_PHEL",       "5.9e9"            },
  {"jh_D1",         "0.48"             },
  {"jh_D2",         "0.48"             },
  {"jh_SFMAX",      "0.8"              },
};
} // namespace

TEST(Registry, DefaultIsNone)
{
  SabotStrength s;
  EXPECT_PETSC_OK(CreateFromOptions("r1_", {}, &s));
  const char *type;
  PetscBool   has;
  PetscReal   Tm, Y[2] = {-1, -1}, G[2] = {-1, -1};
  EXPECT_PETSC_OK(SabotStrengthGetType(s, &type));
  EXPECT_STREQ(type, SABOTSTRENGTHNONE);
  EXPECT_PETSC_OK(SabotStrengthHasStrength(s, &has));
  EXPECT_FALSE(has);
  EXPECT_PETSC_OK(SabotStrengthGetMeltTemperature(s, &Tm));
  EXPECT_EQ(Tm, 0.0);
  EXPECT_PETSC_OK(SabotStrengthEvaluate(s, 2, NULL, Y, G)); /* none reads no state */
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(Y[i], 0.0);
    EXPECT_EQ(G[i], 0.0);
  }
  PetscReal dmg[2] = {0.25, 0.5}, de[2] = {1, 1};
  EXPECT_PETSC_OK(SabotStrengthUpdateDamage(s, 2, NULL, de, dmg)); /* no-op */
  EXPECT_EQ(dmg[0], 0.25);
  EXPECT_EQ(dmg[1], 0.5);
  EXPECT_NE(ViewToString(s).find("Strength none"), std::string::npos);
  EXPECT_PETSC_OK(SabotStrengthDestroy(&s));
}

TEST(Registry, UnknownTypeListsRegisteredNames)
{
  SabotStrength s;
  EXPECT_EQ(CreateFromOptions("t1_", {{"strength_type", "no_such_model"}}, &s), PETSC_ERR_USER_INPUT);
  EXPECT_NE(g_error_message.find("no_such_model"), std::string::npos) << g_error_message;
  EXPECT_NE(g_error_message.find("-t1_strength_type"), std::string::npos) << g_error_message;
  for (const char *name : {SABOTSTRENGTHNONE, SABOTSTRENGTHELASTIC, SABOTSTRENGTHELASTICPLASTIC, SABOTSTRENGTHPOWERLAW, SABOTSTRENGTHJOHNSONCOOK, SABOTSTRENGTHZERILLIARMSTRONG, SABOTSTRENGTHSTEINBERGGUINAN, SABOTSTRENGTHSTEINBERGLUND, SABOTSTRENGTHMOHRCOULOMB, SABOTSTRENGTHJOHNSONHOLMQUIST})
    EXPECT_NE(g_error_message.find(name), std::string::npos) << name << " not in: " << g_error_message;
  EXPECT_PETSC_OK(SabotStrengthDestroy(&s));
}

TEST(Registry, MissingStateArrayIsAnError)
{
  SabotStrength s;
  EXPECT_PETSC_OK(CreateFromOptions("r2_", kJCCopper, &s));
  const PetscReal    eps = 0.1, rate = 1;
  SabotStrengthState st  = {NULL, &eps, &rate, NULL, NULL, NULL}; /* no T */
  PetscReal          Y, G;
  EXPECT_EQ(Quietly([&] { return SabotStrengthEvaluate(s, 1, &st, &Y, &G); }), PETSC_ERR_ARG_NULL);
  EXPECT_NE(g_error_message.find("SabotStrengthState.T"), std::string::npos) << g_error_message;
  EXPECT_PETSC_OK(SabotStrengthDestroy(&s));
}

TEST(Elastic, NeverYieldsAndChecksShearModulus)
{
  SabotStrength s;
  EXPECT_PETSC_OK(CreateFromOptions("el1_", {{"strength_type", "elastic"}, {"shear_modulus", "78.85e9"}}, &s));
  PetscBool has;
  PetscReal Y, G;
  EXPECT_PETSC_OK(SabotStrengthHasStrength(s, &has));
  EXPECT_TRUE(has);
  EXPECT_PETSC_OK(SabotStrengthEvaluate(s, 1, NULL, &Y, &G));
  EXPECT_EQ(Y, PETSC_MAX_REAL);
  EXPECT_EQ(G, 78.85e9);
  const std::string v = ViewToString(s);
  EXPECT_NE(v.find("G = 7.885e+10 Pa"), std::string::npos) << v;
  EXPECT_PETSC_OK(SabotStrengthDestroy(&s));

  ExpectInputError("el2_", {{"strength_type", "elastic"}}, {"Missing required option -el2_shear_modulus"});
  ExpectInputError("el3_", {{"strength_type", "elastic"}, {"shear_modulus", "-1e9"}}, {"-el3_shear_modulus", "must be > 0", "-1e+09"});
}

TEST(ElasticPlastic, ConstantYieldAndChecks)
{
  SabotStrength s;
  EXPECT_PETSC_OK(CreateFromOptions("ep1_", {{"strength_type", "elastic_plastic"}, {"shear_modulus", "30.77e9"}, {"yield_stress", "0.5e9"}}, &s));
  Cell c;
  c.eqps = 0.7;
  c.T    = 900;
  PetscReal Y, G;
  Eval(s, c, &Y, &G);
  EXPECT_EQ(Y, 0.5e9);
  EXPECT_EQ(G, 30.77e9);
  EXPECT_NE(ViewToString(s).find("Y0 = 5e+08 Pa"), std::string::npos);
  EXPECT_PETSC_OK(SabotStrengthDestroy(&s));

  ExpectInputError("ep2_", {{"strength_type", "elastic_plastic"}, {"shear_modulus", "30e9"}}, {"Missing required option -ep2_yield_stress"});
  ExpectInputError("ep3_", {{"strength_type", "elastic_plastic"}, {"shear_modulus", "30e9"}, {"yield_stress", "-5e6"}}, {"-ep3_yield_stress", "must be >= 0", "-5e+06"});
}

TEST(PowerLaw, SeedAluminum6061T651)
{
  SabotStrength s;
  EXPECT_PETSC_OK(CreateFromOptions("pl1_", kPowerLaw, &s));
  const PetscReal eps[3] = {0.0, 0.01, 0.5};
  PetscReal       Y[3], G[3];
  SabotStrengthState st = {NULL, eps, NULL, NULL, NULL, NULL};
  EXPECT_PETSC_OK(SabotStrengthEvaluate(s, 3, &st, Y, G));
  EXPECT_EQ(Y[0], 276e6);
  EXPECT_LT(RelErr(Y[1], 276e6 * std::pow(1 + 249.6 * 0.01, 0.051)), 1e-14); /* 294.2 MPa */
  EXPECT_LT(RelErr(Y[2], 276e6 * std::pow(1 + 249.6 * 0.5, 0.051)), 1e-14);  /* 353.2 MPa */
  EXPECT_NEAR(Y[1], 294.2e6, 0.1e6);
  EXPECT_NEAR(Y[2], 353.2e6, 0.1e6);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(G[i], 30.08e9);
  EXPECT_PETSC_OK(SabotStrengthDestroy(&s));

  Options capped = kPowerLaw;
  capped.push_back({"pl_Ymax", "300e6"});
  EXPECT_PETSC_OK(CreateFromOptions("pl2_", capped, &s));
  EXPECT_PETSC_OK(SabotStrengthEvaluate(s, 3, &st, Y, G));
  EXPECT_EQ(Y[0], 276e6);
  EXPECT_LT(RelErr(Y[1], 276e6 * std::pow(1 + 249.6 * 0.01, 0.051)), 1e-14);
  EXPECT_EQ(Y[2], 300e6);
  EXPECT_NE(ViewToString(s).find("Ymax = 3e+08 Pa"), std::string::npos);
  EXPECT_PETSC_OK(SabotStrengthDestroy(&s));

  ExpectInputError("pl3_", Without(kPowerLaw, "pl_B"), {"Missing required option -pl3_pl_B", "-pl3_strength_type power_law"});
  ExpectInputError("pl4_", With(kPowerLaw, "pl_A", "-1"), {"-pl4_pl_A", "must be >= 0"});
}

TEST(JohnsonCook, OFHCCopperAtChosenState)
{
  SabotStrength s;
  EXPECT_PETSC_OK(CreateFromOptions("jc1_", kJCCopper, &s));
  const PetscReal A = 90e6, B = 292e6, n = 0.31, C = 0.025, m = 1.09, Tm = 1356, Tr = 298;
  Cell            c;
  c.eqps = 0.1;
  c.rate = 1e3;
  c.T    = 500;
  PetscReal Y, G;
  Eval(s, c, &Y, &G);
  const PetscReal Yex = (A + B * std::pow(0.1, n)) * (1 + C * std::log(1e3)) * (1 - std::pow((500 - Tr) / (Tm - Tr), m));
  EXPECT_LT(RelErr(Y, Yex), 1e-13) << Y << " vs " << Yex;
  EXPECT_NEAR(Y, 228.3e6, 0.1e6); /* (90 + 143.0) MPa x 1.1727 x 0.8355 */
  EXPECT_EQ(G, 46e9);

  /* rate below rate0 = 1/s: rate* floored at 1, no softening below the quasi-static curve */
  c.rate = 1e-3;
  EXPECT_LT(RelErr(EvalY(s, c), (A + B * std::pow(0.1, n)) * (1 - std::pow((500 - Tr) / (Tm - Tr), m))), 1e-13);
  /* below room temperature: T* clipped at 0 */
  c.T = 77;
  EXPECT_LT(RelErr(EvalY(s, c), A + B * std::pow(0.1, n)), 1e-14);
  /* at and above melt: Y = 0, G unchanged */
  c.T = Tm;
  Eval(s, c, &Y, &G);
  EXPECT_EQ(Y, 0.0);
  EXPECT_EQ(G, 46e9);
  c.T = 2000;
  EXPECT_EQ(EvalY(s, c), 0.0);
  c.T = Tm - 1e-6;
  EXPECT_GT(EvalY(s, c), 0.0);

  PetscReal Tmelt;
  EXPECT_PETSC_OK(SabotStrengthGetMeltTemperature(s, &Tmelt));
  EXPECT_EQ(Tmelt, 1356.0);
  const std::string v = ViewToString(s);
  EXPECT_NE(v.find("Tmelt = 1356"), std::string::npos) << v;
  EXPECT_NE(v.find("A = 9e+07 Pa"), std::string::npos) << v;
  EXPECT_PETSC_OK(SabotStrengthDestroy(&s));
}

TEST(JohnsonCook, ReferenceRateAndRoomTemperatureOptions)
{
  SabotStrength s;
  Options       o = kJCCopper;
  o.push_back({"jc_rate0", "1e-3"});
  o.push_back({"jc_Troom", "300"});
  EXPECT_PETSC_OK(CreateFromOptions("jc2_", o, &s));
  Cell c;
  c.eqps = 0.3;
  c.rate = 10;
  c.T    = 700;
  const PetscReal Yex = (90e6 + 292e6 * std::pow(0.3, 0.31)) * (1 + 0.025 * std::log(10 / 1e-3)) * (1 - std::pow(400.0 / 1056.0, 1.09));
  EXPECT_LT(RelErr(EvalY(s, c), Yex), 1e-13);
  EXPECT_PETSC_OK(SabotStrengthDestroy(&s));
}

TEST(JohnsonCook, OptionErrors)
{
  ExpectInputError("jc3_", Without(kJCCopper, "jc_B"), {"Missing required option -jc3_jc_B", "johnson_cook"});
  ExpectInputError("jc4_", Without(kJCCopper, "jc_Tmelt"), {"Missing required option -jc4_jc_Tmelt"});
  ExpectInputError("jc5_", Without(kJCCopper, "shear_modulus"), {"Missing required option -jc5_shear_modulus"});
  ExpectInputError("jc6_", With(kJCCopper, "jc_A", "-90e6"), {"-jc6_jc_A (yield stress A, Pa) must be >= 0, got -9e+07"});
  ExpectInputError("jc7_", With(kJCCopper, "jc_Tmelt", "250"), {"-jc7_jc_Tmelt (melt temperature, K) must be > -jc7_jc_Troom = 298", "got 250"});
  ExpectInputError("jc8_", With(kJCCopper, "jc_Tmelt", "298"), {"-jc8_jc_Tmelt", "must be > -jc8_jc_Troom"});
  ExpectInputError("jc9_", With(kJCCopper, "jc_rate0", "0"), {"-jc9_jc_rate0", "must be > 0"});
}

TEST(JohnsonCook, SetFromOptionsTwiceKeepsRequiredValues)
{
  SabotStrength s;
  EXPECT_PETSC_OK(CreateFromOptions("jc10_", kJCCopper, &s)); /* options are cleared afterwards */
  EXPECT_PETSC_OK(SabotStrengthSetFromOptions(s));
  const char *type;
  EXPECT_PETSC_OK(SabotStrengthGetType(s, &type));
  EXPECT_STREQ(type, SABOTSTRENGTHJOHNSONCOOK);
  Cell c;
  c.T = 298;
  EXPECT_EQ(EvalY(s, c), 90e6);
  EXPECT_PETSC_OK(SabotStrengthDestroy(&s));
}

TEST(ZerilliArmstrong, FccAndBccForms)
{
  /* illustrative constants of the size ZA give for copper (fcc) and iron (bcc) */
  const PetscReal C0f = 46.5e6, C2 = 890e6, C3f = 0.0028, C4f = 0.000115;
  SabotStrength   s;
  EXPECT_PETSC_OK(CreateFromOptions("za1_", {{"strength_type", "zerilli_armstrong"}, {"shear_modulus", "46e9"}, {"za_structure", "fcc"}, {"za_C0", "46.5e6"}, {"za_C2", "890e6"}, {"za_C3", "0.0028"}, {"za_C4", "0.000115"}}, &s));
  Cell c;
  c.eqps = 0.2;
  c.rate = 1e3;
  c.T    = 400;
  PetscReal Y, G;
  Eval(s, c, &Y, &G);
  EXPECT_LT(RelErr(Y, C0f + C2 * std::sqrt(0.2) * std::exp(-C3f * 400 + C4f * 400 * std::log(1e3))), 1e-13);
  EXPECT_EQ(G, 46e9);
  c.eqps = 0;
  EXPECT_EQ(EvalY(s, c), C0f); /* fcc: no strain, no thermal part */
  /* zero rate: floored at 1e-6 1/s */
  c.eqps = 0.2;
  c.rate = 0;
  EXPECT_LT(RelErr(EvalY(s, c), C0f + C2 * std::sqrt(0.2) * std::exp(-C3f * 400 + C4f * 400 * std::log(1e-6))), 1e-13);
  PetscReal Tm;
  EXPECT_PETSC_OK(SabotStrengthGetMeltTemperature(s, &Tm));
  EXPECT_EQ(Tm, 0.0);
  EXPECT_NE(ViewToString(s).find("fcc"), std::string::npos);
  EXPECT_PETSC_OK(SabotStrengthDestroy(&s));

  const PetscReal C0b = 70e6, C1 = 1033e6, C3b = 0.00698, C4b = 0.000415, C5 = 266e6, nb = 0.289;
  EXPECT_PETSC_OK(CreateFromOptions("za2_", {{"strength_type", "zerilli_armstrong"}, {"shear_modulus", "81.6e9"}, {"za_structure", "bcc"}, {"za_C0", "70e6"}, {"za_C1", "1033e6"}, {"za_C3", "0.00698"}, {"za_C4", "0.000415"}, {"za_C5", "266e6"}, {"za_n", "0.289"}}, &s));
  c.eqps = 0.2;
  c.rate = 1e3;
  c.T    = 400;
  EXPECT_LT(RelErr(EvalY(s, c), C0b + C1 * std::exp(-C3b * 400 + C4b * 400 * std::log(1e3)) + C5 * std::pow(0.2, nb)), 1e-13);
  c.rate = 5e-9; /* below the floor */
  EXPECT_LT(RelErr(EvalY(s, c), C0b + C1 * std::exp(-C3b * 400 + C4b * 400 * std::log(1e-6)) + C5 * std::pow(0.2, nb)), 1e-13);
  EXPECT_PETSC_OK(SabotStrengthDestroy(&s));
}

TEST(ZerilliArmstrong, OptionErrors)
{
  const Options fcc = {{"strength_type", "zerilli_armstrong"}, {"shear_modulus", "46e9"}, {"za_structure", "fcc"}, {"za_C0", "46.5e6"}, {"za_C2", "890e6"}, {"za_C3", "0.0028"}, {"za_C4", "0.000115"}};
  ExpectInputError("za3_", Without(fcc, "za_structure"), {"Missing required option -za3_za_structure (bcc or fcc)"});
  ExpectInputError("za4_", With(fcc, "za_structure", "hcp"), {"-za4_za_structure must be bcc or fcc, got 'hcp'"});
  ExpectInputError("za5_", Without(fcc, "za_C2"), {"Missing required option -za5_za_C2"});
  ExpectInputError("za6_", With(fcc, "za_structure", "bcc"), {"Missing required option -za6_za_C1"});
  ExpectInputError("za7_", Without(fcc, "", {{"za_C5", "1e6"}}), {"-za7_za_C5", "bcc form"});
  ExpectInputError("za8_", With(fcc, "za_C0", "-1"), {"-za8_za_C0", "must be >= 0"});
}

TEST(SteinbergGuinan, PressureHardeningCapAndMelt)
{
  SabotStrength s;
  EXPECT_PETSC_OK(CreateFromOptions("sg1_", kSGCopper, &s));
  const PetscReal G0 = 47.7e9, Y0 = 0.12e9, Ymax = 0.64e9, beta = 36, n = 0.45, A = 2.83e-11, B = 3.77e-4;
  const PetscReal Tm0 = 1790, g0 = 2.02, a = 1.5, rho0 = 8930;
  Cell            c;
  c.rho  = 1.1 * rho0;
  c.p    = 20e9;
  c.T    = 600;
  c.eqps = 0.05;
  PetscReal Y, G;
  Eval(s, c, &Y, &G);
  const PetscReal ratio = 1 + A * 20e9 / std::cbrt(1.1) - B * (600 - 300);
  EXPECT_LT(RelErr(G, G0 * ratio), 1e-14);
  EXPECT_LT(RelErr(Y, Y0 * std::pow(1 + beta * 0.05, n) * ratio), 1e-13);
  /* pressure hardening: the same state at p = 0 is weaker by exactly the A p eta^(-1/3) term */
  Cell c0 = c;
  c0.p    = 0;
  EXPECT_LT(RelErr(Y / EvalY(s, c0), ratio / (1 - B * 300)), 1e-13);
  /* reference state (p = 0, T = 300 K): G = G0, Y = Y0 at eps = 0 */
  Cell r;
  r.rho = rho0;
  r.T   = 300;
  Eval(s, r, &Y, &G);
  EXPECT_EQ(G, G0);
  EXPECT_LT(RelErr(Y, Y0), 1e-15);
  /* work-hardening cap: Y0 (1 + 36 x 2)^0.45 = 0.83 GPa > Ymax, capped before the G/G0 factor */
  r.eqps = 2.0;
  EXPECT_GT(Y0 * std::pow(1 + beta * 2.0, n), Ymax);
  EXPECT_LT(RelErr(EvalY(s, r), Ymax), 1e-15);
  r.p = 10e9;
  EXPECT_LT(RelErr(EvalY(s, r), Ymax * (1 + A * 10e9)), 1e-14);

  /* melt at eta = 1.1: Tm = Tm0 exp(2 a (1 - 1/eta)) eta^(2 (gamma0 - a - 1/3)) ~ 2436 K */
  const PetscReal Tm = Tm0 * std::exp(2 * a * (1 - 1 / 1.1)) * std::pow(1.1, 2 * (g0 - a - 1.0 / 3.0));
  EXPECT_NEAR(Tm, 2436, 1);
  c.T = Tm * (1 - 1e-9);
  Eval(s, c, &Y, &G);
  EXPECT_GT(Y, 0.0);
  EXPECT_GT(G, 0.0);
  c.T = Tm * (1 + 1e-9);
  Eval(s, c, &Y, &G);
  EXPECT_EQ(Y, 0.0);
  EXPECT_EQ(G, 0.0);
  /* and at rho0 the melt is Tm0 itself */
  r.T = 1790.5;
  Eval(s, r, &Y, &G);
  EXPECT_EQ(Y, 0.0);
  EXPECT_EQ(G, 0.0);

  PetscReal Tmelt;
  EXPECT_PETSC_OK(SabotStrengthGetMeltTemperature(s, &Tmelt));
  EXPECT_EQ(Tmelt, 1790.0);
  const std::string v = ViewToString(s);
  EXPECT_NE(v.find("2.83 1/Mbar"), std::string::npos) << v;
  EXPECT_NE(v.find("Tm0 = 1790"), std::string::npos) << v;
  EXPECT_PETSC_OK(SabotStrengthDestroy(&s));
}

TEST(SteinbergGuinan, OptionErrors)
{
  ExpectInputError("sg2_", Without(kSGCopper, "sg_A"), {"Missing required option -sg2_sg_A", "1/Mbar"});
  ExpectInputError("sg3_", With(kSGCopper, "sg_Y0", "-0.1e9"), {"-sg3_sg_Y0", "must be >= 0"});
  ExpectInputError("sg4_", With(kSGCopper, "sg_Ymax", "0.1e9"), {"-sg4_sg_Ymax", "must be >= -sg4_sg_Y0"});
  ExpectInputError("sg5_", With(kSGCopper, "sg_G0", "0"), {"-sg5_sg_G0", "must be > 0"});
}

namespace
{
/* The Steinberg-Lund rate for a thermal stress YT (Pa) at temperature T (K), forward formula. */
PetscReal SLRate(PetscReal YT, PetscReal T)
{
  const PetscReal YP = 0.82e9, Uk = 0.31, C1 = 7.1e5, C2 = 1.2e3, k = 8.617333262e-5;
  return 1.0 / (std::exp(2 * Uk / (k * T) * std::pow(1 - YT / YP, 2)) / C1 + C2 / YT);
}
} // namespace

TEST(SteinbergLund, RateBoundsAndInversion)
{
  SabotStrength s;
  EXPECT_PETSC_OK(CreateFromOptions("sl1_", kSLTa, &s));
  const PetscReal YA = 0.375e9, YP = 0.82e9, beta = 10, n = 0.1, C1 = 7.1e5, C2 = 1.2e3;
  Cell            c;
  c.rho  = 16690;
  c.p    = 0;
  c.T    = 300; /* G = G0 */
  c.eqps = 0.1;
  const PetscReal YAf = YA * std::pow(1 + beta * 0.1, n);

  /* low bound: no rate -> Y_T = 0, only the athermal part */
  c.rate = 0;
  PetscReal Y, G;
  Eval(s, c, &Y, &G);
  EXPECT_EQ(G, 69e9);
  EXPECT_LT(RelErr(Y, YAf), 1e-15);
  /* high bound: at and above 1/(1/C1 + C2/Y_P) = 3.48e5 1/s, Y_T = Y_P */
  const PetscReal rmax = 1 / (1 / C1 + C2 / YP);
  EXPECT_NEAR(rmax, 3.48e5, 0.01e5);
  for (PetscReal r : {rmax, 1e7}) {
    c.rate = r;
    EXPECT_LT(RelErr(EvalY(s, c), YP + YAf), 1e-15) << r;
  }
  /* in between: Y_T in (0, Y_P), increasing with rate, and the forward formula gives back the rate */
  PetscReal YTprev = 0;
  for (PetscReal r : {1e-4, 1e-2, 1.0, 1e2, 1e4, 1e5, 3e5, 0.999 * rmax}) {
    c.rate          = r;
    const PetscReal YT = EvalY(s, c) - YAf;
    EXPECT_GT(YT, YTprev) << r;
    EXPECT_LT(YT, YP) << r;
    EXPECT_LT(RelErr(SLRate(YT, 300), r), 1e-9) << "rate " << r << " Y_T " << YT;
    YTprev = YT;
  }
  /* colder is stronger at the same rate, and the inversion still holds */
  c.rate = 1e3;
  c.T    = 100;
  Eval(s, c, &Y, &G);
  const PetscReal ratio = 1 - 1.3e-4 * (100 - 300);
  EXPECT_LT(RelErr(G, 69e9 * ratio), 1e-14);
  EXPECT_LT(RelErr(SLRate(Y / ratio - YAf, 100), 1e3), 1e-9);
  /* melt (SG law) */
  c.T = 4341;
  Eval(s, c, &Y, &G);
  EXPECT_EQ(Y, 0.0);
  EXPECT_EQ(G, 0.0);
  PetscReal Tmelt;
  EXPECT_PETSC_OK(SabotStrengthGetMeltTemperature(s, &Tmelt));
  EXPECT_EQ(Tmelt, 4340.0);
  const std::string v = ViewToString(s);
  EXPECT_NE(v.find("U_k = 0.31 eV"), std::string::npos) << v;
  EXPECT_NE(v.find("C2 = 1200"), std::string::npos) << v;
  EXPECT_PETSC_OK(SabotStrengthDestroy(&s));
}

TEST(SteinbergLund, OptionErrors)
{
  ExpectInputError("sl2_", Without(kSLTa, "sl_C2"), {"Missing required option -sl2_sl_C2", "Pa s"});
  ExpectInputError("sl3_", With(kSLTa, "sl_YP", "-1"), {"-sl3_sl_YP", "must be > 0"});
  ExpectInputError("sl4_", With(kSLTa, "sl_Ymax", "0.1e9"), {"-sl4_sl_Ymax", "must be >= -sl4_sl_YA"});
}

TEST(MohrCoulomb, SlopeCapAndTensionCutoff)
{
  SabotStrength s;
  const Options mc = {{"strength_type", "mohr_coulomb"}, {"shear_modulus", "10e9"}, {"mc_Y0", "50e6"}, {"mc_phi", "30"}, {"mc_Ymax", "1e9"}};
  EXPECT_PETSC_OK(CreateFromOptions("mc1_", mc, &s));
  const PetscReal t = std::tan(M_PI / 6); /* 0.57735 */
  Cell            c;
  c.p = 100e6;
  PetscReal Y, G;
  Eval(s, c, &Y, &G);
  EXPECT_LT(RelErr(Y, 50e6 + t * 100e6), 1e-14);
  EXPECT_EQ(G, 10e9);
  c.p = 5e9; /* cap */
  EXPECT_EQ(EvalY(s, c), 1e9);
  c.p = -80e6; /* tension, above the cut-off at -Y0/tan(phi) = -86.6 MPa */
  EXPECT_LT(RelErr(EvalY(s, c), 50e6 - t * 80e6), 1e-12);
  c.p = -50e6 / t * (1 + 1e-9); /* beyond the cut-off */
  EXPECT_EQ(EvalY(s, c), 0.0);
  c.p = -1e9;
  EXPECT_EQ(EvalY(s, c), 0.0);
  const std::string v = ViewToString(s);
  EXPECT_NE(v.find("phi = 30"), std::string::npos) << v;
  EXPECT_NE(v.find("tension cut-off"), std::string::npos) << v;
  EXPECT_PETSC_OK(SabotStrengthDestroy(&s));

  /* -mc_slope instead of -mc_phi; slope 0 gives a constant yield */
  EXPECT_PETSC_OK(CreateFromOptions("mc2_", {{"strength_type", "mohr_coulomb"}, {"shear_modulus", "10e9"}, {"mc_Y0", "50e6"}, {"mc_slope", "0.8"}, {"mc_Ymax", "1e9"}}, &s));
  c.p = 200e6;
  EXPECT_LT(RelErr(EvalY(s, c), 50e6 + 0.8 * 200e6), 1e-14);
  EXPECT_PETSC_OK(SabotStrengthDestroy(&s));
  EXPECT_PETSC_OK(CreateFromOptions("mc3_", {{"strength_type", "mohr_coulomb"}, {"shear_modulus", "10e9"}, {"mc_Y0", "50e6"}, {"mc_slope", "0"}, {"mc_Ymax", "1e9"}}, &s));
  c.p = -5e9;
  EXPECT_EQ(EvalY(s, c), 50e6);
  EXPECT_PETSC_OK(SabotStrengthDestroy(&s));

  ExpectInputError("mc4_", Without(mc, "", {{"mc_slope", "0.5"}}), {"-mc4_mc_phi", "-mc4_mc_slope", "not both"});
  ExpectInputError("mc5_", Without(mc, "mc_phi"), {"Missing required option -mc5_mc_phi"});
  ExpectInputError("mc6_", With(mc, "mc_phi", "95"), {"-mc6_mc_phi (degrees) must be in [0, 90), got 95"});
  ExpectInputError("mc7_", With(mc, "mc_Y0", "-1e6"), {"-mc7_mc_Y0", "must be >= 0"});
  ExpectInputError("mc8_", Without(mc, "mc_Ymax"), {"Missing required option -mc8_mc_Ymax"});
}

TEST(JohnsonHolmquist, IntactFracturedAndDamage)
{
  SabotStrength s;
  EXPECT_PETSC_OK(CreateFromOptions("jh1_", kJH, &s));
  const PetscReal A = 0.96, N = 0.65, B = 0.35, M = 1.0, C = 0.009, T = 0.37e9, HEL = 14.567e9, PHEL = 5.9e9, D1 = 0.48, D2 = 0.48, SFMAX = 0.8;
  const PetscReal sHEL = 1.5 * (HEL - PHEL), Ts = T / PHEL;
  Cell            c;
  c.p    = 2e9;
  c.rate = 100;
  const PetscReal Ps = 2e9 / PHEL, fr = 1 + C * std::log(100.0);
  const PetscReal si = A * std::pow(Ps + Ts, N) * fr, sf = B * std::pow(Ps, M) * fr;
  PetscReal       Y, G;
  c.damage = 0;
  Eval(s, c, &Y, &G);
  EXPECT_LT(RelErr(Y, si * sHEL), 1e-13);
  EXPECT_EQ(G, 193e9);
  c.damage = 1;
  EXPECT_LT(RelErr(EvalY(s, c), sf * sHEL), 1e-13);
  c.damage = 0.5;
  EXPECT_LT(RelErr(EvalY(s, c), (si - 0.5 * (si - sf)) * sHEL), 1e-13);
  /* high pressure: the fractured strength is capped at SFMAX */
  c.p      = 20e9;
  c.damage = 1;
  EXPECT_GT(B * std::pow(20e9 / PHEL, M) * fr, SFMAX);
  EXPECT_LT(RelErr(EvalY(s, c), SFMAX * sHEL), 1e-14);
  /* rates below 1/s: no rate softening */
  c.p      = 2e9;
  c.damage = 0;
  c.rate   = 1e-3;
  EXPECT_LT(RelErr(EvalY(s, c), A * std::pow(Ps + Ts, N) * sHEL), 1e-13);
  /* tension: intact strength vanishes at p = -T, fractured at p <= 0 */
  c.p = -T;
  EXPECT_EQ(EvalY(s, c), 0.0);
  c.p = -0.5 * T;
  EXPECT_LT(RelErr(EvalY(s, c), A * std::pow(0.5 * Ts, N) * sHEL), 1e-12);
  c.damage = 1;
  EXPECT_EQ(EvalY(s, c), 0.0);

  /* damage increment D += deqps / (D1 (P* + T*)^D2), clipped at 1; tension fails at once */
  const PetscReal p[4] = {2e9, 2e9, -T * 1.01, 2e9}, de[4] = {0.01, 1.0, 1e-8, 0.0};
  PetscReal       dmg[4] = {0.1, 0.1, 0.0, 0.3};
  SabotStrengthState st  = {NULL, NULL, NULL, NULL, p, dmg};
  EXPECT_PETSC_OK(SabotStrengthUpdateDamage(s, 4, &st, de, dmg));
  EXPECT_LT(RelErr(dmg[0], 0.1 + 0.01 / (D1 * std::pow(Ps + Ts, D2))), 1e-14);
  EXPECT_EQ(dmg[1], 1.0);
  EXPECT_EQ(dmg[2], 1.0);
  EXPECT_EQ(dmg[3], 0.3);

  PetscReal Tm;
  EXPECT_PETSC_OK(SabotStrengthGetMeltTemperature(s, &Tm));
  EXPECT_EQ(Tm, 0.0);
  const std::string v = ViewToString(s);
  EXPECT_NE(v.find("sigma_HEL = 1.30005e+10 Pa"), std::string::npos) << v;
  EXPECT_PETSC_OK(SabotStrengthDestroy(&s));
}

/* JH-2 bulking along a prescribed damage path at a fixed state (Johnson & Holmquist 1994):
   each step releases dU = (Y(D_old)^2 - Y(D_new)^2)/(6G) and must raise (K1 mu + dp)^2 by exactly
   2 beta K1 dU. At a fixed state the dU telescope, so the end of any path from D = 0 to D = 1 is
   the closed form dp = -K1 mu + sqrt((K1 mu)^2 + 2 beta K1 (Y_i^2 - Y_f^2)/(6G)), whatever the
   steps. K1 = 200 GPa is illustrative (the polynomial EOS's K1 of a ceramic's magnitude). */
TEST(JohnsonHolmquist, BulkingEnergyBalanceOnADamagePath)
{
  const PetscReal A = 0.96, N = 0.65, B = 0.35, M = 1.0, C = 0.009, T = 0.37e9, HEL = 14.567e9, PHEL = 5.9e9, G = 193e9;
  const PetscReal sHEL = 1.5 * (HEL - PHEL), Ts = T / PHEL, K1 = 200e9;
  auto            Yex = [&](PetscReal p, PetscReal rate, PetscReal D) { /* closed form, SFMAX not reached here */
    const PetscReal Ps = p / PHEL, fr = 1 + C * std::log(std::fmax(rate, 1.0));
    const PetscReal si = Ps + Ts > 0 ? A * std::pow(Ps + Ts, N) * fr : 0, sf = Ps > 0 ? B * std::pow(Ps, M) * fr : 0;
    return std::fmax(si - D * (si - sf), 0.0) * sHEL;
  };
  for (PetscReal beta : {1.0, 0.4}) {
    SabotStrength s;
    PetscReal     b;
    EXPECT_PETSC_OK(CreateFromOptions("jhb1_", With(kJH, "jh_beta", std::to_string(beta)), &s));
    EXPECT_PETSC_OK(SabotStrengthGetBulkingFraction(s, &b));
    EXPECT_EQ(b, beta);
    /* two cells: compression (mu = 0.01, p = 2 GPa) and tension (mu = -0.0005, p = -0.1 GPa > -T) */
    const PetscReal p[2] = {2e9, -0.1e9}, rate[2] = {100, 100}, mu[2] = {0.01, -0.0005};
    for (int nsteps : {1, 7, 50}) {
      PetscReal dp[2] = {0, 0}, D[2] = {0, 0};
      for (int k = 1; k <= nsteps; ++k) {
        const PetscReal    Dn[2] = {(PetscReal)k / nsteps, (PetscReal)k / nsteps}, dp0[2] = {dp[0], dp[1]};
        SabotStrengthState st    = {NULL, NULL, rate, NULL, p, D};
        EXPECT_PETSC_OK(SabotStrengthUpdateBulking(s, 2, &st, Dn, K1, mu, dp));
        EXPECT_EQ(dp[1], 0.0) << "no bulking in tension, step " << k; /* K1 mu + dp < 0 */
        D[1] = Dn[1];
        for (int c = 0; c < 1; ++c) {
          const PetscReal dU = (std::pow(Yex(p[c], rate[c], D[c]), 2) - std::pow(Yex(p[c], rate[c], Dn[c]), 2)) / (6 * G);
          const PetscReal x0 = K1 * mu[c] + dp0[c], x1 = K1 * mu[c] + dp[c];
          EXPECT_GT(dU, 0.0);
          EXPECT_GT(dp[c], dp0[c]) << "dp must grow, cell " << c << " step " << k;
          /* the energy balance of the bulking formula, to round-off in the squares (x1^2 ~ 1e19 Pa^2 here) */
          EXPECT_LT(std::fabs((x1 * x1 - x0 * x0) - 2 * beta * K1 * dU), 1e-12 * (x1 * x1 + x0 * x0)) << "cell " << c << " step " << k;
          D[c] = Dn[c];
        }
      }
      for (int c = 0; c < 1; ++c) {
        const PetscReal Yi = Yex(p[c], rate[c], 0), Yf = Yex(p[c], rate[c], 1);
        const PetscReal dpex = -K1 * mu[c] + std::sqrt(std::pow(K1 * mu[c], 2) + 2 * beta * K1 * (Yi * Yi - Yf * Yf) / (6 * G));
        EXPECT_LT(RelErr(dp[c], dpex), 1e-11) << "beta " << beta << " cell " << c << " in " << nsteps << " steps: " << dp[c] << " vs " << dpex;
      }
      if (nsteps == 50) printf("  beta %.1f: dp after D 0 -> 1 at p = 2 GPa, mu = 0.01: %.6g Pa; at p = -0.1 GPa, mu = -5e-4: %.6g Pa\n", (double)beta, (double)dp[0], (double)dp[1]);
    }
    /* tension: the published positive root would turn K1 mu + dp = -|x| into +|x| at the first
       damage step (a tension flipped into a compression); bulking acts in compression only. A
       tension cell with an earlier increment that leaves K1 mu + dp >= 0 still bulks. */
    {
      PetscReal          dp = 0, D0 = 0, D1 = 1e-6;
      SabotStrengthState st = {NULL, NULL, &rate[1], NULL, &p[1], &D0};
      EXPECT_PETSC_OK(SabotStrengthUpdateBulking(s, 1, &st, &D1, K1, &mu[1], &dp));
      EXPECT_EQ(dp, 0.0);
      PetscReal dq = -K1 * mu[1]; /* K1 mu + dq = 0: on the boundary, bulks */
      EXPECT_PETSC_OK(SabotStrengthUpdateBulking(s, 1, &st, &D1, K1, &mu[1], &dq));
      EXPECT_GT(dq, -K1 * mu[1]);
    }
    /* no damage growth, or damage that would fall: dp is kept bitwise */
    {
      PetscReal          dp[2] = {1.5e8, 2.5e8}, D0[2] = {0.3, 0.3}, Dn[2] = {0.3, 0.2};
      SabotStrengthState st    = {NULL, NULL, rate, NULL, p, D0};
      EXPECT_PETSC_OK(SabotStrengthUpdateBulking(s, 2, &st, Dn, K1, mu, dp));
      EXPECT_EQ(dp[0], 1.5e8);
      EXPECT_EQ(dp[1], 2.5e8);
    }
    const std::string v = ViewToString(s);
    EXPECT_NE(v.find("bulking: beta = " + std::string(beta == 1.0 ? "1" : "0.4")), std::string::npos) << v;
    EXPECT_PETSC_OK(SabotStrengthDestroy(&s));
  }
  /* a damaged strength above the intact one (B large, no SFMAX: sigma_f* > sigma_i* at P* = 3) gives
     dU < 0: no bulking */
  {
    SabotStrength s;
    EXPECT_PETSC_OK(CreateFromOptions("jhb2_", With(With(Without(kJH, "jh_SFMAX"), "jh_B", "3.0"), "jh_beta", "1"), &s));
    const PetscReal    p = 3 * PHEL, rate = 1, mu = 0.05, D0 = 0, D1 = 0.5;
    PetscReal          dp = 0;
    SabotStrengthState st = {NULL, NULL, &rate, NULL, &p, &D0};
    EXPECT_PETSC_OK(SabotStrengthUpdateBulking(s, 1, &st, &D1, K1, &mu, &dp));
    EXPECT_EQ(dp, 0.0);
    EXPECT_PETSC_OK(SabotStrengthDestroy(&s));
  }
  /* beta = 0 (the default, and given explicitly): no bulking at all, dp untouched */
  for (const Options &o : {kJH, With(kJH, "jh_beta", "0")}) {
    SabotStrength s;
    PetscReal     b = -1, dp = 7.0, D0 = 0, D1 = 1;
    const PetscReal p = 2e9, rate = 100, mu = 0.01;
    EXPECT_PETSC_OK(CreateFromOptions("jhb3_", o, &s));
    EXPECT_PETSC_OK(SabotStrengthGetBulkingFraction(s, &b));
    EXPECT_EQ(b, 0.0);
    SabotStrengthState st = {NULL, NULL, &rate, NULL, &p, &D0};
    EXPECT_PETSC_OK(SabotStrengthUpdateBulking(s, 1, &st, &D1, K1, &mu, &dp));
    EXPECT_EQ(dp, 7.0);
    EXPECT_PETSC_OK(SabotStrengthDestroy(&s));
  }
  /* other models: no bulking fraction */
  {
    SabotStrength s;
    PetscReal     b = -1;
    EXPECT_PETSC_OK(CreateFromOptions("jhb4_", {{"strength_type", "elastic_plastic"}, {"shear_modulus", "27e9"}, {"yield_stress", "3e8"}}, &s));
    EXPECT_PETSC_OK(SabotStrengthGetBulkingFraction(s, &b));
    EXPECT_EQ(b, 0.0);
    EXPECT_PETSC_OK(SabotStrengthDestroy(&s));
  }
}

/* The JH-2 tensile pressure limit p >= -T (1 - D) is applied by the driver (SabotEvaluateEOS); the
   model reports it: on by default for johnson_holmquist with its T, off with -jh_tension_limit 0,
   and never for another model (the driver then leaves every other material's pressure alone). */
TEST(JohnsonHolmquist, TensionLimitGetter)
{
  struct Case {
    Options   opts;
    PetscBool has;
    PetscReal T;
  };
  const Options kEP = {{"strength_type", "elastic_plastic"}, {"shear_modulus", "27e9"}, {"yield_stress", "3e8"}};
  const std::vector<Case> cases = {
    {kJH,                                    PETSC_TRUE,  0.37e9},
    {With(kJH, "jh_tension_limit", "1"),     PETSC_TRUE,  0.37e9},
    {With(kJH, "jh_tension_limit", "true"),  PETSC_TRUE,  0.37e9},
    {With(kJH, "jh_T", "1.5e8"),             PETSC_TRUE,  1.5e8 },
    {With(kJH, "jh_T", "0"),                 PETSC_TRUE,  0.0   }, /* T = 0: no tension at all */
    {With(kJH, "jh_tension_limit", "0"),     PETSC_FALSE, 0.0   },
    {With(kJH, "jh_tension_limit", "false"), PETSC_FALSE, 0.0   },
    {kEP,                                    PETSC_FALSE, 0.0   },
    {{},                                     PETSC_FALSE, 0.0   }, /* none */
  };
  int k = 0;
  for (const Case &c : cases) {
    SabotStrength s;
    PetscBool     has = c.has ? PETSC_FALSE : PETSC_TRUE; /* the opposite of what is expected */
    PetscReal     T   = -1;
    EXPECT_PETSC_OK(CreateFromOptions("jht" + std::to_string(k++) + "_", c.opts, &s));
    EXPECT_PETSC_OK(SabotStrengthGetTensionLimit(s, &has, &T));
    EXPECT_EQ(has, c.has) << "case " << k - 1;
    EXPECT_EQ(T, c.T) << "case " << k - 1;
    EXPECT_PETSC_OK(SabotStrengthDestroy(&s));
  }
  /* a johnson_holmquist object set to another type forgets its limit */
  {
    SabotStrength s;
    PetscBool     has = PETSC_FALSE;
    PetscReal     T   = -1;
    EXPECT_PETSC_OK(CreateFromOptions("jhtr_", kJH, &s));
    EXPECT_PETSC_OK(SabotStrengthGetTensionLimit(s, &has, &T));
    EXPECT_TRUE(has);
    EXPECT_PETSC_OK(SabotStrengthSetType(s, "elastic"));
    EXPECT_PETSC_OK(SabotStrengthGetTensionLimit(s, &has, &T));
    EXPECT_FALSE(has);
    EXPECT_EQ(T, 0.0);
    EXPECT_PETSC_OK(SabotStrengthDestroy(&s));
  }
}

TEST(JohnsonHolmquist, OptionErrors)
{
  ExpectInputError("jh5_", With(kJH, "jh_beta", "1.5"), {"-jh5_jh_beta", "must be in [0, 1], got 1.5"});
  ExpectInputError("jh6_", With(kJH, "jh_beta", "-0.1"), {"-jh6_jh_beta", "must be in [0, 1]"});
  ExpectInputError("jh2_", Without(kJH, "jh_D1"), {"Missing required option -jh2_jh_D1"});
  ExpectInputError("jh3_", With(kJH, "jh_HEL", "5e9"), {"-jh3_jh_HEL", "must be > -jh3_jh_PHEL"});
  ExpectInputError("jh4_", With(kJH, "jh_T", "-1e6"), {"-jh4_jh_T", "must be >= 0"});
}

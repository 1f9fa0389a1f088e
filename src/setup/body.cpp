/* Problem set-up: bodies inserted in order (later bodies overwrite earlier ones), each with a shape,
   a material, a thermodynamic state and a velocity field; volume fractions by sub-cell sampling
   (weighted by r in axisymmetric geometry); a Sedov energy source. */
#include <sabot/sabotimpl.h>
#include <array>

const char *const SabotShapes[] = {"all", "box", "sphere", "cylinder", "plate", "rod", "SabotShape", "SABOT_SHAPE_", NULL};
const char *const SabotNoses[]  = {"flat", "hemispherical", "ogive", "SabotNose", "SABOT_NOSE_", NULL};

/* Rotate v by angle (degrees) about the unit axis k (Rodrigues' formula). */
static void Rotate(PetscReal v[3], const PetscReal k[3], PetscReal deg)
{
  const PetscReal a = deg * PETSC_PI / 180, c = PetscCosReal(a), sn = PetscSinReal(a);
  const PetscReal kv = k[0] * v[0] + k[1] * v[1] + k[2] * v[2];
  const PetscReal x[3] = {k[1] * v[2] - k[2] * v[1], k[2] * v[0] - k[0] * v[2], k[0] * v[1] - k[1] * v[0]};
  for (PetscInt d = 0; d < 3; d++) v[d] = v[d] * c + x[d] * sn + k[d] * kv * (1 - c);
}

static PetscErrorCode Normalize(MPI_Comm comm, PetscReal v[3], const char opt[])
{
  PetscFunctionBegin;
  PetscReal nrm = PetscSqrtReal(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  PetscCheck(nrm > 0, comm, PETSC_ERR_USER_INPUT, "%s must be a non-zero vector", opt);
  for (PetscInt d = 0; d < 3; d++) v[d] /= nrm;
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotBodiesSetFromOptions(Sabot s)
{
  char     *names[64];
  PetscInt  n = 64;
  PetscBool flg;

  PetscFunctionBegin;
  PetscOptionsBegin(s->comm, NULL, "Bodies", "Sabot");
  PetscCall(PetscOptionsStringArray("-sabot_bodies", "Comma-separated body names, inserted in order (later overwrite earlier); each reads its options under the prefix <name>_", "Sabot", names, &n, &flg));
  PetscCall(PetscOptionsReal("-sabot_sedov_energy", "Energy deposited at -sabot_sedov_center, J (per unit length in 2D planar, per unit area in 1D planar)", "Sabot", s->sedov_energy, &s->sedov_energy, NULL));
  PetscCall(PetscOptionsReal("-sabot_sedov_radius", "Radius of the energy deposit, m (0: the cell containing the centre)", "Sabot", s->sedov_radius, &s->sedov_radius, NULL));
  {
    PetscInt nc = 3;
    PetscCall(PetscOptionsRealArray("-sabot_sedov_center", "Centre of the energy deposit, m", "Sabot", s->sedov_center, &nc, NULL));
  }
  PetscCall(PetscOptionsInt("-sabot_subcell", "Sub-cell samples per direction for the volume fractions of bodies", "Sabot", s->subcell, &s->subcell, NULL));
  PetscOptionsEnd();
  PetscCheck(flg && n > 0, s->comm, PETSC_ERR_USER_INPUT, "Missing required option -sabot_bodies (comma-separated body names; e.g. -sabot_bodies gas -gas_shape all -gas_material air -gas_density 1 -gas_pressure 1e5)");
  PetscCheck(s->subcell >= 1, s->comm, PETSC_ERR_USER_INPUT, "-sabot_subcell must be >= 1, got %" PetscInt_FMT, s->subcell);
  PetscCheck(s->sedov_energy >= 0 && s->sedov_radius >= 0, s->comm, PETSC_ERR_USER_INPUT, "-sabot_sedov_energy and -sabot_sedov_radius must be >= 0");
  s->body.resize(n);
  for (PetscInt k = 0; k < n; k++) {
    SabotBody &B = s->body[k];
    char       prefix[128], mname[128] = "";
    PetscInt   nv;
    PetscReal  pressure = 0;
    PetscBool  hasp = PETSC_FALSE, hase = PETSC_FALSE, hasr = PETSC_FALSE, hasm, has_w = PETSC_FALSE;
    PetscBool  has_lo = PETSC_FALSE, has_hi = PETSC_FALSE, has_c = PETSC_FALSE, has_rad = PETSC_FALSE, has_len = PETSC_FALSE, has_eps = PETSC_FALSE;
    B.name = names[k];
    PetscCall(PetscFree(names[k]));
    PetscCall(PetscSNPrintf(prefix, sizeof(prefix), "%s_", B.name.c_str()));
    PetscOptionsBegin(s->comm, prefix, "Body", "Sabot");
    PetscCall(PetscOptionsEnum("-shape", "Shape of the body", "Sabot", SabotShapes, (PetscEnum)B.shape, (PetscEnum *)&B.shape, NULL));
    PetscCall(PetscOptionsString("-material", "Material of the body (one of -sabot_materials)", "Sabot", mname, mname, sizeof(mname), &hasm));
    PetscCall(PetscOptionsReal("-density", "Density, kg/m^3 (default: the EOS reference density)", "Sabot", B.density, &B.density, &hasr));
    PetscCall(PetscOptionsReal("-sie", "Specific internal energy, J/kg", "Sabot", B.sie, &B.sie, &hase));
    PetscCall(PetscOptionsReal("-pressure", "Pressure, Pa (sets the specific internal energy through the EOS)", "Sabot", pressure, &pressure, &hasp));
    nv = 3;
    PetscCall(PetscOptionsRealArray("-velocity", "Velocity vector, m/s", "Sabot", B.velocity, &nv, NULL));
    PetscCall(PetscOptionsReal("-radial_velocity", "Velocity along the direction from -center, m/s (negative: converging)", "Sabot", B.radial_velocity, &B.radial_velocity, NULL));
    nv = 3;
    PetscCall(PetscOptionsRealArray("-angular_velocity", "Rigid rotation wx,wy,wz about -center, rad/s (lab frame; adds omega x (x - center) to -velocity; 2D planar: about z only; not in 1D or r-z)", "Sabot", B.angular_velocity, &nv, &has_w));
    nv = 6;
    PetscCall(PetscOptionsRealArray("-stress_deviator", "Initial deviatoric stress sxx,syy,szz,sxy,syz,szx, Pa (tension positive; must be traceless; needs a material with strength; beyond the yield surface it is returned onto it at set-up)", "Sabot", B.stress_deviator, &nv, &B.has_stress_deviator));
    PetscCheck(!B.has_stress_deviator || nv == 6, s->comm, PETSC_ERR_USER_INPUT, "-%sstress_deviator needs six values sxx,syy,szz,sxy,syz,szx (Pa), got %" PetscInt_FMT, prefix, nv);
    PetscCall(PetscOptionsReal("-plastic_strain", "Initial equivalent plastic strain of the body's material (a cold-worked or pre-strained part: the hardening models start from it; needs a material with strength)", "Sabot", B.plastic_strain, &B.plastic_strain, &has_eps));
    nv = 3;
    PetscCall(PetscOptionsRealArray("-center", "Centre (sphere), base centre (cylinder, rod), mid-plane point (plate), and the centre of -angular_velocity, m", "Sabot", B.center, &nv, &has_c));
    nv = 3;
    PetscCall(PetscOptionsRealArray("-lo", "Low corner of a box, m", "Sabot", B.lo, &nv, &has_lo));
    nv = 3;
    PetscCall(PetscOptionsRealArray("-hi", "High corner of a box, m", "Sabot", B.hi, &nv, &has_hi));
    PetscCall(PetscOptionsReal("-radius", "Radius of a sphere or cylinder, m", "Sabot", B.radius, &B.radius, &has_rad));
    PetscCall(PetscOptionsReal("-length", "Length of a cylinder along its axis, m", "Sabot", B.length, &B.length, &has_len));
    nv = 3;
    PetscCall(PetscOptionsRealArray("-axis", "Axis of a cylinder or rod (towards the nose), normal of a plate", "Sabot", B.axis, &nv, NULL));
    PetscCall(PetscOptionsBool("-slip_correction", "Seed EQ 1: raise the density by ((R + w_sl/2)/R)^2 (R = -radius, w_sl = -sabot_slide_slip_width) for the tunnel the slip layer widens", "Sabot", B.slip_correction, &B.slip_correction, NULL));
    PetscCall(PetscOptionsReal("-thickness", "Thickness of a plate along its normal, m", "Sabot", B.thickness, &B.thickness, NULL));
    PetscCall(PetscOptionsEnum("-nose", "Nose of a rod (at the +axis end)", "Sabot", SabotNoses, (PetscEnum)B.nose, (PetscEnum *)&B.nose, NULL));
    PetscCall(PetscOptionsReal("-crh", "Ogive nose: caliber-radius-head, ogive radius over rod diameter (>= 0.5)", "Sabot", B.crh, &B.crh, NULL));
    PetscCall(PetscOptionsReal("-yaw", "Yaw: rotation of the body axis (not the velocity) about -rotation_axis, degrees", "Sabot", B.yaw, &B.yaw, NULL));
    PetscCall(PetscOptionsReal("-obliquity", "Obliquity: rotation of the body axis and its velocity about -rotation_axis, degrees", "Sabot", B.obliquity, &B.obliquity, NULL));
    nv = 3;
    PetscCall(PetscOptionsRealArray("-rotation_axis", "Axis of the yaw and obliquity rotations (default z: in the x-y plane)", "Sabot", B.rotation_axis, &nv, NULL));
    PetscOptionsEnd();
    PetscCheck(hasm, s->comm, PETSC_ERR_USER_INPUT, "Body '%s' has no material: give -%smaterial (one of -sabot_materials)", B.name.c_str(), prefix);
    PetscCall(SabotFindMaterial(s, mname, &B.material));
    if (B.material < 0) {
      std::string list;
      for (auto &m : s->mat) list += (list.empty() ? "" : ", ") + m.name;
      SETERRQ(s->comm, PETSC_ERR_USER_INPUT, "-%smaterial %s is not a material of -sabot_materials (%s)", prefix, mname, list.c_str());
    }
    if (!hasr) PetscCall(SabotEOSGetReferenceDensity(s->mat[B.material].eos, &B.density));
    PetscCheck(B.density > 0, s->comm, PETSC_ERR_USER_INPUT, "-%sdensity must be > 0 kg/m^3 (got %g; a gas has no reference density, so give it)", prefix, (double)B.density);
    PetscCheck(!(hasp && hase), s->comm, PETSC_ERR_USER_INPUT, "Give either -%spressure or -%ssie, not both", prefix, prefix);
    if (hasp) PetscCall(SabotEOSSolveEnergy(s->mat[B.material].eos, B.density, pressure, &B.sie));
    if (has_w) {
      const PetscReal *w = B.angular_velocity;
      const PetscBool  rz = (PetscBool)(s->geometry != SABOT_GEOM_PLANAR);
      PetscCheck(s->dim > 1 && !rz, s->comm, PETSC_ERR_USER_INPUT, "-%sangular_velocity needs 2D planar or 3D (in 1D there is no rotation, in %s geometry a spin about the axis would be a swirl velocity sabot does not carry)", prefix, SabotGeometries[s->geometry]);
      PetscCheck(s->dim == 3 || (w[0] == 0 && w[1] == 0), s->comm, PETSC_ERR_USER_INPUT, "-%sangular_velocity in 2D planar: only the spin about z, give 0,0,wz (got %g,%g,%g rad/s)", prefix, (double)w[0], (double)w[1], (double)w[2]);
    }
    if (has_eps) {
      PetscCheck(B.plastic_strain >= 0, s->comm, PETSC_ERR_USER_INPUT, "-%splastic_strain must be >= 0, got %g", prefix, (double)B.plastic_strain);
      PetscCheck(s->mat[B.material].has_strength, s->comm, PETSC_ERR_USER_INPUT, "-%splastic_strain: material %s has no strength (-%s_strength_type none): it carries no plastic strain", prefix, s->mat[B.material].name.c_str(), s->mat[B.material].name.c_str());
    }
    if (B.has_stress_deviator) {
      PetscReal *sd = B.stress_deviator, nrm = 0;
      for (PetscInt c = 0; c < 6; c++) nrm += (c < 3 ? 1 : 2) * sd[c] * sd[c];
      nrm = PetscSqrtReal(nrm);
      const PetscReal tr = sd[0] + sd[1] + sd[2];
      PetscCheck(s->mat[B.material].has_strength, s->comm, PETSC_ERR_USER_INPUT, "-%sstress_deviator: material %s has no strength (-%s_strength_type none): it carries no deviatoric stress", prefix, s->mat[B.material].name.c_str(), s->mat[B.material].name.c_str());
      PetscCheck(PetscAbsReal(tr) <= 1e-10 * nrm, s->comm, PETSC_ERR_USER_INPUT, "-%sstress_deviator must be traceless (sxx + syy + szz = 0; the pressure comes from the EOS through -%sdensity, -%ssie or -%spressure): got sxx + syy + szz = %g Pa", prefix, prefix, prefix, prefix, (double)tr);
      for (PetscInt c = 0; c < 3; c++) sd[c] -= tr / 3; /* exactly traceless */
      PetscCheck(s->dim == 3 || (sd[4] == 0 && sd[5] == 0), s->comm, PETSC_ERR_USER_INPUT, "-%sstress_deviator: syz and szx must be 0 in %" PetscInt_FMT "D (the plane or r-z section carries only xx, yy, zz, xy)", prefix, s->dim);
      PetscCheck(s->dim >= 2 || sd[3] == 0, s->comm, PETSC_ERR_USER_INPUT, "-%sstress_deviator: in 1D only sxx, syy, szz (give sxy = syz = szx = 0)", prefix);
    }
    switch (B.shape) {
    case SABOT_SHAPE_BOX:
      PetscCheck(has_lo && has_hi, s->comm, PETSC_ERR_USER_INPUT, "Body '%s' is a box: give -%slo and -%shi (corners, m)", B.name.c_str(), prefix, prefix);
      for (PetscInt d = 0; d < s->dim; d++) PetscCheck(B.hi[d] > B.lo[d], s->comm, PETSC_ERR_USER_INPUT, "-%shi must exceed -%slo in every direction", prefix, prefix);
      break;
    case SABOT_SHAPE_SPHERE:
      PetscCheck(has_c && has_rad && B.radius > 0, s->comm, PETSC_ERR_USER_INPUT, "Body '%s' is a sphere: give -%scenter and -%sradius > 0", B.name.c_str(), prefix, prefix);
      break;
    case SABOT_SHAPE_CYLINDER:
    case SABOT_SHAPE_ROD:
      PetscCheck(has_c && has_rad && has_len && B.radius > 0 && B.length > 0, s->comm, PETSC_ERR_USER_INPUT, "Body '%s' is a %s: give -%scenter (centre of the tail end), -%sradius > 0, -%slength > 0 (overall) and -%saxis", B.name.c_str(), SabotShapes[B.shape], prefix, prefix, prefix, prefix);
      break;
    case SABOT_SHAPE_PLATE:
      PetscCheck(has_c && B.thickness > 0, s->comm, PETSC_ERR_USER_INPUT, "Body '%s' is a plate: give -%scenter (mid-plane point), -%sthickness > 0, -%saxis (normal) and optionally -%sradius (0: unbounded)", B.name.c_str(), prefix, prefix, prefix, prefix);
      break;
    default:
      break;
    }
    {
      char opt[160];
      PetscCall(PetscSNPrintf(opt, sizeof(opt), "-%saxis", prefix));
      PetscCall(Normalize(s->comm, B.axis, opt));
      PetscCall(PetscSNPrintf(opt, sizeof(opt), "-%srotation_axis", prefix));
      PetscCall(Normalize(s->comm, B.rotation_axis, opt));
    }
    if (B.obliquity != 0) {
      Rotate(B.axis, B.rotation_axis, B.obliquity);
      Rotate(B.velocity, B.rotation_axis, B.obliquity);
    }
    if (B.yaw != 0) Rotate(B.axis, B.rotation_axis, B.yaw);
    if (B.shape == SABOT_SHAPE_ROD) {
      PetscCheck(B.nose != SABOT_NOSE_OGIVE || B.crh >= 0.5, s->comm, PETSC_ERR_USER_INPUT, "-%scrh must be >= 0.5 for an ogive nose (0.5 is hemispherical), got %g", prefix, (double)B.crh);
      if (B.nose == SABOT_NOSE_HEMISPHERICAL) B.nose_length = B.radius;
      else if (B.nose == SABOT_NOSE_OGIVE) B.nose_length = B.radius * PetscSqrtReal(4 * B.crh - 1); /* tangent ogive */
      PetscCheck(B.nose_length <= B.length, s->comm, PETSC_ERR_USER_INPUT, "Rod '%s': the nose (%g m) is longer than -%slength %g m", B.name.c_str(), (double)B.nose_length, prefix, (double)B.length);
    }
    switch (B.shape) {
    default:
      break;
    }
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

static inline PetscBool Inside(const SabotBody &B, const PetscReal x[3])
{
  switch (B.shape) {
  case SABOT_SHAPE_ALL:
    return PETSC_TRUE;
  case SABOT_SHAPE_BOX:
    for (PetscInt d = 0; d < 3; d++)
      if ((B.hi[d] > B.lo[d]) && (x[d] < B.lo[d] || x[d] > B.hi[d])) return PETSC_FALSE;
    return PETSC_TRUE;
  case SABOT_SHAPE_SPHERE: {
    PetscReal r2 = 0;
    for (PetscInt d = 0; d < 3; d++) r2 += (x[d] - B.center[d]) * (x[d] - B.center[d]);
    return (PetscBool)(r2 <= B.radius * B.radius);
  }
  case SABOT_SHAPE_CYLINDER: {
    PetscReal a = 0, r2 = 0, v[3];
    for (PetscInt d = 0; d < 3; d++) {
      v[d] = x[d] - B.center[d];
      a += v[d] * B.axis[d];
    }
    if (a < 0 || a > B.length) return PETSC_FALSE;
    for (PetscInt d = 0; d < 3; d++) r2 += (v[d] - a * B.axis[d]) * (v[d] - a * B.axis[d]);
    return (PetscBool)(r2 <= B.radius * B.radius);
  }
  case SABOT_SHAPE_PLATE: {
    PetscReal a = 0, r2 = 0, v[3];
    for (PetscInt d = 0; d < 3; d++) {
      v[d] = x[d] - B.center[d];
      a += v[d] * B.axis[d];
    }
    if (PetscAbsReal(a) > 0.5 * B.thickness) return PETSC_FALSE;
    if (B.radius <= 0) return PETSC_TRUE;
    for (PetscInt d = 0; d < 3; d++) r2 += (v[d] - a * B.axis[d]) * (v[d] - a * B.axis[d]);
    return (PetscBool)(r2 <= B.radius * B.radius);
  }
  case SABOT_SHAPE_ROD: { /* shank from the tail (a = 0) to the nose, nose at a = length */
    PetscReal a = 0, r2 = 0, v[3];
    for (PetscInt d = 0; d < 3; d++) {
      v[d] = x[d] - B.center[d];
      a += v[d] * B.axis[d];
    }
    if (a < 0 || a > B.length) return PETSC_FALSE;
    for (PetscInt d = 0; d < 3; d++) r2 += (v[d] - a * B.axis[d]) * (v[d] - a * B.axis[d]);
    const PetscReal z = a - (B.length - B.nose_length); /* distance into the nose */
    if (z <= 0) return (PetscBool)(r2 <= B.radius * B.radius);
    if (B.nose == SABOT_NOSE_HEMISPHERICAL) return (PetscBool)(r2 + z * z <= B.radius * B.radius);
    /* tangent ogive of radius S = 2 crh R: local radius sqrt(S^2 - z^2) - (S - R) */
    const PetscReal S = 2 * B.crh * B.radius, rl = PetscSqrtReal(PetscMax(S * S - z * z, 0.0)) - (S - B.radius);
    return (PetscBool)(rl > 0 && r2 <= rl * rl);
  }
  }
  return PETSC_FALSE;
}

/* The last body containing x, or -1: among the bodies that can reach the region being sampled
   (cand, in increasing order; see Candidates), which gives the same answer as all of them. */
static inline PetscInt Owner(const Sabot s, const PetscReal x[3], const std::vector<PetscInt> &cand)
{
  for (PetscInt q = (PetscInt)cand.size() - 1; q >= 0; q--)
    if (Inside(s->body[cand[q]], x)) return cand[q];
  return -1;
}

/* The bodies whose bounding box (bb: lo[3], hi[3] per body, conservative) meets the region [a, e]
   in the grid's directions, in increasing order. */
static inline void Candidates(const Sabot s, const std::vector<std::array<PetscReal, 6>> &bb, const PetscReal a[3], const PetscReal e[3], std::vector<PetscInt> &cand)
{
  cand.clear();
  for (PetscInt q = 0; q < (PetscInt)bb.size(); q++) {
    PetscBool meets = PETSC_TRUE;
    for (PetscInt d = 0; d < s->dim && meets; d++)
      if (bb[q][3 + d] < a[d] || bb[q][d] > e[d]) meets = PETSC_FALSE;
    if (meets) cand.push_back(q);
  }
}

static inline PetscReal BodyVelocity(const SabotBody &B, PetscInt c, const PetscReal x[3], PetscInt dim)
{
  PetscReal v = B.velocity[c];
  { /* rigid rotation: (omega x r)_c, r = x - center (x beyond dim is 0) */
    const PetscReal *w = B.angular_velocity;
    const PetscInt   a = (c + 1) % 3, e = (c + 2) % 3;
    if (w[a] != 0 || w[e] != 0) v += w[a] * (x[e] - B.center[e]) - w[e] * (x[a] - B.center[a]);
  }
  if (B.radial_velocity != 0) {
    PetscReal r2 = 0;
    for (PetscInt d = 0; d < dim; d++) r2 += (x[d] - B.center[d]) * (x[d] - B.center[d]);
    if (r2 > 0) v += B.radial_velocity * (x[c] - B.center[c]) / PetscSqrtReal(r2);
  }
  return v;
}

/* Sample points of the region [a, b] (per direction) into fn(x, weight). */
template <class F>
static void Sample(const Sabot s, const PetscReal a[3], const PetscReal b[3], F fn)
{
  const PetscInt  ns = s->subcell, dim = s->dim;
  const PetscBool rweight = (PetscBool)(s->geometry != SABOT_GEOM_PLANAR);
  const PetscInt  n1 = dim > 1 ? ns : 1, n2 = dim > 2 ? ns : 1;
  for (PetscInt k = 0; k < n2; k++)
    for (PetscInt j = 0; j < n1; j++)
      for (PetscInt i = 0; i < ns; i++) {
        const PetscInt I[3] = {i, j, k};
        PetscReal      x[3] = {0, 0, 0};
        for (PetscInt d = 0; d < dim; d++) x[d] = a[d] + (b[d] - a[d]) * (I[d] + 0.5) / ns;
        PetscReal w = 1;
        if (rweight) w = (s->geometry == SABOT_GEOM_SPHERICAL) ? x[0] * x[0] : PetscAbsReal(x[0]);
        fn(x, w);
      }
}

PetscErrorCode SabotInitialize(Sabot s)
{
  const SabotBox &b = s->box;
  const PetscInt  dim = s->dim, nm = (PetscInt)s->mat.size(), nb = (PetscInt)s->body.size(), g = SABOT_GHOST;
  PetscInt        lo[3], hi[3];
  const PetscScalar *V;
  SabotMatState ms;
  auto         &vf = ms.vf, &rho = ms.rho, &sie = ms.sie;
  std::vector<PetscReal>     frac(nb), Vm(nm), Mm(nm), Em(nm);
  std::vector<PetscInt>      touched(nb, 0);
  PetscBool                  uncovered = PETSC_FALSE;

  std::vector<std::array<PetscReal, 6>> bbox(nb); /* each body's bounding box (lo, hi), m: a conservative one */
  std::vector<PetscInt>                 cand;

  PetscFunctionBegin;
  /* every body must touch the grid */
  for (PetscInt k = 0; k < nb; k++) {
    const SabotBody &B = s->body[k];
    PetscReal        blo[3], bhi[3];
    for (PetscInt d = 0; d < dim; d++) {
      switch (B.shape) {
      case SABOT_SHAPE_BOX:
        blo[d] = B.lo[d];
        bhi[d] = B.hi[d];
        if (!(B.hi[d] > B.lo[d])) { /* no extent given in d: unbounded there (as Inside) */
          blo[d] = PETSC_MIN_REAL;
          bhi[d] = PETSC_MAX_REAL;
        }
        break;
      case SABOT_SHAPE_SPHERE:
        blo[d] = B.center[d] - B.radius;
        bhi[d] = B.center[d] + B.radius;
        break;
      case SABOT_SHAPE_CYLINDER:
      case SABOT_SHAPE_ROD: {
        PetscReal e0 = B.center[d], e1 = B.center[d] + B.length * B.axis[d];
        blo[d] = PetscMin(e0, e1) - B.radius;
        bhi[d] = PetscMax(e0, e1) + B.radius;
      } break;
      case SABOT_SHAPE_PLATE:
        if (B.radius > 0) {
          blo[d] = B.center[d] - B.radius - B.thickness;
          bhi[d] = B.center[d] + B.radius + B.thickness;
        } else if (PetscAbsReal(B.axis[d]) > 1 - 1e-12) {
          blo[d] = B.center[d] - 0.5 * B.thickness;
          bhi[d] = B.center[d] + 0.5 * B.thickness;
        } else {
          blo[d] = s->axis[d].lo;
          bhi[d] = s->axis[d].hi;
        }
        break;
      default:
        blo[d] = s->axis[d].lo;
        bhi[d] = s->axis[d].hi;
      }
      /* for the sampling filter: what reaches the grid's whole extent reaches beyond it too (the
         ghost half-cells beyond a periodic boundary are sampled) */
      const PetscBool whole = (PetscBool)(blo[d] <= s->axis[d].lo && bhi[d] >= s->axis[d].hi);
      bbox[k][d]     = whole ? PETSC_MIN_REAL : blo[d];
      bbox[k][3 + d] = whole ? PETSC_MAX_REAL : bhi[d];
      PetscCheck(bhi[d] > s->axis[d].lo && blo[d] < s->axis[d].hi, s->comm, PETSC_ERR_USER_INPUT, "Body '%s' lies entirely outside the grid in direction %" PetscInt_FMT " (body %g..%g m, grid %g..%g m): check -%s_center/-%s_lo/-%s_hi", B.name.c_str(), d, (double)blo[d], (double)bhi[d], (double)s->axis[d].lo, (double)s->axis[d].hi, B.name.c_str(), B.name.c_str(), B.name.c_str());
    }
  }
  PetscCall(VecGetArrayRead(s->f.vol, &V));
  PetscCall(SabotMatStateGet(s, &ms));
  PetscScalar *sdev[6] = {NULL, NULL, NULL, NULL, NULL, NULL};
  for (PetscInt c = 0; c < 6; c++)
    if (s->f.s[c]) PetscCall(VecGetArray(s->f.s[c], &sdev[c]));
  std::vector<PetscScalar *> eps(nm, NULL);
  std::vector<PetscReal>     Pm(nm);
  for (PetscInt m = 0; m < nm; m++)
    if (s->strength && s->f.eqps[m]) PetscCall(VecGetArray(s->f.eqps[m], &eps[m]));
  SabotOwnedRange(b, lo, hi);
  SabotForBox(b, lo, hi, [&](PetscInt i, PetscInt j, PetscInt k, PetscInt o) {
    const PetscInt I[3] = {i, j, k};
    PetscReal      a[3] = {0, 0, 0}, c[3] = {0, 0, 0}, wsum = 0;
    for (PetscInt d = 0; d < dim; d++) {
      a[d] = s->axis[d].xf[I[d] + g];
      c[d] = s->axis[d].xf[I[d] + 1 + g];
    }
    std::fill(frac.begin(), frac.end(), 0.0);
    Candidates(s, bbox, a, c, cand);
    Sample(s, a, c, [&](const PetscReal x[3], PetscReal w) {
      PetscInt ob = Owner(s, x, cand);
      if (ob >= 0) frac[ob] += w;
      wsum += w;
      for (PetscInt q : cand)
        if (!touched[q] && Inside(s->body[q], x)) touched[q] = 1;
    });
    std::fill(Vm.begin(), Vm.end(), 0.0);
    std::fill(Mm.begin(), Mm.end(), 0.0);
    std::fill(Em.begin(), Em.end(), 0.0);
    std::fill(Pm.begin(), Pm.end(), 0.0);
    PetscReal              cover = 0;
    for (PetscInt q = 0; q < nb; q++) {
      const SabotBody &B = s->body[q];
      const PetscReal  f = frac[q] / wsum;
      if (f == 0) continue;
      cover += f;
      Vm[B.material] += f;
      Mm[B.material] += f * B.density;
      Em[B.material] += f * B.density * B.sie;
      Pm[B.material] += f * B.density * B.plastic_strain;
    }
    if (cover < 1e-12) uncovered = PETSC_TRUE;
    for (PetscInt m = 0; m < nm; m++) { /* what no body covers is void */
      vf[m][o]  = Vm[m];
      rho[m][o] = Vm[m] > 0 ? Mm[m] / Vm[m] : 0;
      sie[m][o] = Mm[m] > 0 ? Em[m] / Mm[m] : 0;
      if (eps[m]) eps[m][o] = Mm[m] > 0 ? Pm[m] / Mm[m] : 0; /* mass-weighted, as it is remapped */
    }
    if (s->strength) { /* the cell's deviator: the mean over its strength-bearing bodies' volume */
      PetscReal sv[6] = {0, 0, 0, 0, 0, 0}, fs = 0;
      for (PetscInt q = 0; q < nb; q++) {
        const SabotBody &B = s->body[q];
        const PetscReal  f = frac[q] / wsum;
        if (f == 0 || !s->mat[B.material].has_strength) continue;
        fs += f;
        if (B.has_stress_deviator)
          for (PetscInt c = 0; c < 6; c++) sv[c] += f * B.stress_deviator[c];
      }
      for (PetscInt c = 0; c < 6; c++)
        if (sdev[c]) sdev[c][o] = fs > 0 ? sv[c] / fs : 0;
    }
  });
  for (PetscInt c = 0; c < 6; c++)
    if (sdev[c]) PetscCall(VecRestoreArray(s->f.s[c], &sdev[c]));
  for (PetscInt m = 0; m < nm; m++)
    if (eps[m]) PetscCall(VecRestoreArray(s->f.eqps[m], &eps[m]));
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, touched.data(), (PetscMPIInt)nb, MPIU_INT, MPI_MAX, s->comm));
  for (PetscInt q = 0; q < nb; q++)
    PetscCheck(touched[q], s->comm, PETSC_ERR_USER_INPUT, "Body '%s' lies outside the grid: it covers no cell (no sub-cell sample falls inside it); check its position and size (-%s_center, -%s_radius, -%s_lo, -%s_hi)", s->body[q].name.c_str(), s->body[q].name.c_str(), s->body[q].name.c_str(), s->body[q].name.c_str(), s->body[q].name.c_str());
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, &uncovered, 1, MPIU_BOOL, MPI_LOR, s->comm));
  if (uncovered) PetscCall(PetscInfo(NULL, "Some cells hold only void\n"));

  /* Sedov source: spread over the cells whose centres lie within the radius, by volume. The
     deposit volume is summed over the global index range in one fixed order on every rank, so
     the fields do not depend on the decomposition. */
  if (s->sedov_energy > 0) {
    PetscInt glo[3] = {0, 0, 0}, ghi[3] = {1, 1, 1};
    for (PetscInt d = 0; d < dim; d++) ghi[d] = s->axis[d].n;
    auto in = [&](PetscInt i, PetscInt j, PetscInt k) {
      const PetscInt I[3] = {i, j, k};
      if (s->sedov_radius > 0) {
        PetscReal r2 = 0;
        for (PetscInt d = 0; d < dim; d++) {
          PetscReal dx = s->axis[d].xc[I[d] + g] - s->sedov_center[d];
          r2 += dx * dx;
        }
        return r2 <= s->sedov_radius * s->sedov_radius;
      }
      for (PetscInt d = 0; d < dim; d++) {
        const PetscReal x0 = s->axis[d].xf[I[d] + g], x1 = s->axis[d].xf[I[d] + 1 + g], c = s->sedov_center[d];
        if (!(c >= x0 && (c < x1 || (I[d] == s->axis[d].n - 1 && c <= x1)))) return false;
      }
      return true;
    };
    PetscReal Vs = 0;
    for (PetscInt k = glo[2]; k < ghi[2]; k++)
      for (PetscInt j = glo[1]; j < ghi[1]; j++)
        for (PetscInt i = glo[0]; i < ghi[0]; i++)
          if (in(i, j, k)) Vs += s->axis[0].cm[i + g] * s->axis[1].cm[j + g] * s->axis[2].cm[k + g];
    PetscCheck(Vs > 0, s->comm, PETSC_ERR_USER_INPUT, "-sabot_sedov_center lies outside the grid");
    SabotForBox(b, lo, hi, [&](PetscInt i, PetscInt j, PetscInt k, PetscInt o) {
      if (!in(i, j, k)) return;
      PetscReal M = 0;
      for (PetscInt m = 0; m < nm; m++) M += vf[m][o] * rho[m][o] * V[o];
      for (PetscInt m = 0; m < nm; m++)
        if (rho[m][o] > 0) sie[m][o] += s->sedov_energy * V[o] / Vs / M;
    });
  }
  PetscCall(VecRestoreArrayRead(s->f.vol, &V));
  PetscCall(SabotMatStateRestore(s, &ms));

  /* face velocities: the control volume of a face is half of each neighbouring cell, each half
     holding its share of its cell's mass (as the remap and the accelerations count it, SabotFaceMass:
     half, or on a radial axis the half's measure). So: the
     density-weighted velocity over each half, or the cell's own mean velocity where its material
     lies entirely in the other half, weighted by the cells' masses. */
  for (PetscInt c = 0; c < dim; c++) {
    PetscScalar     *u;
    const SabotAxis &ax = s->axis[c];
    PetscCall(VecGetArray(s->f.u[c], &u));
    SabotForBox(b, lo, hi, [&](PetscInt i, PetscInt j, PetscInt k, PetscInt o) {
      const PetscInt  I[3] = {i, j, k};
      const PetscBool wall = (PetscBool)(ax.bc[0] != SABOT_BC_PERIODIC && I[c] == 0);
      PetscReal       num = 0, den = 0;
      for (PetscInt side = wall ? 1 : 0; side < 2; side++) { /* 0: the cell below the face, 1: above */
        const PetscInt ic = I[c] - 1 + side;
        PetscReal      a[3] = {0, 0, 0}, e[3] = {0, 0, 0}, nF = 0, dF = 0, wF = 0, nH = 0, dH = 0;
        for (PetscInt d = 0; d < dim; d++) {
          a[d] = s->axis[d].xf[I[d] + g];
          e[d] = s->axis[d].xf[I[d] + 1 + g];
        }
        a[c] = ax.xf[ic + g];
        e[c] = ax.xf[ic + 1 + g];
        Candidates(s, bbox, a, e, cand);
        Sample(s, a, e, [&](const PetscReal x[3], PetscReal w) {
          PetscInt ob = Owner(s, x, cand);
          wF += w;
          if (ob < 0) return;
          nF += w * s->body[ob].density * BodyVelocity(s->body[ob], c, x, dim);
          dF += w * s->body[ob].density;
        });
        if (!(dF > 0)) continue;
        if (side) e[c] = ax.xc[ic + g];
        else a[c] = ax.xc[ic + g];
        Sample(s, a, e, [&](const PetscReal x[3], PetscReal w) { /* a half of the region above: the same candidates serve */
          PetscInt ob = Owner(s, x, cand);
          if (ob < 0) return;
          nH += w * s->body[ob].density * BodyVelocity(s->body[ob], c, x, dim);
          dH += w * s->body[ob].density;
        });
        const PetscReal v = dH > 0 ? nH / dH : nF / dF;
        PetscReal M = dF / wF * ax.cm[ic + g]; /* proportional to the cell's mass */
        if (ax.cv_measure) M *= SabotHalfShare(ax, ic, side == 0); /* its half's share (SabotFaceMass) */
        num += M * v;
        den += M;
      }
      u[o] = den > 0 ? num / den : 0;
    });
    PetscCall(SabotApplyVelocityBC(s, c, u));
    PetscCall(VecRestoreArray(s->f.u[c], &u));
  }
  PetscCall(SabotGhostState(s));
  for (PetscInt c = 0; c < dim; c++) PetscCall(SabotGhostVelocity(s, c));
  PetscCall(SabotUpdateEOS(s));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Private side of the Sabot driver: the data every phase of the step shares.
   Fields are stored structure-of-arrays: one ghosted local Vec of the cell DMDA per field, x fastest.
   Face velocities live in the same layout: slot i of u[d] holds the d-face at i-1/2 (the low face
   of cell i), so the high boundary face of the domain is the first ghost slot. This keeps one DMDA
   (one ownership map, one ghost exchange) for cells and faces; see DESIGN.md section 3. */
#pragma once
#include <sabot.h>
#include <sabot/eos.h>
#include <sabot/strength.h>
#include <sabot/failure.h>
#include <sabot/checkpoint.h>
#include <sabot/pressure_relax.h>
#include <petscsf.h>
#include <vector>
#include <string>
#include <array>

#define SABOT_MAX_DIM 3
#define SABOT_GHOST 3 /* remap: mass flux at the face beyond the owned range needs slopes two cells further */

typedef enum { SABOT_GEOM_PLANAR, SABOT_GEOM_AXISYMMETRIC, SABOT_GEOM_CYLINDRICAL, SABOT_GEOM_SPHERICAL } SabotGeometry;
PETSC_EXTERN const char *const SabotGeometries[];

typedef enum { SABOT_BC_REFLECT, SABOT_BC_OUTFLOW, SABOT_BC_VELOCITY, SABOT_BC_PERIODIC } SabotBCType;
PETSC_EXTERN const char *const SabotBCTypes[];

/* How a mixed cell shares its volume change among its materials (void always closes first);
   pressure_relax: equal-strain shares, then the pressures relaxed after the remap (material/pressure_relax.cpp). */
typedef enum { SABOT_MIXED_EQUAL_STRAIN, SABOT_MIXED_COMPRESSIBILITY, SABOT_MIXED_PRESSURE_RELAX } SabotMixedCell;
PETSC_EXTERN const char *const SabotMixedCells[];

/* Objective rate of the deviatoric stress (-sabot_stress_rate): the Jaumann rate (midpoint
   rotation by the spin W), the Green-Naghdi rate (exact rotation by the polar spin Omega of the
   cell's left stretch V, Flanagan & Taylor 1987), or the exact rotation by W. */
typedef enum { SABOT_RATE_JAUMANN, SABOT_RATE_GREEN_NAGHDI, SABOT_RATE_EXACT_SPIN } SabotStressRate;
PETSC_EXTERN const char *const SabotStressRates[];

/* What the deviator of a cell whose void takes (part of) the step's volume change does on its faces
   (-sabot_void_stress): frozen, all of it (the material is not strained, so its stress stays as it
   was); released, its normal components in proportion to the share its materials take, as the
   pressure and the viscosity (else a face between a solid/void cell and void, which no strain
   resists, is driven by the frozen normal stress alone and drifts). */
typedef enum { SABOT_VOID_STRESS_FROZEN, SABOT_VOID_STRESS_RELEASED } SabotVoidStress;
PETSC_EXTERN const char *const SabotVoidStresses[];

typedef enum { SABOT_LIMITER_VANLEER, SABOT_LIMITER_MC, SABOT_LIMITER_MINMOD, SABOT_LIMITER_NONE } SabotLimiterType;
PETSC_EXTERN const char *const SabotLimiterTypes[];
typedef enum { SABOT_QLIMITER_NONE, SABOT_QLIMITER_CHRISTENSEN } SabotQLimiter;
PETSC_EXTERN const char *const SabotQLimiters[];
/* How the shear stress of the cells meets at a corner and how the corner rates make a cell's shear
   rate (stress.cpp): mean, the plain mean of 4 cells and of 4 corners; transpose, the forces' plain
   mean and its transpose for the rates; volume, each cell weighted by its quarter's share of the
   corner's control volume in the forces and the transpose in the rates (consistent and transposed). */
typedef enum { SABOT_SHEAR_CORNERS_MEAN, SABOT_SHEAR_CORNERS_TRANSPOSE, SABOT_SHEAR_CORNERS_VOLUME } SabotShearCorners;
PETSC_EXTERN const char *const SabotShearCornerTypes[];

/* One axis of the tensor-product grid. Arrays are indexed by cell/face index + SABOT_GHOST and
   extend SABOT_GHOST slots beyond both ends (mirrored or wrapped as the boundary condition says). */
struct SabotAxis {
  PetscInt               n = 1;          /* cells */
  PetscReal              lo = 0, hi = 1; /* extent, m */
  std::vector<PetscReal> xf;             /* face i-1/2 position, m */
  std::vector<PetscReal> xc;             /* cell centre, m */
  std::vector<PetscReal> dx;             /* cell width, m */
  std::vector<PetscReal> cm;             /* cell measure: dx, or pi(r+^2-r-^2) on the r axis in r-z, ... */
  std::vector<PetscReal> fa;             /* face measure: 1, or 2 pi r on the r axis in r-z, ... */
  std::vector<PetscReal> cvm;            /* measure of [xc(i-1), xc(i)], the face control volume's extent */
  std::vector<PetscReal> cw;             /* share of cvm(i) in cell i, measure of [xf(i), xc(i)] / cvm(i); 1 - cw(i) in cell i-1 */
  std::vector<PetscReal> wlo, whi;       /* shares of cell i's measure below and above its centre (1/2 each on a planar axis) */
  PetscBool              cv_measure = PETSC_FALSE; /* face control-volume masses from the half cells' measures (radial axis; see SabotFaceMass) */
  PetscReal              fine[2] = {0, 0}; /* graded grid: uniform fine cells in [fine0, fine1] */
  PetscReal              growth  = 1.0;    /* graded grid: cell-size ratio outside the fine region */
  SabotBCType            bc[2]   = {SABOT_BC_REFLECT, SABOT_BC_REFLECT};
  PetscReal              bc_velocity[2] = {0, 0}; /* prescribed normal velocity for SABOT_BC_VELOCITY, m/s */
};

struct SabotMaterial {
  std::string   name;
  SabotEOS      eos      = NULL;
  SabotStrength strength = NULL;
  SabotFailure  failure  = NULL;
  PetscBool     has_strength = PETSC_FALSE;
  PetscReal     Hk = 0;   /* kinematic hardening modulus of the back stress, Pa (0: none) */
  PetscReal     rho0 = 0; /* reference density for void insertion at failure, kg/m^3 */
  PetscReal     density_scale = 1; /* seed EQ 1: the material is heavier by this factor, its EOS sees rho / scale */
  PetscReal     jh_beta = 0; /* JH-2 bulking fraction (-<m>_jh_beta; 0: none, no Delta p field) */
  PetscReal     K1 = 0;      /* the polynomial EOS's K1 that the bulking uses, Pa */
  PetscBool     jh_tension = PETSC_FALSE; /* JH-2 tensile pressure limit p >= -T (1 - D) (-<m>_jh_tension_limit) */
  PetscReal     jh_T = 0;                 /* its T, Pa */
  PetscReal   cv  = 0;   /* specific heat, J/(kg K); 0: no temperature */
  PetscReal   T0  = 298; /* temperature at sie = 0, K */
};

typedef enum { SABOT_SHAPE_ALL, SABOT_SHAPE_BOX, SABOT_SHAPE_SPHERE, SABOT_SHAPE_CYLINDER, SABOT_SHAPE_PLATE, SABOT_SHAPE_ROD } SabotShape;
PETSC_EXTERN const char *const SabotShapes[];
typedef enum { SABOT_NOSE_FLAT, SABOT_NOSE_HEMISPHERICAL, SABOT_NOSE_OGIVE } SabotNose;
PETSC_EXTERN const char *const SabotNoses[];

struct SabotBody {
  std::string name;
  SabotShape  shape    = SABOT_SHAPE_ALL;
  PetscInt    material = -1;
  PetscReal   density  = 0;             /* kg/m^3 */
  PetscReal   sie      = 0;             /* J/kg */
  PetscReal   velocity[3] = {0, 0, 0};  /* m/s */
  PetscReal   radial_velocity = 0;      /* m/s, towards +r from center (negative: implosion) */
  PetscReal   angular_velocity[3] = {0, 0, 0}; /* rad/s, rigid rotation about center: v += omega x (x - center) */
  PetscReal   stress_deviator[6] = {0, 0, 0, 0, 0, 0}; /* initial deviatoric stress xx, yy, zz, xy, yz, zx, Pa (traceless) */
  PetscBool   has_stress_deviator = PETSC_FALSE;
  PetscReal   plastic_strain = 0; /* initial equivalent plastic strain of its material (a cold-worked part) */
  PetscReal   center[3] = {0, 0, 0};    /* m */
  PetscReal   lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0}; /* box corners, m */
  PetscReal   radius = 0, length = 0;   /* m */
  PetscReal   axis[3] = {0, 0, 1};      /* cylinder, rod or plate-normal axis (unit) */
  PetscReal   thickness = 0;            /* plate, m */
  SabotNose   nose = SABOT_NOSE_HEMISPHERICAL;
  PetscReal   crh = 3.0;                /* ogive nose: caliber-radius-head (ogive radius / rod diameter) */
  PetscReal   nose_length = 0;          /* derived, m */
  PetscReal   yaw = 0, obliquity = 0;   /* degrees, about rotation_axis: yaw turns the axis, obliquity axis and velocity */
  PetscReal   rotation_axis[3] = {0, 0, 1};
  PetscBool   slip_correction = PETSC_FALSE; /* seed EQ 1: density times ((R + w_sl/2)/R)^2 */
};

/* Ghosted box of the cell DMDA on this rank, and the strides of the local arrays. */
struct SabotBox {
  PetscInt xs[3], xm[3];   /* owned start and size per direction */
  PetscInt gs[3], gm[3];   /* ghosted start and size */
  PetscInt st[3];          /* stride of a unit step in each direction */
  PetscInt n;              /* local (ghosted) array length */
  inline PetscInt at(PetscInt i, PetscInt j, PetscInt k) const { return (i - gs[0]) + (j - gs[1]) * st[1] + (k - gs[2]) * st[2]; }
};

/* Fields that are one Vec per cell (material fields are indexed per material). */
struct SabotFields {
  std::vector<Vec> vf, rho, sie, pm, csm; /* per material: volume fraction, density kg/m^3, sie J/kg, pressure Pa, sound speed m/s */
  std::vector<Vec> share;                 /* per material: its share of the cell's Lagrangian volume change (the rest goes to void) */
  std::vector<Vec> eqps, dmg;             /* per material: equivalent plastic strain, damage in [0,1] (ride with the material's mass) */
  std::vector<Vec> bulk;                  /* per material: JH-2 bulking pressure Delta p, Pa, added to its EOS pressure (rides with its mass); NULL unless -<m>_jh_beta > 0 */
  Vec s[6] = {NULL, NULL, NULL, NULL, NULL, NULL};  /* cell deviatoric stress xx, yy, zz (hoop in r-z), xy, yz, zx, Pa; NULL if absent */
  Vec alpha[6] = {NULL, NULL, NULL, NULL, NULL, NULL}; /* cell back stress (kinematic hardening), as s; NULL unless some material has -kinematic_hardening */
  Vec stretch[6] = {NULL, NULL, NULL, NULL, NULL, NULL}; /* cell left stretch less the identity, V - I (dimensionless), as s; NULL unless -sabot_stress_rate green_naghdi (2D, 3D) */
  Vec D[6] = {NULL, NULL, NULL, NULL, NULL, NULL};  /* cell strain rate from the Lagrangian step, 1/s */
  Vec W[3] = {NULL, NULL, NULL};                    /* cell spin xy, yz, zx, 1/s */
  Vec G = NULL;                                     /* cell shear modulus (volume-fraction weighted), Pa */
  Vec strained = NULL;                              /* share of the cell's volume change its materials take (1 - void's) */
  Vec u[3] = {NULL, NULL, NULL};          /* face velocities, m/s */
  Vec u0[3] = {NULL, NULL, NULL};         /* face velocities at the start of the step */
  Vec p = NULL, cs = NULL;                /* cell pressure Pa, sound speed m/s */
  Vec q[3] = {NULL, NULL, NULL};          /* directional artificial viscosity, Pa */
  Vec vol = NULL;                         /* fixed cell volume, m^3 (per radian-free true volume) */
  Vec flux[3] = {NULL, NULL, NULL};       /* face volume flux A u_half dt, m^3 */
  Vec dv[3] = {NULL, NULL, NULL};         /* Lagrangian cell volume change from each direction, m^3 */
  std::vector<Vec> work;                  /* scratch */
};

/* A DMDA's ghost exchange (bc/boundary.cpp): the ghost leaves of its global-to-local scatter, with
   their roots moved into the owners' local arrays, so an exchange copies the ghosts only, not every
   owned value onto itself. */
struct SabotGhostScatter {
  PetscSF      sf   = NULL;
  MPI_Datatype unit = MPI_DATATYPE_NULL; /* what one leaf moves: a scalar, or the DMDA's dof scalars */
  PetscBool    own_unit = PETSC_FALSE;
};

/* Silling's boundary layer algorithm (hydro/boundary_layer.cpp). */
struct SabotSlide {
  std::vector<std::array<PetscInt, 2>> pairs; /* (hard, soft) material indices */
  PetscReal mu = 0.0, slip_width = 0, layer_width = 0, vf_min = 0.01, hard_fraction = 0.5;
  PetscInt  kavg = 4, klay = 2;
  PetscInt  nf = 0, sslot[6] = {-1, -1, -1, -1, -1, -1}; /* fields packed per cell; slot of each deviator component among them (-1: none) */
  PetscBool on = PETSC_TRUE;
  std::vector<char> near; /* scratch: cells within the layer reach of an interface cell */
  std::vector<PetscInt> iface; /* wide-local offsets of the owned interface cells last set (to reset them) */
  std::vector<char> slipnear; /* per cell of the ghosted box: is a slip-layer cell within two cells (stress.cpp's corner tests) */
  PetscInt  mlo[3] = {0, 0, 0}, mhi[3] = {0, 0, 0}; /* owned cells that may have a layer class or a force: [mlo, mhi), cell DMDA indices */
  PetscBool remap_tangential = PETSC_FALSE; /* material crossing into or out of the slip layer keeps the tangential velocity of the side it enters */
  PetscBool rates = PETSC_TRUE; /* keep the sliding jump out of the shear rates of the cells beside the slip layer */
  PetscBool rates_renorm = PETSC_FALSE; /* the shear rate of a cell beside the slip layer: the mean over its remaining corners (the rule before December 2026) */
  PetscBool slip_strain = PETSC_FALSE; /* the slip layer's cells run the strength update (and gain plastic strain from the sliding) as before December 2026 */
  PetscBool soft_traction = PETSC_FALSE; /* the friction's normal traction from the soft material alone (else the mean of both) */
  DM        da = NULL, dai = NULL;  /* wide-stencil DMDAs: packed cell data, interface-cell data */
  SabotGhostScatter ghost, ghosti; /* their ghost exchanges */
  Vec       l = NULL, li = NULL;     /* their local vectors, filled in the owned slots, then exchanged */
  Vec       force[3] = {NULL, NULL, NULL}; /* friction body force per cell, N (cell DMDA, local) */
  Vec       layer = NULL;                   /* 0 none, 1 interface, 2 hard layer, 3 soft layer, 4 slip layer */
};

/* JH-2 tensile pressure limit of a material at damage D: its pressure may not fall below this, Pa
   (-T (1 - D), D clipped to [0, 1]; meaningful where mat.jh_tension). */
static inline PetscReal SabotTensionFloor(const SabotMaterial &mat, PetscReal D)
{
  return -mat.jh_T * (1.0 - PetscMin(PetscMax(D, 0.0), 1.0));
}

struct SabotHistoryState {
  PetscReal boundary_work = 0; /* energy put in through the domain boundary, J */
  /* this rank's energy ledger, J, per material m: ledger[SABOT_LEDGER_N * m + kind], kinds below */
  std::vector<PetscReal> ledger;
};
/* the heating the history itemises per material (each already in the internal energy):
   viscous: the artificial viscosity's work (Lagrangian step);
   plastic: the plastic work of the radial return, sum Y deqp over the strength-bearing volume;
   remap:   the kinetic energy the remap's momentum advection loses, returned as heat (-sabot_ke_fix);
   deviatoric: the work of the deviatoric stress, s:D (the power of its forces; elastic and plastic);
   friction: the work of the boundary layer algorithm's friction forces, returned as heat;
   pressure: the work of the pressure, -p dV (Lagrangian step);
   inflow:   the internal energy the remap carries in through the domain boundary (negative: out) */
enum { SABOT_LEDGER_VISCOUS, SABOT_LEDGER_PLASTIC, SABOT_LEDGER_REMAP, SABOT_LEDGER_DEVIATORIC, SABOT_LEDGER_FRICTION, SABOT_LEDGER_PRESSURE, SABOT_LEDGER_INFLOW, SABOT_LEDGER_TRACE, SABOT_LEDGER_N };

struct _p_Sabot {
  MPI_Comm      comm;
  PetscMPIInt   rank, size;
  PetscInt      dim = 2;
  SabotGeometry geometry = SABOT_GEOM_PLANAR;
  SabotAxis     axis[3];
  DM            da = NULL;
  SabotGhostScatter ghost; /* of da */
  SabotBox      box;
  SabotFields   f;
  std::vector<SabotMaterial> mat;
  std::vector<SabotBody>     body;
  /* Sedov-type energy source */
  PetscReal sedov_energy = 0, sedov_radius = 0, sedov_center[3] = {0, 0, 0};
  PetscInt  subcell = 4; /* sub-cell samples per direction for volume fractions */

  /* time control (names mirror TS) */
  PetscReal time = 0, dt = 0, max_time = 0, cfl = 0.7, dt_initial = 0, dt_growth = 1.1, dt_max = PETSC_MAX_REAL;
  PetscInt  step = 0, max_steps = PETSC_MAX_INT;
  PetscReal dt_prev = 0;

  /* numerics */
  PetscReal        q_quadratic = 0.75, q_linear = 0.1; /* see README: Sod and Noh against these */
  SabotLimiterType limiter = SABOT_LIMITER_MC;
  PetscBool        predictor = PETSC_TRUE, ke_fix = PETSC_TRUE;
  PetscBool        ke_fix_emptied = PETSC_FALSE; /* a face's remap KE loss all to its other cell when the sweep empties one (see remap.cpp) */
  SabotQLimiter    q_limiter = SABOT_QLIMITER_NONE;
  PetscBool        cv_measure = PETSC_FALSE; /* radial face control volumes from the half cells' measures (see SabotFaceMass) */
  PetscBool        swept_area = PETSC_FALSE; /* radial faces' force and flux area: the mean area over the step's motion (see lagrange.cpp); default on in 1D cylindrical and spherical */
  PetscBool        remap_symmetric = PETSC_FALSE; /* the remap is the mean over every sweep order (remap_symmetric.cpp) */
  std::vector<Vec> sym_save;            /* its copy of the remapped fields before the remap */
  PetscReal        heat_flux = 0; /* Noh's artificial heat flux coefficient c_h (lagrange.cpp); 0: none */
  std::vector<PetscScalar> heat_in; /* its scratch: each cell's heat in the step, J */
  PetscBool        q_tensor = PETSC_FALSE; /* viscosity without a hoop component on the radial axis (see lagrange.cpp) */
  PetscBool         normal_share  = PETSC_FALSE; /* the normal and hoop deviatoric forces of a face scaled by its strength-bearing share, as the shear (stress.cpp) */
  SabotShearCorners shear_corners = SABOT_SHEAR_CORNERS_VOLUME; /* corner weights of the shear forces and rates (stress.cpp) */
  PetscBool         shear_strained = PETSC_FALSE; /* the stress update scales the shear rates by the cell's strained share too (the code before session 15; constitutive.cpp) */
  PetscBool         shear_face_share = PETSC_FALSE; /* the shear forces of a face scaled by its own strength-bearing share (the code before session 15), not each corner's by the smaller share of the two faces it joins (stress.cpp) */
  SabotMixedCell   mixed_cell = SABOT_MIXED_EQUAL_STRAIN;
  SabotPressureRelax prelax;  /* -sabot_mixed_cell pressure_relax: its options and counters */
  PetscInt         state_order = 1; /* remap of the deviator, back stress, stretch and the materials' state variables: 1 donor cell, 2 Van Leer (limited slopes) */
  PetscBool        youngs = PETSC_TRUE; /* interface reconstruction in mixed donors (else donor-cell volume fractions) */
  PetscBool        strength = PETSC_FALSE; /* some material has strength: deviatoric stress is on */
  PetscBool        kinematic = PETSC_FALSE; /* some material has kinematic hardening: the cells carry a back stress */
  std::vector<PetscReal> face_drive[3]; /* scratch of SabotStressWork: each face's weighted velocity, and whether the forces move it */
  std::vector<char>      face_moved[3];
  std::vector<PetscScalar> a_swept;    /* scratch of SabotLagrangeStep: the radial faces' mean areas (-sabot_swept_area) */
  std::vector<PetscReal> face_vel[3];   /* and its unweighted velocity, which the normal and hoop forces drive (not with -sabot_normal_share) */
  std::vector<PetscReal> face_share[3]; /* each face's strength-bearing share (SabotStressForces' scratch) */
  std::vector<PetscReal> corner_weight[9]; /* [3 d + e]: the smaller share of d-face f and f + e, from SabotStressForces to SabotStressWork and SabotStrainRates */
  SabotStressRate  stress_rate = SABOT_RATE_JAUMANN; /* objective rate of the deviatoric stress */
  PetscBool        elastic_matrix = PETSC_FALSE; /* mixed cells: elastic materials stiffen the plastic matrix, Y_p / (1 - f_e), instead of making the cell elastic */
  PetscReal        void_open = 0; /* -sabot_void_open_fraction: in expansion the void takes min(1, f_void / void_open) of the change (0: all) */
  SabotVoidStress  void_stress = SABOT_VOID_STRESS_RELEASED; /* normal deviatoric force of cells whose void takes the volume change */

  /* output */
  char        view_spec[PETSC_MAX_PATH_LEN] = "", final_spec[PETSC_MAX_PATH_LEN] = "", history_file[PETSC_MAX_PATH_LEN] = "";
  PetscReal   view_interval = 0, next_view = 0;
  PetscInt    view_count = 0, history_interval = 1;
  PetscBool   monitor = PETSC_FALSE, view_setup = PETSC_FALSE, allow_unused = PETSC_FALSE;
  PetscViewer view = NULL;
  FILE       *history = NULL;
  SabotHistoryState hist;
  SabotSlide  slide;
  SabotCheckpoint ckpt; /* checkpoint and restart (io/checkpoint.cpp) */
  /* penetrator tracking */
  char      track_name[64] = "";
  PetscInt  track = -1;
  PetscReal track_dir[3] = {0, 0, 0}, track_surface = 0, track_exit = -PETSC_MAX_REAL, stop_velocity = -1;
  PetscBool track_started = PETSC_FALSE;
  PetscBool   setup_called = PETSC_FALSE;

  /* row buffers of the batched EOS calls (sized to the owned x-extent at set-up) */
  std::vector<PetscReal> eos_rho, eos_sie, eos_p, eos_cs;
  std::vector<PetscInt>  eos_idx;

  /* physical-failure report, set by kernels, checked collectively with the time step */
  PetscInt  fail_cell[3] = {0, 0, 0};
  char      fail_msg[256] = "";
};

/* Logging: one event per phase. */
PETSC_EXTERN PetscLogEvent SABOT_Step, SABOT_TimeStep, SABOT_Lagrange, SABOT_Remap, SABOT_EOS, SABOT_Strength, SABOT_Slide, SABOT_Ghost, SABOT_Output;

/* grid/grid.cpp */
PETSC_INTERN PetscErrorCode SabotAxisBuild(SabotAxis *, PetscInt d, SabotGeometry, MPI_Comm);

/* Mass of the control volume of face i along axis ax (local index i without the ghost offset), whose
   lower and upper cells hold the masses ML and MR: the upper half of the lower cell and the lower half
   of the upper cell: half of each cell, or on a radial axis with -sabot_cv_measure each half cell by
   its measure, so that the faces' masses are where the cells' mass is (the cell on r = 0 gives 3/4 of
   its mass to its outer face in r-z, 7/8 in a sphere). The Lagrangian step, the
   stress and friction forces, the momentum remap and the kinetic energy all use it. */
/* The share of cell i's mass (local index without the ghost offset) in the control volume of its
   upper face (upper = true) or its lower face: 1/2, or with -sabot_cv_measure its half's measure. */
static inline PetscReal SabotHalfShare(const SabotAxis &ax, PetscInt i, bool upper)
{
  if (!ax.cv_measure) return 0.5;
  return upper ? ax.whi[i + SABOT_GHOST] : ax.wlo[i + SABOT_GHOST];
}
static inline PetscReal SabotFaceMass(const SabotAxis &ax, PetscInt i, PetscReal ML, PetscReal MR)
{
  if (!ax.cv_measure) return 0.5 * (ML + MR);
  return SabotHalfShare(ax, i - 1, true) * ML + SabotHalfShare(ax, i, false) * MR;
}
/* The same with the domain's ends: a boundary face of a non-periodic axis owns its inner half cell.
   X holds one value per cell (masses, or mass fluxes to be shared the same way); o is the slot of
   face ic (its upper cell), st the axis's stride. */
static inline PetscReal SabotControlVolumeMass(const SabotAxis &ax, PetscInt ic, const PetscScalar *X, PetscInt o, PetscInt st)
{
  const PetscBool wall = (PetscBool)(ax.bc[0] != SABOT_BC_PERIODIC);
  if (wall && ic == 0) return SabotHalfShare(ax, 0, false) * X[o];
  if (wall && ic == ax.n) return SabotHalfShare(ax, ax.n - 1, true) * X[o - st];
  return SabotFaceMass(ax, ic, X[o - st], X[o]);
}
PETSC_INTERN PetscErrorCode SabotGradedFaces(PetscInt n, PetscReal lo, PetscReal hi, PetscReal a, PetscReal b, PetscReal growth, PetscReal *xf);
/* bc/boundary.cpp */
PETSC_INTERN PetscErrorCode SabotGhostScatterCreate(DM, SabotGhostScatter *);
PETSC_INTERN PetscErrorCode SabotGhostScatterApply(const SabotGhostScatter &, PetscScalar *);
PETSC_INTERN PetscErrorCode SabotGhostScatterDestroy(SabotGhostScatter *);
PETSC_INTERN PetscErrorCode SabotGhostCell(Sabot, Vec);
PETSC_INTERN PetscErrorCode SabotGhostCellExchange(Sabot, Vec);
PETSC_INTERN PetscErrorCode SabotGhostVelocity(Sabot, PetscInt c);
PETSC_INTERN PetscErrorCode SabotApplyVelocityBC(Sabot, PetscInt c, PetscScalar *u);
PETSC_INTERN PetscErrorCode SabotGhostState(Sabot);
PETSC_INTERN PetscErrorCode SabotGhostStress(Sabot, PetscInt);
PETSC_INTERN PetscErrorCode SabotGhostTensor(Sabot, Vec, PetscInt);
/* material/material.cpp */
PETSC_INTERN PetscErrorCode SabotMaterialsSetFromOptions(Sabot);
PETSC_INTERN PetscErrorCode SabotUpdateEOS(Sabot);
PETSC_INTERN PetscErrorCode SabotFindMaterial(Sabot, const char[], PetscInt *);
PETSC_INTERN PetscErrorCode SabotEvaluateEOS(Sabot, PetscInt, const PetscScalar *, const PetscScalar *, const PetscScalar *, PetscScalar *, PetscScalar *);
PETSC_INTERN PetscErrorCode SabotCellTotals(Sabot);
/* setup/body.cpp */
PETSC_INTERN PetscErrorCode SabotBodiesSetFromOptions(Sabot);
PETSC_INTERN PetscErrorCode SabotInitialize(Sabot);
/* hydro */
PETSC_INTERN PetscErrorCode SabotComputeTimeStep(Sabot);
PETSC_INTERN PetscErrorCode SabotLagrangeStep(Sabot);
PETSC_INTERN PetscErrorCode SabotRemap(Sabot);
/* The 18 tensor slots the remap carries by the strength-bearing volume: deviator, back stress,
   stretch (NULL where absent). */
static inline Vec SabotRemapTensor(Sabot s, PetscInt c) { return c < 6 ? s->f.s[c] : (c < 12 ? s->f.alpha[c - 6] : s->f.stretch[c - 12]); }
PETSC_INTERN PetscErrorCode SabotRemapSweeps(Sabot, const PetscInt order[]);
PETSC_INTERN PetscErrorCode SabotRemapHeat(Sabot, const PetscScalar *dE, const PetscBool remaining[3]);
PETSC_INTERN PetscErrorCode SabotRemapSymmetric(Sabot);
PETSC_INTERN PetscErrorCode SabotRemapSymmetricDestroy(Sabot);
/* hydro/stress.cpp and material/constitutive.cpp */
PETSC_INTERN PetscErrorCode SabotStressForces(Sabot, PetscScalar *const u[], const PetscScalar *M, PetscReal dt);
PETSC_INTERN PetscErrorCode SabotStrainRates(Sabot, PetscReal alpha);
PETSC_INTERN PetscErrorCode SabotStressWork(Sabot, PetscReal dt);
PETSC_INTERN PetscErrorCode SabotStressUpdate(Sabot);
PETSC_INTERN PetscErrorCode SabotSlideSetFromOptions(Sabot);
PETSC_INTERN PetscErrorCode SabotSlideSetUp(Sabot);
PETSC_INTERN PetscErrorCode SabotSlideDestroy(Sabot);
PETSC_INTERN PetscErrorCode SabotSlideApply(Sabot);
PETSC_INTERN PetscErrorCode SabotSlideForces(Sabot, PetscScalar *const u[], const PetscScalar *M, PetscReal dt);
PETSC_INTERN PetscErrorCode SabotSlideHeat(Sabot, PetscReal dt);
PETSC_EXTERN const char *const SabotLayerNames[];
static const PetscInt SabotStressPairs[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {1, 2}, {2, 0}};
/* io */
PETSC_INTERN PetscErrorCode SabotOutputCheckOptions(Sabot);
PETSC_INTERN PetscErrorCode SabotOutputSetUp(Sabot);
PETSC_INTERN PetscErrorCode SabotOutputWrite(Sabot, PetscBool final_state);
PETSC_INTERN PetscErrorCode SabotOutputFinalize(Sabot);
PETSC_INTERN PetscErrorCode SabotHistoryWrite(Sabot);
PETSC_INTERN PetscErrorCode SabotTrack(Sabot, PetscReal *nose, PetscReal *tail, PetscReal *velocity, PetscReal *mass, PetscReal c[3], PetscReal vc[3], PetscReal omega[3]);
PETSC_INTERN PetscErrorCode SabotGlobalSums(Sabot, PetscReal *mass, PetscReal mom[3], PetscReal *ke, PetscReal *ie, PetscReal permat[]);

/* Face measure of the d-face in slot (i,j,k): fa_d times the cell measures of the other directions. */
static inline PetscReal SabotFaceArea(const Sabot s, PetscInt d, PetscInt i, PetscInt j, PetscInt k)
{
  const PetscInt g = SABOT_GHOST;
  const PetscInt idx[3] = {i + g, j + g, k + g};
  PetscReal      a = 1;
  for (PetscInt e = 0; e < 3; e++) a *= (e == d) ? s->axis[e].fa[idx[e]] : s->axis[e].cm[idx[e]];
  return a;
}

/* Loop over the slots lo <= (i,j,k) < hi with the contiguous index innermost; fn(i, j, k, offset). */
template <class F>
static inline void SabotForBox(const SabotBox &b, const PetscInt lo[3], const PetscInt hi[3], F fn)
{
  for (PetscInt k = lo[2]; k < hi[2]; k++)
    for (PetscInt j = lo[1]; j < hi[1]; j++) {
      PetscInt o = b.at(lo[0], j, k);
      for (PetscInt i = lo[0]; i < hi[0]; i++, o++) fn(i, j, k, o);
    }
}

/* The owned range, optionally widened by w slots on each side (within the ghosted box). */
static inline void SabotOwnedRange(const SabotBox &b, PetscInt lo[3], PetscInt hi[3])
{
  for (PetscInt d = 0; d < 3; d++) {
    lo[d] = b.xs[d];
    hi[d] = b.xs[d] + b.xm[d];
  }
}
static inline void SabotGhostedRange(const SabotBox &b, PetscInt lo[3], PetscInt hi[3])
{
  for (PetscInt d = 0; d < 3; d++) {
    lo[d] = b.gs[d];
    hi[d] = b.gs[d] + b.gm[d];
  }
}

/* Limited change across a donor of width h0 at position x0, from neighbours at xm and xp
   (Van Leer 1977: the harmonic-mean slope; MC and minmod as options). */
static inline PetscReal SabotLimitedDelta(SabotLimiterType t, PetscReal qm, PetscReal q0, PetscReal qp, PetscReal xm, PetscReal x0, PetscReal xp, PetscReal h0)
{
  const PetscReal sl = (q0 - qm) / (x0 - xm), sr = (qp - q0) / (xp - x0);
  if (sl * sr <= 0) return 0;
  PetscReal s = 0;
  switch (t) {
  case SABOT_LIMITER_VANLEER:
    s = 2 * sl * sr / (sl + sr);
    break;
  case SABOT_LIMITER_MC: {
    const PetscReal c = (qp - qm) / (xp - xm);
    s = PetscMin(PetscMin(2 * PetscAbsReal(sl), 2 * PetscAbsReal(sr)), PetscAbsReal(c));
    s = sl > 0 ? s : -s;
  } break;
  case SABOT_LIMITER_MINMOD:
    s = PetscAbsReal(sl) < PetscAbsReal(sr) ? sl : sr;
    break;
  default:
    s = 0;
  }
  return s * h0;
}

/* The per-material state arrays (volume fraction, density, sie) of the local vectors, read-write:
   what most kernels take before they loop. */
struct SabotMatState {
  std::vector<PetscScalar *> vf, rho, sie;
};
PETSC_INTERN PetscErrorCode SabotMatStateGet(Sabot, SabotMatState *);
PETSC_INTERN PetscErrorCode SabotMatStateRestore(Sabot, SabotMatState *);

/* The Sabot driver: options, grid, fields, the operator-split step and the run loop.
   SabotStep reads like the algorithm (seed section 2.1):
     time step -> Lagrangian step (viscosity, predictor, momentum, energy) -> remap
     -> [mixed-cell pressure relaxation] -> EOS. */
#include <sabot/sabotimpl.h>

const char *const SabotMixedCells[]   = {"equal_strain", "compressibility", "pressure_relax", "SabotMixedCell", "SABOT_MIXED_", NULL};
const char *const SabotStressRates[]  = {"jaumann", "green_naghdi", "exact_spin", "SabotStressRate", "SABOT_RATE_", NULL};
const char *const SabotShearCornerTypes[] = {"mean", "transpose", "volume", "SabotShearCorners", "SABOT_SHEAR_CORNERS_", NULL};
const char *const SabotVoidStresses[] = {"frozen", "released", "SabotVoidStress", "SABOT_VOID_STRESS_", NULL};
const char *const SabotLimiterTypes[] = {"van_leer", "mc", "minmod", "none", "SabotLimiterType", "SABOT_LIMITER_", NULL};
const char *const SabotQLimiters[]    = {"none", "christensen", "SabotQLimiter", "SABOT_QLIMITER_", NULL};

PetscLogEvent SABOT_Step, SABOT_TimeStep, SABOT_Lagrange, SABOT_Remap, SABOT_EOS, SABOT_Strength, SABOT_Slide, SABOT_Ghost, SABOT_Output;
static PetscBool SabotPackageInitialized = PETSC_FALSE;

PetscErrorCode SabotInitializePackage(void)
{
  PetscClassId id;

  PetscFunctionBegin;
  if (SabotPackageInitialized) PetscFunctionReturn(PETSC_SUCCESS);
  SabotPackageInitialized = PETSC_TRUE;
  PetscCall(PetscClassIdRegister("Sabot", &id));
  PetscCall(PetscLogEventRegister("SabotStep", id, &SABOT_Step));
  PetscCall(PetscLogEventRegister("SabotTimeStep", id, &SABOT_TimeStep));
  PetscCall(PetscLogEventRegister("SabotLagrange", id, &SABOT_Lagrange));
  PetscCall(PetscLogEventRegister("SabotRemap", id, &SABOT_Remap));
  PetscCall(PetscLogEventRegister("SabotEOS", id, &SABOT_EOS));
  PetscCall(PetscLogEventRegister("SabotStrength", id, &SABOT_Strength));
  PetscCall(PetscLogEventRegister("SabotSlide", id, &SABOT_Slide));
  PetscCall(PetscLogEventRegister("SabotGhost", id, &SABOT_Ghost));
  PetscCall(PetscLogEventRegister("SabotOutput", id, &SABOT_Output));
  PetscCall(PetscLogEventRegister("SabotPressureRelax", id, &SABOT_PressureRelax));
  PetscCall(SabotEOSRegisterAll());
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotCreate(MPI_Comm comm, Sabot *s)
{
  PetscFunctionBegin;
  PetscCall(SabotInitializePackage());
  PetscCallCXX(*s = new _p_Sabot());
  (*s)->comm = comm;
  PetscCallMPI(MPI_Comm_rank(comm, &(*s)->rank));
  PetscCallMPI(MPI_Comm_size(comm, &(*s)->size));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotSetFromOptions(Sabot s)
{
  const char *xyz[3] = {"x", "y", "z"};
  PetscBool   flg;

  PetscFunctionBegin;
  PetscOptionsBegin(s->comm, NULL, "sabot: Eulerian shock physics (Lagrange step + Van Leer remap on a DMDA)", "Sabot");
  PetscCall(PetscOptionsRangeInt("-sabot_dim", "Spatial dimension (1, 2 or 3); cells per direction from -da_grid_x, -da_grid_y, -da_grid_z", "Sabot", s->dim, &s->dim, NULL, 1, 3));
  PetscCall(PetscOptionsEnum("-sabot_geometry", "Geometry: planar (any dim), axisymmetric (2D, x = r, y = z), cylindrical or spherical (1D, x = r)", "Sabot", SabotGeometries, (PetscEnum)s->geometry, (PetscEnum *)&s->geometry, NULL));
  for (PetscInt d = 0; d < s->dim; d++) {
    char      opt[64], help[160];
    SabotAxis &ax = s->axis[d];
    PetscInt  nf  = 2;
    PetscCall(PetscSNPrintf(opt, sizeof(opt), "-sabot_%smin", xyz[d]));
    PetscCall(PetscSNPrintf(help, sizeof(help), "Low end of the grid in %s, m", xyz[d]));
    PetscCall(PetscOptionsReal(opt, help, "Sabot", ax.lo, &ax.lo, NULL));
    PetscCall(PetscSNPrintf(opt, sizeof(opt), "-sabot_%smax", xyz[d]));
    PetscCall(PetscSNPrintf(help, sizeof(help), "High end of the grid in %s, m", xyz[d]));
    PetscCall(PetscOptionsReal(opt, help, "Sabot", ax.hi, &ax.hi, NULL));
    PetscCall(PetscSNPrintf(opt, sizeof(opt), "-sabot_grid_%s_fine", xyz[d]));
    PetscCall(PetscSNPrintf(help, sizeof(help), "Graded grid in %s: uniform fine cells in [a,b] (m), growing outside", xyz[d]));
    PetscCall(PetscOptionsRealArray(opt, help, "Sabot", ax.fine, &nf, &flg));
    PetscCheck(!flg || nf == 2, s->comm, PETSC_ERR_USER_INPUT, "%s takes two values a,b (m)", opt);
    PetscCall(PetscSNPrintf(opt, sizeof(opt), "-sabot_grid_%s_growth", xyz[d]));
    PetscCall(PetscSNPrintf(help, sizeof(help), "Graded grid in %s: cell-size ratio between neighbours outside the fine region", xyz[d]));
    PetscCall(PetscOptionsReal(opt, help, "Sabot", ax.growth, &ax.growth, NULL));
    for (PetscInt side = 0; side < 2; side++) {
      PetscCall(PetscSNPrintf(opt, sizeof(opt), "-sabot_bc_%s%s", xyz[d], side ? "hi" : "lo"));
      PetscCall(PetscSNPrintf(help, sizeof(help), "Boundary condition on the %s %s face", side ? "high" : "low", xyz[d]));
      PetscCall(PetscOptionsEnum(opt, help, "Sabot", SabotBCTypes, (PetscEnum)ax.bc[side], (PetscEnum *)&ax.bc[side], NULL));
      PetscCall(PetscSNPrintf(opt, sizeof(opt), "-sabot_bc_%s%s_velocity", xyz[d], side ? "hi" : "lo"));
      PetscCall(PetscSNPrintf(help, sizeof(help), "Prescribed normal velocity on the %s %s face (bc velocity), m/s", side ? "high" : "low", xyz[d]));
      PetscCall(PetscOptionsReal(opt, help, "Sabot", ax.bc_velocity[side], &ax.bc_velocity[side], NULL));
    }
    PetscCheck((ax.bc[0] == SABOT_BC_PERIODIC) == (ax.bc[1] == SABOT_BC_PERIODIC), s->comm, PETSC_ERR_USER_INPUT, "-sabot_bc_%slo and -sabot_bc_%shi must both be periodic or neither", xyz[d], xyz[d]);
  }
  PetscCall(PetscOptionsReal("-sabot_max_time", "Final time, s", "Sabot", s->max_time, &s->max_time, NULL));
  PetscCall(PetscOptionsInt("-sabot_max_steps", "Maximum number of steps", "Sabot", s->max_steps, &s->max_steps, NULL));
  PetscCall(PetscOptionsReal("-sabot_cfl", "Courant number (fraction of the stable step)", "Sabot", s->cfl, &s->cfl, NULL));
  PetscCall(PetscOptionsReal("-sabot_dt_initial", "Upper bound on the first time step, s", "Sabot", s->dt_initial, &s->dt_initial, NULL));
  PetscCall(PetscOptionsReal("-sabot_dt_growth", "Largest ratio of a time step to the previous one", "Sabot", s->dt_growth, &s->dt_growth, NULL));
  PetscCall(PetscOptionsReal("-sabot_dt_max", "Largest time step, s", "Sabot", s->dt_max, &s->dt_max, NULL));
  PetscCall(PetscOptionsReal("-sabot_q_quadratic", "Quadratic artificial viscosity coefficient (q = c_q rho du^2)", "Sabot", s->q_quadratic, &s->q_quadratic, NULL));
  PetscCall(PetscOptionsReal("-sabot_q_linear", "Linear artificial viscosity coefficient (q = c_l rho c |du|)", "Sabot", s->q_linear, &s->q_linear, NULL));
  PetscCall(PetscOptionsEnum("-sabot_q_limiter", "Limiter of the artificial viscosity: none, or christensen (q times 1 - psi, psi the monotonic limiter of the ratios of the neighbouring cells' velocity gradients along the same axis, Christensen 1990: no viscosity where the velocity is linear, as in uniform compression)", "Sabot", SabotQLimiters, (PetscEnum)s->q_limiter, (PetscEnum *)&s->q_limiter, NULL));
  PetscCall(PetscOptionsBool("-sabot_normal_share", "Scale the normal and hoop deviatoric forces on a face by the strength-bearing share of its two half cells, as the shear forces are (the code before session 14: on a face between a full cell and void the traction is then -p + s_nn/2). Default off: in full, as the pressure, so a free surface at rest carries no traction", "Sabot", s->normal_share, &s->normal_share, NULL));
  PetscCall(PetscOptionsBool("-sabot_shear_face_share", "Scale the shear forces on a face by the strength-bearing share of its own two half cells (the code before session 15; implied by -sabot_normal_share). The pair of faces a corner joins then takes its shear unequally, so the shear forces neither conserve momentum nor are the transpose of the shear rates: a free block holding a shear stress gains momentum and kinetic energy without bound. Default off: each corner's shear acts on both faces it joins times the smaller of their shares (0 where one is void or fluid, so a free surface carries no shear), and the shear rates take the same weights", "Sabot", s->shear_face_share, &s->shear_face_share, NULL));
  PetscCall(PetscOptionsEnum("-sabot_shear_corners", "How the cells' shear stresses meet at a corner of the grid and how the corners' shear rates make a cell's rate: mean (the plain mean of the four cells in the forces and of the four corners in the rates; in r-z not each other's transpose, and the shortest shear modes near the axis grow: README, Known defects), transpose (the forces' plain mean, and for the rates its transpose, the corners weighted r_corner / r_cell on the r axis: stable, but twice the shear rate of the cell on the axis in a flow whose rate grows as r), volume, the default (each cell weighted by its quarter's share of the corner's control volume in the forces, pi |r^2 - r_face^2| on the r axis, and the transpose in the rates: stable and consistent; on a uniform Cartesian grid all three are the plain mean, to rounding)", "Sabot", SabotShearCornerTypes, (PetscEnum)s->shear_corners, (PetscEnum *)&s->shear_corners, NULL));
  PetscCall(PetscOptionsBool("-sabot_shear_strained", "Scale a cell's shear rates in the stress update by the share of the step's volume change its materials take (1 - the void's), as its normal deviatoric rates are (the code before session 15). The shear forces are not scaled, so the shear stress of a cell whose void takes the volume change then does work that its update never sees: a free block holding a shear stress gains kinetic energy without bound. Default off: the shear rates in full, as the shear forces", "Sabot", s->shear_strained, &s->shear_strained, NULL));
  if (s->normal_share) s->shear_face_share = s->shear_strained = PETSC_TRUE; /* -sabot_normal_share: the forces before session 14 */
  PetscCall(PetscOptionsBool("-sabot_cv_measure", "On the radial axis give each face's control volume the half cells by their measure (the cell on r = 0 gives 3/4 of its mass to its outer face in r-z, 7/8 in a sphere; the momentum remap's fluxes at the cell centres weighted to match, exact for a flux growing as r^2) instead of half of each cell (the default: then the flux at the centre of the axis cell is the mean of its faces', twice the true one, and the first face's radial velocity in a convergent flow is 13 %% above the flow's at the face, the mean over a control volume whose mass lies further out; with the measure 8 %%). Off by default: it narrows the Taylor anvil's foot to 0.90 of an independent Lagrangian code's (README)", "Sabot", s->cv_measure, &s->cv_measure, NULL));
  s->swept_area = (PetscBool)(s->dim == 1 && (s->geometry == SABOT_GEOM_CYLINDRICAL || s->geometry == SABOT_GEOM_SPHERICAL));
  PetscCall(PetscOptionsBool("-sabot_swept_area", "On the radial axis (r-z, 1D cylindrical and spherical) a face pushes and sweeps with its mean area over the step, A (1 + d/(2r)) (cylindrical) or A (1 + d/r + d^2/(3r^2)) (spherical), d = u dt from the start-of-step velocity, so the volume flux is the volume the moving face sweeps (to dt^3) instead of A u dt (first order in dt/r: a convergent flow gains density); planar axes are unchanged. Default: on in 1D cylindrical and spherical (second order in smooth convergent flow), off in r-z (there the transverse cross term keeps the error first order; see README)", "Sabot", s->swept_area, &s->swept_area, NULL));
  PetscCall(PetscOptionsBool("-sabot_remap_symmetric", "The remap of each step as the mean over every order of the directional sweeps (2 in 2D, 6 in 3D), each from the same Lagrangian state, of the conserved quantities (the kinetic energy the mean velocity loses goes to the internal energy with -sabot_ke_fix): a problem symmetric under an exchange of axes stays so to round-off, where the alternating order leaves a splitting error (1e-3 on the blast of test_symmetry). Costs one remap per order. Off by default", "Sabot", s->remap_symmetric, &s->remap_symmetric, NULL));
  PetscCall(PetscOptionsReal("-sabot_heat_flux", "Noh's (1987) artificial heat flux coefficient c_h: across a face between two full cells of one material, where either is in compression, heat c_h rho (c + |du|) (e_L - e_R) A dt flows from the hotter (a conduction kappa = c_h rho (c + |du|) dx), which spreads the excess heating of a shock that forms at a centre, a wall or an axis; 0 (default): none; stable for c_h <= 0.25", "Sabot", s->heat_flux, &s->heat_flux, NULL));
  PetscCheck(s->heat_flux >= 0 && s->heat_flux <= 0.25, s->comm, PETSC_ERR_USER_INPUT, "-sabot_heat_flux must be in [0, 0.25] (explicit stability of the conduction), got %g", (double)s->heat_flux);
  PetscCall(PetscOptionsBool("-sabot_q_tensor", "Viscosity as a normal stress along each grid axis with no hoop component: on the radial axis (r-z, 1D cylindrical and spherical) it does the work q_r du_r times the cell's mean cross-section instead of q_r times the volume change (the hoop part of the convergence overheats shocked gas in convergent flow); the cell on r = 0 keeps the scalar form; planar axes are unchanged", "Sabot", s->q_tensor, &s->q_tensor, NULL));
  PetscCall(PetscOptionsEnum("-sabot_limiter", "Slope limiter of the remap", "Sabot", SabotLimiterTypes, (PetscEnum)s->limiter, (PetscEnum *)&s->limiter, NULL));
  PetscCall(PetscOptionsBool("-sabot_predictor", "Drive the Lagrangian step with the half-step pressure (second order in time; 0 pairs the start-of-step pressure with time-centred rates, which undamped sound waves grow under: for comparison only)", "Sabot", s->predictor, &s->predictor, NULL));
  PetscCall(PetscOptionsEnum("-sabot_mixed_cell", "Mixed cells: equal_strain (every material the same share of the volume change, as CTH's homogeneous flow), compressibility (shares in proportion to vf/(rho c^2): equal pressure increments) or pressure_relax (equal-strain shares, then after the remap the materials exchange volume towards one pressure, doing their work at that pressure: -sabot_pressure_relax_*); void closes first in each", "Sabot", SabotMixedCells, (PetscEnum)s->mixed_cell, (PetscEnum *)&s->mixed_cell, NULL));
  PetscCall(SabotPressureRelaxOptions(PetscOptionsObject, s));
  PetscCall(PetscOptionsBool("-sabot_elastic_matrix", "Mixed cells holding an elastic (never yielding) material and plastic ones yield at the plastic materials' mean flow stress over (1 - f_e), f_e the elastic materials' share of the strength-bearing volume (0: any elastic material makes the cell elastic)", "Sabot", s->elastic_matrix, &s->elastic_matrix, NULL));
  PetscCall(PetscOptionsBool("-sabot_youngs", "Youngs' piecewise-linear interface reconstruction in mixed cells (0: donor-cell volume fractions, for comparison)", "Sabot", s->youngs, &s->youngs, NULL));
  {
    PetscBool gn = PETSC_FALSE, gn_set, rate_set;
    PetscCall(PetscOptionsEnum("-sabot_stress_rate", "Objective rate of the deviatoric stress: jaumann (spin W of the velocity gradient, midpoint rotation), green_naghdi (spin Omega = dR/dt R^T of the polar rotation of F = V R: each cell carries its left stretch V, Flanagan & Taylor 1987) or exact_spin (the Jaumann rotation by W done exactly, Rodrigues)", "Sabot", SabotStressRates, (PetscEnum)s->stress_rate, (PetscEnum *)&s->stress_rate, &rate_set));
    PetscCall(PetscOptionsBool("-sabot_green_naghdi", "Same as -sabot_stress_rate green_naghdi (the older name; before it rotated by W exactly, now exact_spin)", "Sabot", gn, &gn, &gn_set));
    PetscCheck(!(gn_set && rate_set) || (gn == (PetscBool)(s->stress_rate == SABOT_RATE_GREEN_NAGHDI)), s->comm, PETSC_ERR_USER_INPUT, "-sabot_green_naghdi %s contradicts -sabot_stress_rate %s: give -sabot_stress_rate (jaumann, green_naghdi or exact_spin) only", gn ? "1" : "0", SabotStressRates[s->stress_rate]);
    if (gn_set && !rate_set) s->stress_rate = gn ? SABOT_RATE_GREEN_NAGHDI : SABOT_RATE_JAUMANN;
  }
  PetscCall(PetscOptionsReal("-sabot_void_open_fraction", "In expansion a cell's void takes the share min(1, f_void / f0) of the volume change, the materials the rest (0: the void takes all of it, however little there is). With f0 > 0 a trace of void that the remap carries into a solid cannot grow without the solid going into tension first", "Sabot", s->void_open, &s->void_open, NULL));
  PetscCall(PetscOptionsEnum("-sabot_void_stress", "Deviatoric force of a cell whose void takes (part of) the step's volume change: frozen (all of it, as the material's stress stands) or released (its normal components in proportion to the share of the change its materials take, as the pressure and viscosity are; the shear in full)", "Sabot", SabotVoidStresses, (PetscEnum)s->void_stress, (PetscEnum *)&s->void_stress, NULL));
  PetscCall(PetscOptionsInt("-sabot_remap_state_order", "Order of the remap of the deviatoric stress (and back stress, stretch) and of each material's plastic strain, damage and bulking pressure: 1 donor cell, 2 Van Leer's limited slopes, as density and energy", "Sabot", s->state_order, &s->state_order, NULL));
  PetscCheck(s->state_order == 1 || s->state_order == 2, s->comm, PETSC_ERR_USER_INPUT, "-sabot_remap_state_order must be 1 (donor cell) or 2 (Van Leer), got %" PetscInt_FMT, s->state_order);
  PetscCall(PetscOptionsBool("-sabot_ke_fix", "Return the kinetic energy lost in the momentum remap to internal energy (conserves total energy)", "Sabot", s->ke_fix, &s->ke_fix, NULL));
  PetscCall(PetscOptionsBool("-sabot_ke_fix_emptied", "When the sweep empties one of a face's two cells, give the face's kinetic-energy loss all to the other one; a cell left with less than 1e-12 of its mass and fluxes (a trace) counts as emptied (default off: by the cells' pre-sweep masses, and an emptied cell's share is lost: about 1e-8 of the energy in problems with void; with the option energy is kept to round-off, but the Taylor anvil's foot narrows to 0.89 of an independent Lagrangian code's; see README, Known defects)", "Sabot", s->ke_fix_emptied, &s->ke_fix_emptied, NULL));
  PetscCall(PetscOptionsString("-sabot_view", "Time-series output: hdf5:FILE.h5 (with an XDMF sidecar) or vtk:FILE.vts", "Sabot", s->view_spec, s->view_spec, sizeof(s->view_spec), NULL));
  PetscCall(PetscOptionsReal("-sabot_view_interval", "Time between time-series dumps, s (0: every step)", "Sabot", s->view_interval, &s->view_interval, NULL));
  PetscCall(PetscOptionsString("-sabot_view_final", "Final-state output: hdf5:FILE.h5 or vtk:FILE.vts", "Sabot", s->final_spec, s->final_spec, sizeof(s->final_spec), NULL));
  PetscCall(PetscOptionsString("-sabot_history", "CSV file of global sums per step: mass, momentum, kinetic and internal energy, boundary work, J, per material mass and internal energy, the tracked penetrator, and per material, cumulative, J, what is inside its internal energy: viscous_heat (artificial viscosity), plastic_work (radial return), remap_heat (kinetic energy the remap loses, -sabot_ke_fix), deviatoric_work (s:D), friction_heat (boundary layer friction), pressure_work (-p dV), inflow_energy (internal energy carried in through the boundary), trace_energy (minus the internal energy of the traces below 1e-14 of a cell that the remap drops)", "Sabot", s->history_file, s->history_file, sizeof(s->history_file), NULL));
  PetscCall(PetscOptionsInt("-sabot_history_interval", "Steps between history lines", "Sabot", s->history_interval, &s->history_interval, NULL));
  PetscCall(PetscOptionsBool("-sabot_monitor", "Print one line per step", "Sabot", s->monitor, &s->monitor, NULL));
  PetscCall(PetscOptionsBool("-sabot_view_setup", "Print the resolved problem (grid, materials, bodies, boundaries) before running", "Sabot", s->view_setup, &s->view_setup, NULL));
  PetscCall(PetscOptionsString("-sabot_track", "Track this material as the penetrator: nose position, residual velocity, mass (history columns and the final report)", "Sabot", s->track_name, s->track_name, sizeof(s->track_name), NULL));
  {
    PetscInt n = 3;
    PetscCall(PetscOptionsRealArray("-sabot_track_direction", "Flight direction of the tracked penetrator (a vector)", "Sabot", s->track_dir, &n, NULL));
  }
  PetscCall(PetscOptionsReal("-sabot_track_surface", "Position of the target surface along the flight direction, m (depth of penetration is measured from it)", "Sabot", s->track_surface, &s->track_surface, NULL));
  PetscCall(PetscOptionsReal("-sabot_track_exit", "Position of the target's back face along the flight direction, m: the run stops when the penetrator's tail has passed it (perforation)", "Sabot", s->track_exit, &s->track_exit, NULL));
  PetscCall(PetscOptionsReal("-sabot_stop_when_at_rest", "Stop when the tracked penetrator's velocity along its flight direction falls below this, m/s (after it has reached the target surface)", "Sabot", s->stop_velocity, &s->stop_velocity, NULL));
  PetscCall(PetscOptionsBool("-sabot_allow_unused", "Warn instead of stopping when an option is never used", "Sabot", s->allow_unused, &s->allow_unused, NULL));
  PetscCall(SabotCheckpointOptions(PetscOptionsObject, s));
  PetscOptionsEnd();

  PetscCheck(s->geometry != SABOT_GEOM_AXISYMMETRIC || s->dim == 2, s->comm, PETSC_ERR_USER_INPUT, "-sabot_geometry axisymmetric needs -sabot_dim 2 (got %" PetscInt_FMT ")", s->dim);
  PetscCheck((s->geometry != SABOT_GEOM_CYLINDRICAL && s->geometry != SABOT_GEOM_SPHERICAL) || s->dim == 1, s->comm, PETSC_ERR_USER_INPUT, "-sabot_geometry %s needs -sabot_dim 1 (use axisymmetric in 2D)", SabotGeometries[s->geometry]);
  PetscCheck(s->cfl > 0 && s->cfl <= 1, s->comm, PETSC_ERR_USER_INPUT, "-sabot_cfl must be in (0, 1], got %g", (double)s->cfl);
  PetscCheck(s->dt_growth >= 1, s->comm, PETSC_ERR_USER_INPUT, "-sabot_dt_growth must be >= 1, got %g", (double)s->dt_growth);
  PetscCheck(s->void_open >= 0 && s->void_open <= 1, s->comm, PETSC_ERR_USER_INPUT, "-sabot_void_open_fraction must be in [0, 1] (0: the void takes all of an expansion), got %g", (double)s->void_open);
  PetscCheck(s->q_quadratic >= 0 && s->q_linear >= 0, s->comm, PETSC_ERR_USER_INPUT, "-sabot_q_quadratic and -sabot_q_linear must be >= 0");
  PetscCheck(s->max_time > 0 || s->max_steps < PETSC_MAX_INT, s->comm, PETSC_ERR_USER_INPUT, "Give -sabot_max_time (s) or -sabot_max_steps: the run needs an end");
  PetscCheck(s->history_interval >= 1, s->comm, PETSC_ERR_USER_INPUT, "-sabot_history_interval must be >= 1");
  PetscCall(SabotOutputCheckOptions(s));
  PetscCall(SabotMaterialsSetFromOptions(s));
  PetscCall(SabotBodiesSetFromOptions(s));
  PetscCall(SabotSlideSetFromOptions(s));
  if (s->track_name[0]) {
    PetscCall(SabotFindMaterial(s, s->track_name, &s->track));
    PetscCheck(s->track >= 0, s->comm, PETSC_ERR_USER_INPUT, "-sabot_track %s is not a material of -sabot_materials", s->track_name);
    PetscReal n = PetscSqrtReal(PetscSqr(s->track_dir[0]) + PetscSqr(s->track_dir[1]) + PetscSqr(s->track_dir[2]));
    PetscCheck(n > 0, s->comm, PETSC_ERR_USER_INPUT, "-sabot_track needs -sabot_track_direction (the flight direction, a non-zero vector)");
    for (PetscInt d = 0; d < 3; d++) s->track_dir[d] /= n;
  }
  PetscCheck(s->stop_velocity < 0 || s->track >= 0, s->comm, PETSC_ERR_USER_INPUT, "-sabot_stop_when_at_rest needs -sabot_track <material>");
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Stop on options nobody read (a misspelt key must not be silently ignored). */
static PetscErrorCode CheckUnusedOptions(Sabot s)
{
  PetscInt n;
  char   **names, **values;

  PetscFunctionBegin;
  PetscCall(PetscOptionsLeftGet(NULL, &n, &names, &values));
  std::string list;
  for (PetscInt i = 0; i < n; i++) {
    PetscBool skip = PETSC_FALSE;
    /* read by PETSc itself after this point (logging, finalisation) */
    const char *late[] = {"log_view", "options_left", "malloc_dump", "malloc_debug", "memory_view", "help", "options_view", "info", "log_trace", "fp_trap", "on_error_abort", "no_signal_handler", "history", NULL};
    for (PetscInt k = 0; late[k]; k++) {
      PetscBool m;
      PetscCall(PetscStrbeginswith(names[i], late[k], &m));
      if (m) skip = PETSC_TRUE;
    }
    if (!skip) list += std::string(" -") + names[i];
  }
  PetscCall(PetscOptionsLeftRestore(NULL, &n, &names, &values));
  if (!list.empty()) {
    if (s->allow_unused) PetscCall(PetscPrintf(s->comm, "sabot: warning: unused options:%s\n", list.c_str()));
    else SETERRQ(s->comm, PETSC_ERR_USER_INPUT, "Unused options (misspelt, or not meant for this problem):%s. Run with -help to list the options; -sabot_allow_unused turns this into a warning", list.c_str());
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotSetUp(Sabot s)
{
  const PetscInt  dim = s->dim;
  DMBoundaryType  bt[3];
  PetscInt        M[3] = {64, 64, 64};

  PetscFunctionBegin;
  if (s->setup_called) PetscFunctionReturn(PETSC_SUCCESS);
  for (PetscInt d = 0; d < 3; d++) bt[d] = (d < dim && s->axis[d].bc[0] == SABOT_BC_PERIODIC) ? DM_BOUNDARY_PERIODIC : DM_BOUNDARY_GHOSTED;
  if (dim == 1) PetscCall(DMDACreate1d(s->comm, bt[0], M[0], 1, SABOT_GHOST, NULL, &s->da));
  else if (dim == 2) PetscCall(DMDACreate2d(s->comm, bt[0], bt[1], DMDA_STENCIL_BOX, M[0], M[1], PETSC_DECIDE, PETSC_DECIDE, 1, SABOT_GHOST, NULL, NULL, &s->da));
  else PetscCall(DMDACreate3d(s->comm, bt[0], bt[1], bt[2], DMDA_STENCIL_BOX, M[0], M[1], M[2], PETSC_DECIDE, PETSC_DECIDE, PETSC_DECIDE, 1, SABOT_GHOST, NULL, NULL, NULL, &s->da));
  PetscCall(DMSetFromOptions(s->da));
  PetscCall(DMSetUp(s->da));
  PetscCall(SabotGhostScatterCreate(s->da, &s->ghost));
  {
    PetscInt N[3], xs[3], xm[3], gs[3], gm[3];
    PetscCall(DMDAGetInfo(s->da, NULL, &N[0], &N[1], &N[2], NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL));
    PetscCall(DMDAGetCorners(s->da, &xs[0], &xs[1], &xs[2], &xm[0], &xm[1], &xm[2]));
    PetscCall(DMDAGetGhostCorners(s->da, &gs[0], &gs[1], &gs[2], &gm[0], &gm[1], &gm[2]));
    for (PetscInt d = 0; d < 3; d++) {
      if (d >= dim) {
        N[d] = 1; xs[d] = 0; xm[d] = 1; gs[d] = 0; gm[d] = 1;
        s->axis[d].lo = 0; s->axis[d].hi = 1; s->axis[d].fine[0] = s->axis[d].fine[1] = 0;
      }
      s->axis[d].n = N[d];
      s->box.xs[d] = xs[d]; s->box.xm[d] = xm[d]; s->box.gs[d] = gs[d]; s->box.gm[d] = gm[d];
      PetscCheck(d >= dim || xm[d] >= SABOT_GHOST, s->comm, PETSC_ERR_USER_INPUT, "Each rank needs at least %d cells per direction; direction %" PetscInt_FMT " has %" PetscInt_FMT " on rank %d: use fewer ranks or more cells", SABOT_GHOST, d, xm[d], s->rank);
      PetscCall(SabotAxisBuild(&s->axis[d], d, d < dim ? s->geometry : SABOT_GEOM_PLANAR, s->comm));
      s->axis[d].cv_measure = (PetscBool)(d == 0 && s->geometry != SABOT_GEOM_PLANAR && s->cv_measure);
    }
    s->box.st[0] = 1;
    s->box.st[1] = gm[0];
    s->box.st[2] = gm[0] * gm[1];
    s->box.n     = gm[0] * gm[1] * gm[2];
  }
  /* fields */
  const PetscInt nm = (PetscInt)s->mat.size();
  s->hist.ledger.assign((size_t)(SABOT_LEDGER_N * nm), 0.0);
  auto newvec = [&](Vec *v) -> PetscErrorCode {
    PetscFunctionBegin;
    PetscCall(DMCreateLocalVector(s->da, v));
    PetscCall(VecSet(*v, 0.0));
    PetscFunctionReturn(PETSC_SUCCESS);
  };
  s->f.vf.resize(nm); s->f.rho.resize(nm); s->f.sie.resize(nm); s->f.pm.resize(nm); s->f.csm.resize(nm); s->f.share.resize(nm);
  for (PetscInt m = 0; m < nm; m++) {
    PetscCall(newvec(&s->f.vf[m]));
    PetscCall(newvec(&s->f.rho[m]));
    PetscCall(newvec(&s->f.sie[m]));
    PetscCall(newvec(&s->f.pm[m]));
    PetscCall(newvec(&s->f.csm[m]));
    PetscCall(newvec(&s->f.share[m]));
  }
  for (PetscInt d = 0; d < dim; d++) {
    PetscCall(newvec(&s->f.u[d]));
    PetscCall(newvec(&s->f.u0[d]));
    PetscCall(newvec(&s->f.q[d]));
    PetscCall(newvec(&s->f.flux[d]));
    PetscCall(newvec(&s->f.dv[d]));
  }
  if (s->strength) {
    const PetscInt ncomp[4] = {0, 3, 4, 6}; /* xx yy zz in 1D; + xy in 2D; all six in 3D */
    s->f.eqps.resize(nm);
    s->f.dmg.resize(nm);
    s->f.bulk.resize(nm); /* NULL where the material has no JH-2 bulking */
    for (PetscInt m = 0; m < nm; m++) {
      PetscCall(newvec(&s->f.eqps[m]));
      PetscCall(newvec(&s->f.dmg[m]));
      if (s->mat[m].jh_beta > 0) PetscCall(newvec(&s->f.bulk[m]));
    }
    for (PetscInt c = 0; c < ncomp[dim]; c++) {
      PetscCall(newvec(&s->f.s[c]));
      PetscCall(newvec(&s->f.D[c]));
      if (s->kinematic) PetscCall(newvec(&s->f.alpha[c]));
      if (s->stress_rate == SABOT_RATE_GREEN_NAGHDI && dim > 1) PetscCall(newvec(&s->f.stretch[c])); /* V - I = 0 (1D: no spin, Omega = 0) */
    }
    for (PetscInt c = 0; c < (dim == 3 ? 3 : (dim == 2 ? 1 : 0)); c++) PetscCall(newvec(&s->f.W[c]));
    PetscCall(newvec(&s->f.G));
    PetscCall(newvec(&s->f.strained));
    PetscCall(VecSet(s->f.strained, 1.0));
  }
  PetscCall(newvec(&s->f.p));
  PetscCall(newvec(&s->f.cs));
  PetscCall(newvec(&s->f.vol));
  s->f.work.resize(14); /* scratch; 8..13 hold the six cell deviators phi s from SabotStressForces to SabotStressWork */
  for (auto &w : s->f.work) PetscCall(newvec(&w));
  /* geometry: cell volumes and face areas over the ghosted box */
  {
    PetscScalar *V, *A[3];
    PetscInt     glo[3], ghi[3];
    const PetscInt g = SABOT_GHOST;
    SabotGhostedRange(s->box, glo, ghi);
    PetscCall(VecGetArray(s->f.vol, &V));
    for (PetscInt d = 0; d < dim; d++) PetscCall(VecGetArray(s->f.work[d], &A[d]));
    SabotForBox(s->box, glo, ghi, [&](PetscInt i, PetscInt j, PetscInt k, PetscInt o) {
      V[o] = s->axis[0].cm[i + g] * s->axis[1].cm[j + g] * s->axis[2].cm[k + g];
      for (PetscInt d = 0; d < dim; d++) A[d][o] = SabotFaceArea(s, d, i, j, k);
    });
    PetscCall(VecRestoreArray(s->f.vol, &V));
    for (PetscInt d = 0; d < dim; d++) PetscCall(VecRestoreArray(s->f.work[d], &A[d]));
  }
  PetscCall(SabotSlideSetUp(s));
  PetscCall(SabotInitialize(s));
  if (s->strength) PetscCall(SabotStressUpdate(s)); /* shear moduli for the first time step (no strain yet) */
  PetscCall(SabotCheckpointSetUp(s)); /* -sabot_restart replaces the initial state */
  PetscCall(CheckUnusedOptions(s));
  PetscCall(SabotOutputSetUp(s));
  s->setup_called = PETSC_TRUE;
  if (s->view_setup) PetscCall(SabotView(s, PETSC_VIEWER_STDOUT_(s->comm)));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotStep(Sabot s)
{
  PetscFunctionBegin;
  PetscCall(PetscLogEventBegin(SABOT_Step, 0, 0, 0, 0));
  PetscCall(SabotComputeTimeStep(s));
  PetscCall(SabotSlideApply(s));
  PetscCall(SabotLagrangeStep(s));
  PetscCall(SabotRemap(s));
  PetscCall(SabotPressureRelaxApply(s)); /* -sabot_mixed_cell pressure_relax only */
  PetscCall(SabotUpdateEOS(s));
  PetscCall(SabotStressUpdate(s));
  s->time += s->dt;
  s->step++;
  s->dt_prev = s->dt;
  PetscCall(PetscLogEventEnd(SABOT_Step, 0, 0, 0, 0));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotSolve(Sabot s)
{
  PetscFunctionBegin;
  PetscCall(SabotSetUp(s));
  if (s->view_spec[0]) PetscCall(SabotOutputWrite(s, PETSC_FALSE));
  PetscCall(SabotHistoryWrite(s));
  const PetscReal tend = s->max_time > 0 ? s->max_time * (1 - 1e-12) : PETSC_MAX_REAL;
  while (s->time < tend && s->step < s->max_steps) {
    PetscCall(SabotStep(s));
    if (s->monitor) {
      PetscReal mass, mom[3], ke, ie;
      PetscCall(SabotGlobalSums(s, &mass, mom, &ke, &ie, NULL));
      PetscCall(PetscPrintf(s->comm, "step %6" PetscInt_FMT " time %.6e dt %.4e mass %.10e energy %.10e\n", s->step, (double)s->time, (double)s->dt, (double)mass, (double)(ke + ie)));
    }
    if (s->step % s->history_interval == 0) PetscCall(SabotHistoryWrite(s));
    if (s->stop_velocity >= 0) {
      PetscReal nose, tail, vel, mass;
      PetscCall(SabotTrack(s, &nose, &tail, &vel, &mass, NULL, NULL, NULL));
      if (nose - s->track_surface > 0) s->track_started = PETSC_TRUE;
      const PetscBool through = (PetscBool)(s->track_exit > s->track_surface && tail > s->track_exit);
      if (s->track_started && (vel < s->stop_velocity || through)) {
        PetscCall(PetscPrintf(s->comm, "sabot: the penetrator %s at step %" PetscInt_FMT ", t = %g s (velocity %g m/s)\n", through ? "is through the target" : "came to rest", s->step, (double)s->time, (double)vel));
        break;
      }
    }
    if (s->view_spec[0] && (s->view_interval <= 0 || s->time >= s->next_view * (1 - 1e-12))) PetscCall(SabotOutputWrite(s, PETSC_FALSE));
    PetscBool stop;
    PetscCall(SabotCheckpointStep(s, &stop));
    if (stop) PetscFunctionReturn(PETSC_SUCCESS); /* SIGTERM: the checkpoint is the run's result */
  }
  if (s->step % s->history_interval != 0) PetscCall(SabotHistoryWrite(s));
  if (s->track >= 0) {
    PetscReal nose, tail, vel, mass;
    PetscCall(SabotTrack(s, &nose, &tail, &vel, &mass, NULL, NULL, NULL));
    PetscCall(PetscPrintf(s->comm, "sabot: penetrator %s: depth of penetration %.6g m (nose at %.6g m along the flight direction), velocity %.6g m/s, mass %.6g kg, length %.6g m\n", s->track_name, (double)(nose - s->track_surface), (double)nose, (double)vel, (double)mass, (double)(nose - tail)));
  }
  PetscCall(SabotOutputWrite(s, PETSC_TRUE));
  PetscCall(SabotCheckpointFinal(s));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotGetTime(Sabot s, PetscReal *t, PetscInt *step)
{
  PetscFunctionBegin;
  if (t) *t = s->time;
  if (step) *step = s->step;
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotView(Sabot s, PetscViewer v)
{
  const char *xyz[3] = {"x", "y", "z"};

  PetscFunctionBegin;
  PetscCall(PetscViewerASCIIPrintf(v, "sabot problem: %" PetscInt_FMT "D %s, %d rank(s)\n", s->dim, SabotGeometries[s->geometry], s->size));
  PetscCall(PetscViewerASCIIPushTab(v));
  for (PetscInt d = 0; d < s->dim; d++) {
    const SabotAxis &ax = s->axis[d];
    PetscReal        hmin = PETSC_MAX_REAL, hmax = 0;
    for (PetscInt i = 0; i < ax.n; i++) {
      hmin = PetscMin(hmin, ax.dx[i + SABOT_GHOST]);
      hmax = PetscMax(hmax, ax.dx[i + SABOT_GHOST]);
    }
    PetscCall(PetscViewerASCIIPrintf(v, "%s: %" PetscInt_FMT " cells on [%g, %g] m, cell size %g..%g m, boundaries %s / %s\n", xyz[d], ax.n, (double)ax.lo, (double)ax.hi, (double)hmin, (double)hmax, SabotBCTypes[ax.bc[0]], SabotBCTypes[ax.bc[1]]));
  }
  PetscCall(PetscViewerASCIIPrintf(v, "time: end %g s, max steps %" PetscInt_FMT ", CFL %g; viscosity c_q %g c_l %g%s%s; heat flux c_h %g; limiter %s; predictor %s; KE fix %s; radial swept area %s; state remap order %" PetscInt_FMT "; sweep order %s; shear corners %s; normal deviatoric force at free surfaces %s; shear %s%s\n", (double)s->max_time, s->max_steps, (double)s->cfl, (double)s->q_quadratic, (double)s->q_linear, s->q_tensor ? " tensor" : "", s->q_limiter ? " christensen-limited" : "", (double)s->heat_flux, SabotLimiterTypes[s->limiter], s->predictor ? "on" : "off", s->ke_fix ? "on" : "off", s->swept_area ? "on" : "off", s->state_order, s->remap_symmetric && s->dim > 1 ? "the mean over every order" : "alternating", SabotShearCornerTypes[s->shear_corners], s->normal_share ? "times the face share (-sabot_normal_share)" : "in full", s->shear_face_share ? "times each face's share (-sabot_shear_face_share)" : "times each corner's smaller face share", s->shear_strained ? " (shear rates times the strained share: -sabot_shear_strained)" : ""));
  for (auto &m : s->mat) {
    PetscCall(PetscViewerASCIIPrintf(v, "material %s (cv %g J/(kg K)):\n", m.name.c_str(), (double)m.cv));
    PetscCall(PetscViewerASCIIPushTab(v));
    PetscCall(SabotEOSView(m.eos, v));
    PetscCall(SabotStrengthView(m.strength, v));
    if (m.failure) PetscCall(SabotFailureView(m.failure, v));
    PetscCall(PetscViewerASCIIPopTab(v));
  }
  for (auto &b : s->body)
    PetscCall(PetscViewerASCIIPrintf(v, "body %s: %s of %s, density %g kg/m^3, sie %g J/kg, velocity (%g, %g, %g) m/s\n", b.name.c_str(), SabotShapes[b.shape], s->mat[b.material].name.c_str(), (double)b.density, (double)b.sie, (double)b.velocity[0], (double)b.velocity[1], (double)b.velocity[2]));
  if (s->sedov_energy > 0) PetscCall(PetscViewerASCIIPrintf(v, "energy source: %g J at (%g, %g, %g) m, radius %g m\n", (double)s->sedov_energy, (double)s->sedov_center[0], (double)s->sedov_center[1], (double)s->sedov_center[2], (double)s->sedov_radius));
  PetscCall(PetscViewerASCIIPopTab(v));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotDestroy(Sabot *sp)
{
  Sabot s = *sp;

  PetscFunctionBegin;
  if (!s) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(SabotOutputFinalize(s));
  auto del = [](std::vector<Vec> &v) -> PetscErrorCode {
    PetscFunctionBegin;
    for (auto &x : v) PetscCall(VecDestroy(&x));
    PetscFunctionReturn(PETSC_SUCCESS);
  };
  PetscCall(del(s->f.vf));
  PetscCall(del(s->f.rho));
  PetscCall(del(s->f.sie));
  PetscCall(del(s->f.pm));
  PetscCall(del(s->f.csm));
  PetscCall(del(s->f.share));
  PetscCall(del(s->f.eqps));
  PetscCall(del(s->f.dmg));
  PetscCall(del(s->f.bulk));
  for (PetscInt c = 0; c < 6; c++) {
    PetscCall(VecDestroy(&s->f.s[c]));
    PetscCall(VecDestroy(&s->f.alpha[c]));
    PetscCall(VecDestroy(&s->f.stretch[c]));
    PetscCall(VecDestroy(&s->f.D[c]));
  }
  for (PetscInt c = 0; c < 3; c++) PetscCall(VecDestroy(&s->f.W[c]));
  PetscCall(SabotRemapSymmetricDestroy(s));
  PetscCall(VecDestroy(&s->f.G));
  PetscCall(VecDestroy(&s->f.strained));
  PetscCall(SabotSlideDestroy(s));
  PetscCall(del(s->f.work));
  for (PetscInt d = 0; d < 3; d++) {
    PetscCall(VecDestroy(&s->f.u[d]));
    PetscCall(VecDestroy(&s->f.u0[d]));
    PetscCall(VecDestroy(&s->f.q[d]));
    PetscCall(VecDestroy(&s->f.flux[d]));
    PetscCall(VecDestroy(&s->f.dv[d]));
  }
  PetscCall(VecDestroy(&s->f.p));
  PetscCall(VecDestroy(&s->f.cs));
  PetscCall(VecDestroy(&s->f.vol));
  for (auto &m : s->mat) {
    PetscCall(SabotEOSDestroy(&m.eos));
    PetscCall(SabotStrengthDestroy(&m.strength));
    PetscCall(SabotFailureDestroy(&m.failure));
  }
  PetscCall(SabotGhostScatterDestroy(&s->ghost));
  PetscCall(DMDestroy(&s->da));
  delete s;
  *sp = NULL;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Output through PETSc viewers: HDF5 (one dataset per cell field, cell-centre and face coordinates,
   attributes time/step/dim/geometry/materials; a time series as groups /dump_NNNNN) with an XDMF
   sidecar for ParaView and VisIt, and VTK structured grids for a quick look. */
#include <sabot/sabotimpl.h>
#include <petscviewerhdf5.h>
#include <string>

typedef enum { OUT_NONE, OUT_HDF5, OUT_VTK } OutKind;

static PetscErrorCode ParseSpec(MPI_Comm comm, const char opt[], const char spec[], OutKind *kind, std::string *file)
{
  PetscFunctionBegin;
  *kind = OUT_NONE;
  if (!spec[0]) PetscFunctionReturn(PETSC_SUCCESS);
  std::string s(spec);
  size_t      c = s.find(':');
  PetscCheck(c != std::string::npos && c + 1 < s.size(), comm, PETSC_ERR_USER_INPUT, "%s %s: expected hdf5:FILE.h5 or vtk:FILE.vts", opt, spec);
  std::string t = s.substr(0, c);
  *file         = s.substr(c + 1);
  if (t == "hdf5") *kind = OUT_HDF5;
  else if (t == "vtk") *kind = OUT_VTK;
  else SETERRQ(comm, PETSC_ERR_USER_INPUT, "%s %s: unknown viewer type '%s' (allowed: hdf5, vtk)", opt, spec, t.c_str());
  PetscFunctionReturn(PETSC_SUCCESS);
}

static std::vector<std::string> FieldNames(Sabot);
static const char *StressNames[6] = {"s_xx", "s_yy", "s_zz", "s_xy", "s_yz", "s_zx"};

/* The XDMF description of the dumps written so far (rewritten at every dump, so it is always valid). */
static std::vector<std::pair<std::string, PetscReal>> xdmf_dumps;

static PetscErrorCode WriteXDMF(Sabot s, const std::string &h5, const std::string &xmf, const std::vector<std::pair<std::string, PetscReal>> &dumps)
{
  FILE       *fp;
  const char *xyz[3] = {"x", "y", "z"};
  std::string base = h5.substr(h5.find_last_of('/') == std::string::npos ? 0 : h5.find_last_of('/') + 1);
  char        nodes[128] = "", cells[128] = "";

  PetscFunctionBegin;
  if (s->dim < 2) PetscFunctionReturn(PETSC_SUCCESS); /* XDMF has no 1D rectilinear mesh; read the HDF5 directly */
  for (PetscInt d = s->dim - 1; d >= 0; d--) {
    char b1[32], b2[32];
    PetscCall(PetscSNPrintf(b1, sizeof(b1), "%s%" PetscInt_FMT, nodes[0] ? " " : "", s->axis[d].n + 1));
    PetscCall(PetscSNPrintf(b2, sizeof(b2), "%s%" PetscInt_FMT, cells[0] ? " " : "", s->axis[d].n));
    PetscCall(PetscStrlcat(nodes, b1, sizeof(nodes)));
    PetscCall(PetscStrlcat(cells, b2, sizeof(cells)));
  }
  const std::vector<std::string> names = FieldNames(s);
  PetscCall(PetscFOpen(s->comm, xmf.c_str(), "w", &fp));
  PetscCall(PetscFPrintf(s->comm, fp, "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n  <Grid Name=\"sabot\" GridType=\"Collection\" CollectionType=\"Temporal\">\n"));
  for (auto &dp : dumps) {
    PetscCall(PetscFPrintf(s->comm, fp, "   <Grid Name=\"%s\" GridType=\"Uniform\">\n    <Time Value=\"%.9e\"/>\n", dp.first.empty() ? "final" : dp.first.c_str(), (double)dp.second));
    PetscCall(PetscFPrintf(s->comm, fp, "    <Topology TopologyType=\"%dDRectMesh\" Dimensions=\"%s\"/>\n    <Geometry GeometryType=\"%s\">\n", (int)s->dim, nodes, s->dim == 2 ? "VXVY" : "VXVYVZ"));
    for (PetscInt d = 0; d < s->dim; d++) PetscCall(PetscFPrintf(s->comm, fp, "     <DataItem Dimensions=\"%" PetscInt_FMT "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">%s:/%s_faces</DataItem>\n", s->axis[d].n + 1, base.c_str(), xyz[d]));
    PetscCall(PetscFPrintf(s->comm, fp, "    </Geometry>\n"));
    for (auto &n : names) PetscCall(PetscFPrintf(s->comm, fp, "    <Attribute Name=\"%s\" AttributeType=\"Scalar\" Center=\"Cell\">\n     <DataItem Dimensions=\"%s\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">%s:%s/%s</DataItem>\n    </Attribute>\n", n.c_str(), cells, base.c_str(), dp.first.c_str(), n.c_str()));
    PetscCall(PetscFPrintf(s->comm, fp, "   </Grid>\n"));
  }
  PetscCall(PetscFPrintf(s->comm, fp, "  </Grid>\n </Domain>\n</Xdmf>\n"));
  PetscCall(PetscFClose(s->comm, fp));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Evaluate one named cell field into the local vector out (owned cells). */
static PetscErrorCode ComputeField(Sabot s, const std::string &name, Vec out)
{
  const SabotBox &b = s->box;
  const PetscInt  nm = (PetscInt)s->mat.size();
  PetscInt        lo[3], hi[3];
  PetscScalar    *o_;
  std::vector<const PetscScalar *> vf(nm), rho(nm), sie(nm);

  PetscFunctionBegin;
  SabotOwnedRange(b, lo, hi);
  PetscCall(VecGetArray(out, &o_));
  for (PetscInt m = 0; m < nm; m++) {
    PetscCall(VecGetArrayRead(s->f.vf[m], &vf[m]));
    PetscCall(VecGetArrayRead(s->f.rho[m], &rho[m]));
    PetscCall(VecGetArrayRead(s->f.sie[m], &sie[m]));
  }
  auto copy = [&](Vec v) -> PetscErrorCode {
    const PetscScalar *a;
    PetscFunctionBegin;
    PetscCall(VecGetArrayRead(v, &a));
    SabotForBox(b, lo, hi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) { o_[o] = a[o]; });
    PetscCall(VecRestoreArrayRead(v, &a));
    PetscFunctionReturn(PETSC_SUCCESS);
  };
  if (name == "density") SabotForBox(b, lo, hi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) {
      PetscReal r = 0;
      for (PetscInt m = 0; m < nm; m++) r += vf[m][o] * rho[m][o];
      o_[o] = r;
    });
  else if (name == "sie") SabotForBox(b, lo, hi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) {
      PetscReal r = 0, e = 0;
      for (PetscInt m = 0; m < nm; m++) {
        r += vf[m][o] * rho[m][o];
        e += vf[m][o] * rho[m][o] * sie[m][o];
      }
      o_[o] = r > 0 ? e / r : 0;
    });
  else if (name == "pressure") PetscCall(copy(s->f.p));
  else if (name == "layer") PetscCall(copy(s->slide.layer));
  else if (name.rfind("friction_", 0) == 0) PetscCall(copy(s->slide.force[name[9] - 'x']));
  else if (name == "von_mises") {
    const PetscScalar *sc[6] = {NULL, NULL, NULL, NULL, NULL, NULL};
    for (PetscInt c = 0; c < 6; c++)
      if (s->f.s[c]) PetscCall(VecGetArrayRead(s->f.s[c], &sc[c]));
    SabotForBox(b, lo, hi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) {
      PetscReal j2 = 0;
      for (PetscInt c = 0; c < 6; c++)
        if (sc[c]) j2 += (c < 3 ? 0.5 : 1.0) * sc[c][o] * sc[c][o];
      o_[o] = PetscSqrtReal(3 * j2);
    });
    for (PetscInt c = 0; c < 6; c++)
      if (s->f.s[c]) PetscCall(VecRestoreArrayRead(s->f.s[c], &sc[c]));
  } else if (name.rfind("s_", 0) == 0 && name.size() == 4) {
    for (PetscInt c = 0; c < 6; c++)
      if (name == StressNames[c]) PetscCall(copy(s->f.s[c]));
  } else if (name.rfind("alpha_", 0) == 0 && name.size() == 8) {
    for (PetscInt c = 0; c < 6; c++)
      if (name == std::string("alpha_") + (StressNames[c] + 2)) PetscCall(copy(s->f.alpha[c]));
  } else if (name.rfind("V_", 0) == 0 && name.size() == 4) { /* the left stretch V = I + (V - I) */
    for (PetscInt c = 0; c < 6; c++)
      if (name == std::string("V_") + (StressNames[c] + 2)) {
        PetscCall(copy(s->f.stretch[c]));
        if (c < 3) SabotForBox(b, lo, hi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) { o_[o] += 1.0; });
      }
  }
  else if (name == "sound_speed") PetscCall(copy(s->f.cs));
  else if (name[0] == 'v' && name.size() == 2) {
    const PetscInt     c = name[1] - 'x';
    const PetscScalar *u;
    PetscCall(VecGetArrayRead(s->f.u[c], &u));
    SabotForBox(b, lo, hi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) { o_[o] = 0.5 * (u[o] + u[o + b.st[c]]); });
    PetscCall(VecRestoreArrayRead(s->f.u[c], &u));
  } else {
    for (PetscInt m = 0; m < nm; m++) {
      const std::string &mn = s->mat[m].name;
      if (name == "vf_" + mn) SabotForBox(b, lo, hi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) { o_[o] = vf[m][o]; });
      else if (name == "density_" + mn) SabotForBox(b, lo, hi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) { o_[o] = rho[m][o]; });
      else if (name == "sie_" + mn) SabotForBox(b, lo, hi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) { o_[o] = sie[m][o]; });
      else if (name == "pressure_" + mn) PetscCall(copy(s->f.pm[m]));
      else if (name == "eqps_" + mn) PetscCall(copy(s->f.eqps[m]));
      else if (name == "damage_" + mn) PetscCall(copy(s->f.dmg[m]));
      else if (name == "bulking_" + mn) PetscCall(copy(s->f.bulk[m]));
    }
  }
  for (PetscInt m = 0; m < nm; m++) {
    PetscCall(VecRestoreArrayRead(s->f.vf[m], &vf[m]));
    PetscCall(VecRestoreArrayRead(s->f.rho[m], &rho[m]));
    PetscCall(VecRestoreArrayRead(s->f.sie[m], &sie[m]));
  }
  PetscCall(VecRestoreArray(out, &o_));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static std::vector<std::string> FieldNames(Sabot s)
{
  const char *xyz[3] = {"x", "y", "z"};
  std::vector<std::string> names = {"density", "pressure", "sie", "sound_speed"};
  for (PetscInt d = 0; d < s->dim; d++) names.push_back(std::string("v") + xyz[d]);
  for (auto &m : s->mat)
    for (const char *f : {"vf_", "density_", "sie_", "pressure_"}) names.push_back(f + m.name);
  if (s->strength) {
    for (PetscInt c = 0; c < 6; c++)
      if (s->f.s[c]) names.push_back(StressNames[c]);
    for (PetscInt c = 0; c < 6; c++)
      if (s->f.alpha[c]) names.push_back(std::string("alpha_") + (StressNames[c] + 2));
    for (PetscInt c = 0; c < 6; c++)
      if (s->f.stretch[c]) names.push_back(std::string("V_") + (StressNames[c] + 2));
    names.push_back("von_mises");
    for (auto &m : s->mat)
      for (const char *f : {"eqps_", "damage_"}) names.push_back(f + m.name);
    for (size_t m = 0; m < s->mat.size(); m++)
      if (s->f.bulk[m]) names.push_back("bulking_" + s->mat[m].name); /* JH-2 Delta p, Pa */
  }
  if (!s->slide.pairs.empty()) {
    const char *xyz[3] = {"x", "y", "z"};
    names.push_back("layer");
    for (PetscInt d = 0; d < s->dim; d++) names.push_back(std::string("friction_") + xyz[d]);
  }
  return names;
}

/* Owned cells of a local vector into a global one. (DMLocalToGlobal with INSERT_VALUES would also
   send the local vector's ghosts back onto their owners on a periodic DMDA.) */
static PetscErrorCode CopyOwned(Sabot s, Vec local, Vec global)
{
  const PetscScalar *l;
  PetscScalar       *g;
  PetscInt           lo[3], hi[3], n = 0;

  PetscFunctionBegin;
  PetscCall(VecGetArrayRead(local, &l));
  PetscCall(VecGetArray(global, &g));
  SabotOwnedRange(s->box, lo, hi);
  SabotForBox(s->box, lo, hi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) { g[n++] = l[o]; });
  PetscCall(VecRestoreArray(global, &g));
  PetscCall(VecRestoreArrayRead(local, &l));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Write all cell fields into the current group of an HDF5 viewer, or as VTK fields. */
static PetscErrorCode WriteFields(Sabot s, PetscViewer v)
{
  PetscFunctionBegin;
  for (auto &n : FieldNames(s)) {
    Vec g;
    PetscCall(ComputeField(s, n, s->f.work[3]));
    PetscCall(DMCreateGlobalVector(s->da, &g));
    PetscCall(CopyOwned(s, s->f.work[3], g));
    PetscCall(PetscObjectSetName((PetscObject)g, n.c_str()));
    PetscCall(VecView(g, v));
    PetscCall(VecDestroy(&g)); /* the VTK viewer keeps its own reference until it writes */
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Root of an HDF5 file: coordinates (cell centres and faces) and the problem's attributes. */
static PetscErrorCode WriteHDF5Header(Sabot s, PetscViewer v)
{
  const char *xyz[3] = {"x", "y", "z"};
  std::string mats;

  PetscFunctionBegin;
  for (PetscInt d = 0; d < s->dim; d++) {
    const SabotAxis &ax = s->axis[d];
    for (PetscInt faces = 0; faces < 2; faces++) {
      const PetscInt n = ax.n + faces;
      Vec            c;
      PetscScalar   *a;
      char           name[32];
      PetscCall(VecCreateMPI(s->comm, s->rank == 0 ? n : 0, n, &c));
      PetscCall(VecGetArray(c, &a));
      if (s->rank == 0)
        for (PetscInt i = 0; i < n; i++) a[i] = faces ? ax.xf[i + SABOT_GHOST] : ax.xc[i + SABOT_GHOST];
      PetscCall(VecRestoreArray(c, &a));
      PetscCall(PetscSNPrintf(name, sizeof(name), "%s%s", xyz[d], faces ? "_faces" : ""));
      PetscCall(PetscObjectSetName((PetscObject)c, name));
      PetscCall(VecView(c, v));
      PetscCall(VecDestroy(&c));
    }
  }
  for (auto &m : s->mat) mats += (mats.empty() ? "" : ",") + m.name;
  PetscInt dim = s->dim;
  PetscCall(PetscViewerHDF5WriteAttribute(v, "/", "dim", PETSC_INT, &dim));
  PetscCall(PetscViewerHDF5WriteAttribute(v, "/", "geometry", PETSC_STRING, SabotGeometries[s->geometry]));
  PetscCall(PetscViewerHDF5WriteAttribute(v, "/", "materials", PETSC_STRING, mats.c_str()));
  /* the -sabot_track material, so that pictures know the penetrator without being told */
  if (s->track >= 0) PetscCall(PetscViewerHDF5WriteAttribute(v, "/", "track", PETSC_STRING, s->mat[s->track].name.c_str()));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode WriteHDF5State(Sabot s, PetscViewer v, const char group[])
{
  PetscFunctionBegin;
  PetscCall(PetscViewerHDF5PushGroup(v, group));
  PetscCall(WriteFields(s, v));
  PetscCall(PetscViewerHDF5WriteAttribute(v, group, "time", PETSC_REAL, &s->time));
  PetscCall(PetscViewerHDF5WriteAttribute(v, group, "step", PETSC_INT, &s->step));
  PetscCall(PetscViewerHDF5PopGroup(v));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* VTK needs coordinates on the DMDA: the cell centres. */
static PetscErrorCode SetVTKCoordinates(Sabot s)
{
  DM           cdm;
  Vec          c;
  PetscScalar *a;
  PetscInt     lo[3], hi[3], n = 0;

  PetscFunctionBegin;
  PetscCall(DMDASetUniformCoordinates(s->da, 0, 1, 0, 1, 0, 1));
  PetscCall(DMGetCoordinateDM(s->da, &cdm));
  PetscCall(DMGetCoordinates(s->da, &c));
  PetscCall(VecGetArray(c, &a));
  SabotOwnedRange(s->box, lo, hi);
  for (PetscInt k = lo[2]; k < hi[2]; k++)
    for (PetscInt j = lo[1]; j < hi[1]; j++)
      for (PetscInt i = lo[0]; i < hi[0]; i++) {
        const PetscInt I[3] = {i, j, k};
        for (PetscInt d = 0; d < s->dim; d++) a[n++] = s->axis[d].xc[I[d] + SABOT_GHOST];
      }
  PetscCall(VecRestoreArray(c, &a));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Called from SabotSetFromOptions: a bad viewer specification stops the run before any work. */
PetscErrorCode SabotOutputCheckOptions(Sabot s)
{
  OutKind     kind;
  std::string file;

  PetscFunctionBegin;
  PetscCall(ParseSpec(s->comm, "-sabot_view", s->view_spec, &kind, &file));
  PetscCall(ParseSpec(s->comm, "-sabot_view_final", s->final_spec, &kind, &file));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotOutputSetUp(Sabot s)
{
  OutKind     kind, fkind;
  std::string file, ffile;

  PetscFunctionBegin;
  PetscCall(ParseSpec(s->comm, "-sabot_view", s->view_spec, &kind, &file));
  PetscCall(ParseSpec(s->comm, "-sabot_view_final", s->final_spec, &fkind, &ffile));
  if (kind == OUT_VTK || fkind == OUT_VTK) PetscCall(SetVTKCoordinates(s));
  if (kind == OUT_HDF5) {
    PetscCall(PetscViewerHDF5Open(s->comm, file.c_str(), FILE_MODE_WRITE, &s->view));
    PetscCall(WriteHDF5Header(s, s->view));
  } /* a VTK series writes one file per dump, opened when written */
  if (s->history_file[0]) {
    PetscCall(PetscFOpen(s->comm, s->history_file, "w", &s->history));
    std::string cols = "step,time,dt,mass,momentum_x,momentum_y,momentum_z,kinetic,internal,total,boundary_work,total_minus_boundary_work";
    for (auto &m : s->mat) cols += ",mass_" + m.name + ",internal_" + m.name;
    if (s->track >= 0) cols += ",nose,depth,penetrator_velocity,penetrator_mass,penetrator_length,penetrator_cx,penetrator_cy,penetrator_cz,penetrator_vx,penetrator_vy,penetrator_vz,penetrator_omega_x,penetrator_omega_y,penetrator_omega_z";
    for (auto &m : s->mat) cols += ",viscous_heat_" + m.name + ",plastic_work_" + m.name + ",remap_heat_" + m.name + ",deviatoric_work_" + m.name + ",friction_heat_" + m.name + ",pressure_work_" + m.name + ",inflow_energy_" + m.name + ",trace_energy_" + m.name;
    PetscCall(PetscFPrintf(s->comm, s->history, "%s\n", cols.c_str()));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotOutputWrite(Sabot s, PetscBool final_state)
{
  OutKind     kind;
  std::string file;

  PetscFunctionBegin;
  PetscCall(PetscLogEventBegin(SABOT_Output, 0, 0, 0, 0));
  PetscCall(ParseSpec(s->comm, final_state ? "-sabot_view_final" : "-sabot_view", final_state ? s->final_spec : s->view_spec, &kind, &file));
  if (kind == OUT_HDF5 && final_state) {
    PetscViewer v;
    PetscCall(PetscViewerHDF5Open(s->comm, file.c_str(), FILE_MODE_WRITE, &v));
    PetscCall(WriteHDF5Header(s, v));
    PetscCall(WriteHDF5State(s, v, "/"));
    PetscCall(PetscViewerDestroy(&v));
    std::string xmf = file.substr(0, file.rfind('.')) + ".xmf";
    PetscCall(WriteXDMF(s, file, xmf, {{std::string(""), s->time}}));
  } else if (kind == OUT_HDF5) {
    char group[64];
    PetscCall(PetscSNPrintf(group, sizeof(group), "/dump_%05" PetscInt_FMT, s->view_count));
    PetscCall(WriteHDF5State(s, s->view, group));
    PetscCall(PetscViewerFlush(s->view));
    xdmf_dumps.push_back({std::string(group), s->time});
    std::string xmf = file.substr(0, file.rfind('.')) + ".xmf";
    PetscCall(WriteXDMF(s, file, xmf, xdmf_dumps));
  } else if (kind == OUT_VTK) {
    PetscViewer v;
    std::string name = file;
    if (!final_state) {
      char buf[PETSC_MAX_PATH_LEN];
      std::string stem = file.substr(0, file.rfind('.'));
      PetscCall(PetscSNPrintf(buf, sizeof(buf), "%s_%05" PetscInt_FMT ".vts", stem.c_str(), s->view_count));
      name = buf;
    }
    PetscCall(PetscViewerVTKOpen(s->comm, name.c_str(), FILE_MODE_WRITE, &v));
    PetscCall(WriteFields(s, v));
    PetscCall(PetscViewerDestroy(&v));
  }
  if (!final_state) {
    s->view_count++;
    s->next_view = s->view_interval > 0 ? (PetscFloorReal(s->time / s->view_interval * (1 + 1e-12)) + 1) * s->view_interval : 0;
  }
  PetscCall(PetscLogEventEnd(SABOT_Output, 0, 0, 0, 0));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotOutputFinalize(Sabot s)
{
  PetscFunctionBegin;
  PetscCall(PetscViewerDestroy(&s->view));
  if (s->history) PetscCall(PetscFClose(s->comm, s->history));
  s->history = NULL;
  xdmf_dumps.clear();
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Global sums: mass and internal energy over cells; momentum and kinetic energy over the face
   control volumes (half a cell on each side; boundary faces own the inner half only). */
PetscErrorCode SabotGlobalSums(Sabot s, PetscReal *mass, PetscReal mom[3], PetscReal *ke, PetscReal *ie, PetscReal permat[])
{
  const SabotBox &b = s->box;
  const PetscInt  nm = (PetscInt)s->mat.size(), dim = s->dim;
  PetscInt        lo[3], hi[3];
  const PetscScalar *V;
  std::vector<const PetscScalar *> vf(nm), rho(nm), sie(nm);
  std::vector<PetscReal> loc(6 + 2 * nm, 0.0), glob(6 + 2 * nm); /* mass, momentum[3], kinetic, internal, per material (mass, internal) */
  PetscScalar *M;

  PetscFunctionBegin;
  PetscCall(VecGetArrayRead(s->f.vol, &V));
  PetscCall(VecGetArray(s->f.work[3], &M));
  for (PetscInt m = 0; m < nm; m++) {
    PetscCall(VecGetArrayRead(s->f.vf[m], &vf[m]));
    PetscCall(VecGetArrayRead(s->f.rho[m], &rho[m]));
    PetscCall(VecGetArrayRead(s->f.sie[m], &sie[m]));
  }
  PetscInt glo[3], ghi[3];
  SabotGhostedRange(b, glo, ghi);
  SabotForBox(b, glo, ghi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) {
    PetscReal mm = 0;
    for (PetscInt m = 0; m < nm; m++) mm += vf[m][o] * rho[m][o] * V[o];
    M[o] = mm;
  });
  SabotOwnedRange(b, lo, hi);
  SabotForBox(b, lo, hi, [&](PetscInt, PetscInt, PetscInt, PetscInt o) {
    for (PetscInt m = 0; m < nm; m++) {
      const PetscReal mm = vf[m][o] * rho[m][o] * V[o];
      loc[0] += mm;
      loc[5] += mm * sie[m][o];
      loc[6 + 2 * m] += mm;
      loc[7 + 2 * m] += mm * sie[m][o];
    }
  });
  for (PetscInt c = 0; c < dim; c++) {
    const PetscScalar *u;
    const SabotAxis   &ax = s->axis[c];
    const PetscBool    wall = (PetscBool)(ax.bc[0] != SABOT_BC_PERIODIC);
    PetscInt           l[3], h[3];
    PetscCall(VecGetArrayRead(s->f.u[c], &u));
    SabotOwnedRange(b, l, h);
    if (wall && b.xs[c] + b.xm[c] == ax.n) h[c]++;
    SabotForBox(b, l, h, [&](PetscInt i, PetscInt j, PetscInt k, PetscInt o) {
      const PetscInt  I[3] = {i, j, k};
      const PetscReal mc   = SabotControlVolumeMass(ax, I[c], M, o, b.st[c]);
      loc[1 + c] += mc * u[o];
      loc[4] += 0.5 * mc * u[o] * u[o];
    });
    PetscCall(VecRestoreArrayRead(s->f.u[c], &u));
  }
  for (PetscInt m = 0; m < nm; m++) {
    PetscCall(VecRestoreArrayRead(s->f.vf[m], &vf[m]));
    PetscCall(VecRestoreArrayRead(s->f.rho[m], &rho[m]));
    PetscCall(VecRestoreArrayRead(s->f.sie[m], &sie[m]));
  }
  PetscCall(VecRestoreArray(s->f.work[3], &M));
  PetscCall(VecRestoreArrayRead(s->f.vol, &V));
  PetscCall(MPIU_Allreduce(loc.data(), glob.data(), (PetscMPIInt)loc.size(), MPIU_REAL, MPIU_SUM, s->comm));
  *mass = glob[0];
  for (PetscInt c = 0; c < 3; c++) mom[c] = glob[1 + c];
  *ke = glob[4];
  *ie = glob[5];
  if (permat)
    for (PetscInt m = 0; m < 2 * nm; m++) permat[m] = glob[6 + m];
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The tracked penetrator: its leading and trailing extent along the flight direction (cells more
   than half full of it, plus half a cell), the velocity of its centre of mass along that direction
   and its mass. The extents are taken per plane of cells across the grid axis closest to the flight
   direction, and only over the unbroken run of planes holding such cells that contains the nose:
   a clump of the material left behind in the tunnel, with empty planes between it and the body,
   does not lengthen it. In r-z the material's volumes carry 2 pi r, so the centre-of-mass velocity is that of
   the body. One MAX/MIN and one SUM reduction; the extents are exact, the sums are not bitwise.
   Given c, vc and omega (else NULL), also its rigid-body motion: centre of mass c, its velocity V, and the angular
   velocity about c, each component omega_a = L_a / I_aa, with L = sum m (x - c) x v and I_aa the
   moment of inertia about the axis a through c (cells as uniform bricks: each adds its own
   m (dx_b^2 + dx_c^2) / 12). Exact for a rigid body spinning about a principal axis; for a sphere about
   any axis. Cells holding the material count with its mass vf rho V and the cell-centre velocity.
   The same pass sums the raw moments (m, m x, m v, m x x, m x v) for one more SUM reduction; they
   are shifted to c afterwards (parallel-axis theorem). On a half grid with a symmetry plane normal to
   axis a, the columns of the mirrored body are c and V in the plane and omega_a; the others are the
   half body's. In r-z the body lies on the axis and does not spin: c_r = V_r = omega = 0. */
PetscErrorCode SabotTrack(Sabot s, PetscReal *nose, PetscReal *tail, PetscReal *vel, PetscReal *mass, PetscReal c[3], PetscReal vc[3], PetscReal omega[3])
{
  const SabotBox &b = s->box;
  const PetscInt  m = s->track, dim = s->dim, g = SABOT_GHOST;
  const PetscBool motion = (PetscBool)(c && vc && omega);
  PetscInt        lo[3], hi[3];
  const PetscScalar *vf, *rho, *V, *u[3];
  PetscReal sum[2] = {0, 0}, gsum[2];
  /* per plane across the axis A closest to the flight direction: the largest x + half and -(x - half)
     of its cells more than half full (one MAX reduction) */
  PetscInt A = 0;
  for (PetscInt d = 1; d < dim; d++)
    if (PetscAbsReal(s->track_dir[d]) > PetscAbsReal(s->track_dir[A])) A = d;
  const PetscInt         NA = s->axis[A].n;
  std::vector<PetscReal> plane(2 * NA, -PETSC_MAX_REAL), gplane(2 * NA);
  /* raw moments: [0] m, [1..3] m x, [4..6] m v, [7..15] m x_a x_b, [16..24] m x_a v_b, [25..27] m dx_a^2 / 12 */
  PetscReal loc[28] = {0}, glob[28];

  PetscFunctionBegin;
  PetscCall(VecGetArrayRead(s->f.vf[m], &vf));
  PetscCall(VecGetArrayRead(s->f.rho[m], &rho));
  PetscCall(VecGetArrayRead(s->f.vol, &V));
  for (PetscInt d = 0; d < dim; d++) PetscCall(VecGetArrayRead(s->f.u[d], &u[d]));
  SabotOwnedRange(b, lo, hi);
  SabotForBox(b, lo, hi, [&](PetscInt i, PetscInt j, PetscInt k, PetscInt o) {
    const PetscInt I[3] = {i, j, k};
    const PetscReal M   = vf[o] * rho[o] * V[o];
    PetscReal       x = 0, half = 0, v = 0, xa[3] = {0, 0, 0}, va[3] = {0, 0, 0};
    for (PetscInt d = 0; d < dim; d++) {
      xa[d] = s->axis[d].xc[I[d] + g];
      va[d] = 0.5 * (u[d][o] + u[d][o + b.st[d]]);
      x += xa[d] * s->track_dir[d];
      half += 0.5 * s->axis[d].dx[I[d] + g] * PetscAbsReal(s->track_dir[d]);
      v += va[d] * s->track_dir[d];
    }
    sum[0] += M;
    sum[1] += M * v;
    if (vf[o] > 0.5) {
      plane[2 * I[A]]     = PetscMax(plane[2 * I[A]], x + half);
      plane[2 * I[A] + 1] = PetscMax(plane[2 * I[A] + 1], -(x - half));
    }
    if (!motion || M <= 0) return;
    for (PetscInt d = 0; d < dim; d++) loc[25 + d] += M * PetscSqr(s->axis[d].dx[I[d] + g]) / 12;
    loc[0] += M;
    for (PetscInt a = 0; a < 3; a++) {
      loc[1 + a] += M * xa[a];
      loc[4 + a] += M * va[a];
      for (PetscInt e = 0; e < 3; e++) {
        loc[7 + 3 * a + e] += M * xa[a] * xa[e];
        loc[16 + 3 * a + e] += M * xa[a] * va[e];
      }
    }
  });
  PetscCall(VecRestoreArrayRead(s->f.vf[m], &vf));
  PetscCall(VecRestoreArrayRead(s->f.rho[m], &rho));
  PetscCall(VecRestoreArrayRead(s->f.vol, &V));
  for (PetscInt d = 0; d < dim; d++) PetscCall(VecRestoreArrayRead(s->f.u[d], &u[d]));
  PetscCall(MPIU_Allreduce(plane.data(), gplane.data(), (PetscMPIInt)(2 * NA), MPIU_REAL, MPIU_MAX, s->comm));
  PetscCall(MPIU_Allreduce(sum, gsum, 2, MPIU_REAL, MPIU_SUM, s->comm));
  {
    PetscInt bn = -1; /* the plane holding the nose */
    for (PetscInt b = 0; b < NA; b++)
      if (gplane[2 * b] > -PETSC_MAX_REAL && (bn < 0 || gplane[2 * b] > gplane[2 * bn])) bn = b;
    PetscReal gext[2] = {-PETSC_MAX_REAL, -PETSC_MAX_REAL};
    if (bn >= 0) {
      PetscInt b0 = bn, b1 = bn; /* the unbroken run of occupied planes through it */
      while (b0 > 0 && gplane[2 * (b0 - 1)] > -PETSC_MAX_REAL) b0--;
      while (b1 < NA - 1 && gplane[2 * (b1 + 1)] > -PETSC_MAX_REAL) b1++;
      for (PetscInt b = b0; b <= b1; b++) {
        gext[0] = PetscMax(gext[0], gplane[2 * b]);
        gext[1] = PetscMax(gext[1], gplane[2 * b + 1]);
      }
    }
    *nose = gext[0];
    *tail = -gext[1];
  }
  *mass = gsum[0];
  *vel  = gsum[0] > 0 ? gsum[1] / gsum[0] : 0;
  if (!motion) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(MPIU_Allreduce(loc, glob, 28, MPIU_REAL, MPIU_SUM, s->comm));
  const PetscReal M = glob[0];
  PetscReal       S[3][3], L[3][3]; /* second moments about c: sum m x'_a x'_b, sum m x'_a v'_b */
  for (PetscInt a = 0; a < 3; a++) {
    c[a]     = M > 0 ? glob[1 + a] / M : 0;
    vc[a]    = M > 0 ? glob[4 + a] / M : 0;
    omega[a] = 0;
  }
  for (PetscInt a = 0; a < 3; a++)
    for (PetscInt e = 0; e < 3; e++) {
      S[a][e] = glob[7 + 3 * a + e] - M * c[a] * c[e];
      L[a][e] = glob[16 + 3 * a + e] - M * c[a] * vc[e];
    }
  if (s->geometry == SABOT_GEOM_AXISYMMETRIC) c[0] = vc[0] = 0;
  else if (M > 0 && dim >= 2) {
    for (PetscInt a = (dim == 2 ? 2 : 0); a < 3; a++) { /* 2D planar: the spin about z only */
      const PetscInt  p = (a + 1) % 3, q = (a + 2) % 3;
      const PetscReal Ia = S[p][p] + S[q][q] + glob[25 + p] + glob[25 + q];
      omega[a] = Ia > 0 ? (L[p][q] - L[q][p]) / Ia : 0;
    }
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode SabotHistoryWrite(Sabot s)
{
  PetscReal mass, mom[3], ke, ie, bw;
  std::vector<PetscReal> permat(2 * s->mat.size());

  PetscFunctionBegin;
  if (!s->history_file[0]) PetscFunctionReturn(PETSC_SUCCESS); /* the FILE is open on rank 0 only */
  PetscCall(SabotGlobalSums(s, &mass, mom, &ke, &ie, permat.data()));
  PetscCall(MPIU_Allreduce(&s->hist.boundary_work, &bw, 1, MPIU_REAL, MPIU_SUM, s->comm));
  PetscCall(PetscFPrintf(s->comm, s->history, "%" PetscInt_FMT ",%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g", s->step, (double)s->time, (double)s->dt, (double)mass, (double)mom[0], (double)mom[1], (double)mom[2], (double)ke, (double)ie, (double)(ke + ie), (double)bw, (double)(ke + ie - bw)));
  for (PetscInt m = 0; m < 2 * (PetscInt)s->mat.size(); m++) PetscCall(PetscFPrintf(s->comm, s->history, ",%.17g", (double)permat[m]));
  if (s->track >= 0) {
    PetscReal nose, tail, vel, mass;
    PetscReal c[3], vc[3], omega[3];
    PetscCall(SabotTrack(s, &nose, &tail, &vel, &mass, c, vc, omega));
    PetscCall(PetscFPrintf(s->comm, s->history, ",%.17g,%.17g,%.17g,%.17g,%.17g", (double)nose, (double)(nose - s->track_surface), (double)vel, (double)mass, (double)(nose - tail)));
    for (PetscInt a = 0; a < 3; a++) PetscCall(PetscFPrintf(s->comm, s->history, ",%.17g", (double)c[a]));
    for (PetscInt a = 0; a < 3; a++) PetscCall(PetscFPrintf(s->comm, s->history, ",%.17g", (double)vc[a]));
    for (PetscInt a = 0; a < 3; a++) PetscCall(PetscFPrintf(s->comm, s->history, ",%.17g", (double)omega[a]));
  }
  {
    std::vector<PetscReal> led(s->hist.ledger.size());
    PetscCall(MPIU_Allreduce(s->hist.ledger.data(), led.data(), (PetscMPIInt)led.size(), MPIU_REAL, MPIU_SUM, s->comm));
    for (PetscReal e : led) PetscCall(PetscFPrintf(s->comm, s->history, ",%.17g", (double)e));
  }
  PetscCall(PetscFPrintf(s->comm, s->history, "\n"));
  PetscFunctionReturn(PETSC_SUCCESS);
}

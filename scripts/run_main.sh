#!/bin/sh
# The main job: installs what is missing, builds, and runs the seed's first sample calculation
# (examples/rod_into_aluminum: a hard steel rod at 959 m/s into 6061-T651, mu = 0.06, 2D r-z, 0.4 mm
# cells, options/problems/forrestal_rod.opts) on 2 ranks, about 2 minutes. It prints the depth of
# penetration and writes an HDF5/XDMF time series (open run/rod.xmf in ParaView), the history
# run/rod.csv and PNG pictures (initial and final material maps, time histories) in run/.
# Extra arguments go to sabot, e.g.  sh scripts/run_main.sh -rod_velocity 0,-600,0
set -e
cd "$(dirname "$0")/.."
sh scripts/build.sh
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
mkdir -p run
NP=${NP:-2}
mpiexec -n "$NP" build/sabot -options_file examples/rod_into_aluminum.opts "$@"
/usr/bin/python3 scripts/sabot_pictures.py run/rod.h5 --history run/rod.csv --zoom -40,40,-125,75

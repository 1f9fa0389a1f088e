/* Checkpoint and restart (io/checkpoint.cpp): the state at a step boundary in one HDF5 file, written
   through DMDA global vectors so that a restart may use another number of ranks. */
#pragma once
#include <sabot.h>

struct SabotCheckpoint {
  char      file[PETSC_MAX_PATH_LEN]    = ""; /* -sabot_checkpoint: where checkpoints go */
  char      restart[PETSC_MAX_PATH_LEN] = ""; /* -sabot_restart: the checkpoint to continue from */
  PetscReal interval = 0;                     /* simulated time between checkpoints, s (0: none by time) */
  PetscInt  steps    = 0;                     /* steps between checkpoints (0: none by count) */
  PetscReal next     = 0;                     /* time of the next checkpoint by interval, s */
  PetscInt  written  = -1;                    /* step of the last checkpoint written */
  PetscBool handler  = PETSC_FALSE;           /* our SIGTERM handler is installed */
  PetscBool stopped  = PETSC_FALSE;           /* SIGTERM: checkpoint written, the run stops */
};

/* inside SabotSetFromOptions' options block (the options show under the Sabot heading of -help) */
PETSC_INTERN PetscErrorCode SabotCheckpointOptions(PetscOptionItems *, Sabot);
/* end of SabotSetUp: load -sabot_restart over the initial state, install the SIGTERM handler */
PETSC_INTERN PetscErrorCode SabotCheckpointSetUp(Sabot);
/* after every step of SabotSolve: a checkpoint when due; on SIGTERM (any rank) one and stop = true */
PETSC_INTERN PetscErrorCode SabotCheckpointStep(Sabot, PetscBool *stop);
/* end of the run: the final state, so a run stopped by -sabot_max_steps can be continued */
PETSC_INTERN PetscErrorCode SabotCheckpointFinal(Sabot);
PETSC_INTERN PetscErrorCode SabotCheckpointWrite(Sabot, const char file[]);
PETSC_INTERN PetscErrorCode SabotCheckpointLoad(Sabot, const char file[]);

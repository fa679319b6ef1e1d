/* Private declarations of the package: the class ids, log events and log stages
   that NMInitializePackage() registers, for the layers above to log with. */
#ifndef NEMAMORPH_PRIVATE_SYSIMPL_H
#define NEMAMORPH_PRIVATE_SYSIMPL_H

#include "nemamorph/sys.h"

PETSC_EXTERN PetscClassId  NM_CLASSID, NM_STABILITY_CLASSID;
PETSC_EXTERN PetscLogEvent NM_EVENT_ENERGY, NM_EVENT_HESSIAN, NM_EVENT_EIGEN;
/* the phases of a command (-log_view): Set-up (options, problem, solver), Starts (the
   multi-start's minimizations), Stability (saddle check and escapes, spectra), Output */
PETSC_EXTERN PetscLogStage NM_STAGE_SETUP, NM_STAGE_STARTS, NM_STAGE_STABILITY, NM_STAGE_OUTPUT;

#endif

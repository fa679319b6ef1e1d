/* The nemamorph package: one initialization that every constructor calls lazily
   (as PETSc's DMTaoInitializePackage), and its finalizer. */
#include <slepcsys.h>

#include "nemamorph/private/sysimpl.h"
#include "nemamorph/tao.h"

PetscClassId  NM_CLASSID, NM_STABILITY_CLASSID;
PetscLogEvent NM_EVENT_ENERGY, NM_EVENT_HESSIAN, NM_EVENT_EIGEN;
PetscLogStage NM_STAGE_SETUP, NM_STAGE_STARTS, NM_STAGE_STABILITY, NM_STAGE_OUTPUT;

static PetscBool package_initialized = PETSC_FALSE;

/* Registered with PetscRegisterFinalize(): the next PetscInitialize() cycle registers again. */
static PetscErrorCode NMFinalizePackage(void)
{
  PetscFunctionBeginUser;
  package_initialized = PETSC_FALSE;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMInitializePackage - register nemamorph's class ids, its log events (NMEnergyGrad,
  NMHessian, NMEigenSolve), its log stages (Set-up, Starts, Stability, Output: the
  commands push them around their phases) and its TAO types (nmanneal); check that
  SLEPc is initialized. Called by every constructor of the library; calling it again does nothing.

  Not collective.

  Level: developer
*/
PetscErrorCode NMInitializePackage(void)
{
  PetscBool slepc;

  PetscFunctionBeginUser;
  if (package_initialized) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(SlepcInitialized(&slepc));
  PetscCheck(slepc, PETSC_COMM_SELF, PETSC_ERR_ORDER, "nemamorph needs SLEPc: call SlepcInitialize() instead of PetscInitialize()");
  package_initialized = PETSC_TRUE;
  PetscCall(PetscClassIdRegister("nemamorph", &NM_CLASSID));
  PetscCall(PetscLogEventRegister("NMEnergyGrad", NM_CLASSID, &NM_EVENT_ENERGY));
  PetscCall(PetscLogEventRegister("NMHessian", NM_CLASSID, &NM_EVENT_HESSIAN));
  PetscCall(TaoRegister(TAONMANNEAL, TaoCreate_NMAnneal));
  PetscCall(PetscClassIdRegister("nemamorph stability", &NM_STABILITY_CLASSID));
  PetscCall(PetscLogEventRegister("NMEigenSolve", NM_STABILITY_CLASSID, &NM_EVENT_EIGEN));
  PetscCall(PetscLogStageRegister("Set-up", &NM_STAGE_SETUP));
  PetscCall(PetscLogStageRegister("Starts", &NM_STAGE_STARTS));
  PetscCall(PetscLogStageRegister("Stability", &NM_STAGE_STABILITY));
  PetscCall(PetscLogStageRegister("Output", &NM_STAGE_OUTPUT));
  PetscCall(PetscRegisterFinalize(NMFinalizePackage));
  PetscFunctionReturn(PETSC_SUCCESS);
}

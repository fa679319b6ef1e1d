/* Private declarations of the package: the class ids and log events that
   NMInitializePackage() registers, for the layers above to log with. */
#ifndef NEMAMORPH_PRIVATE_SYSIMPL_H
#define NEMAMORPH_PRIVATE_SYSIMPL_H

#include "nemamorph/sys.h"

PETSC_EXTERN PetscClassId  NM_CLASSID, NM_STABILITY_CLASSID;
PETSC_EXTERN PetscLogEvent NM_EVENT_ENERGY, NM_EVENT_HESSIAN, NM_EVENT_EIGEN;

#endif

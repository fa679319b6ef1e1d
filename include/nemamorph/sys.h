/* The nemamorph package: its initialization (class ids, log events, TAO types). */
#ifndef NEMAMORPH_SYS_H
#define NEMAMORPH_SYS_H

#include <slepcsys.h>

#include "nemamorph/tao.h"

PETSC_EXTERN PetscErrorCode NMInitializePackage(void);

#endif

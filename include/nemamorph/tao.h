/* nemamorph's own TAO types, registered with TaoRegister() by NMInitializePackage()
   (src/sys/package.c). */
#ifndef NEMAMORPH_TAO_H
#define NEMAMORPH_TAO_H

#include <petsctao.h>

#if !defined(PETSC_SUCCESS)
#  define PETSC_SUCCESS 0
#endif

/* The paper's simulated annealing (src/tao/anneal.c, docs/annealing.md). */
#define TAONMANNEAL "nmanneal"

PETSC_EXTERN PetscErrorCode TaoCreate_NMAnneal(Tao);

#endif

/* Private: the problem's struct and the operations of its discretization type. */
#ifndef NEMAMORPH_PRIVATE_PROBLEMIMPL_H
#define NEMAMORPH_PRIVATE_PROBLEMIMPL_H

#include "nemamorph/problem.h"

/* What a discretization type provides (NMProblemRegister's create function fills it):
   the grid and bounds, the energy with its gradient, the Hessian, the profile of a
   state and the flat state. */
typedef struct {
  PetscErrorCode (*setup)(NMProblem);                         /* grid coordinates, radii, bounds */
  PetscErrorCode (*energy)(NMProblem, Vec, PetscReal *, Vec); /* F(X) and, when G is not NULL, its gradient */
  PetscErrorCode (*hessian)(NMProblem, Vec, Mat);
  PetscErrorCode (*profile)(NMProblem, Vec, NMProfile *);
  PetscErrorCode (*flat_state)(NMProblem, PetscReal, Vec);
  PetscErrorCode (*destroy)(NMProblem); /* the type's data; may be NULL */
} NMProblemOps;

struct _n_NMProblem {
  NMProblemOps ops;
  char         type_name[64];
  void        *data; /* the type's own */
  MPI_Comm     comm;
  NMParams     params;
  DM           da;
  PetscReal   *x; /* grid coordinate of every node (t = ln r or r), length n + 1 */
  PetscReal   *r; /* radius of every node, length n + 1 */
  Vec          lower, upper;
  Mat          hessian;
  PetscInt     hessian_assemblies; /* NMProblemHessian calls into `hessian`: tells whether it changed */
  Vec          local_x, local_g;
  /* The unknowns TAO iterates on (src/problem/tao_space.c): all nodal fields, or with a
     prescribed phase only phi. Set up on first use by NMProblemTaoSpaceSetUp. */
  struct {
    PetscBool setup, reduced;
    IS        is;              /* reduced: the entries of phi in the full vector */
    Vec       x, lower, upper; /* TAO's solution and bounds */
    Vec       full_x, full_g;  /* reduced: full-size work vectors of the callbacks */
    Mat       hessian;         /* TAO's Hessian (reduced: the phi-phi block) */
  } tao_space;
  /* Grid sequencing: the scene on n/2 cells (NMProblemGetCoarse), and on a coarse
     problem the interpolation to the finer one's grid. */
  struct _n_NMProblem *coarse;
  Mat                  interpolation;
};

/* The Monge-gauge P1 midpoint type (src/problem/monge_p1.c, energy.c, profile.c). */
PETSC_INTERN PetscErrorCode NMProblemCreate_MongeP1(NMProblem);
PETSC_INTERN PetscErrorCode NMProblemEnergy_MongeP1(NMProblem, Vec, PetscReal *, Vec);
PETSC_INTERN PetscErrorCode NMProblemHessian_MongeP1(NMProblem, Vec, Mat);
PETSC_INTERN PetscErrorCode NMProfileCompute_MongeP1(NMProblem, Vec, NMProfile *);

#endif

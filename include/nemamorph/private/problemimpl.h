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
  PetscErrorCode (*set_quadrature)(NMProblem, NMQuadratureType); /* the rule of the cell integrals; NULL: the type has one */
  PetscErrorCode (*destroy)(NMProblem);                          /* the type's data; may be NULL */
} NMProblemOps;

/* A quadrature rule on the reference cell [0, 1]: points xi_q and weights w_q
   (summing to 1); a cell integral of width h is h sum_q w_q f(x_i + xi_q h). */
#define NM_QUAD_MAX 2
typedef struct {
  PetscInt  npoints;
  PetscReal xi[NM_QUAD_MAX], w[NM_QUAD_MAX];
} NMQuadRule;

/* The data of the type monge_p1: its quadrature rule. */
typedef struct {
  NMQuadRule rule;
} NMProblem_MongeP1;

struct _n_NMProblem {
  NMProblemOps     ops;
  char             type_name[64];
  void            *data;       /* the type's own */
  NMQuadratureType quadrature; /* the rule the type was asked for (NMProblemSetQuadrature) */
  MPI_Comm         comm;
  NMParams         params;
  DM               da;
  PetscReal       *x; /* grid coordinate of every node (t = ln r or r), length n + 1 */
  PetscReal       *r; /* radius of every node, length n + 1 */
  Vec              lower, upper;
  Mat              hessian;
  PetscInt         hessian_assemblies; /* NMProblemHessian calls into `hessian`: tells whether it changed */
  Vec              local_x, local_g;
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

/* The Monge-gauge P1 type (src/problem/monge_p1.c, energy.c, profile.c). */
PETSC_INTERN PetscErrorCode NMProblemCreate_MongeP1(NMProblem);
PETSC_INTERN PetscErrorCode NMProblemEnergy_MongeP1(NMProblem, Vec, PetscReal *, Vec);
PETSC_INTERN PetscErrorCode NMProblemHessian_MongeP1(NMProblem, Vec, Mat);
PETSC_INTERN PetscErrorCode NMProfileCompute_MongeP1(NMProblem, Vec, NMProfile *);
PETSC_INTERN NMMetric       NMProblemPointMetric_MongeP1(NMProblem, PetscInt, PetscReal);
PETSC_INTERN void           NMCellArguments(PetscReal, PetscReal, const NMNode *, const NMNode *, PetscReal[NM_NARG]);

#endif

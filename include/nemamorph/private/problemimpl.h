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
  PetscErrorCode (*flat_state)(NMProblem, PetscReal, Vec);       /* NULL: phi = 0 and the uniform psi at every node (both gauges) */
  PetscErrorCode (*set_quadrature)(NMProblem, NMQuadratureType); /* the rule of the cell integrals; NULL: the type has one */
  PetscErrorCode (*lumped_mass)(NMProblem, Vec);                 /* the diagonal norm of the stability eigenproblem */
  PetscErrorCode (*interpolation)(NMProblem, NMProblem, Mat *);  /* from a coarse problem (first) to its finer one (second) */
  PetscErrorCode (*destroy)(NMProblem);                          /* the type's data; may be NULL */
} NMProblemOps;

/* The highest element order (-fe_order) and the most nodes of an element. */
#define NM_ORDER_MAX 4
#define NM_ELEM_NODES_MAX (NM_ORDER_MAX + 1)

/* A quadrature rule on the reference element [0, 1]: points xi_q and weights w_q
   (summing to 1); an element integral of width h is h sum_q w_q f(x_e + xi_q h). */
#define NM_QUAD_MAX (NM_ORDER_MAX + 1)
typedef struct {
  PetscInt  npoints;
  PetscReal xi[NM_QUAD_MAX], w[NM_QUAD_MAX];
} NMQuadRule;

/* The Lagrange element of order k on [0, 1] (src/problem/element.c): its k + 1 nodes at
   the Gauss-Lobatto-Legendre points (the ends and k - 1 interior points), their GLL
   weights (the lumped mass), the quadrature rule of the element integrals, and the
   shape functions L_j and their derivatives dL_j/dxi at the rule's points. */
typedef struct {
  PetscInt   order;
  PetscReal  node[NM_ELEM_NODES_MAX], node_weight[NM_ELEM_NODES_MAX];
  NMQuadRule rule;
  PetscReal  shape[NM_QUAD_MAX][NM_ELEM_NODES_MAX], dshape[NM_QUAD_MAX][NM_ELEM_NODES_MAX];
} NMElement;

PETSC_INTERN PetscErrorCode NMElementCheckRule(MPI_Comm, PetscInt, NMQuadratureType);
PETSC_INTERN PetscErrorCode NMElementSetUp(MPI_Comm, PetscInt, NMQuadratureType, NMElement *);
PETSC_INTERN void           NMElementShape(const NMElement *, PetscReal, PetscReal[NM_ELEM_NODES_MAX], PetscReal[NM_ELEM_NODES_MAX]);
PETSC_INTERN PetscReal      NMElementNodeCoordinate(PetscInt, PetscInt, PetscInt);

/* The data of the type monge: its element (order, nodes, quadrature). */
typedef struct {
  NMElement elem;
} NMProblem_Monge;

struct _n_NMProblem {
  NMProblemOps     ops;
  char             type_name[64];
  void            *data;       /* the type's own */
  NMQuadratureType quadrature; /* the rule the type was asked for (NMProblemSetQuadrature) */
  PetscInt         fe_order;   /* the element order k: elements of k cells, k + 1 nodes (-fe_order) */
  MPI_Comm         comm;
  NMParams         params;
  DM               da;
  PetscReal       *x; /* grid coordinate of every node (t = ln r or r), length n + 1 */
  PetscReal       *r; /* radius of every node, length n + 1 */
  Vec              lower, upper;
  Mat              hessian;            /* the exact Hessian: assembled, or a MATSHELL (arclength) */
  Mat              hessian_pre;        /* with a MATSHELL Hessian: the banded matrix of its preconditioner (NULL otherwise) */
  Mat              hessian_aij;        /* with a MATSHELL Hessian: its last assembled form (NMProblemHessianAssembled) */
  PetscReal        phi_bound;          /* the gauge's bound on |phi| (the type's setup sets it) */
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

/* The Monge-gauge type (src/problem/monge.c, energy.c, profile.c). */
PETSC_INTERN PetscErrorCode NMProblemCreate_Monge(NMProblem);
PETSC_INTERN PetscErrorCode NMProblemEnergy_Monge(NMProblem, Vec, PetscReal *, Vec);
PETSC_INTERN PetscErrorCode NMProblemHessian_Monge(NMProblem, Vec, Mat);
PETSC_INTERN PetscErrorCode NMProfileCompute_Monge(NMProblem, Vec, NMProfile *);
PETSC_INTERN NMMetric       NMProblemElementMetric_Monge(NMProblem, PetscInt, PetscReal);
PETSC_INTERN PetscErrorCode NMProblemBuildBounds(NMProblem);
PETSC_INTERN PetscErrorCode NMElementInterpolation(const NMElement *, NMProblem, NMProblem, Mat *);
PETSC_INTERN PetscReal      NMProfileMinRadius(const NMProfile *, PetscReal);

/* The arclength type (src/problem/arclength.c). */
PETSC_INTERN PetscErrorCode NMProblemCreate_Arclength(NMProblem);
PETSC_INTERN void           NMElementArguments(const NMElement *, const PetscReal[NM_ELEM_NODES_MAX], const PetscReal[NM_ELEM_NODES_MAX], PetscReal, const NMNode *, PetscReal[NM_NARG]);

#endif

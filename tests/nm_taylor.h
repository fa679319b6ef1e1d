/* The Taylor test of the C tests of a discrete energy (test_discrete.c, the Monge gauge;
   test_arclength.c, the arclength gauge): the observed orders of the first- and
   second-order remainders of F at X along D, from two steps eps and eps/2. Exact
   derivatives give 2 and 3. */
#ifndef NM_TAYLOR_H
#define NM_TAYLOR_H

#include "nemamorph.h"

static PetscErrorCode nm_taylor_orders(NMProblem prob, Vec X, Vec D, PetscReal eps, PetscReal order[2])
{
  Vec       G, Y, HD;
  Mat       H;
  PetscReal F0, F1, dg, dHd, rem[2][2];

  PetscFunctionBeginUser;
  PetscCall(VecDuplicate(X, &G));
  PetscCall(VecDuplicate(X, &Y));
  PetscCall(VecDuplicate(X, &HD));
  PetscCall(NMProblemEnergy(prob, X, &F0, G));
  PetscCall(NMProblemGetHessianMatrix(prob, &H));
  PetscCall(NMProblemHessian(prob, X, H));
  PetscCall(VecDot(G, D, &dg));
  PetscCall(MatMult(H, D, HD));
  PetscCall(VecDot(HD, D, &dHd));
  for (int k = 0; k < 2; k++) {
    const PetscReal e = eps / (1 << k);
    PetscCall(VecWAXPY(Y, e, D, X));
    PetscCall(NMProblemEnergy(prob, Y, &F1, NULL));
    rem[0][k] = PetscAbsReal(F1 - F0 - e * dg);
    rem[1][k] = PetscAbsReal(F1 - F0 - e * dg - 0.5 * e * e * dHd);
  }
  order[0] = PetscLog2Real(rem[0][0] / rem[0][1]);
  order[1] = PetscLog2Real(rem[1][0] / rem[1][1]);
  PetscCall(VecDestroy(&G));
  PetscCall(VecDestroy(&Y));
  PetscCall(VecDestroy(&HD));
  PetscFunctionReturn(PETSC_SUCCESS);
}

#endif

/* NMInitializePackage: a constructor under PetscInitialize alone fails with
   PETSC_ERR_ORDER (nemamorph needs SLEPc); under SlepcInitialize the package
   registers its log events and nmanneal, and a second SlepcInitialize/Finalize
   cycle (MPI kept alive by the test) registers them again. */
#include "nemamorph.h"
#include "nm_test.h"

/* One cycle: create a problem, check the event NMEnergyGrad and the TAO type nmanneal. */
static PetscErrorCode slepc_cycle(int *argc, char ***argv, int cycle)
{
  NMParams      p;
  NMProblem     prob;
  PetscLogEvent event = -1;
  Tao           tao;
  char          what[96];

  PetscFunctionBeginUser;
  PetscCall(SlepcInitialize(argc, argv, NULL, NULL));
  PetscCall(NMParamsSetDefaults(&p));
  p.n = 20;
  PetscCall(NMProblemCreate(PETSC_COMM_WORLD, &p, &prob));
  PetscCall(PetscLogEventGetId("NMEnergyGrad", &event));
  PetscCall(PetscSNPrintf(what, sizeof(what), "cycle %d: the log event NMEnergyGrad is registered (id)", cycle));
  nm_check(event >= 0, what, (double)event, 0);
  PetscCall(TaoCreate(PETSC_COMM_WORLD, &tao));
  PetscCall(TaoSetType(tao, TAONMANNEAL)); /* an error if nmanneal is not registered */
  PetscCall(TaoDestroy(&tao));
  PetscCall(PetscSNPrintf(what, sizeof(what), "cycle %d: the TAO type nmanneal is registered", cycle));
  nm_check(1, what, 1, 1);
  PetscCall(NMProblemDestroy(&prob));
  PetscCall(SlepcFinalize());
  PetscFunctionReturn(PETSC_SUCCESS);
}

int main(int argc, char **argv)
{
  NMParams       p;
  NMProblem      prob = NULL;
  PetscErrorCode code;

  MPI_Init(&argc, &argv);
  for (int cycle = 1; cycle <= 2; cycle++)
    if (slepc_cycle(&argc, &argv, cycle)) return 1;

  if (PetscInitialize(&argc, &argv, NULL, NULL)) return 1;
  PetscCall(NMParamsSetDefaults(&p));
  p.n = 20;
  PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
  code = NMProblemCreate(PETSC_COMM_WORLD, &p, &prob);
  PetscCall(PetscPopErrorHandler());
  nm_check(code == PETSC_ERR_ORDER, "PetscInitialize without SLEPc: NMProblemCreate fails with PETSC_ERR_ORDER", (double)code, (double)PETSC_ERR_ORDER);
  nm_check(prob == NULL, "no problem was created (pointer is NULL)", prob ? 1 : 0, 0);
  PetscCall(PetscFinalize());
  MPI_Finalize();
  return nm_test_finish();
}

/* The one atomic write of an output file: every file nemamorph writes whole (the
   solve, stability, surface and sweep HDF5 files and the XDMF file) is written
   under the temporary name NAME.tmp-<pid> next to its target and renamed over the
   target once complete, so that a crash leaves the old file or none, never a
   truncated one (docs/robustness.md). */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "nemamorph/private/output.h"

/*
  NMAtomicFileBegin - name the temporary file of `path`: path + ".tmp-<pid>".

  Not collective (every rank may call it; only rank 0's file is written).

  Input:
. path - the target; the string must outlive af

  Output:
. af - the atomic file; write af->tmp, then NMAtomicFileCommit() or NMAtomicFileAbort()
*/
PetscErrorCode NMAtomicFileBegin(const char *path, NMAtomicFile *af)
{
  PetscFunctionBeginUser;
  af->path = path;
  PetscCall(PetscSNPrintf(af->tmp, sizeof(af->tmp), "%s.tmp-%d", path, (int)getpid()));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMAtomicFileRename - rename the complete temporary file over the target; on
  failure remove the temporary file.

  Not collective.

  Output:
. err - 0, or the errno of the failed rename
*/
PetscErrorCode NMAtomicFileRename(NMAtomicFile *af, int *err)
{
  PetscFunctionBeginUser;
  *err = 0;
  if (rename(af->tmp, af->path)) {
    *err = errno;
    remove(af->tmp);
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMAtomicFileCommit - rank 0 of comm renames its complete temporary file over the
  target (removing it on failure); a failure is an error on every rank, naming the
  option that gave the file.

  Collective.

  Input:
+ comm   - the ranks that wrote the file (rank 0 wrote it)
. af     - the atomic file
- option - the option naming the file, e.g. "-output"
*/
PetscErrorCode NMAtomicFileCommit(MPI_Comm comm, NMAtomicFile *af, const char *option)
{
  PetscMPIInt rank;
  int         err = 0;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (rank == 0) PetscCall(NMAtomicFileRename(af, &err));
  PetscCallMPI(MPI_Bcast(&err, 1, MPI_INT, 0, comm));
  PetscCheck(!err, comm, PETSC_ERR_FILE_WRITE, "Option %s: cannot rename %s to %s (%s)", option, af->tmp, af->path, strerror(err));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMAtomicFileAbort - remove the temporary file (after a failed write); the target
  is not touched.

  Not collective.
*/
PetscErrorCode NMAtomicFileAbort(NMAtomicFile *af)
{
  PetscFunctionBeginUser;
  remove(af->tmp);
  PetscFunctionReturn(PETSC_SUCCESS);
}

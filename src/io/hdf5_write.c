/* The pieces of every HDF5 file nemamorph writes through PetscViewerHDF5: a real
   array as a sequential Vec viewed into the current group, scalar attributes, and
   the error path of a write (a full disk): quiet, the file closed, one line. */
#define _GNU_SOURCE /* memfd_create */
#include <dirent.h>
#include <errno.h>
#include <petscviewerhdf5.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include "nemamorph/private/io.h"

/*
  NMViewerHDF5WriteReals - write count reals as the dataset `name` of the viewer's
  current group: shape (count / bs, bs) when bs > 1, else (count).

  Not collective (the viewer is on PETSC_COMM_SELF).
*/
PetscErrorCode NMViewerHDF5WriteReals(PetscViewer viewer, const char *name, const PetscReal *values, PetscInt count, PetscInt bs)
{
  Vec v;

  PetscFunctionBeginUser;
  PetscCall(VecCreateSeqWithArray(PETSC_COMM_SELF, bs, count, values, &v));
  PetscCall(PetscObjectSetName((PetscObject)v, name));
  PetscCall(VecView(v, viewer));
  PetscCall(VecDestroy(&v));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMViewerHDF5WriteRealAttribute - the real attribute `name` of `group`.

  Not collective.
*/
PetscErrorCode NMViewerHDF5WriteRealAttribute(PetscViewer viewer, const char *group, const char *name, PetscReal value)
{
  PetscFunctionBeginUser;
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, group, name, PETSC_REAL, &value));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMViewerHDF5WriteIntAttribute - the integer attribute `name` of `group`.

  Not collective.
*/
PetscErrorCode NMViewerHDF5WriteIntAttribute(PetscViewer viewer, const char *group, const char *name, PetscInt value)
{
  PetscFunctionBeginUser;
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, group, name, PETSC_INT, &value));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The HDF5 error stack printing of the library, saved while a write is quiet. */
static H5E_auto2_t quiet_func;
static void       *quiet_data;
static int         quiet_depth;

/*
  NMOutputQuietBegin - start a part of rank 0's write whose failure is reported once,
  at the end, in one line: PETSc returns errors without a traceback and HDF5 prints no
  error stack until NMOutputQuietEnd(). Clears errno, so that the one of a failed
  write can be reported.

  Not collective.
*/
PetscErrorCode NMOutputQuietBegin(void)
{
  PetscFunctionBeginUser;
  PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
  if (!quiet_depth++) {
    H5Eget_auto2(H5E_DEFAULT, &quiet_func, &quiet_data);
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  }
  errno = 0;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMOutputQuietEnd - end what NMOutputQuietBegin() began. Not collective. */
PetscErrorCode NMOutputQuietEnd(void)
{
  PetscFunctionBeginUser;
  if (!--quiet_depth) H5Eset_auto2(H5E_DEFAULT, quiet_func, quiet_data);
  PetscCall(PetscPopErrorHandler());
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* PETSc's message of the first failed write (PetscErrorMessage() gives the last one's). */
static char first_failure[256];

/*
  NMOutputWriteFailed - keep the first failure of a write: *werr (0 until one failed)
  takes ierr, *werrno the errno of that moment (0 when none was set), and its message
  is kept for NMOutputWriteErrorText().

  Not collective.
*/
void NMOutputWriteFailed(PetscErrorCode ierr, PetscErrorCode *werr, int *werrno)
{
  const char *text     = NULL;
  char       *specific = NULL;

  if (!ierr || *werr) return;
  *werr = ierr;
  /* only an errno that a failed write sets (another may be left from any earlier call) */
  *werrno = (errno == ENOSPC || errno == EDQUOT || errno == EFBIG || errno == EIO || errno == EROFS) ? errno : 0;
  PetscErrorMessage(ierr, &text, &specific);
  snprintf(first_failure, sizeof(first_failure), "%s", specific && specific[0] ? specific : (text ? text : "error"));
}

/* The temporary file of a failed write is discarded, but HDF5 still flushes its last
   metadata when it closes the file, and on a full disk that flush fails again: HDF5
   then keeps the file half-closed and crashes when it closes it at MPI_Finalize. So
   the descriptors open on it are pointed at an anonymous memory file (memfd_create:
   the flush and the final ftruncate succeed there) and the file is emptied, which
   gives its room back at once. First, when the failure set no errno (a short write),
   ENOSPC if its file system is full. */
static void discard_file(const char *tmp, int *werrno)
{
  struct stat    st, fst;
  struct statvfs fs;
  DIR           *fds;
  struct dirent *e;
  int            mfd;

  if (!*werrno && !statvfs(tmp, &fs) && fs.f_bavail == 0) *werrno = ENOSPC;
  if (stat(tmp, &st)) return;
  if ((mfd = memfd_create("nemamorph-discarded-output", MFD_CLOEXEC)) >= 0 && (fds = opendir("/proc/self/fd"))) {
    while ((e = readdir(fds))) {
      const int fd = atoi(e->d_name);
      if (e->d_name[0] != '.' && fd != mfd && fd != dirfd(fds) && !fstat(fd, &fst) && fst.st_dev == st.st_dev && fst.st_ino == st.st_ino) dup2(mfd, fd);
    }
    closedir(fds);
  }
  if (mfd >= 0) close(mfd);
  if (truncate(tmp, 0)) errno = 0; /* nothing more to do: the close reports its failure */
}

/*
  NMViewerHDF5Close - close rank 0's viewer of the temporary file `tmp` being written;
  after a failed write (or a failed flush or close) the file is discarded first
  (discard_file()), so that the close succeeds and no HDF5 file stays open to the end
  of the run. A failure is kept in *werr, *werrno.

  Not collective.
*/
PetscErrorCode NMViewerHDF5Close(PetscViewer *viewer, const char *tmp, PetscErrorCode *werr, int *werrno)
{
  hid_t fid = -1;

  PetscFunctionBeginUser;
  if (!*viewer) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(NMOutputQuietBegin());
  if (PetscViewerHDF5GetFileId(*viewer, &fid)) fid = -1;
  if (!*werr && fid >= 0 && H5Fflush(fid, H5F_SCOPE_GLOBAL) < 0) {
    NMOutputWriteFailed(PETSC_ERR_FILE_WRITE, werr, werrno);
    snprintf(first_failure, sizeof(first_failure), "H5Fflush() failed");
  }
  if (*werr) discard_file(tmp, werrno);
  {
    PetscErrorCode ierr = PetscViewerDestroy(viewer);
    NMOutputWriteFailed(ierr, werr, werrno);
    if (ierr) {
      *viewer = NULL;
      discard_file(tmp, werrno);
      if (fid >= 0 && H5Iis_valid(fid) > 0) H5Fclose(fid);
    }
  }
  PetscCall(NMOutputQuietEnd());
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMOutputWriteErrorText - the reason of a failed write, for one line: the errno's
  text when one was set (NMViewerHDF5Close() sets ENOSPC when the file system was
  full), then PETSc's message of the first failure.

  Not collective.
*/
void NMOutputWriteErrorText(PetscErrorCode werr, int werrno, char *buf, size_t len)
{
  if (werrno) snprintf(buf, len, "%s; %s", strerror(werrno), werr == PETSC_ERR_FILE_WRITE && !first_failure[0] ? "the file cannot be flushed" : first_failure);
  else snprintf(buf, len, "%s", first_failure[0] ? first_failure : "the write failed");
}

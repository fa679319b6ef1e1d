/* The one atomic write of an output file: every file nemamorph writes whole (the
   solve, stability, surface and sweep HDF5 files and the XDMF file) is written
   under the temporary name NAME.tmp-<pid> next to its target and renamed over the
   target once complete, so that a crash leaves the old file or none, never a
   truncated one (docs/robustness.md). Here too the checks every output gets before
   any work: what the target is, its length, aliases, stale temporaries. */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include "nemamorph/private/output.h"

/* The temporary files in flight, removed by SIGINT and SIGTERM (unlink() is
   async-signal-safe); a slot is in use while its flag is set. */
#define NM_ATOMIC_SLOTS 8
static char                  inflight[NM_ATOMIC_SLOTS][PETSC_MAX_PATH_LEN];
static volatile sig_atomic_t inflight_used[NM_ATOMIC_SLOTS];
static struct sigaction      previous_int, previous_term;
static int                   handlers_installed;

static void remove_inflight(int sig)
{
  struct sigaction *prev = sig == SIGINT ? &previous_int : &previous_term;

  for (int k = 0; k < NM_ATOMIC_SLOTS; k++)
    if (inflight_used[k]) unlink(inflight[k]);
  /* then what would have happened without us: PETSc's handler, or the default action */
  sigaction(sig, prev, NULL);
  if (prev->sa_flags & SA_SIGINFO) {
    if (prev->sa_sigaction) prev->sa_sigaction(sig, NULL, NULL);
  } else if (prev->sa_handler == SIG_DFL) raise(sig);
  else if (prev->sa_handler != SIG_IGN) prev->sa_handler(sig);
}

/* Catch sig unless it is ignored: a signal ignored from the start (SIGINT in a job started
   in the background by a shell script, SIGTERM under some supervisors) stays ignored, so
   that it neither removes the temporary file of a run that then goes on, nor stops it. */
static void catch_unless_ignored(int sig, struct sigaction *prev)
{
  struct sigaction sa;

  sigaction(sig, NULL, prev);
  if (!(prev->sa_flags & SA_SIGINFO) && prev->sa_handler == SIG_IGN) return;
  memset(&sa, 0, sizeof(sa));
  sa.sa_handler = remove_inflight;
  sigemptyset(&sa.sa_mask);
  sigaction(sig, &sa, prev);
}

static void inflight_add(const char *tmp)
{
  if (!handlers_installed) {
    catch_unless_ignored(SIGINT, &previous_int);
    catch_unless_ignored(SIGTERM, &previous_term);
    handlers_installed = 1;
  }
  for (int k = 0; k < NM_ATOMIC_SLOTS; k++)
    if (!inflight_used[k]) {
      memcpy(inflight[k], tmp, strlen(tmp) + 1);
      inflight_used[k] = 1;
      return;
    }
}

static void inflight_remove(const char *tmp)
{
  for (int k = 0; k < NM_ATOMIC_SLOTS; k++)
    if (inflight_used[k] && !strcmp(inflight[k], tmp)) inflight_used[k] = 0;
}

/* What a target that exists and is not a regular file is (NULL for a regular file or
   none); *errnum is lstat's errno when it fails for another reason than ENOENT. */
static const char *target_kind(const char *path, int *errnum)
{
  struct stat st;

  *errnum = 0;
  if (lstat(path, &st)) {
    if (errno != ENOENT) *errnum = errno;
    return NULL;
  }
  if (S_ISREG(st.st_mode)) return NULL;
  if (S_ISLNK(st.st_mode)) return "a symbolic link";
  if (S_ISDIR(st.st_mode)) return "a directory";
  if (S_ISFIFO(st.st_mode)) return "a FIFO";
  if (S_ISCHR(st.st_mode)) return "a character device";
  if (S_ISBLK(st.st_mode)) return "a block device";
  if (S_ISSOCK(st.st_mode)) return "a socket";
  return "not a regular file";
}

const char *NMOutputStrerror(int err)
{
  if (err == NM_ENOTREGULAR) return "it exists and is not a regular file; it is not replaced";
  return strerror(err);
}

/* The temporary name of path for this process, path + ".tmp-<pid>" (remove_stale()
   recognizes the names of other processes by this pattern). */
static PetscErrorCode temporary_name(const char *path, char *tmp, size_t len)
{
  PetscFunctionBeginUser;
  PetscCall(PetscSNPrintf(tmp, len, "%s.tmp-%d", path, (int)getpid()));
  PetscFunctionReturn(PETSC_SUCCESS);
}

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
  PetscCall(temporary_name(path, af->tmp, sizeof(af->tmp)));
  inflight_add(af->tmp);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMAtomicFileRename - rename the complete temporary file over the target; on
  failure remove the temporary file. A target that has become something else than a
  regular file since the check (a symbolic link, a FIFO, ...) is not replaced.

  Not collective.

  Output:
. err - 0, NM_ENOTREGULAR, or the errno of the failed rename
*/
PetscErrorCode NMAtomicFileRename(NMAtomicFile *af, int *err)
{
  int lstat_err;

  PetscFunctionBeginUser;
  *err = 0;
  if (target_kind(af->path, &lstat_err)) *err = NM_ENOTREGULAR;
  else if (rename(af->tmp, af->path)) *err = errno;
  if (*err) remove(af->tmp);
  inflight_remove(af->tmp);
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
  PetscCheck(!err, comm, PETSC_ERR_FILE_WRITE, "Option %s: cannot rename %s to %s (%s)", option, af->tmp, af->path, NMOutputStrerror(err));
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
  inflight_remove(af->tmp);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The directory part of path ("." when none) and its base name. */
static void split_path(const char *path, char *dir, size_t len, const char **base)
{
  const char *slash = strrchr(path, '/');

  if (!slash) {
    snprintf(dir, len, ".");
    *base = path;
  } else {
    snprintf(dir, len, "%.*s", slash == path ? 1 : (int)(slash - path), path);
    *base = slash + 1;
  }
}

/* Remove the temporaries BASE.tmp-<pid> in dir of processes that no longer exist
   (kill(pid, 0) fails with ESRCH): regular files named exactly so, never our own. */
static void remove_stale(const char *dir, const char *base)
{
  const size_t   nb = strlen(base);
  DIR           *d  = opendir(dir);
  struct dirent *e;

  if (!d) return;
  while ((e = readdir(d))) {
    const char *digits = e->d_name + nb + 5;
    char        full[PETSC_MAX_PATH_LEN], *end;
    long        pid;
    struct stat st;

    if (strncmp(e->d_name, base, nb) || strncmp(e->d_name + nb, ".tmp-", 5) || !*digits || strspn(digits, "0123456789") != strlen(digits) || strlen(digits) > 9) continue;
    pid = strtol(digits, &end, 10);
    if (pid <= 0 || pid == (long)getpid()) continue;
    if (!(kill((pid_t)pid, 0) == -1 && errno == ESRCH)) continue;
    if (snprintf(full, sizeof(full), "%s/%s", dir, e->d_name) >= (int)sizeof(full)) continue;
    if (!lstat(full, &st) && S_ISREG(st.st_mode)) unlink(full);
  }
  closedir(d);
}

/*
  NMOutputTargetCheck - the checks of an output target before any work; msg[0] is 0
  when it passes, else msg is the one-line reason (naming the option).

  Not collective.

  Input:
+ option - the option naming the file, e.g. "-output"
. path   - the target
- kind   - NM_OUTPUT_HDF5 for a file written through PetscViewerHDF5 (its length is limited)

  A target that exists must be a regular file: a symbolic link, directory, FIFO, device
  or socket is refused (never followed, written into or replaced). Stale temporaries
  of the target (path.tmp-<pid> of a dead process) are removed, then a temporary file
  of this process is created and removed, so that a directory that takes no new file
  fails now.
*/
PetscErrorCode NMOutputTargetCheck(const char *option, const char *path, NMOutputKind kind, char *msg, size_t len)
{
  const size_t len_path = strlen(path);
  const char  *what, *base;
  char         dir[PETSC_MAX_PATH_LEN], tmp[PETSC_MAX_PATH_LEN];
  int          err, fd;

  PetscFunctionBeginUser;
  msg[0] = '\0';
  if (!path[0]) {
    snprintf(msg, len, "Option %s needs a file name", option);
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  if (kind == NM_OUTPUT_HDF5 && len_path > NM_OUTPUT_HDF5_PATH_MAX) {
    snprintf(msg, len, "Option %s: the path %.40s... is %zu characters long; a file written through HDF5 takes at most %d (longer names abort Open MPI's I/O layer): give a shorter path (a relative path counts as given)", option, path, len_path,
             NM_OUTPUT_HDF5_PATH_MAX);
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  if (len_path + 16 >= PETSC_MAX_PATH_LEN) {
    snprintf(msg, len, "Option %s: the path %.40s... is %zu characters long; an output takes at most %d", option, path, len_path, PETSC_MAX_PATH_LEN - 17);
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  what = target_kind(path, &err);
  if (what && !strcmp(what, "a symbolic link")) {
    snprintf(msg, len, "Option %s: %s is a symbolic link; an output is never written through one or replaced: give the path of the file itself", option, path);
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  if (what) {
    snprintf(msg, len, "Option %s: %s exists and is %s, not a regular file; it is not replaced", option, path, what);
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  if (err && err != ENOENT) {
    snprintf(msg, len, "Option %s: cannot write %s (%s)", option, path, strerror(err));
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  split_path(path, dir, sizeof(dir), &base);
  remove_stale(dir, base);
  PetscCall(temporary_name(path, tmp, sizeof(tmp)));
  fd = open(tmp, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW, 0644);
  if (fd < 0 && errno == EEXIST && !target_kind(tmp, &err) && !err) {
    /* a regular file with this process's temporary name, not made by it: left by a dead
       process that had the same pid */
    unlink(tmp);
    fd = open(tmp, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW, 0644);
  }
  if (fd < 0 && errno == EEXIST) snprintf(msg, len, "Option %s: cannot write %s: its temporary name %s is taken by something that is not a regular file", option, path, tmp);
  else if (fd < 0) snprintf(msg, len, "Option %s: cannot write %s (%s)", option, path, strerror(errno));
  else {
    close(fd);
    unlink(tmp);
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMOutputCheckTarget - NMOutputTargetCheck() on rank 0 of comm; its failure is an
  error on every rank.

  Collective.
*/
PetscErrorCode NMOutputCheckTarget(MPI_Comm comm, const char *option, const char *path, NMOutputKind kind)
{
  PetscMPIInt rank;
  char        msg[PETSC_MAX_PATH_LEN + 512] = "";

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (rank == 0) PetscCall(NMOutputTargetCheck(option, path, kind, msg, sizeof(msg)));
  PetscCallMPI(MPI_Bcast(msg, (PetscMPIInt)sizeof(msg), MPI_CHAR, 0, comm));
  PetscCheck(!msg[0], comm, PETSC_ERR_USER_INPUT, "%s", msg);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The file a path names: its device and inode when it exists, else its canonical
   directory and base name (the directory's realpath(), or the path as given when the
   directory does not exist). */
typedef struct {
  int   exists;
  dev_t dev;
  ino_t ino;
  char  name[PETSC_MAX_PATH_LEN + 256];
} FileIdentity;

static void file_identity(const char *path, FileIdentity *id)
{
  struct stat st;
  char        dir[PETSC_MAX_PATH_LEN], real[PATH_MAX];
  const char *base;

  memset(id, 0, sizeof(*id));
  if (!stat(path, &st)) {
    id->exists = 1;
    id->dev    = st.st_dev;
    id->ino    = st.st_ino;
    return;
  }
  split_path(path, dir, sizeof(dir), &base);
  if (realpath(dir, real)) snprintf(id->name, sizeof(id->name), "%s/%s", real, base);
  else snprintf(id->name, sizeof(id->name), "%s", path);
}

/*
  NMOutputCheckDistinct - refuse two outputs that name one file (compared by the files
  they name, not by their strings: "d/./f" and "d/f", a hard link, a path through a
  linked directory).

  Collective (rank 0 checks).

  Input:
+ n       - the number of outputs
. options - the option of each (the derived ones may be described, e.g. "-output_xdmf (its surface file)")
- paths   - the file of each; NULL or "" for an output not written
*/
PetscErrorCode NMOutputCheckDistinct(MPI_Comm comm, PetscInt n, const char *const options[], const char *const paths[])
{
  PetscMPIInt   rank;
  char          msg[2 * PETSC_MAX_PATH_LEN + 512] = "";
  FileIdentity *id;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (rank == 0) {
    PetscCall(PetscMalloc1(n, &id));
    for (PetscInt i = 0; i < n; i++)
      if (paths[i] && paths[i][0]) file_identity(paths[i], &id[i]);
    for (PetscInt i = 0; i < n && !msg[0]; i++)
      for (PetscInt j = i + 1; j < n && !msg[0]; j++) {
        if (!paths[i] || !paths[i][0] || !paths[j] || !paths[j][0] || id[i].exists != id[j].exists) continue;
        if (id[i].exists ? (id[i].dev == id[j].dev && id[i].ino == id[j].ino) : !strcmp(id[i].name, id[j].name))
          snprintf(msg, sizeof(msg), "Option %s: %s is the same file as %s of option %s; every output needs a file of its own", options[j], paths[j], paths[i], options[i]);
      }
    PetscCall(PetscFree(id));
  }
  PetscCallMPI(MPI_Bcast(msg, (PetscMPIInt)sizeof(msg), MPI_CHAR, 0, comm));
  PetscCheck(!msg[0], comm, PETSC_ERR_USER_INPUT, "%s", msg);
  PetscFunctionReturn(PETSC_SUCCESS);
}

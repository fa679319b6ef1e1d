/* The output building blocks of the sys layer, below the problem: one JSON writer
   (into a growable buffer, flushed to a FILE or handed over as text) and one atomic
   write of a file (a temporary name renamed over the target). Private: not installed. */
#ifndef NEMAMORPH_PRIVATE_OUTPUT_H
#define NEMAMORPH_PRIVATE_OUTPUT_H

#include <stdio.h>

#include <petscsys.h>

/* PETSc 3.18 has no PETSC_SUCCESS (3.19 does); as in nemamorph.h. */
#if !defined(PETSC_SUCCESS)
#  define PETSC_SUCCESS 0
#endif

/* A minimal JSON writer: keys and scalars, objects and lists, one object per
   nm_json_begin()/nm_json_end(). The text grows in buf; nm_json_end() writes it to fp
   (a summary on rank 0's stdout) or, when fp is NULL, keeps it for NMJsonGetText()
   (a journal line). Reals are written with 17 significant digits ("%.17g", read back
   exactly), non-finite ones as null. */
typedef struct {
  FILE          *fp;
  char          *buf;
  size_t         len, cap;
  int            depth;
  int            need_comma[32];
  PetscErrorCode err; /* the first failure (no memory), reported by NMJsonGetText() */
} NMJson;

PETSC_EXTERN void           nm_json_begin(NMJson *, FILE *);
PETSC_EXTERN void           nm_json_open(NMJson *, const char *key, char bracket);
PETSC_EXTERN void           nm_json_close(NMJson *, char bracket);
PETSC_EXTERN void           nm_json_real(NMJson *, const char *key, double value);
PETSC_EXTERN void           nm_json_int(NMJson *, const char *key, long value);
PETSC_EXTERN void           nm_json_bool(NMJson *, const char *key, int value);
PETSC_EXTERN void           nm_json_string(NMJson *, const char *key, const char *value);
PETSC_EXTERN void           nm_json_end(NMJson *);
PETSC_EXTERN PetscErrorCode NMJsonGetText(NMJson *, char **text, size_t *len);

/* A file written under a temporary name in the target's directory and renamed over
   the target once complete, so that a crash leaves the old file or none. SIGINT and
   SIGTERM remove the temporary files in flight (then the previous disposition runs). */
typedef struct {
  const char *path;                    /* the target (the caller's string) */
  char        tmp[PETSC_MAX_PATH_LEN]; /* path + ".tmp-<pid>" */
} NMAtomicFile;

PETSC_EXTERN PetscErrorCode NMAtomicFileBegin(const char *path, NMAtomicFile *);
PETSC_EXTERN PetscErrorCode NMAtomicFileRename(NMAtomicFile *, int *err);
PETSC_EXTERN PetscErrorCode NMAtomicFileCommit(MPI_Comm, NMAtomicFile *, const char *option);
PETSC_EXTERN PetscErrorCode NMAtomicFileAbort(NMAtomicFile *);

/* The error code of NMAtomicFileRename() for a target that has become something else
   than a regular file (a symbolic link, directory, FIFO, device or socket): it is never
   followed or replaced. Not an errno value; NMOutputStrerror() names it. */
#define NM_ENOTREGULAR 100001
PETSC_EXTERN const char *NMOutputStrerror(int err);

/* The longest output path (as given) that is written through HDF5: Open MPI's
   shared-file-pointer component (sharedfp/lockedfile, queried on every MPI_File_open)
   prints the name of the temporary file, path + ".tmp-<pid>" (at most 12 more
   characters), and ".locktest.0" into a 256-byte buffer and aborts when it does not
   fit: 255 - 11 - 12 = 232. */
#define NM_OUTPUT_HDF5_PATH_MAX 232

typedef enum {
  NM_OUTPUT_TEXT, /* written with stdio (XDMF, journal) */
  NM_OUTPUT_HDF5  /* written through PetscViewerHDF5 and MPI-IO */
} NMOutputKind;

/* The checks every output gets before any work (docs/robustness.md, "Hardening:
   outputs"): the target is a regular file or absent (never a symbolic link), its path
   fits, its directory takes a new file, and the stale temporaries NAME.tmp-<pid> of
   dead processes are removed. NMOutputTargetCheck is not collective (msg[0] is 0 when
   the target is fine); NMOutputCheckTarget is, rank 0 checks. */
PETSC_EXTERN PetscErrorCode NMOutputTargetCheck(const char *option, const char *path, NMOutputKind, char *msg, size_t len);
PETSC_EXTERN PetscErrorCode NMOutputCheckTarget(MPI_Comm, const char *option, const char *path, NMOutputKind);
/* Refuse two outputs that name one file: the same device and inode when both exist,
   else the same canonical directory and base name. Collective; rank 0 checks. */
PETSC_EXTERN PetscErrorCode NMOutputCheckDistinct(MPI_Comm, PetscInt n, const char *const options[], const char *const paths[]);

#endif

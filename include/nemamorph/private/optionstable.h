/* The tables of nemamorph's options: every option the program reads or checks, with
   what it takes and which commands list it in -help. src/cli/checks.c checks the values
   from them, the options take their help from them where they are registered, and
   tests/cli/options_doc.py compares them with -help and docs/options.md. */
#ifndef NEMAMORPH_PRIVATE_OPTIONSTABLE_H
#define NEMAMORPH_PRIVATE_OPTIONSTABLE_H

#include <petscsys.h>

#include "nemamorph/private/output.h"

/* What an option takes: nothing (a PetscBool flag), a real, an integer, one of a list
   of names, or a string (a path, a comma-separated list). */
typedef enum { NM_OPTION_FLAG, NM_OPTION_REAL, NM_OPTION_INT, NM_OPTION_ENUM, NM_OPTION_STRING } NMOptionKind;
PETSC_EXTERN const char *const NMOptionKinds[];

/* Who registers it: the scene (NMParamsSetFromOptions, which also checks its numbers),
   a command or its solvers (in a "nemamorph ..." section of -help), the TAO type
   nmanneal (listed with -tao_type nmanneal), or PETSc (options nemamorph checks). */
typedef enum { NM_OPTION_SCENE, NM_OPTION_COMMAND, NM_OPTION_TAO_TYPE, NM_OPTION_PETSC } NMOptionSource;
PETSC_EXTERN const char *const NMOptionSources[];

/* The commands whose -help lists an option (a bit each, in NMOptionCommandNames order). */
enum { NM_CMD_SOLVE = 1, NM_CMD_STABILITY = 2, NM_CMD_THRESHOLD = 4, NM_CMD_ANALYTIC = 8, NM_CMD_SWEEP = 16, NM_CMD_ALL = 31 };
PETSC_EXTERN const char *const NMOptionCommandNames[];

/* One option. */
typedef struct {
  const char    *name;
  NMOptionKind   kind;
  NMOptionSource source;
  unsigned       commands;
  PetscBool      nonnegative; /* a PETSc number nemamorph requires finite and >= 0 */
  const char    *help;        /* its text in -help; NULL for PETSc's, and for an option
                                 each of its commands words its own way (NMOptionCommandHelp) */
} NMOptionInfo;

/* The options outside the scene (src/sys/options_table.c). Not collective. */
PETSC_EXTERN PetscErrorCode NMOptionsTableGet(PetscInt *, const NMOptionInfo **);
/* The help of an option of the table, where it is registered (fails on a name the table
   does not hold). Not collective. */
PETSC_EXTERN PetscErrorCode NMOptionHelp(const char *, const char **);
PETSC_EXTERN PetscErrorCode NMOptionCommandHelp(const char *, unsigned, const char **);
/* The default -help shows for a list-valued or computed default (NULL: PETSc's own). */
PETSC_EXTERN const char *NMOptionHelpDefault(const char *);
/* Its numbers whose names start with a prefix must parse (PETSc's, or nemamorph's). Collective. */
PETSC_EXTERN PetscErrorCode NMOptionsTableCheckNumbers(MPI_Comm, const char *, PetscBool);

/* Integers that never wrap: the text of an integer option must be a decimal integer
   within the range of PetscInt (src/sys/options_table.c). NMOptionsInt is
   PetscOptionsInt (inside PetscOptionsBegin/End) after that check; every integer
   option of nemamorph is read with it. */
PETSC_EXTERN int            NMOptionsParseInt(const char *, PetscInt *);
PETSC_EXTERN PetscErrorCode NMOptionsCheckInt(MPI_Comm, PetscOptions, const char *, const char *);
PETSC_EXTERN PetscErrorCode NMOptionsInt_Private(PetscOptionItems *, const char *, const char *, const char *, PetscInt, PetscInt *, PetscBool *);
#define NMOptionsInt(name, help, man, current, value, set) NMOptionsInt_Private(PetscOptionsObject, name, help, man, current, value, set)
/* A list option of at most max entries: more is an error naming the option and max. */
PETSC_EXTERN PetscErrorCode NMOptionsCheckListLength(MPI_Comm, const char *, PetscInt);

#endif

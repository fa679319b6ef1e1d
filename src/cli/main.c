/* nemamorph: command dispatch, one-line messages for user errors. */
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <slepcsys.h>

#include "commands.h"
#include "nemamorph/private/optionstable.h"
#include "nemamorph/private/paramsimpl.h"

static const char help[] = "nemamorph: equilibrium shapes of a nematic fluid membrane with a +1 defect\n"
                           "  (Pearce, Thibault, Chaboche, Blanch-Mercader, \"Passive defect driven morphogenesis in nematic membranes\").\n\n"
                           "Usage: nemamorph [command] [options]\n"
                           "  solve      minimize from a set of starts, report the distinct minima (the default command)\n"
                           "  stability  Hessian spectrum of the flat state (or of a solved one) and its verdict\n"
                           "  threshold  where the flat state's lowest shape eigenvalue crosses zero, beside SI eq:43\n"
                           "  analytic   the paper's closed forms for the same parameters (SI-consistent B)\n"
                           "  sweep      a phase diagram: a grid of scenes over MPI ranks, with continuation, journal and resume\n"
                           "Options of the command follow; every -tao_* option of PETSc applies to the solves.\n"
                           "nemamorph -version prints its version and those of PETSc, SLEPc and HDF5 it was built with.\n\n";

/* The user errors reported as one line "nemamorph: error: <message>"; every other
   error gets PETSc's traceback. */
static PetscBool user_error_reported = PETSC_FALSE;

static PetscBool is_user_error(PetscErrorCode code)
{
  return (PetscBool)(code == PETSC_ERR_USER_INPUT || code == PETSC_ERR_USER || code == PETSC_ERR_ARG_OUTOFRANGE || code == PETSC_ERR_ARG_WRONG || code == PETSC_ERR_ARG_UNKNOWN_TYPE || code == PETSC_ERR_FILE_OPEN || code == PETSC_ERR_NOT_CONVERGED ||
                     code == PETSC_ERR_FILE_WRITE || code == PETSC_ERR_FILE_READ || code == PETSC_ERR_ARG_INCOMP);
}

/* PETSc's messages for a number that does not parse ("Input string abc has no numeric
   value") and for an unknown type ("Unable to find requested Tao type bogus") do not say
   which option carried the value: find the option whose value it is, as "Option -name: "
   (empty when there is none or the message is another one). */
static void option_with_value(const char *message, char *out, size_t size)
{
  static const char number[] = "Input string ";
  const char       *value = NULL, *end = NULL;
  char             *all = NULL, *save = NULL, *prev = NULL;

  out[0] = '\0';
  if (!strncmp(message, "Option", 6)) return; /* names its option already */
  if (!strncmp(message, number, sizeof(number) - 1)) {
    value = message + sizeof(number) - 1;
    end   = strstr(value, " has no ");
  } else if (strstr(message, " type ")) { /* "Unable to find requested Tao type X", "Unknown EPS type given: X" */
    value = strrchr(message, ' ') + 1;
    end   = value + strlen(value);
  }
  if (!value || !end || end <= value) return;
  if (PetscOptionsGetAll(NULL, &all) || !all) return;
  for (char *tok = strtok_r(all, " ", &save); tok; prev = tok, tok = strtok_r(NULL, " ", &save))
    if (prev && prev[0] == '-' && strlen(tok) == (size_t)(end - value) && !strncmp(tok, value, (size_t)(end - value))) {
      snprintf(out, size, "Option %s: ", prev);
      break;
    }
  PetscFree(all);
}

static PetscErrorCode error_handler(MPI_Comm comm, int line, const char *func, const char *file, PetscErrorCode code, PetscErrorType type, const char *message, void *ctx)
{
  PetscMPIInt rank = 0;

  if (user_error_reported) return code;
  if (type == PETSC_ERROR_INITIAL && is_user_error(code)) {
    char option[256] = "";
    if (comm != MPI_COMM_NULL) MPI_Comm_rank(comm, &rank);
    option_with_value(message, option, sizeof(option));
    if (rank == 0) fprintf(stderr, "nemamorph: error: %s%s\n", option, message);
    user_error_reported = PETSC_TRUE;
    return code;
  }
  return PetscTraceBackErrorHandler(comm, line, func, file, code, type, message, ctx);
}

/* -help as nemamorph prints it: PETSc's help printer, with two corrections on the
   lines of nemamorph's own options (those of its tables; PETSc's are left as they are):
   the empty manual-page field " ()" at the end is dropped, and an option whose default
   PETSc cannot show (a list, of which it prints the first entry, or a default computed
   later) shows the one NMOptionHelpDefault gives. PETSc prints a line in pieces, so
   text is held until its newline. */
static PetscErrorCode (*help_printf_petsc)(MPI_Comm, const char[], ...);
static char  *help_line;
static size_t help_len, help_cap;

static PetscBool is_nemamorph_option(const char *name)
{
  const NMOptionInfo *table, *scene;
  PetscInt            n;

  for (PetscInt k = 0;; k++) {
    if (NMParamsOptionGet(k, &scene) || !scene) break;
    if (!strcmp(scene->name, name)) return PETSC_TRUE;
  }
  if (NMOptionsTableGet(&n, &table)) return PETSC_FALSE;
  for (PetscInt k = 0; k < n; k++)
    if (!strcmp(table[k].name, name)) return (PetscBool)(table[k].source != NM_OPTION_PETSC);
  return PETSC_FALSE;
}

/* One whole line of help (with its newline), corrected, to PETSc's printer. */
static PetscErrorCode help_emit_line(MPI_Comm comm, char *line)
{
  char        name[256];
  size_t      lead = strspn(line, " "), len = strcspn(line + lead, ": <\n");
  const char *shown;

  PetscFunctionBeginUser;
  if (line[lead] == '-' && len < sizeof(name)) {
    memcpy(name, line + lead, len);
    name[len] = '\0';
    if (is_nemamorph_option(name)) {
      size_t end = strlen(line);
      if (end >= 4 && !strcmp(line + end - 4, " ()\n")) strcpy(line + end - 4, "\n");
      PetscBool given = PETSC_FALSE;
      shown           = NMOptionHelpDefault(name);
      if (shown) PetscCall(PetscOptionsHasName(NULL, NULL, name, &given));
      if (given) shown = NULL; /* PETSc shows the value given (its first entry, for a list) */
      char *open = strchr(line + lead, '<'), *close = open ? strchr(open, '>') : NULL;
      if (shown && close) {
        char fixed[4096];
        snprintf(fixed, sizeof(fixed), "%.*s<%s>%s", (int)(open - line), line, shown, close + 1);
        PetscCall(help_printf_petsc(comm, "%s", fixed));
        PetscFunctionReturn(PETSC_SUCCESS);
      }
    }
  }
  PetscCall(help_printf_petsc(comm, "%s", line));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode help_printf(MPI_Comm comm, const char format[], ...)
{
  va_list ap;
  int     len;
  char   *nl;

  va_start(ap, format);
  len = vsnprintf(NULL, 0, format, ap);
  va_end(ap);
  if (len < 0) return PETSC_SUCCESS;
  if (help_len + (size_t)len + 1 > help_cap) {
    size_t cap  = 2 * (help_len + (size_t)len + 1);
    char  *grow = (char *)realloc(help_line, cap);
    if (!grow) return PETSC_ERR_MEM;
    help_line = grow;
    help_cap  = cap;
  }
  va_start(ap, format);
  vsnprintf(help_line + help_len, help_cap - help_len, format, ap);
  va_end(ap);
  help_len += (size_t)len;
  while ((nl = strchr(help_line, '\n'))) {
    const size_t   n    = (size_t)(nl - help_line) + 1;
    const char     keep = help_line[n];
    PetscErrorCode code;
    help_line[n] = '\0';
    code         = help_emit_line(comm, help_line);
    help_line[n] = keep;
    memmove(help_line, help_line + n, help_len - n + 1);
    help_len -= n;
    if (code) return code;
  }
  return PETSC_SUCCESS;
}

/* Start (begin true) or end the corrected -help; the end prints what is left. */
static PetscErrorCode help_filter(PetscBool begin)
{
  PetscFunctionBeginUser;
  if (begin) {
    help_printf_petsc = PetscHelpPrintf;
    PetscHelpPrintf   = help_printf;
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  if (!help_printf_petsc) PetscFunctionReturn(PETSC_SUCCESS);
  PetscHelpPrintf = help_printf_petsc;
  if (help_len) PetscCall(help_printf_petsc(PETSC_COMM_WORLD, "%s", help_line));
  free(help_line);
  help_line         = NULL;
  help_len          = 0;
  help_cap          = 0;
  help_printf_petsc = NULL;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The command is the first argument when it is not an option. */
static const char *command_name(int argc, char **argv)
{
  return (argc > 1 && argv[1][0] != '-') ? argv[1] : "solve";
}

static const struct {
  const char *name;
  PetscErrorCode (*run)(MPI_Comm);
} commands[] = {
    {"solve", NMCommandSolve}, {"stability", NMCommandStability}, {"threshold", NMCommandThreshold}, {"analytic", NMCommandAnalytic}, {"sweep", NMCommandSweep},
};

/* The error for a command that is not in commands[], listing those that are. */
static PetscErrorCode unknown_command(const char *name)
{
  char list[256] = "";

  PetscFunctionBeginUser;
  for (size_t k = 0; k < sizeof(commands) / sizeof(commands[0]); k++) {
    if (k) PetscCall(PetscStrlcat(list, ", ", sizeof(list)));
    PetscCall(PetscStrlcat(list, commands[k].name, sizeof(list)));
  }
  SETERRQ(PETSC_COMM_WORLD, PETSC_ERR_USER_INPUT, "Unknown command \"%s\"; the commands are: %s", name, list);
}

static PetscErrorCode run(int argc, char **argv)
{
  const char *name = command_name(argc, argv);
  PetscBool   match, help, strict = PETSC_FALSE;

  PetscFunctionBeginUser;
  PetscCall(PetscOptionsHasHelp(NULL, &help));
  if (help) PetscCall(help_filter(PETSC_TRUE));
  /* options no table of this command holds: reported (with -strict an error) before any work */
  if (!help) PetscCall(NMCheckUnusedOptionsBefore(PETSC_COMM_WORLD, name, &strict));
  PetscCall(NMCheckOptionValues(PETSC_COMM_WORLD));
  if (help && !(argc > 1 && argv[1][0] != '-')) {
    /* "nemamorph -help": the options of every command (each lists them and returns) */
    for (size_t k = 0; k < sizeof(commands) / sizeof(commands[0]); k++) PetscCall(commands[k].run(PETSC_COMM_WORLD));
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  for (size_t k = 0; k < sizeof(commands) / sizeof(commands[0]); k++) {
    PetscCall(PetscStrcmp(name, commands[k].name, &match));
    if (match) {
      PetscCall(commands[k].run(PETSC_COMM_WORLD));
      /* every option set and never used, with the closest known name (-strict: an error) */
      if (!help) PetscCall(NMCheckUnusedOptionsAfter(PETSC_COMM_WORLD, name, strict));
      PetscFunctionReturn(PETSC_SUCCESS);
    }
  }
  PetscCall(unknown_command(name));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Open MPI's start-up of a process not launched by mpiexec (a singleton) probes every
   network transport. A singleton talks only to itself, so unless the user set them, ask
   for the self and shared-memory transports (docs/benchmarks.md, "Start-up"). Not
   `ess_singleton_isolated` (no daemon), which would be faster still: it gives every
   singleton the same session directory, and concurrent runs then remove it under each
   other (seen as a failed mkdir in /tmp/ompi.*). Under mpiexec (OMPI_COMM_WORLD_SIZE,
   PMI or PMIx set) nothing changes; other MPI implementations ignore these variables;
   NEMAMORPH_MPI_DEFAULTS=0 turns this off. */
static void singleton_mpi_defaults(void)
{
  static const char *const launched[] = {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE", "SLURM_PROCID"};
  const char              *mine       = getenv("NEMAMORPH_MPI_DEFAULTS");

  if (mine && strcmp(mine, "0") == 0) return;
  for (size_t k = 0; k < sizeof(launched) / sizeof(launched[0]); k++)
    if (getenv(launched[k])) return;
  setenv("OMPI_MCA_pml", "ob1", 0);
  setenv("OMPI_MCA_btl", "self,vader", 0);
}

int main(int argc, char **argv)
{
  PetscErrorCode code;

  if (NMVersionOption(argc, argv)) return 0;
  if (NMCheckArguments(argc, argv)) return 1;
  singleton_mpi_defaults();
  PetscCall(SlepcInitialize(&argc, &argv, NULL, help));
  PetscCall(PetscPushErrorHandler(error_handler, NULL));
  code = run(argc, argv);
  PetscCall(help_filter(PETSC_FALSE));
  PetscCall(PetscPopErrorHandler());
  PetscCall(SlepcFinalize());
  return code ? 1 : 0;
}

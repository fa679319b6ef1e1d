/* Checks of the raw command line and options files (before PetscInitialize reads
   them) and of option values PETSc would accept silently (docs/robustness.md). */
#include <ctype.h>
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>

#include <petsctao.h>
#include <slepceps.h>

#include "commands.h"
#include "nemamorph/private/paramsimpl.h"
#include "nemamorph/private/stabilityimpl.h"

/* Longest option value (a path: PETSc's buffers are PETSC_MAX_PATH_LEN) and name. */
#define NM_MAX_VALUE_LEN (PETSC_MAX_PATH_LEN - 1)
#define NM_MAX_NAME_LEN 255
/* Depth of -options_file lines inside options files. */
#define NM_MAX_FILE_DEPTH 8

/* An option name: '-' followed by a letter or '_' (a value such as -1e308 starts with a digit or '.'). */
static int is_option_name(const char *s)
{
  return s[0] == '-' && ((s[1] >= 'a' && s[1] <= 'z') || (s[1] >= 'A' && s[1] <= 'Z') || s[1] == '_');
}

static int check_token(const char *where, const char *tok, size_t len)
{
  if (is_option_name(tok) && len > NM_MAX_NAME_LEN) {
    fprintf(stderr, "nemamorph: error: %s: an option name of %zu characters (\"%.20s...\") is not an option of nemamorph or PETSc (at most %d)\n", where, len, tok, NM_MAX_NAME_LEN);
    return 1;
  }
  if (len > NM_MAX_VALUE_LEN) {
    fprintf(stderr, "nemamorph: error: %s: a value of %zu characters (\"%.20s...\") is longer than the %d that PETSc's buffers hold\n", where, len, tok, NM_MAX_VALUE_LEN);
    return 1;
  }
  return 0;
}

/* Length of the UTF-8 sequence at s (at most n bytes), 0 when it is not valid UTF-8. */
static size_t utf8_length(const unsigned char *s, size_t n)
{
  size_t len;
  if (s[0] < 0x80) return 1;
  if (s[0] >= 0xc2 && s[0] <= 0xdf) len = 2;
  else if (s[0] >= 0xe0 && s[0] <= 0xef) len = 3;
  else if (s[0] >= 0xf0 && s[0] <= 0xf4) len = 4;
  else return 0;
  if (len > n) return 0;
  for (size_t k = 1; k < len; k++)
    if ((s[k] & 0xc0) != 0x80) return 0;
  return len;
}

static int check_file_from(const char *what, const char *path, int depth);

/* One line of an options file, as PETSc reads it: text from '#' on is a comment; the
   first token must be an option (or PETSc's "alias"); quotes must pair up. */
static int check_line(const char *what, const char *path, int lineno, char *line, size_t len, int depth)
{
  char   where[2 * PETSC_MAX_PATH_LEN + 256];
  size_t quotes = 0;

  snprintf(where, sizeof(where), "%s %s, line %d", what, path, lineno);
  for (size_t k = 0; k < len;) {
    const unsigned char c = (unsigned char)line[k];
    if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7f) {
      fprintf(stderr, "nemamorph: error: %s: control byte 0x%02x: not a text file\n", where, c);
      return 1;
    }
    const size_t u = utf8_length((const unsigned char *)line + k, len - k);
    if (!u) {
      fprintf(stderr, "nemamorph: error: %s: byte 0x%02x is not UTF-8 text: not a text file\n", where, c);
      return 1;
    }
    k += u;
  }
  if (lineno == 1 && len >= 3 && !memcmp(line, "\xef\xbb\xbf", 3)) {
    fprintf(stderr, "nemamorph: error: %s: the file starts with a UTF-8 byte-order mark, which PETSc reads as part of the first option: save it without one\n", where);
    return 1;
  }
  line[len]  = '\0';
  char *hash = strchr(line, '#');
  if (hash) *hash = '\0';
  for (char *p = line; *p; p++) quotes += (*p == '"');
  if (quotes % 2) {
    fprintf(stderr, "nemamorph: error: %s: unterminated quote (\")\n", where);
    return 1;
  }
  char *save = NULL, *first = strtok_r(line, " \t\r", &save);
  if (!first) return 0;
  if (first[0] != '-' && strcasecmp(first, "alias") != 0) {
    fprintf(stderr, "nemamorph: error: %s: \"%.40s\" is not an option: every line starts with -name (or is a # comment)\n", where, first);
    return 1;
  }
  for (char *tok = first; tok; tok = strtok_r(NULL, " \t\r", &save)) {
    if (check_token(where, tok, strlen(tok))) return 1;
    if (!strcmp(tok, "-options_file")) {
      char *nested = strtok_r(NULL, " \t\r", &save);
      if (nested && check_file_from(what, nested, depth + 1)) return 1; /* named after the file that started it */
    }
  }
  return 0;
}

/* An options file (what names it: -options_file on the command line or in a file,
   PETSC_OPTIONS, or one of PETSc's default files): a regular file is checked before
   it is opened, since opening a FIFO blocks until a writer comes (PETSc would hang). */
static int check_file_from(const char *what, const char *path, int depth)
{
  struct stat st;
  FILE       *fp;
  char       *text;
  size_t      size;
  int         lineno = 0, bad = 0;

  if (depth > NM_MAX_FILE_DEPTH) {
    fprintf(stderr, "nemamorph: error: %s %s: options files nested deeper than %d (a file that includes itself?)\n", what, path, NM_MAX_FILE_DEPTH);
    return 1;
  }
  if (stat(path, &st)) {
    fprintf(stderr, "nemamorph: error: %s: cannot read %s (%s)\n", what, path, strerror(errno));
    return 1;
  }
  if (!S_ISREG(st.st_mode)) {
    fprintf(stderr, "nemamorph: error: %s: cannot read %s (not a regular file: %s)\n", what, path, S_ISFIFO(st.st_mode) ? "a FIFO" : S_ISDIR(st.st_mode) ? "a directory" : "a device or socket");
    return 1;
  }
  fp = fopen(path, "rb");
  if (!fp) {
    fprintf(stderr, "nemamorph: error: %s: cannot read %s (%s)\n", what, path, strerror(errno));
    return 1;
  }
  size = (size_t)st.st_size;
  text = (char *)malloc(size + 1);
  if (!text || fread(text, 1, size, fp) != size) {
    fprintf(stderr, "nemamorph: error: %s: cannot read %s\n", what, path);
    free(text);
    fclose(fp);
    return 1;
  }
  fclose(fp);
  for (size_t start = 0; start < size && !bad;) {
    const char  *nl  = memchr(text + start, '\n', size - start);
    const size_t end = nl ? (size_t)(nl - text) : size;
    bad              = check_line(what, path, ++lineno, text + start, end - start, depth);
    start            = end + 1;
  }
  free(text);
  return bad;
}

static int check_file(const char *path, int depth)
{
  return check_file_from("Option -options_file", path, depth);
}

/* -options_file_yaml names a file PETSc opens at start-up: it must be a regular file
   (its YAML is not checked here). */
static int check_yaml_file(const char *what, const char *path)
{
  struct stat st;

  if (stat(path, &st)) {
    fprintf(stderr, "nemamorph: error: %s -options_file_yaml: cannot read %s (%s)\n", what, path, strerror(errno));
    return 1;
  }
  if (!S_ISREG(st.st_mode)) {
    fprintf(stderr, "nemamorph: error: %s -options_file_yaml: cannot read %s (not a regular file)\n", what, path);
    return 1;
  }
  return 0;
}

/* PETSC_OPTIONS, which PETSc inserts as options (tokens split at blanks): every token
   within PETSc's buffers, every -options_file a readable text file of option lines. */
static int check_environment_options(void)
{
  const char *env = getenv("PETSC_OPTIONS");
  char       *copy, *save = NULL;
  int         bad = 0;

  if (!env || !env[0]) return 0;
  copy = strdup(env);
  if (!copy) {
    fprintf(stderr, "nemamorph: error: PETSC_OPTIONS: out of memory\n");
    return 1;
  }
  for (char *tok = strtok_r(copy, " \t\r\n", &save); tok && !bad; tok = strtok_r(NULL, " \t\r\n", &save)) {
    bad = check_token("Environment variable PETSC_OPTIONS", tok, strlen(tok));
    if (bad || (strcmp(tok, "-options_file") && strcmp(tok, "-options_file_yaml"))) continue;
    const int   yaml = !strcmp(tok, "-options_file_yaml");
    const char *file = strtok_r(NULL, " \t\r\n", &save);
    if (!file) {
      fprintf(stderr, "nemamorph: error: Environment variable PETSC_OPTIONS: %s needs a file name\n", tok);
      bad = 1;
    } else bad = yaml ? check_yaml_file("Environment variable PETSC_OPTIONS:", file) : check_file_from("Environment variable PETSC_OPTIONS: -options_file", file, 1);
  }
  free(copy);
  return bad;
}

/* The files PETSc reads at start-up unless -skip_petscrc is given (PetscOptionsInsert
   in PETSc's src/sys/objects/options.c): $HOME/.petscrc, then .petscrc and petscrc in
   the working directory. A missing one is skipped; one that exists is read as an
   options file. */
static int check_default_files(int argc, char **argv)
{
  char        home[PETSC_MAX_PATH_LEN] = "";
  const char *env                      = getenv("HOME");
  const char *files[3];
  int         nfiles = 0;

  for (int i = 1; i < argc; i++)
    if (!strcmp(argv[i], "-skip_petscrc") && !(i + 1 < argc && (!strcasecmp(argv[i + 1], "false") || !strcmp(argv[i + 1], "0") || !strcasecmp(argv[i + 1], "no")))) return 0;
  if (env && env[0] && strlen(env) + sizeof("/.petscrc") <= sizeof(home)) {
    snprintf(home, sizeof(home), "%s/.petscrc", env);
    files[nfiles++] = home;
  }
  files[nfiles++] = ".petscrc";
  files[nfiles++] = "petscrc";
  for (int k = 0; k < nfiles; k++) {
    struct stat st;
    char        what[PETSC_MAX_PATH_LEN + 96];
    if (lstat(files[k], &st) && errno == ENOENT) continue;
    snprintf(what, sizeof(what), "PETSc's start-up options file %s (-skip_petscrc skips it)", files[k]);
    if (check_file_from(what, files[k], 1)) return 1;
  }
  return 0;
}

/*
  NMCheckArguments - before PetscInitialize: every option name and value on the command
  line and in PETSC_OPTIONS within PETSc's buffers, every -options_file (on the command
  line, in PETSC_OPTIONS, nested in a file) and every start-up file PETSc reads
  (~/.petscrc, .petscrc, petscrc) a regular, readable text file of option lines, nested
  at most NM_MAX_FILE_DEPTH deep. Prints one line and returns 1 on the first problem.
*/
int NMCheckArguments(int argc, char **argv)
{
  for (int i = 1; i < argc; i++) {
    char where[64];
    snprintf(where, sizeof(where), "Argument %d", i);
    if (check_token(where, argv[i], strlen(argv[i]))) return 1;
  }
  for (int i = 1; i < argc; i++) {
    if (strcmp(argv[i], "-options_file") != 0 && strcmp(argv[i], "-options_file_yaml") != 0) continue;
    if (i + 1 >= argc) {
      fprintf(stderr, "nemamorph: error: Option %s needs a file name\n", argv[i]);
      return 1;
    }
    if (!strcmp(argv[i], "-options_file_yaml") ? check_yaml_file("Option", argv[i + 1]) : check_file(argv[i + 1], 1)) return 1;
  }
  if (check_environment_options()) return 1;
  if (check_default_files(argc, argv)) return 1;
  return 0;
}

/* Every option of the table that takes a value: PETSc ignores one silently when its
   value is missing. The scene's numbers are left to NMParamsSetFromOptions. */
static PetscErrorCode check_values_given(MPI_Comm comm, const NMOptionInfo *o)
{
  char      value[8];
  PetscBool set;

  PetscFunctionBeginUser;
  if (o->kind == NM_OPTION_FLAG || (o->source == NM_OPTION_SCENE && o->kind != NM_OPTION_ENUM)) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscOptionsGetString(NULL, NULL, o->name, value, sizeof(value), &set));
  PetscCheck(!set || value[0], comm, PETSC_ERR_USER_INPUT, "Option %s needs a value", o->name);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* TAO's tolerances and limits, for the solves and their Newton polish: PETSc ignores a
   negative tolerance, takes nan and inf as given (inf: every start "converges" at once;
   nan: none ever does) and a negative limit as no iteration. */
static PetscErrorCode check_nonnegative(MPI_Comm comm, const NMOptionInfo *o)
{
  PetscBool set;

  PetscFunctionBeginUser;
  if (!o->nonnegative) PetscFunctionReturn(PETSC_SUCCESS);
  if (o->kind == NM_OPTION_REAL) {
    PetscReal v;
    PetscCall(PetscOptionsGetReal(NULL, NULL, o->name, &v, &set));
    PetscCheck(!set || (!PetscIsInfOrNanReal(v) && v >= 0.0), comm, PETSC_ERR_USER_INPUT, "Option %s must be a finite number >= 0 (got %g)", o->name, (double)v);
  } else {
    PetscInt v;
    PetscCall(PetscOptionsGetInt(NULL, NULL, o->name, &v, &set));
    PetscCheck(!set || v >= 0, comm, PETSC_ERR_USER_INPUT, "Option %s must be >= 0 (got %" PetscInt_FMT ")", o->name, v);
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The k-th of nemamorph's options: the scene's (params.c) first, then the table's; NULL past the end. */
static PetscErrorCode option_at(PetscInt k, const NMOptionInfo **info)
{
  const NMOptionInfo *table;
  PetscInt            nscene = 0, n;

  PetscFunctionBeginUser;
  for (const NMOptionInfo *e = NULL;; nscene++) {
    PetscCall(NMParamsOptionGet(nscene, &e));
    if (!e) break;
  }
  PetscCall(NMOptionsTableGet(&n, &table));
  if (k < nscene) PetscCall(NMParamsOptionGet(k, info));
  else *info = k - nscene < n ? &table[k - nscene] : NULL;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMCheckOptionValues - after PetscInitialize, from the tables of options
  (nemamorph/private/optionstable.h): every option that takes a value and is given has
  one, the numbers of nemamorph and of TAO parse (a message naming the option), and
  TAO's tolerances and limits are finite and >= 0. Collective.
*/
PetscErrorCode NMCheckOptionValues(MPI_Comm comm)
{
  const NMOptionInfo *table, *info;
  PetscInt            n;

  PetscFunctionBeginUser;
  for (PetscInt k = 0;; k++) {
    PetscCall(option_at(k, &info));
    if (!info) break;
    PetscCall(check_values_given(comm, info));
  }
  PetscCall(NMOptionsTableGet(&n, &table));
  /* PETSc's message for "-stability_nev abc" does not name the option */
  PetscCall(NMOptionsTableCheckNumbers(comm, "-", PETSC_FALSE));
  PetscCall(NMOptionsTableCheckNumbers(comm, "-", PETSC_TRUE));
  /* the TAO type's integers also with the Newton polish's prefix */
  for (PetscInt k = 0; k < n; k++)
    if (table[k].source == NM_OPTION_TAO_TYPE && table[k].kind == NM_OPTION_INT) PetscCall(NMOptionsCheckInt(comm, NULL, "polish_", table[k].name));
  for (PetscInt k = 0; k < n; k++) PetscCall(check_nonnegative(comm, &table[k]));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* ---- Options set and never used (docs/options.md, "Unused options") ---- */

/* The restricted Damerau-Levenshtein distance of a and b (a transposition of two
   neighbours counts one): the number of edits that turn one name into the other. */
static size_t option_distance(const char *a, const char *b)
{
  const size_t la = strlen(a), lb = strlen(b);
  size_t      *d, dist;

  if (la > NM_MAX_NAME_LEN || lb > NM_MAX_NAME_LEN) return (size_t)-1;
  d = (size_t *)malloc((la + 1) * (lb + 1) * sizeof(*d));
  if (!d) return (size_t)-1;
#define D(i, j) d[(i) * (lb + 1) + (j)]
  for (size_t i = 0; i <= la; i++) D(i, 0) = i;
  for (size_t j = 0; j <= lb; j++) D(0, j) = j;
  for (size_t i = 1; i <= la; i++)
    for (size_t j = 1; j <= lb; j++) {
      size_t best = D(i - 1, j - 1) + (tolower((unsigned char)a[i - 1]) != tolower((unsigned char)b[j - 1]));
      if (D(i - 1, j) + 1 < best) best = D(i - 1, j) + 1;
      if (D(i, j - 1) + 1 < best) best = D(i, j - 1) + 1;
      if (i > 1 && j > 1 && tolower((unsigned char)a[i - 1]) == tolower((unsigned char)b[j - 2]) && tolower((unsigned char)a[i - 2]) == tolower((unsigned char)b[j - 1]) && D(i - 2, j - 2) + 1 < best) best = D(i - 2, j - 2) + 1;
      D(i, j) = best;
    }
  dist = D(la, lb);
#undef D
  free(d);
  return dist;
}

/* The largest distance at which a known name is suggested for a name of len
   characters (without the dash): one edit for names of up to 3 characters, two up to
   8, three beyond. */
static size_t suggestion_limit(size_t len)
{
  return len <= 3 ? 1 : len <= 8 ? 2 : 3;
}

/* The prefix of the eigen-solver's options (SLEPc's EPS, ST, BV, DS, RG) per command
   (docs/stability.md, "The eigen-solver"). */
static const struct {
  const char *command, *prefix;
} eps_prefixes[] = {
    {"stability", "stability_"}, {"solve", "solve_saddle_"}, {"sweep", "solve_saddle_"}, {"sweep", "threshold_"}, /* -sweep_flat_stability */
    {"threshold", "threshold_"},
};

/* The PETSc objects whose options nemamorph's solvers take (TAO with its KSP and PC,
   SLEPc's EPS with its ST, BV, DS, RG): an option whose name has one of these as a
   component (-tao_*, -polish_tao_*, -stability_eps_*) is PETSc's to use. */
static const char *const petsc_objects[] = {"tao", "ksp", "pc", "mat", "vec", "dm", "da", "snes", "ts", "eps", "st", "bv", "ds", "rg", "fn", "svd", "pep", "nep", "mfn", "lme", "sf", "is"};
/* PETSc's own options without an object (start-up, logging, debugging, finalize). */
static const char *const petsc_globals[] = {"log",     "malloc", "options",  "info",  "help", "h",      "version", "viewer",   "on_error", "mpi",         "memory", "objects",  "citations", "fp_trap", "check",      "petsc",      "no_signal",
                                            "history", "skip",   "debugger", "start", "stop", "saws",   "python",  "nox",      "display",  "draw",        "sleep",  "error",    "device",    "use",     "checkstack", "vecscatter", "matstash",
                                            "blas",    "omp",    "hwloc",    "cuda",  "hip",  "kokkos", "sycl",    "viennacl", "slepc",    "num_threads", "timer",  "trmalloc", "compare",   "v",       "nompi"};

/* Where the object component of name (without the dash) starts, or -1 when it has
   none; its prefix is what comes before. */
static long object_component(const char *name)
{
  for (const char *c = name; *c; c = strchr(c, '_') ? strchr(c, '_') + 1 : c + strlen(c)) {
    for (size_t k = 0; k < sizeof(petsc_objects) / sizeof(petsc_objects[0]); k++) {
      const size_t len = strlen(petsc_objects[k]);
      if (!strncasecmp(c, petsc_objects[k], len) && (c[len] == '_' || c[len] == '\0')) return (long)(c - name);
    }
  }
  return -1;
}

/* Whether an option (without the dash) may belong to PETSc, TAO or SLEPc: then only
   the end of the run can tell whether it was used. */
static int petsc_namespace(const char *name)
{
  if (object_component(name) >= 0) return 1;
  for (size_t k = 0; k < sizeof(petsc_globals) / sizeof(petsc_globals[0]); k++) {
    const size_t len = strlen(petsc_globals[k]);
    if (!strncasecmp(name, petsc_globals[k], len) && (name[len] == '_' || name[len] == '\0')) return 1;
  }
  return 0;
}

/* Whether the option component at `object` is one of the eigen-solver's objects (eps_,
   st_, ...), as its name is written. */
static int is_eigen_object(const char *object)
{
  for (const char *const *obj = NMEigenObjects; *obj; obj++)
    if (!strncmp(object, *obj, strlen(*obj))) return 1;
  return 0;
}

/* For an unused option of the eigen-solver's objects without one of the command's
   prefixes (-eps_type, before the prefix), the name the command reads with its first
   prefix (stability_eps_type) into out; 0 when there is none. */
static int eps_suggestion(const char *command, const char *name, char *out, size_t size)
{
  const long at    = object_component(name);
  int        slepc = 0;

  if (at < 0) return 0;
  for (const char *const *obj = NMEigenObjects; *obj; obj++) slepc |= !strncasecmp(name + at, *obj, strlen(*obj));
  if (!slepc) return 0;
  for (size_t k = 0; k < sizeof(eps_prefixes) / sizeof(eps_prefixes[0]); k++) /* one of the command's prefixes: nothing to suggest */
    if (!strcmp(command, eps_prefixes[k].command) && (size_t)at == strlen(eps_prefixes[k].prefix) && !strncasecmp(name, eps_prefixes[k].prefix, (size_t)at)) return 0;
  for (size_t k = 0; k < sizeof(eps_prefixes) / sizeof(eps_prefixes[0]); k++)
    if (!strcmp(command, eps_prefixes[k].command)) {
      snprintf(out, size, "%s%s", eps_prefixes[k].prefix, name + at);
      return 1;
    }
  return 0;
}

/* The options PETSc and SLEPc read in PetscFinalize/SlepcFinalize, after the report. */
static const char *const finalize_options[] = {"options_left", "options_view",          "log_view",     "log_view_memory", "log_view_gpu_time", "log_all",     "log_summary", "memory_view", "malloc_dump",
                                               "malloc_view",  "malloc_view_threshold", "objects_dump", "citations",       "checkfunctionlist", "mpi_finalize"};

static int read_at_finalize(const char *name)
{
  for (size_t k = 0; k < sizeof(finalize_options) / sizeof(finalize_options[0]); k++)
    if (!strcasecmp(name, finalize_options[k])) return 1;
  return 0;
}

/* The bit of a command in the tables' commands masks, 0 for an unknown command. */
static unsigned command_bit(const char *command)
{
  for (unsigned k = 0; NMOptionCommandNames[k]; k++)
    if (!strcmp(command, NMOptionCommandNames[k])) return 1u << k;
  return 0;
}

/* The entry of the tables (the scene's, then the others) called -name, NULL when none. */
static PetscErrorCode table_entry(const char *name, const NMOptionInfo **entry)
{
  PetscFunctionBeginUser;
  for (PetscInt k = 0;; k++) {
    PetscCall(option_at(k, entry));
    if (!*entry || !strcasecmp((*entry)->name + 1, name)) break;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* A list of option names (without the dash), the candidates of a suggestion. */
typedef struct {
  char **names;
  size_t n, cap;
} NMNameList;

static void name_list_add(NMNameList *list, const char *name, size_t len)
{
  for (size_t k = 0; k < list->n; k++)
    if (strlen(list->names[k]) == len && !strncmp(list->names[k], name, len)) return;
  if (list->n == list->cap) {
    size_t cap   = list->cap ? 2 * list->cap : 64;
    char **names = (char **)realloc(list->names, cap * sizeof(*names));
    if (!names) return;
    list->names = names;
    list->cap   = cap;
  }
  list->names[list->n] = strndup(name, len);
  if (list->names[list->n]) list->n++;
}

static void name_list_free(NMNameList *list)
{
  for (size_t k = 0; k < list->n; k++) free(list->names[k]);
  free(list->names);
  list->names = NULL;
  list->n = list->cap = 0;
}

/* nemamorph's options of one command (the scene's and the table's) into list. */
static PetscErrorCode add_command_options(unsigned bit, NMNameList *list)
{
  const NMOptionInfo *info;

  PetscFunctionBeginUser;
  for (PetscInt k = 0;; k++) {
    PetscCall(option_at(k, &info));
    if (!info) break;
    if (info->commands & bit) name_list_add(list, info->name + 1, strlen(info->name + 1));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The closest name of list to name, NULL when none is within suggestion_limit(). */
static const char *closest_name(const NMNameList *list, const char *name)
{
  const char *best  = NULL;
  size_t      bestd = suggestion_limit(strlen(name)) + 1;

  for (size_t k = 0; k < list->n; k++) {
    const size_t d = option_distance(name, list->names[k]);
    if (d < bestd && strcasecmp(name, list->names[k])) {
      bestd = d;
      best  = list->names[k];
    }
  }
  return best;
}

/* The help text of PETSc's objects, captured instead of printed (harvest_petsc_names):
   the name of every line that starts (after blanks) with -name. */
static NMNameList *capture_list;

/* Every line of text that starts (after blanks) with -name: name into capture_list. */
static void parse_help_text(const char *text)
{
  static const char name_chars[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_";

  for (const char *c = text; c && *c;) {
    const char *start = c + strspn(c, " \t");
    if (start[0] == '-' && start[1] && start[1] != '_' && strchr(name_chars, start[1]) && capture_list) name_list_add(capture_list, start + 1, strspn(start + 1, name_chars));
    c = strchr(start, '\n');
    if (c) c++;
  }
}

static PetscErrorCode capture_help(MPI_Comm comm, const char format[], ...)
{
  char    text[2048];
  va_list ap;

  (void)comm;
  va_start(ap, format);
  vsnprintf(text, sizeof(text), format, ap);
  va_end(ap);
  parse_help_text(text);
  return PETSC_SUCCESS;
}

/* The prefix that the objects of the harvest put before the user's: PETSc lists an
   object's options once per prefix and title in a run, and those of the run's own
   objects count as listed; with it the harvest's objects read no option the user set. */
#define NM_HARVEST_PREFIX "nm_harvest_"

/* The value of an option (with its dash) as the run saw it: from the unused ones (names,
   values), else from the database (used already, so reading it changes nothing). */
static PetscErrorCode option_value(const char *option, PetscInt n, char **names, char **values, char *out, size_t size, PetscBool *set)
{
  PetscBool used;

  PetscFunctionBeginUser;
  *set   = PETSC_FALSE;
  out[0] = '\0';
  for (PetscInt k = 0; k < n; k++)
    if (!strcasecmp(names[k], option + 1)) {
      if (values[k]) PetscCall(PetscStrncpy(out, values[k], size));
      *set = (PetscBool)(values[k] && values[k][0]);
      PetscFunctionReturn(PETSC_SUCCESS);
    }
  PetscCall(PetscOptionsUsed(NULL, option + 1, &used)); /* the name without its dash */
  if (used) PetscCall(PetscOptionsGetString(NULL, NULL, option, out, size, set));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* One PETSc object of the kind of the component at name + at, of the type the run
   gave it, with NM_HARVEST_PREFIX and the prefix before the component, set from the
   options (with -help on it lists the options it reads). */
static PetscErrorCode list_object_options(const char *name, long at, PetscInt n, char **names, char **values)
{
  char        prefix[NM_MAX_NAME_LEN + 1], mine[NM_MAX_NAME_LEN + 32], option[NM_MAX_NAME_LEN + 32], type[256];
  const char *object = name + at;
  PetscBool   set;

  PetscFunctionBeginUser;
  snprintf(prefix, sizeof(prefix), "%.*s", (int)at, name);
  snprintf(mine, sizeof(mine), "%s%s", NM_HARVEST_PREFIX, prefix);
  if (!strncmp(object, "tao_", 4) || !strcmp(object, "tao")) {
    Tao tao;
    snprintf(option, sizeof(option), "-%stao_type", prefix);
    PetscCall(option_value(option, n, names, values, type, sizeof(type), &set));
    PetscCall(TaoCreate(PETSC_COMM_SELF, &tao));
    PetscCall(TaoSetOptionsPrefix(tao, mine));
    /* else the types of nemamorph's two roles: blmvm, and bnls for the polish (src/solve/tao_setup.c) */
    PetscCall(TaoSetType(tao, set ? type : strstr(prefix, "polish") ? TAOBNLS : TAOBLMVM));
    PetscCall(TaoSetFromOptions(tao));
    PetscCall(TaoDestroy(&tao));
  } else if (!strncmp(object, "ksp_", 4) || !strncmp(object, "pc_", 3)) {
    KSP ksp;
    PC  pc;
    PetscCall(KSPCreate(PETSC_COMM_SELF, &ksp));
    PetscCall(KSPSetOptionsPrefix(ksp, mine));
    snprintf(option, sizeof(option), "-%sksp_type", prefix);
    PetscCall(option_value(option, n, names, values, type, sizeof(type), &set));
    if (set) PetscCall(KSPSetType(ksp, type));
    snprintf(option, sizeof(option), "-%spc_type", prefix);
    PetscCall(option_value(option, n, names, values, type, sizeof(type), &set));
    PetscCall(KSPGetPC(ksp, &pc));
    if (set) PetscCall(PCSetType(pc, type));
    PetscCall(KSPSetFromOptions(ksp));
    PetscCall(KSPDestroy(&ksp));
  } else if (is_eigen_object(object)) {
    EPS eps;
    snprintf(option, sizeof(option), "-%seps_type", prefix);
    PetscCall(option_value(option, n, names, values, type, sizeof(type), &set));
    PetscCall(EPSCreate(PETSC_COMM_SELF, &eps));
    PetscCall(EPSSetOptionsPrefix(eps, mine));
    if (set) PetscCall(EPSSetType(eps, type));
    PetscCall(EPSSetFromOptions(eps));
    PetscCall(EPSDestroy(&eps));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The names PETSc's objects read for the unused names that belong to one (their
   component and prefix), as -help lists them, into list: PetscHelpPrintf and stdout
   (where PETSc prints the lists of types) captured, NM_HARVEST_PREFIX taken off. The
   options the user set stay unused for PETSc's -options_left. A failure here only
   leaves a suggestion out. Not collective (rank 0). */
static PetscErrorCode harvest_petsc_names(PetscInt n, char **names, char **values, NMNameList *list)
{
  PetscErrorCode (*print)(MPI_Comm, const char[], ...) = PetscHelpPrintf;
  NMNameList raw                                       = {NULL, 0, 0};
  FILE      *out                                       = tmpfile();
  int        saved;

  PetscFunctionBeginUser;
  if (!out) PetscFunctionReturn(PETSC_SUCCESS);
  fflush(stdout);
  saved = dup(STDOUT_FILENO);
  if (saved < 0 || dup2(fileno(out), STDOUT_FILENO) < 0) {
    if (saved >= 0) close(saved);
    fclose(out);
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  PetscCall(PetscOptionsSetValue(NULL, "-help", NULL));
  PetscHelpPrintf = capture_help;
  capture_list    = &raw;
  PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
  for (PetscInt k = 0; k < n; k++) {
    const long at = object_component(names[k]);
    if (at >= 0) {
      PetscErrorCode code = list_object_options(names[k], at, n, names, values);
      (void)code;
    }
  }
  PetscCall(PetscPopErrorHandler());
  PetscHelpPrintf = print;
  PetscCall(PetscOptionsClearValue(NULL, "-help"));
  fflush(stdout);
  dup2(saved, STDOUT_FILENO);
  close(saved);
  rewind(out);
  {
    char   *line = NULL;
    size_t  cap  = 0;
    ssize_t len;
    while ((len = getline(&line, &cap, out)) > 0) parse_help_text(line);
    free(line);
  }
  fclose(out);
  capture_list = NULL;
  for (size_t k = 0; k < raw.n; k++)
    if (!strncmp(raw.names[k], NM_HARVEST_PREFIX, sizeof(NM_HARVEST_PREFIX) - 1)) name_list_add(list, raw.names[k] + sizeof(NM_HARVEST_PREFIX) - 1, strlen(raw.names[k] + sizeof(NM_HARVEST_PREFIX) - 1));
  name_list_free(&raw);
  /* set again (unused) what those objects read all the same */
  for (PetscInt k = 0; k < n; k++) {
    char      option[NM_MAX_NAME_LEN + 2];
    PetscBool used;
    PetscCall(PetscOptionsUsed(NULL, names[k], &used)); /* the name as the database holds it, without the dash */
    if (!used) continue;
    snprintf(option, sizeof(option), "-%s", names[k]);
    PetscCall(PetscOptionsClearValue(NULL, option));
    PetscCall(PetscOptionsSetValue(NULL, option, values[k]));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The names reported before the command ran (not again at the end). */
static NMNameList reported_before;

/* A printable list of the names of list ("-a, -b"), cut to size. */
static void join_names(const NMNameList *list, char *out, size_t size)
{
  out[0] = '\0';
  for (size_t k = 0; k < list->n; k++) {
    size_t used = strlen(out);
    snprintf(out + used, size - used, "%s-%s", k ? ", " : "", list->names[k]);
  }
}

/* The commands whose tables list an option (a mask), as "sweep" or "solve, stability". */
static void command_list(unsigned mask, char *out, size_t size)
{
  out[0] = '\0';
  for (unsigned k = 0; NMOptionCommandNames[k]; k++)
    if (mask & (1u << k)) {
      size_t used = strlen(out);
      snprintf(out + used, size - used, "%s%s", used ? ", " : "", NMOptionCommandNames[k]);
    }
}

/* The lines of the options known unused before the command ran, printed with the
   others at its end (a run that fails prints its one error line only). */
static NMNameList lines_before;

/*
  NMCheckUnusedOptionsBefore - before the command reads anything: every option given
  that nemamorph's tables hold but not for this command, and every name that is no
  option of the tables, not PETSc's (no object component such as tao_ or eps_, no
  PETSc global), and within a few edits of one of the command's options, will not be
  used. Each gets its line (with the closest option of the command), printed by
  NMCheckUnusedOptionsAfter at the end of a run that succeeds; with -strict (for the
  commands that have it) they are an error now, before any work, in one line. Collective.

  Input:
+ comm    - the command's communicator
- command - the command's name

  Output:
. strict - whether -strict was given (for a command that takes it)
*/
PetscErrorCode NMCheckUnusedOptionsBefore(MPI_Comm comm, const char *command, PetscBool *strict)
{
  const unsigned      bit = command_bit(command);
  const NMOptionInfo *strict_entry;
  NMNameList          mine = {NULL, 0, 0};
  PetscInt            n;
  char              **names, **values, brief[1024] = "";

  PetscFunctionBeginUser;
  *strict = PETSC_FALSE;
  if (!bit) PetscFunctionReturn(PETSC_SUCCESS); /* an unknown command: its own error follows */
  PetscCall(add_command_options(bit, &mine));
  PetscCall(PetscOptionsLeftGet(NULL, &n, &names, &values));
  for (PetscInt k = 0; k < n; k++) {
    const NMOptionInfo *entry;
    const char         *near;
    char                line[1024], what[512];
    size_t              used = strlen(brief);
    PetscCall(table_entry(names[k], &entry));
    if (entry && (entry->commands & bit)) continue;
    near = closest_name(&mine, names[k]);
    if (entry) {
      char others[128];
      command_list(entry->commands, others, sizeof(others));
      snprintf(what, sizeof(what), "-%s is not an option of nemamorph %s (it is one of %s)", names[k], command, others);
    } else if (!petsc_namespace(names[k]) && near) {
      snprintf(what, sizeof(what), "-%s is not an option of nemamorph %s", names[k], command);
    } else continue;
    snprintf(line, sizeof(line), "nemamorph: warning: option %s: not used%s%s%s\n", what, near ? "; did you mean -" : "", near ? near : "", near ? "?" : "");
    name_list_add(&lines_before, line, strlen(line));
    name_list_add(&reported_before, names[k], strlen(names[k]));
    snprintf(brief + used, sizeof(brief) - used, "%s%s%s%s%s", used ? "; " : "", what, near ? " (did you mean -" : "", near ? near : "", near ? "?)" : "");
  }
  PetscCall(PetscOptionsLeftRestore(NULL, &n, &names, &values));
  name_list_free(&mine);
  PetscCall(table_entry("strict", &strict_entry));
  if (strict_entry && (strict_entry->commands & bit)) PetscCall(PetscOptionsGetBool(NULL, NULL, "-strict", strict, NULL));
  PetscCheck(!*strict || !reported_before.n, comm, PETSC_ERR_USER_INPUT, "Option -strict: %s; nothing was run", brief);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMCheckUnusedOptionsAfter - after the command: the lines of the options known unused
  before it ran, then every option given and used on no rank (PetscOptionsLeftGet),
  other than those PETSc reads when it finalizes and those known before, one line on
  stderr each with the closest name nemamorph or PETSc's
  objects would have read ("did you mean -k1?"). With strict, an error. stdout is left
  alone (a JSON summary stays valid) and PETSc's -options_left still lists them.
  Collective.

  Input:
+ comm    - the command's communicator
. command - the command's name
- strict  - whether an unused option is an error
*/
PetscErrorCode NMCheckUnusedOptionsAfter(MPI_Comm comm, const char *command, PetscBool strict)
{
  PetscMPIInt rank;
  PetscInt    n, m = 0;
  char      **names, **values, *buffer = NULL;
  int         size   = 0;
  NMNameList  unused = {NULL, 0, 0};

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  for (size_t k = 0; k < lines_before.n; k++) PetscCall(PetscFPrintf(comm, PETSC_STDERR, "%s", lines_before.names[k]));
  name_list_free(&lines_before);
  /* rank 0's unused names, "\0"-separated, to every rank */
  PetscCall(PetscOptionsLeftGet(NULL, &n, &names, &values));
  if (!rank) {
    for (PetscInt k = 0; k < n; k++) size += (int)strlen(names[k]) + 1;
  }
  PetscCallMPI(MPI_Bcast(&size, 1, MPI_INT, 0, comm));
  PetscCall(PetscMalloc1(size + 1, &buffer));
  if (!rank) {
    char *c = buffer;
    for (PetscInt k = 0; k < n; k++) {
      strcpy(c, names[k]);
      c += strlen(names[k]) + 1;
    }
  }
  PetscCallMPI(MPI_Bcast(buffer, size, MPI_CHAR, 0, comm));
  PetscCall(PetscOptionsLeftRestore(NULL, &n, &names, &values));
  for (char *c = buffer; c < buffer + size; c += strlen(c) + 1) m++;
  {
    int  *flags;
    char *c = buffer;
    PetscCall(PetscMalloc1(m + 1, &flags));
    for (PetscInt k = 0; k < m; k++, c += strlen(c) + 1) {
      PetscBool used;
      PetscCall(PetscOptionsUsed(NULL, c, &used)); /* the name as the database holds it, without the dash */
      flags[k] = used ? 1 : 0;
    }
    PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, flags, (PetscMPIInt)m, MPI_INT, MPI_MAX, comm));
    c = buffer;
    for (PetscInt k = 0; k < m; k++, c += strlen(c) + 1) {
      int before = 0;
      for (size_t j = 0; j < reported_before.n; j++) before |= !strcmp(reported_before.names[j], c);
      if (flags[k] || before || read_at_finalize(c)) continue;
      name_list_add(&unused, c, strlen(c));
    }
    PetscCall(PetscFree(flags));
  }
  PetscCall(PetscFree(buffer));
  if (unused.n && !rank) {
    NMNameList known = {NULL, 0, 0};
    char     **vals;
    PetscCall(add_command_options(command_bit(command), &known));
    /* their values (PetscOptionsGetString would mark them used) */
    PetscCall(PetscOptionsLeftGet(NULL, &n, &names, &values));
    PetscCall(PetscMalloc1(unused.n, &vals));
    for (size_t k = 0; k < unused.n; k++) {
      vals[k] = NULL;
      for (PetscInt j = 0; j < n; j++)
        if (!strcmp(names[j], unused.names[k]) && values[j]) vals[k] = strdup(values[j]);
    }
    PetscCall(PetscOptionsLeftRestore(NULL, &n, &names, &values));
    PetscCall(harvest_petsc_names((PetscInt)unused.n, unused.names, vals, &known));
    for (size_t k = 0; k < unused.n; k++) {
      const char *near  = closest_name(&known, unused.names[k]);
      int         exact = 0;
      char        prefixed[NM_MAX_NAME_LEN + 32];
      for (size_t j = 0; j < known.n; j++) exact |= !strcasecmp(known.names[j], unused.names[k]);
      if (eps_suggestion(command, unused.names[k], prefixed, sizeof(prefixed))) {
        near  = prefixed;
        exact = 0;
      }
      if (exact) PetscCall(PetscFPrintf(PETSC_COMM_SELF, PETSC_STDERR, "nemamorph: warning: option -%s was set but never used (nemamorph %s does not read it here)\n", unused.names[k], command));
      else PetscCall(PetscFPrintf(PETSC_COMM_SELF, PETSC_STDERR, "nemamorph: warning: option -%s was set but never used%s%s%s\n", unused.names[k], near ? "; did you mean -" : "", near ? near : "", near ? "?" : ""));
      free(vals[k]);
    }
    PetscCall(PetscFree(vals));
    name_list_free(&known);
  }
  if (strict && unused.n) {
    char list[512];
    join_names(&unused, list, sizeof(list));
    name_list_free(&unused);
    SETERRQ(comm, PETSC_ERR_USER_INPUT, "Option -strict: %s set but never used (see above)", list);
  }
  name_list_free(&unused);
  PetscFunctionReturn(PETSC_SUCCESS);
}

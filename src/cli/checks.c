/* Checks of the raw command line and options files (before PetscInitialize reads
   them) and of option values PETSc would accept silently (docs/robustness.md). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

#include "commands.h"
#include "nemamorph/private/paramsimpl.h"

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

/*
  NMCheckOptionValues - after PetscInitialize, from the tables of options
  (nemamorph/private/optionstable.h): every option that takes a value and is given has
  one, the numbers of nemamorph and of TAO parse (a message naming the option), and
  TAO's tolerances and limits are finite and >= 0. Collective.
*/
PetscErrorCode NMCheckOptionValues(MPI_Comm comm)
{
  const NMOptionInfo *table, *scene;
  PetscInt            n;

  PetscFunctionBeginUser;
  for (PetscInt k = 0;; k++) {
    PetscCall(NMParamsOptionGet(k, &scene));
    if (!scene) break;
    PetscCall(check_values_given(comm, scene));
  }
  PetscCall(NMOptionsTableGet(&n, &table));
  for (PetscInt k = 0; k < n; k++) PetscCall(check_values_given(comm, &table[k]));
  /* PETSc's message for "-stability_nev abc" does not name the option */
  PetscCall(NMOptionsTableCheckNumbers(comm, "-", PETSC_FALSE));
  PetscCall(NMOptionsTableCheckNumbers(comm, "-", PETSC_TRUE));
  /* the TAO type's integers also with the Newton polish's prefix */
  for (PetscInt k = 0; k < n; k++)
    if (table[k].source == NM_OPTION_TAO_TYPE && table[k].kind == NM_OPTION_INT) PetscCall(NMOptionsCheckInt(comm, NULL, "polish_", table[k].name));
  for (PetscInt k = 0; k < n; k++) PetscCall(check_nonnegative(comm, &table[k]));
  PetscFunctionReturn(PETSC_SUCCESS);
}

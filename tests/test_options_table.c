/* Prints the tables of options (nemamorph/private/optionstable.h), one option a line:
   "name kind source command,command,...", then for each of those commands (none for
   PETSc's options) a line "<tab>help command text" with its help as that command's
   -help shows it, for tests/cli/options_doc.py; fails when the
   scene-parameter table and NMParamNames disagree (every parameter exactly once, its
   option named -<its name>). */
#include <stdio.h>
#include <string.h>

#include "nemamorph/private/paramsimpl.h"

static PetscErrorCode print_option(const NMOptionInfo *o)
{
  int first = 1;

  PetscFunctionBeginUser;
  printf("%s %s %s ", o->name, NMOptionKinds[o->kind], NMOptionSources[o->source]);
  for (int c = 0; NMOptionCommandNames[c]; c++)
    if (o->commands & (1u << c)) printf("%s%s", first ? "" : ",", NMOptionCommandNames[c]), first = 0;
  printf("\n");
  if (o->source == NM_OPTION_PETSC) PetscFunctionReturn(PETSC_SUCCESS);
  for (int c = 0; NMOptionCommandNames[c]; c++) {
    const char *help = o->help; /* the scene's; the other table's may differ per command */

    if (!(o->commands & (1u << c))) continue;
    if (o->source != NM_OPTION_SCENE) PetscCall(NMOptionCommandHelp(o->name, 1u << c, &help));
    printf("\thelp %s %s\n", NMOptionCommandNames[c], help ? help : "");
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

int main(int argc, char **argv)
{
  const NMOptionInfo *table, *o;
  PetscInt            n, param, seen[NM_PARAM_K + 1] = {0};
  int                 bad = 0;

  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  for (PetscInt k = 0;; k++) {
    PetscCall(NMParamsOptionGet(k, &o));
    if (!o) break;
    PetscCall(print_option(o));
    PetscCall(NMParamsOptionParam(k, &param));
    if (param < 0) continue;
    seen[param]++;
    if (o->name[0] != '-' || strcmp(o->name + 1, NMParamNames[param])) {
      fprintf(stderr, "FAIL: scene option %s is parameter %s\n", o->name, NMParamNames[param]);
      bad = 1;
    }
  }
  for (int q = 0; q <= NM_PARAM_K; q++)
    if (seen[q] != 1) {
      fprintf(stderr, "FAIL: parameter %s has %d entries in the scene table\n", NMParamNames[q], (int)seen[q]);
      bad = 1;
    }
  PetscCall(NMOptionsTableGet(&n, &table));
  for (PetscInt k = 0; k < n; k++) PetscCall(print_option(&table[k]));
  PetscCall(PetscFinalize());
  return bad;
}

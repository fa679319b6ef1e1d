/* State labels in the paper's vocabulary, from documented rules (docs/model.md,
   "State labels"): a shape word from the tangent-angle profile and a director word
   from the phase at the edge and at the centre. */
#include "nemamorph.h"

/* Thresholds of the rules; radians for angles. */
#define NM_LABEL_FLAT_PHI     1e-3 /* max |phi| below this: flat */
#define NM_LABEL_SIGN_FRAC    0.05 /* both signs beyond this fraction of max |phi|: inverted */
#define NM_LABEL_CONE_RATIO   (2.0 / 3.0) /* min |phi| / max |phi| above this: conical */
#define NM_LABEL_PHASE_TOL    0.05 /* psi within this of 0 (pi/2): aster (vortex) */

static const char *shape_word(const NMProfile *prof)
{
  const PetscInt n     = prof->n;
  const PetscReal amax = prof->max_abs_phi;
  PetscReal       amin = PETSC_MAX_REAL, most_pos = 0.0, most_neg = 0.0, r_at_max = 0.0;

  if (amax < NM_LABEL_FLAT_PHI) return "flat";
  for (PetscInt i = 0; i <= n; i++) {
    const PetscReal a = PetscAbsReal(prof->phi[i]);
    amin              = PetscMin(amin, a);
    most_pos          = PetscMax(most_pos, prof->phi[i]);
    most_neg          = PetscMin(most_neg, prof->phi[i]);
    if (a == amax) r_at_max = prof->r[i];
  }
  if (most_pos > NM_LABEL_SIGN_FRAC * amax && -most_neg > NM_LABEL_SIGN_FRAC * amax) return "inverted";
  if (amin >= NM_LABEL_CONE_RATIO * amax) return "conical";
  if (r_at_max > 0.5 && PetscAbsReal(prof->phi[0]) < 0.5 * amax) return "domed";
  if (PetscAbsReal(prof->phi[n]) < 0.2 * amax) return "pointy";
  if (PetscAbsReal(prof->phi[0]) > PetscAbsReal(prof->phi[n])) return "concave";
  return "deformed";
}

static const char *phase_word(PetscReal psi)
{
  if (psi <= NM_LABEL_PHASE_TOL) return "aster";
  if (psi >= PETSC_PI / 2 - NM_LABEL_PHASE_TOL) return "vortex";
  return "spiral";
}

/*
  NMLabelState - label a state, e.g. "conical aster", "flat vortex", "domed
  aster-to-vortex" (edge phase first, centre phase second, as in the paper's Fig. 3).
*/
PetscErrorCode NMLabelState(const NMProfile *prof, char *label, size_t len)
{
  const char *edge = phase_word(prof->psi_edge), *center = phase_word(prof->psi_center);
  PetscBool   same;

  PetscFunctionBeginUser;
  PetscCall(PetscStrcmp(edge, center, &same));
  if (same) PetscCall(PetscSNPrintf(label, len, "%s %s", shape_word(prof), center));
  else PetscCall(PetscSNPrintf(label, len, "%s %s-to-%s", shape_word(prof), edge, center));
  PetscFunctionReturn(PETSC_SUCCESS);
}

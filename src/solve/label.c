/* State labels in the paper's vocabulary, from documented rules (docs/model.md,
   "State labels"): a shape word from the tangent-angle profile and a director word
   from the phase at the edge and at the centre. */
#include "nemamorph/solve.h"

/* Thresholds of the rules; radians for angles. */
#define NM_LABEL_FLAT_PHI 1e-3          /* max |phi| below this: flat */
#define NM_LABEL_SIGN_FRAC 0.05         /* both signs beyond this fraction of max |phi|: inverted */
#define NM_LABEL_CONE_RATIO (2.0 / 3.0) /* min |phi| / max |phi| above this: conical */
#define NM_LABEL_PHASE_TOL 0.05         /* psi within this of 0 (pi/2): aster (vortex) */

static const char *shape_word(const NMProfile *prof)
{
  const PetscInt  n    = prof->n;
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

/* With the same word at the edge and the centre: the word of the node whose phase is
   farthest from the edge's, when at least NM_LABEL_INTERIOR_FRAC of the nodes carry a
   different word (a flat vortex whose phase dips to a spiral in between is not a
   "flat vortex"); NULL otherwise. */
#define NM_LABEL_INTERIOR_FRAC 0.05

static const char *interior_word(const NMProfile *prof, const char *end_word)
{
  PetscInt  differ = 0, far = 0;
  PetscReal farthest = -1.0;

  for (PetscInt i = 1; i < prof->n; i++) {
    PetscBool same;
    PetscStrcmp(phase_word(prof->psi[i]), end_word, &same);
    if (!same) differ++;
    if (PetscAbsReal(prof->psi[i] - prof->psi_edge) > farthest) farthest = PetscAbsReal(prof->psi[i] - prof->psi_edge), far = i;
  }
  if (differ < NM_LABEL_INTERIOR_FRAC * (prof->n + 1)) return NULL;
  return phase_word(prof->psi[far]);
}

/*
  NMLabelState - label a state, e.g. "conical aster", "flat vortex", "domed
  aster-to-vortex" (edge phase first, centre phase second, as in the paper's Fig. 3),
  "flat vortex-spiral-vortex" (same at both ends, another phase in between).
*/
PetscErrorCode NMLabelState(const NMProfile *prof, char *label, size_t len)
{
  const char *edge = phase_word(prof->psi_edge), *center = phase_word(prof->psi_center), *inner;
  PetscBool   same;

  PetscFunctionBeginUser;
  PetscCall(PetscStrcmp(edge, center, &same));
  if (!same) PetscCall(PetscSNPrintf(label, len, "%s %s-to-%s", shape_word(prof), edge, center));
  else if ((inner = interior_word(prof, edge))) PetscCall(PetscSNPrintf(label, len, "%s %s-%s-%s", shape_word(prof), edge, inner, center));
  else PetscCall(PetscSNPrintf(label, len, "%s %s", shape_word(prof), center));
  PetscFunctionReturn(PETSC_SUCCESS);
}

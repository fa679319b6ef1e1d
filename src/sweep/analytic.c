/* The paper's closed forms at a sweep's point (docs/sweep.md, "Closed forms per
   point"): every value comes from src/analytic (include/nemamorph/analytic.h), none
   is computed here. They are recorded in every sweep file, and they are the whole
   answer of `-sweep_solve analytic` (Fig. S1-S3) and `analytic_delta0` (Fig. S2). */
#include <math.h>

#include "nemamorph/analytic.h"
#include "nemamorph/sweep.h"

const char *const NMSweepSolveModes[]    = {"numeric", "analytic", "analytic_delta0", "NMSweepSolve", "NM_SWEEP_SOLVE_", NULL};
const char *const NMSweepAnalyticNames[] = {"analytic_phase", "cone_slope2", "cone_height", "eq5_margin", "eq6_margin", "stability_margin", NULL};

/*
  NMSweepAnalyticValues - the closed forms at the scene p, at its uniform phase psi
  (NMSweepFlatPhase: the prescribed phase, else the fixed edge phase, else the aster).

  Input: p - the point's scene; delta0 - PETSC_TRUE for the limit Delta -> 0.
  Output: values[NM_SWEEP_NANALYTIC], in the order of NMSweepAnalyticNames:
    analytic_phase    psi;
    cone_slope2       m^2 of the eq:FSI-minimizing cone, SI eq:m2SI (negative: no cone);
    cone_height       m = sqrt(max(m^2, 0)), the SI's plotted height ("if m^2 < 0 we
                      set m = 0", SI Section 2.3), the exact cone's height at R = 1;
    eq5_margin        k1 - the Eq. 5 k1 (SI-consistent): > 0 past the flat/cone aster threshold;
    eq6_margin        k1 - the Eq. 6 k1 (SI B) at the point's k3: < 0 where the aster
                      cone is below the flat vortex (together with eq5_margin > 0: the
                      buckled aster region of Fig. 2a, SI Fig. S1c);
    stability_margin  LHS - RHS of SI eq:43 at psi (> 0: the flat disc is linearly
                      unstable as Delta -> 0).
  In the limit Delta -> 0 the tension enters every one of these forms only through
  M sigma / L, which vanishes (SI Section 2.4), so they are evaluated with sigma = 0:
  eq:m2SI is then SI eq:32, Eq. 5 is kB/2 (SI eq:39), Eq. 6 takes B = 0 (SI eq:310).
*/
PetscErrorCode NMSweepAnalyticValues(const NMParams *p, PetscBool delta0, PetscReal values[])
{
  NMAnModuli   m = p->moduli;
  const double D = p->core_radius;
  PetscReal    psi;

  PetscFunctionBeginUser;
  if (delta0) m.sigma = 0.0;
  PetscCall(NMSweepFlatPhase(p, &psi));
  const double m2                     = nm_an_cone_slope2(&m, D, psi);
  values[NM_SWEEP_A_PHASE]            = psi;
  values[NM_SWEEP_A_CONE_SLOPE2]      = m2;
  values[NM_SWEEP_A_CONE_HEIGHT]      = m2 > 0 ? sqrt(m2) : 0.0;
  values[NM_SWEEP_A_EQ5_MARGIN]       = m.k1 - nm_an_eq5_k1(m.kB, m.sigma, D);
  values[NM_SWEEP_A_EQ6_MARGIN]       = m.k1 - nm_an_eq6_k1(m.kB, m.k3, nm_an_B(m.sigma, m.kB, D));
  values[NM_SWEEP_A_STABILITY_MARGIN] = nm_an_stability_margin(&m, psi);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* nemamorph analytic: the paper's closed forms for the given parameters (SI-consistent
   B, docs/analytic.md), Table S1, and the biological estimate of SI Section 6. */
#include "nemamorph/analytic.h"
#include "commands.h"
#include "nemamorph/private/optionstable.h"

/* One named closed-form value with the equation it comes from. */
typedef struct {
  const char *key, *equation;
  double      value;
} NMAnValue;

static int analytic_values(const NMParams *p, NMAnValue *v)
{
  const NMAnModuli m = p->moduli;
  const double     D = p->core_radius, psi = p->phase;
  const double     k = m.k1 + m.k2 + m.k3;
  const double     A = nm_an_A(k, m.kB), B = nm_an_B(m.sigma, m.kB, D);
  const double     m2 = nm_an_cone_slope2(&m, D, psi);
  const double     s0 = nm_an_cone_slope2_sigma0(&m, psi);
  int              n  = 0;

  v[n++] = (NMAnValue){"L", "2 pi ln(1/Delta)", nm_an_L(D)};
  v[n++] = (NMAnValue){"M", "pi (1 - Delta^2)", nm_an_M(D)};
  v[n++] = (NMAnValue){"flat_energy", "L (k1 cos^2 + k3 sin^2) + pi sigma (flat disc with the cap)", nm_an_flat_energy(m.k1, m.k3, m.sigma, D, psi)};
  v[n++] = (NMAnValue){"cone_slope2", "SI eq:m2SI (negative: no cone)", m2};
  v[n++] = (NMAnValue){"cone_energy", "SI eq:FSI at the eq:m2SI slope (annulus)", m2 >= 0 ? nm_an_cone_energy(&m, D, psi, sqrt(m2)) : NAN};
  v[n++] = (NMAnValue){"cone_total_energy", "SI eq:FSI + F_core at the eq:m2SI slope", m2 >= 0 ? nm_an_cone_total_energy(&m, D, psi, sqrt(m2)) : NAN};
  v[n++] = (NMAnValue){"cone_slope2_sigma0", "SI eq:32 (sigma = 0)", s0};
  v[n++] = (NMAnValue){"phase_stationary_slope2", "SI eq:34", nm_an_cone_slope2_k1k3(&m, psi)};
  v[n++] = (NMAnValue){"aster_cone_slope2_sigma0", "SI eq:36", nm_an_aster_cone_slope2_sigma0(m.k1, m.kB)};
  v[n++] = (NMAnValue){"aster_cone_energy_sigma0", "SI eq:37", nm_an_aster_cone_energy_sigma0(m.k1, m.kB, D)};
  v[n++] = (NMAnValue){"vortex_flat_energy_sigma0", "SI eq:38", nm_an_vortex_flat_energy_sigma0(m.k3, D)};
  v[n++] = (NMAnValue){"stability_margin", "SI eq:43, LHS - RHS (> 0: flat disc unstable as Delta -> 0)", nm_an_stability_margin(&m, psi)};
  v[n++] = (NMAnValue){"stability_threshold_k1", "SI eq:43 solved for k1", nm_an_stability_threshold_k1(&m, psi)};
  v[n++] = (NMAnValue){"A", "4 k / (3 kB), k = k1 + k2 + k3", A};
  v[n++] = (NMAnValue){"B", "4 M sigma / (L kB), SI-consistent (half the printed Eq. 3 value)", B};
  v[n++] = (NMAnValue){"eq3_slope2", "Eq. 3 with the SI B", nm_an_eq3_slope2(A, B, psi)};
  v[n++] = (NMAnValue){"eq4_energy", "Eq. 4 with the SI B", nm_an_eq4_energy(m.kB, A, B, psi, D)};
  v[n++] = (NMAnValue){"eq5_k1", "Eq. 5, SI-consistent: kB/2 + sigma (1 - Delta^2)/(2 ln(1/Delta))", nm_an_eq5_k1(m.kB, m.sigma, D)};
  v[n++] = (NMAnValue){"eq6_k1", "Eq. 6 with the SI B", nm_an_eq6_k1(m.kB, m.k3, B)};
  return n;
}

static PetscErrorCode bio_estimate(MPI_Comm comm, NMAnBioSystem *s, PetscBool *given)
{
  const char *text;
  PetscBool   set[5];

  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, NULL, "nemamorph analytic: SI Section 6 estimate (units of Table S1)", "");
  PetscCall(NMOptionHelp("-bio_kB", &text));
  PetscCall(PetscOptionsReal("-bio_kB", text, "", s->kB, &s->kB, &set[0]));
  PetscCall(NMOptionHelp("-bio_sigma", &text));
  PetscCall(PetscOptionsReal("-bio_sigma", text, "", s->sigma, &s->sigma, &set[1]));
  PetscCall(NMOptionHelp("-bio_k", &text));
  PetscCall(PetscOptionsReal("-bio_k", text, "", s->k, &s->k, &set[2]));
  PetscCall(NMOptionHelp("-bio_h", &text));
  PetscCall(PetscOptionsReal("-bio_h", text, "", s->h, &s->h, &set[3]));
  PetscCall(NMOptionHelp("-bio_R", &text));
  PetscCall(PetscOptionsReal("-bio_R", text, "", s->R, &s->R, &set[4]));
  PetscOptionsEnd();
  *given = (PetscBool)(set[0] || set[1] || set[2] || set[3] || set[4]);
  if (!*given) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCheck(set[0] && set[1] && set[2] && set[3] && set[4], comm, PETSC_ERR_USER_INPUT, "Options -bio_kB -bio_sigma -bio_k -bio_h -bio_R go together: give all five");
  PetscCheck(s->kB > 0 && s->sigma > 0 && s->k > 0 && s->h > 0 && s->R > s->h && isfinite(s->kB + s->sigma + s->k + s->h + s->R), comm, PETSC_ERR_USER_INPUT, "Options -bio_*: need finite kB, sigma, k, h > 0 and R > h");
  PetscFunctionReturn(PETSC_SUCCESS);
}

static void bio_json(NMJson *js, const NMAnBioRatios *b)
{
  nm_json_open(js, "biological_estimate", '{');
  nm_json_real(js, "k_over_kB", b->k_over_kB);
  nm_json_real(js, "k_over_sigma_R2", b->k_over_sigma_R2);
  nm_json_real(js, "k_over_sigma_h2", b->k_over_sigma_h2);
  nm_json_real(js, "kB_over_sigma_R2", b->kB_over_sigma_R2);
  nm_json_real(js, "kB_over_sigma_h2", b->kB_over_sigma_h2);
  nm_json_real(js, "length", b->length);
  nm_json_real(js, "k1_threshold", b->k1_threshold);
  nm_json_real(js, "threshold_ratio", b->threshold_ratio);
  nm_json_close(js, '}');
}

static PetscErrorCode print_table_s1(MPI_Comm comm)
{
  const NMAnTableS1Row *rows;
  const int             count = nm_an_table_s1(&rows);

  PetscFunctionBeginUser;
  PetscCall(PetscPrintf(comm, "Table S1 (SI Section 6):\n  %-36s %-16s %-7s %-22s %s\n", "system", "quantity", "unit", "range", "refs"));
  for (int k = 0; k < count; k++) PetscCall(PetscPrintf(comm, "  %-36s %-16s %-7s %-10.3g - %-10.3g%s %s\n", rows[k].system, rows[k].quantity, rows[k].unit, rows[k].lo, rows[k].hi, rows[k].estimated ? "*" : " ", rows[k].refs));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMCommandAnalytic - print the closed forms for the scene's parameters.
*/
PetscErrorCode NMCommandAnalytic(MPI_Comm comm)
{
  const char     *text;
  NMParams        params;
  NMSummaryFormat format = NM_SUMMARY_HUMAN;
  NMAnBioSystem   bio    = {"user", 0, 0, 0, 0, 0};
  NMAnValue       values[32];
  PetscBool       table = PETSC_FALSE, bio_given = PETSC_FALSE, help;
  PetscMPIInt     rank;
  int             n;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCall(NMParamsSetDefaults(&params));
  PetscCall(NMParamsSetFromOptionsFor(comm, PETSC_TRUE, &params));
  PetscOptionsBegin(comm, NULL, "nemamorph analytic", "");
  PetscCall(NMOptionHelp("-analytic_table", &text));
  PetscCall(PetscOptionsBool("-analytic_table", text, "", table, &table, NULL));
  PetscCall(NMOptionCommandHelp("-summary_format", NM_CMD_ANALYTIC, &text));
  PetscCall(PetscOptionsEnum("-summary_format", text, "", NMSummaryFormats, (PetscEnum)format, (PetscEnum *)&format, NULL));
  PetscOptionsEnd();
  PetscCall(bio_estimate(comm, &bio, &bio_given));
  PetscCall(PetscOptionsHasHelp(NULL, &help));
  if (help) PetscFunctionReturn(PETSC_SUCCESS);
  n = analytic_values(&params, values);
  if (format == NM_SUMMARY_JSON) {
    NMJson js;
    if (rank) PetscFunctionReturn(PETSC_SUCCESS);
    NMSummaryJsonBegin(&js, "nemamorph-analytic-summary-1", "analytic");
    nm_json_real(&js, "core_radius", params.core_radius);
    nm_json_real(&js, "phase", params.phase);
    for (int k = 0; k < n; k++) nm_json_real(&js, values[k].key, values[k].value);
    if (bio_given) {
      const NMAnBioRatios b = nm_an_bio_ratios(&bio);
      bio_json(&js, &b);
    }
    PetscCall(NMParamsJson(&params, &js));
    nm_json_end(&js);
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  PetscCall(PetscPrintf(comm, "nemamorph analytic: kB %g  sigma %g  k1 %g  k2 %g  k3 %g  core_radius %g  phase %g\n", (double)params.moduli.kB, (double)params.moduli.sigma, (double)params.moduli.k1, (double)params.moduli.k2, (double)params.moduli.k3,
                        (double)params.core_radius, (double)params.phase));
  for (int k = 0; k < n; k++) PetscCall(PetscPrintf(comm, "  %-26s %+.10e   %s\n", values[k].key, values[k].value, values[k].equation));
  if (bio_given) {
    const NMAnBioRatios b = nm_an_bio_ratios(&bio);
    PetscCall(PetscPrintf(comm, "SI Section 6 estimate: k/kB %.3g  k/(sigma R^2) %.3g  k/(sigma h^2) %.3g  kB/(sigma R^2) %.3g  sqrt(kB/sigma) %.3g um\n", b.k_over_kB, b.k_over_sigma_R2, b.k_over_sigma_h2, b.kB_over_sigma_R2, b.length));
    PetscCall(PetscPrintf(comm, "  Eq. 5 threshold (Delta = h/R) k1_c = %.4g uN um; k / k1_c = %.3g (%s)\n", b.k1_threshold, b.threshold_ratio, b.threshold_ratio > 1 ? "past the threshold" : "below the threshold"));
  }
  if (table) PetscCall(print_table_s1(comm));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The summary of a solve: a short human table by default, one JSON object with
   -summary_format json. Printed by rank 0. */
#include "nemamorph/private/io.h"
#include "nemamorph/version.h"

const char *const NMSummaryFormats[] = {"human", "json", "NMSummaryFormat", "NM_SUMMARY_", NULL};

static PetscBool near_gauge_bound(const NMMinimum *m)
{
  return (PetscBool)(m && m->near_gauge_bound);
}

/*
  NMSummaryJsonBegin - start the JSON summary object of a command on stdout with the
  keys every summary has first: "format", the name and version of its layout
  ("nemamorph-X-summary-1", JSON Schema docs/schemas/X-summary.schema.json), then
  "nemamorph_version" and "command".
*/
void NMSummaryJsonBegin(NMJson *js, const char *format, const char *command)
{
  nm_json_begin(js, PETSC_STDOUT);
  nm_json_string(js, "format", format);
  nm_json_string(js, "nemamorph_version", NEMAMORPH_VERSION_STRING);
  nm_json_string(js, "command", command);
}

/* NMDiscretizationJson - the keys of the discretization: gauge, n, grid, quadrature, fe_order. */
PetscErrorCode NMDiscretizationJson(NMProblem prob, NMJson *js)
{
  const NMParams  *p;
  NMQuadratureType quadrature;
  PetscInt         fe_order;
  NMProblemType    gauge;

  PetscFunctionBeginUser;
  PetscCall(NMProblemGetParams(prob, &p));
  PetscCall(NMProblemGetQuadrature(prob, &quadrature));
  PetscCall(NMProblemGetFEOrder(prob, &fe_order));
  PetscCall(NMProblemGetType(prob, &gauge));
  nm_json_string(js, "gauge", gauge);
  nm_json_int(js, "n", (long)p->n);
  nm_json_string(js, "grid", NMGridTypes[p->grid]);
  nm_json_string(js, "quadrature", NMQuadratureTypes[quadrature]);
  nm_json_int(js, "fe_order", (long)fe_order);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSolveResultAnswer - the lowest converged minimum, or when no start converged the
  lowest failed one (whose converged flag is false); NULL when there was no start.
*/
const NMMinimum *NMSolveResultAnswer(const NMSolveResult *res)
{
  if (res->nminima > 0) return &res->minima[0];
  if (res->nfailed > 0) return &res->failed[0];
  return NULL;
}

PetscErrorCode NMParamsJson(const NMParams *p, NMJson *js)
{
  PetscFunctionBeginUser;
  nm_json_open(js, "parameters", '{');
  nm_json_real(js, "kB", p->moduli.kB);
  nm_json_real(js, "sigma", p->moduli.sigma);
  nm_json_real(js, "k1", p->moduli.k1);
  nm_json_real(js, "k2", p->moduli.k2);
  nm_json_real(js, "k3", p->moduli.k3);
  nm_json_string(js, "bc_slope", NMSlopeBCs[p->bc_slope]);
  if (p->bc_slope == NM_SLOPE_CLAMPED) nm_json_real(js, "slope", p->slope);
  nm_json_string(js, "bc_phase", NMPhaseBCs[p->bc_phase]);
  if (p->bc_phase == NM_EDGE_PHASE_FIXED) nm_json_real(js, "phase_edge", p->phase_edge);
  nm_json_string(js, "phase_mode", NMPhaseModes[p->phase_mode]);
  if (p->phase_mode == NM_PHASE_PRESCRIBED) nm_json_real(js, "phase", p->phase);
  nm_json_real(js, "gauge_margin", p->gauge_margin);
  nm_json_close(js, '}');
  PetscFunctionReturn(PETSC_SUCCESS);
}

static void minimum_json(NMJson *js, const NMMinimum *m)
{
  nm_json_open(js, NULL, '{');
  nm_json_real(js, "energy", m->energy);
  nm_json_real(js, "apex_height", m->apex_height);
  nm_json_real(js, "psi_center", m->psi_center);
  nm_json_real(js, "psi_edge", m->psi_edge);
  nm_json_real(js, "phi_core", m->phi_core);
  nm_json_real(js, "max_abs_phi", m->max_abs_phi);
  nm_json_bool(js, "overhang", m->overhang);
  nm_json_real(js, "min_radius", m->min_radius);
  nm_json_bool(js, "self_contact", m->self_contact);
  nm_json_string(js, "state", m->state);
  nm_json_bool(js, "converged", m->converged);
  nm_json_bool(js, "gauge_limited", m->gauge_limited);
  nm_json_bool(js, "near_gauge_bound", m->near_gauge_bound);
  nm_json_string(js, "tao_reason", TaoConvergedReasons[m->reason]);
  nm_json_bool(js, "polished", m->polished);
  if (m->polished) nm_json_string(js, "primary_reason", TaoConvergedReasons[m->primary_reason]);
  nm_json_real(js, "gradient_norm", m->gnorm);
  nm_json_real(js, "gradient_floor", m->gradient_floor);
  nm_json_real(js, "lambda_min", m->lambda_min);
  nm_json_bool(js, "stable", m->stable);
  if (m->modes_checked) { /* -stability_modes */
    nm_json_string(js, "modes_verdict", NMVerdicts[m->modes_verdict]);
    nm_json_real(js, "modes_lambda_min", m->modes_lambda_min);
    if (m->modes_m_min >= 0) nm_json_int(js, "modes_m_min", (long)m->modes_m_min);
    else nm_json_real(js, "modes_m_min", NAN);
    nm_json_string(js, "modes_remark", m->modes_remark);
  }
  nm_json_int(js, "iterations", (long)m->iterations);
  nm_json_string(js, "start", m->start);
  nm_json_real(js, "solve_time", m->solve_time);
  nm_json_close(js, '}');
}

/* -solve_richardson: energy_2n, energy_extrapolated and error_estimate beside energy
   (null when not trusted), and the details in "richardson" (docs/output.md). */
static PetscErrorCode richardson_json(NMJson *js, const NMRichardson *r)
{
  const PetscBool fine = (PetscBool)(r->fine.X != NULL);

  PetscFunctionBeginUser;
  nm_json_real(js, "energy_2n", r->energy_fine);
  nm_json_real(js, "energy_extrapolated", r->trusted ? r->extrapolated : NAN);
  nm_json_real(js, "error_estimate", r->trusted ? r->error_estimate : NAN);
  nm_json_open(js, "richardson", '{');
  nm_json_int(js, "order", (long)r->order);
  nm_json_int(js, "n", (long)r->n);
  nm_json_int(js, "n_2n", (long)r->n_fine);
  nm_json_real(js, "energy", r->energy);
  nm_json_real(js, "energy_2n", r->energy_fine);
  nm_json_real(js, "extrapolated", r->extrapolated);
  nm_json_real(js, "error_estimate", r->error_estimate);
  nm_json_bool(js, "trusted", r->trusted);
  nm_json_string(js, "remark", r->remark);
  nm_json_bool(js, "same_state", r->same_state);
  nm_json_bool(js, "on_bound", r->on_bound);
  nm_json_real(js, "field_change", r->field_change);
  nm_json_bool(js, "converged_2n", fine && r->fine.converged);
  nm_json_string(js, "state_2n", fine ? r->fine.state : "none");
  nm_json_real(js, "apex_height_2n", fine ? r->fine.apex_height : NAN);
  nm_json_real(js, "lambda_min_2n", fine ? r->fine.lambda_min : NAN);
  nm_json_int(js, "iterations_2n", fine ? (long)r->fine.iterations : 0);
  nm_json_real(js, "solve_time_2n", fine ? r->fine.solve_time : NAN);
  if (r->levels == 3) {
    nm_json_real(js, "energy_4n", r->energy_4n);
    nm_json_real(js, "observed_order", r->observed_order);
    nm_json_real(js, "field_change_4n", r->field_change_4n);
    nm_json_int(js, "iterations_4n", (long)r->fine4.iterations);
  }
  nm_json_close(js, '}');
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode summary_json(NMProblem prob, const NMSolveResult *res)
{
  const NMParams  *p;
  const NMMinimum *best = NMSolveResultAnswer(res);
  NMJson           js;

  PetscFunctionBeginUser;
  PetscCall(NMProblemGetParams(prob, &p));
  NMSummaryJsonBegin(&js, "nemamorph-solve-summary-1", "solve");
  nm_json_bool(&js, "converged", best && best->converged);
  nm_json_real(&js, "energy", best ? best->energy : NAN);
  nm_json_real(&js, "apex_height", best ? best->apex_height : NAN);
  nm_json_real(&js, "psi_center", best ? best->psi_center : NAN);
  nm_json_real(&js, "psi_edge", best ? best->psi_edge : NAN);
  nm_json_real(&js, "phi_core", best ? best->phi_core : NAN);
  nm_json_real(&js, "max_abs_phi", best ? best->max_abs_phi : NAN);
  nm_json_bool(&js, "gauge_limited", best && best->gauge_limited);
  nm_json_bool(&js, "near_gauge_bound", near_gauge_bound(best));
  nm_json_bool(&js, "overhang", best && best->overhang);
  nm_json_real(&js, "min_radius", best ? best->min_radius : NAN);
  nm_json_bool(&js, "self_contact", best && best->self_contact);
  nm_json_string(&js, "state", best ? best->state : "none");
  if (res->richardson.computed) PetscCall(richardson_json(&js, &res->richardson));
  PetscCall(NMDiscretizationJson(prob, &js));
  nm_json_real(&js, "core_radius", p->core_radius);
  nm_json_string(&js, "tao_type", res->tao_type);
  nm_json_int(&js, "iterations", best ? (long)best->iterations : 0);
  nm_json_int(&js, "starts", (long)res->nstarts);
  nm_json_int(&js, "unknowns", best ? (long)best->unknowns : 0);
  nm_json_real(&js, "solve_time", res->solve_time);
  PetscCall(NMParamsJson(p, &js));
  nm_json_open(&js, "minima", '[');
  for (PetscInt k = 0; k < res->nminima; k++) minimum_json(&js, &res->minima[k]);
  nm_json_close(&js, ']');
  nm_json_open(&js, "saddles", '[');
  for (PetscInt k = 0; k < res->nsaddles; k++) minimum_json(&js, &res->saddles[k]);
  nm_json_close(&js, ']');
  nm_json_open(&js, "failed_starts", '[');
  for (PetscInt k = 0; k < res->nfailed; k++) minimum_json(&js, &res->failed[k]);
  nm_json_close(&js, ']');
  nm_json_end(&js);
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode minimum_row(MPI_Comm comm, PetscInt k, const NMMinimum *m)
{
  PetscFunctionBeginUser;
  PetscCall(PetscPrintf(comm, "  %2" PetscInt_FMT "  %16.10f  %11.6f  %10.6f  %10.6f  %-28s %-5s %5" PetscInt_FMT "  %s%s\n", k, (double)m->energy, (double)m->apex_height, (double)m->psi_center, (double)m->psi_edge, m->state,
                        m->converged ? "yes" : "NO", m->iterations, m->start, m->gauge_limited ? "  [gauge-limited]" : ""));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* -stability_modes: the angular modes' verdict under a minimum's row. */
static PetscErrorCode modes_row(MPI_Comm comm, const NMMinimum *m)
{
  PetscFunctionBeginUser;
  if (!m->modes_checked) PetscFunctionReturn(PETSC_SUCCESS);
  if (m->modes_m_min < 0) PetscCall(PetscPrintf(comm, "      angular modes: %s (%s)\n", NMVerdicts[m->modes_verdict], m->modes_remark));
  else
    PetscCall(PetscPrintf(comm, "      angular modes: %s, lowest eigenvalue %+.6e at m = %" PetscInt_FMT "%s%s%s\n", NMVerdicts[m->modes_verdict], (double)m->modes_lambda_min, m->modes_m_min,
                          m->modes_verdict == NM_UNSTABLE ? ": NOT a stable minimum (a saddle of the full problem)" : "", m->modes_remark[0] ? "; " : "", m->modes_remark));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode richardson_human(MPI_Comm comm, const NMRichardson *r)
{
  PetscFunctionBeginUser;
  if (!r->fine.X) {
    PetscCall(PetscPrintf(comm, "richardson: not extrapolated: %s\n", r->remark));
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  PetscCall(PetscPrintf(comm, "richardson (order %" PetscInt_FMT "): energy %.10f on n = %" PetscInt_FMT ", %.10f on 2n = %" PetscInt_FMT " (%s, apex height %.7f, %" PetscInt_FMT " iterations from the interpolated answer)\n", r->order,
                        (double)r->energy, r->n, (double)r->energy_fine, r->n_fine, r->fine.state, (double)r->fine.apex_height, r->fine.iterations));
  if (r->levels == 3 && !PetscIsNanReal(r->energy_4n)) PetscCall(PetscPrintf(comm, "  energy %.10f on 4n = %" PetscInt_FMT ", observed order %.4f\n", (double)r->energy_4n, 2 * r->n_fine, (double)r->observed_order));
  if (r->trusted) PetscCall(PetscPrintf(comm, "  energy extrapolated %.10f, error estimate of the 2n energy %+.3e\n", (double)r->extrapolated, (double)r->error_estimate));
  else PetscCall(PetscPrintf(comm, "  NOT EXTRAPOLATED: %s (the formula would give %.10f; do not use it)\n", r->remark, (double)r->extrapolated));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode summary_human(NMProblem prob, const NMSolveResult *res)
{
  const NMParams  *p;
  const NMMinimum *best = NMSolveResultAnswer(res);
  MPI_Comm         comm;
  NMProblemType    gauge;
  PetscBool        monge;

  PetscFunctionBeginUser;
  PetscCall(NMProblemGetParams(prob, &p));
  PetscCall(NMProblemGetComm(prob, &comm));
  PetscCall(PetscPrintf(comm, "nemamorph solve: kB %g  sigma %g  k1 %g  k2 %g  k3 %g  core_radius %g\n", (double)p->moduli.kB, (double)p->moduli.sigma, (double)p->moduli.k1, (double)p->moduli.k2, (double)p->moduli.k3, (double)p->core_radius));
  PetscCall(NMProblemGetType(prob, &gauge));
  PetscCall(PetscStrcmp(gauge, NMPROBLEMMONGE, &monge));
  if (monge) PetscCall(PetscPrintf(comm, "  grid %s, n %" PetscInt_FMT "; slope %s", NMGridTypes[p->grid], p->n, NMSlopeBCs[p->bc_slope]));
  else PetscCall(PetscPrintf(comm, "  gauge %s, n %" PetscInt_FMT "; slope %s", gauge, p->n, NMSlopeBCs[p->bc_slope]));
  if (p->bc_slope == NM_SLOPE_CLAMPED) PetscCall(PetscPrintf(comm, " %g", (double)p->slope));
  if (p->phase_mode == NM_PHASE_PRESCRIBED) PetscCall(PetscPrintf(comm, "; phase prescribed %g\n", (double)p->phase));
  else if (p->bc_phase == NM_EDGE_PHASE_FIXED) PetscCall(PetscPrintf(comm, "; phase field, edge fixed %g\n", (double)p->phase_edge));
  else PetscCall(PetscPrintf(comm, "; phase field, edge free\n"));
  PetscCall(PetscPrintf(comm, "  %" PetscInt_FMT " starts with tao %s in %.3f s: %" PetscInt_FMT " distinct minima, %" PetscInt_FMT " saddles, %" PetscInt_FMT " failed starts\n", res->nstarts, res->tao_type, (double)res->solve_time, res->nminima,
                        res->nsaddles, res->nfailed));
  PetscCall(PetscPrintf(comm, "   #            energy  apex_height  psi_center    psi_edge  state                        conv.  iter  start\n"));
  for (PetscInt k = 0; k < res->nminima; k++) {
    PetscCall(minimum_row(comm, k, &res->minima[k]));
    PetscCall(modes_row(comm, &res->minima[k]));
  }
  if (res->nsaddles) {
    PetscCall(PetscPrintf(comm, "  saddles (stationary, with a negative Hessian eigenvalue; not minima):\n"));
    for (PetscInt k = 0; k < res->nsaddles; k++) {
      PetscCall(minimum_row(comm, k, &res->saddles[k]));
      PetscCall(PetscPrintf(comm, "      lambda_min %+.3e\n", (double)res->saddles[k].lambda_min));
    }
  }
  if (res->nfailed) {
    PetscCall(PetscPrintf(comm, "  failed starts (not minima):\n"));
    for (PetscInt k = 0; k < res->nfailed; k++) {
      PetscCall(minimum_row(comm, k, &res->failed[k]));
      PetscCall(PetscPrintf(comm, "      TAO reason %s, projected gradient %.1e\n", TaoConvergedReasons[res->failed[k].reason], (double)res->failed[k].gnorm));
    }
  }
  if (!best) {
    PetscCall(PetscPrintf(comm, "answer: none: %s\n", res->nsaddles ? "every converged state is a saddle (try more -starts)" : "no start"));
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  PetscCall(PetscPrintf(comm, "answer: %s, energy %.10f, apex height %.7f%s\n", best->state, (double)best->energy, (double)best->apex_height, best->converged ? "" : "  (NOT CONVERGED: no start converged)"));
  if (best->modes_checked && best->modes_verdict == NM_UNSTABLE) PetscCall(PetscPrintf(comm, "warning: every minimum is unstable at a requested angular mode; the answer is the lowest of them, a saddle of the full problem\n"));
  if (best->gauge_limited && monge) PetscCall(PetscPrintf(comm, "warning: the answer presses on the gauge bound |phi| <= pi/2 - %g: it wants a vertical wall the Monge gauge cannot represent (try -gauge arclength)\n", (double)p->gauge_margin));
  if (best->gauge_limited && !monge)
    PetscCall(PetscPrintf(comm, "warning: the answer presses on the %s gauge's bound |phi| <= pi - %g: its meridian points straight back toward the axis there (the core cap diverges at pi)\n", gauge, (double)p->gauge_margin));
  if (near_gauge_bound(best) && monge)
    PetscCall(PetscPrintf(comm,
                          "warning: the answer's tangent angle reaches %.1f deg, within %d deg of the Monge gauge's bound 90 deg: the true minimum may overhang, which the gauge cannot hold; check that its energy converges with n "
                          "(-solve_richardson), or solve with -gauge arclength\n",
                          (double)(best->max_abs_phi * 180 / PETSC_PI), (int)NM_NEAR_GAUGE_DEG));
  if (best->overhang) PetscCall(PetscPrintf(comm, "geometry: the meridian overhangs (largest tangent angle %.1f deg), narrowest neck r = %.4f\n", (double)(best->max_abs_phi * 180 / PETSC_PI), (double)best->min_radius));
  if (res->nself_contact) PetscCall(PetscPrintf(comm, "note: %" PetscInt_FMT " converged state(s) whose meridian meets itself (self-contact): not a valid membrane, listed with the failed starts, never the answer\n", res->nself_contact));
  if (res->richardson.computed) PetscCall(richardson_human(comm, &res->richardson));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSolveSummaryView - print what a multi-start solve found, on rank 0.
*/
PetscErrorCode NMSolveSummaryView(NMProblem prob, const NMSolveResult *res, NMSummaryFormat format)
{
  PetscMPIInt rank;
  MPI_Comm    comm;

  PetscFunctionBeginUser;
  PetscCall(NMProblemGetComm(prob, &comm));
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (format == NM_SUMMARY_HUMAN) PetscCall(summary_human(prob, res));
  else if (rank == 0) PetscCall(summary_json(prob, res));
  PetscFunctionReturn(PETSC_SUCCESS);
}

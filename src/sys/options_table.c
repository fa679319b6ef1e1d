/* The table of nemamorph's options outside the scene (the scene's are in the
   scene-parameter table of src/problem/params.c). Each is registered where it is read,
   with its help from here (NMOptionHelp); tests/cli/options_doc.py fails when -help and
   this table (or docs/options.md) disagree. */
#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "nemamorph/private/optionstable.h"

const char *const NMOptionKinds[]        = {"flag", "real", "int", "enum", "string", "NMOptionKind", "NM_OPTION_", NULL};
const char *const NMOptionSources[]      = {"scene", "command", "tao_type", "petsc", "NMOptionSource", "NM_OPTION_", NULL};
const char *const NMOptionCommandNames[] = {"solve", "stability", "threshold", "analytic", "sweep", NULL};

/* The commands that solve (multi-start, TAO, spectra). */
#define NM_CMD_SOLVERS (NM_CMD_SOLVE | NM_CMD_STABILITY | NM_CMD_SWEEP)

static const NMOptionInfo options[] = {
    /* output of the commands */
    {"-summary_format", NM_OPTION_ENUM, NM_OPTION_COMMAND, NM_CMD_ALL, PETSC_FALSE, NULL},
    {"-output", NM_OPTION_STRING, NM_OPTION_COMMAND, NM_CMD_SOLVE | NM_CMD_STABILITY, PETSC_FALSE, NULL},
    {"-output_xdmf", NM_OPTION_STRING, NM_OPTION_COMMAND, NM_CMD_SOLVE, PETSC_FALSE, "Write the answer's surface as XDMF (+ .surface.h5) for ParaView"},
    {"-strict", NM_OPTION_FLAG, NM_OPTION_COMMAND, NM_CMD_SOLVE | NM_CMD_STABILITY | NM_CMD_THRESHOLD, PETSC_FALSE, NULL},
    {"-initial_state", NM_OPTION_STRING, NM_OPTION_COMMAND, NM_CMD_SOLVE | NM_CMD_STABILITY, PETSC_FALSE, NULL},
    {"-quiet", NM_OPTION_FLAG, NM_OPTION_COMMAND, NM_CMD_SOLVE, PETSC_FALSE, "No progress on stderr (one line per start once the solve has run longer than a second)"},
    /* discretization (src/problem/problem.c) */
    {"-gauge", NM_OPTION_ENUM, NM_OPTION_COMMAND, NM_CMD_SOLVERS | NM_CMD_THRESHOLD, PETSC_FALSE,
     "Parametrization of the meridian: monge (phi(r), |phi| < pi/2) or arclength (phi along the meridian's conformal coordinate, |phi| < pi: overhangs and necks; any -fe_order on the log grid, no -stability_modes)"},
    {"-quadrature", NM_OPTION_ENUM, NM_OPTION_COMMAND, NM_CMD_SOLVERS | NM_CMD_THRESHOLD, PETSC_FALSE, "Quadrature of the element integrals: gauss (k + 1 Gauss-Legendre points for -fe_order k) or midpoint (one point; -fe_order 1 only)"},
    {"-fe_order", NM_OPTION_INT, NM_OPTION_COMMAND, NM_CMD_SOLVERS | NM_CMD_THRESHOLD, PETSC_FALSE, "Element order k = 1..4: Lagrange elements of k cells (k + 1 nodes at Gauss-Lobatto points); -n must be a multiple of k"},
    /* multi-start (src/solve) */
    {"-starts", NM_OPTION_STRING, NM_OPTION_COMMAND, NM_CMD_SOLVERS, PETSC_FALSE, "Start profiles of phi, comma separated: flat,cone,dome,pointy,inverted"},
    {"-start_phases", NM_OPTION_STRING, NM_OPTION_COMMAND, NM_CMD_SOLVERS, PETSC_FALSE, "Uniform phases of the starts, comma separated (default 0,0.8,1.5)"},
    {"-start_amplitude", NM_OPTION_REAL, NM_OPTION_COMMAND, NM_CMD_SOLVERS, PETSC_FALSE, "Tangent-angle amplitude of the non-flat starts (radians)"},
    {"-solve_polish", NM_OPTION_FLAG, NM_OPTION_COMMAND, NM_CMD_SOLVERS, PETSC_FALSE, "When a start's TAO stops unconverged, finish it with Newton (bnls, options prefix -polish_)"},
    {"-solve_stability", NM_OPTION_FLAG, NM_OPTION_COMMAND, NM_CMD_SOLVERS, PETSC_FALSE, "Check each converged state's lowest Hessian eigenvalue and list saddles apart from the minima"},
    {"-solve_escape_saddles", NM_OPTION_FLAG, NM_OPTION_COMMAND, NM_CMD_SOLVERS, PETSC_FALSE, "Leave each saddle along its unstable mode (both ways) and minimize again"},
    {"-solve_reduce_phase", NM_OPTION_FLAG, NM_OPTION_COMMAND, NM_CMD_SOLVERS, PETSC_FALSE, "With a prescribed phase, let TAO iterate on the phi unknowns only (false: also on the fixed psi, as equal bounds)"},
    {"-grid_sequence", NM_OPTION_INT, NM_OPTION_COMMAND, NM_CMD_SOLVERS, PETSC_FALSE, "Solve each start on the grid 2^k times coarser first, then interpolate and solve on each finer grid (n must be divisible by 2^k, n/2^k >= 4)"},
    {"-solve_reuse_tao", NM_OPTION_FLAG, NM_OPTION_COMMAND, NM_CMD_SOLVERS, PETSC_FALSE, "Keep each TAO object (and its vectors, factorization storage) for the next start; false: create a new one per start"},
    {"-solve_richardson", NM_OPTION_FLAG, NM_OPTION_COMMAND, NM_CMD_SOLVE | NM_CMD_THRESHOLD, PETSC_FALSE, NULL},
    {"-solve_richardson_observed_order", NM_OPTION_FLAG, NM_OPTION_COMMAND, NM_CMD_SOLVE, PETSC_FALSE, "With -solve_richardson: solve the 2n state again on 4n cells and report the observed order; not trusted unless it is the order 2k +- 0.2"},
    {"-solve_lmvm_h0", NM_OPTION_ENUM, NM_OPTION_COMMAND, NM_CMD_SOLVERS, PETSC_FALSE, "Initial Hessian of blmvm/lmvm: the exact Hessian at each start made positive definite, or PETSc's scalar scaling"},
    /* spectra (src/stability) */
    {"-stability_nev", NM_OPTION_INT, NM_OPTION_COMMAND, NM_CMD_SOLVERS, PETSC_FALSE, "Number of lowest eigenvalues to compute"},
    {"-stability_marginal_tol", NM_OPTION_REAL, NM_OPTION_COMMAND, NM_CMD_SOLVERS, PETSC_FALSE, "Eigenvalues with |lambda| below this are marginal"},
    {"-stability_modes", NM_OPTION_STRING, NM_OPTION_COMMAND, NM_CMD_STABILITY | NM_CMD_THRESHOLD | NM_CMD_SOLVE | NM_CMD_SWEEP, PETSC_FALSE,
     "Angular modes m of the flat (or, with -stability_state solved, the solved) state to analyse as well, e.g. 0,1,2 or 0:8; threshold: the critical value of each m's shape block; solve: the modes of every distinct minimum; sweep: of "
     "every point's answer (a state is stable only if every m is; not given: only today's axisymmetric spectrum)"},
    {"-core_model", NM_OPTION_ENUM, NM_OPTION_COMMAND, NM_CMD_STABILITY | NM_CMD_THRESHOLD | NM_CMD_SOLVE | NM_CMD_SWEEP, PETSC_FALSE,
     "Core r < Delta of the modes: projected (a disc in projection with the linearized-bending cap matched in height and slope; at m = 0 the cap of model.md) or intrinsic (a core of fixed in-surface radius: adds the ring the annulus gains when the "
     "surface near the core tilts)"},
    {"-stability_state", NM_OPTION_ENUM, NM_OPTION_COMMAND, NM_CMD_STABILITY, PETSC_FALSE,
     "State whose Hessian is analysed: flat (phi = 0, psi = -phase), solved (the answer of a multi-start solve; with -initial_state, of the solve from it) or file (the state of -initial_state as stored; its default when -initial_state is given)"},
    /* threshold */
    {"-threshold_param", NM_OPTION_ENUM, NM_OPTION_COMMAND, NM_CMD_THRESHOLD, PETSC_FALSE, "Parameter varied: k1, k2, k3, kB, sigma, phase or core_radius"},
    {"-threshold_range", NM_OPTION_STRING, NM_OPTION_COMMAND, NM_CMD_THRESHOLD, PETSC_FALSE, "Bracket a,b of the parameter"},
    {"-threshold_tol", NM_OPTION_REAL, NM_OPTION_COMMAND, NM_CMD_THRESHOLD, PETSC_FALSE, "Absolute tolerance on the critical value"},
    {"-threshold_core_radii", NM_OPTION_STRING, NM_OPTION_COMMAND, NM_CMD_THRESHOLD, PETSC_FALSE, "Core radii to repeat the search for, comma separated (default: -core_radius)"},
    {"-threshold_scan", NM_OPTION_STRING, NM_OPTION_COMMAND, NM_CMD_THRESHOLD, PETSC_FALSE, "Scan instead: name:from:to:count, e.g. k1:0:1:41, prints lambda_min along the line"},
    /* analytic */
    {"-analytic_table", NM_OPTION_FLAG, NM_OPTION_COMMAND, NM_CMD_ANALYTIC, PETSC_FALSE, "Also print the paper's Table S1"},
    {"-bio_kB", NM_OPTION_REAL, NM_OPTION_COMMAND, NM_CMD_ANALYTIC, PETSC_FALSE, "Bending rigidity [uN um]"},
    {"-bio_sigma", NM_OPTION_REAL, NM_OPTION_COMMAND, NM_CMD_ANALYTIC, PETSC_FALSE, "Surface tension [N/m]"},
    {"-bio_k", NM_OPTION_REAL, NM_OPTION_COMMAND, NM_CMD_ANALYTIC, PETSC_FALSE, "Reduced Frank constant k = K h [uN um]"},
    {"-bio_h", NM_OPTION_REAL, NM_OPTION_COMMAND, NM_CMD_ANALYTIC, PETSC_FALSE, "Layer thickness [um]"},
    {"-bio_R", NM_OPTION_REAL, NM_OPTION_COMMAND, NM_CMD_ANALYTIC, PETSC_FALSE, "Disc radius [um]"},
    /* sweep: parameter space (src/sweep/grid.c) */
    {"-sweep_solve", NM_OPTION_ENUM, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE,
     "Per point: numeric (multi-start and continuation), analytic (only the closed forms of src/analytic, no solver), analytic_delta0 (the closed forms in the limit Delta -> 0)"},
    {"-sweep_space", NM_OPTION_ENUM, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE, "Parameter space: line (one parameter), ratio (k1/(k1+k3) x a second parameter), simplex (k1+k2+k3 = sum), triangle (k+kB+sigma = sum, k1=k2=k3=k/3)"},
    {"-sweep_param", NM_OPTION_ENUM, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE, "Parameter of a line sweep: k1, k2, k3, kB, sigma, phase, phase_edge, core_radius, slope, or k (k1=k2=k3=k/3)"},
    {"-sweep_range", NM_OPTION_STRING, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE, "Range a,b of the line's parameter, or of k1/(k1+k3) for ratio (default 0,1)"},
    {"-sweep_points", NM_OPTION_INT, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE, "Points along the line, or along the k1/(k1+k3) axis for ratio (ends included)"},
    {"-sweep_param2", NM_OPTION_ENUM, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE, "Second axis of a ratio sweep: phase (prescribed), phase_edge (psi_R), k2, kB, sigma, core_radius, slope (default: phase_edge with -bc_phase fixed, else phase)"},
    {"-sweep_range2", NM_OPTION_STRING, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE, "Range a,b of the second axis of a ratio sweep (default 0,pi/2)"},
    {"-sweep_points2", NM_OPTION_INT, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE, "Points along the second axis of a ratio sweep (ends included); one row each"},
    {"-sweep_step", NM_OPTION_REAL, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE, "Grid step of simplex and triangle sweeps; 1/step must be an integer (0.02: 1326 points)"},
    {"-sweep_sum", NM_OPTION_REAL, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE, "The fixed sum: k1+k3 for ratio (default: the scene's), k1+k2+k3 for simplex and k+kB+sigma for triangle (default 1)"},
    {"-sweep_reverse", NM_OPTION_FLAG, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE, "Run every row from its high end (largest k1, ratio, kB or line value) down: that point gets a row's first multi-start"},
    {"-sweep_segment", NM_OPTION_INT, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE, "Cut every row into continuation segments of at most this many points (0: whole rows); results depend on it, not on the ranks"},
    {"-sweep_starts", NM_OPTION_ENUM, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE,
     "Multi-start at every point (full), or at each row's first point only and where continuation finds no stable minimum, continuing the answer (first) or every minimum found (track)"},
    {"-sweep_branches", NM_OPTION_INT, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE, "With -sweep_starts track: continue at most this many lowest minima of a neighbour (0: all)"},
    {"-sweep_flat_stability", NM_OPTION_FLAG, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE, "Record the flat state's lowest shape eigenvalue at every point"},
    {"-sweep_check", NM_OPTION_ENUM, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE,
     "Stability check of every solved state: inertia (Sylvester's count of the eigenvalues below -stability_marginal_tol; lambda_min computed for unstable states only, NaN for minima) or spectrum (SLEPc's lowest eigenvalue of every state, "
     "recorded)"},
    {"-sweep_store_fields", NM_OPTION_FLAG, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE, "Keep every point's answer as a state group /fields/K of the sweep file (the datasets of a solve file's /state)"},
    {"-sweep_initial_state", NM_OPTION_STRING, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE,
     "FILE.h5[:GROUP]: continue every row's first point from this stored state, as the others from their neighbour (a sweep file's /fields/K; default group /state)"},
    /* sweep: output, journal and progress (src/cli/sweep.c) */
    {"-sweep_output", NM_OPTION_STRING, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE, "HDF5 file of the sweep (written atomically at the end)"},
    {"-sweep_journal", NM_OPTION_STRING, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE, "Journal of finished points, one JSON line each (default: the output name + .journal)"},
    {"-sweep_resume", NM_OPTION_FLAG, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE, "Continue an interrupted sweep from its journal: finished rows are kept, the others solved"},
    {"-sweep_overwrite", NM_OPTION_FLAG, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE, "Discard an existing journal of an unfinished sweep and start over"},
    {"-sweep_quiet", NM_OPTION_FLAG, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE, "No progress on stderr"},
    /* the TAO type nmanneal (src/tao/anneal.c, which registers them with the same helps:
       the tao layer is below this one) */
    {"-tao_nmanneal_t0", NM_OPTION_REAL, NM_OPTION_TAO_TYPE, NM_CMD_SOLVERS, PETSC_FALSE, "Initial temperature; <= 0: T0 = mean uphill dF of 100 trial bumps from the start / ln 2"},
    {"-tao_nmanneal_tmin", NM_OPTION_REAL, NM_OPTION_TAO_TYPE, NM_CMD_SOLVERS, PETSC_FALSE, "Stop (TAO_CONVERGED_USER) when the temperature falls below this"},
    {"-tao_nmanneal_cooling", NM_OPTION_REAL, NM_OPTION_TAO_TYPE, NM_CMD_SOLVERS, PETSC_FALSE, "Geometric cooling factor per temperature stage, in (0, 1)"},
    {"-tao_nmanneal_steps", NM_OPTION_INT, NM_OPTION_TAO_TYPE, NM_CMD_SOLVERS, PETSC_FALSE, "Proposals (objective evaluations) per temperature stage; one stage is one TAO iteration"},
    {"-tao_nmanneal_amplitude", NM_OPTION_REAL, NM_OPTION_TAO_TYPE, NM_CMD_SOLVERS, PETSC_FALSE, "Largest bump amplitude |A| (rad), fixed; the SI's value is 0.1"},
    {"-tao_nmanneal_seed", NM_OPTION_INT, NM_OPTION_TAO_TYPE, NM_CMD_SOLVERS, PETSC_FALSE, "Seed of the random numbers (the same seed gives the same run)"},
    /* PETSc's, checked by nemamorph: the TAO types (an unknown one fails at once), and
       TAO's tolerances and limits, which PETSc takes silently when negative, nan or inf */
    {"-tao_type", NM_OPTION_STRING, NM_OPTION_PETSC, NM_CMD_SOLVERS, PETSC_FALSE, NULL},
    {"-polish_tao_type", NM_OPTION_STRING, NM_OPTION_PETSC, NM_CMD_SOLVERS, PETSC_FALSE, NULL},
    {"-tao_gatol", NM_OPTION_REAL, NM_OPTION_PETSC, NM_CMD_SOLVERS, PETSC_TRUE, NULL},
    {"-tao_grtol", NM_OPTION_REAL, NM_OPTION_PETSC, NM_CMD_SOLVERS, PETSC_TRUE, NULL},
    {"-tao_gttol", NM_OPTION_REAL, NM_OPTION_PETSC, NM_CMD_SOLVERS, PETSC_TRUE, NULL},
    {"-polish_tao_gatol", NM_OPTION_REAL, NM_OPTION_PETSC, NM_CMD_SOLVERS, PETSC_TRUE, NULL},
    {"-polish_tao_grtol", NM_OPTION_REAL, NM_OPTION_PETSC, NM_CMD_SOLVERS, PETSC_TRUE, NULL},
    {"-polish_tao_gttol", NM_OPTION_REAL, NM_OPTION_PETSC, NM_CMD_SOLVERS, PETSC_TRUE, NULL},
    {"-tao_max_it", NM_OPTION_INT, NM_OPTION_PETSC, NM_CMD_SOLVERS, PETSC_TRUE, NULL},
    {"-tao_max_funcs", NM_OPTION_INT, NM_OPTION_PETSC, NM_CMD_SOLVERS, PETSC_TRUE, NULL},
    {"-polish_tao_max_it", NM_OPTION_INT, NM_OPTION_PETSC, NM_CMD_SOLVERS, PETSC_TRUE, NULL},
    {"-polish_tao_max_funcs", NM_OPTION_INT, NM_OPTION_PETSC, NM_CMD_SOLVERS, PETSC_TRUE, NULL},
};

/* The options whose help each command words its own way (their entry above has none). */
static const struct {
  const char *name;
  unsigned    commands;
  const char *help;
} command_helps[] = {
    {"-summary_format", NM_CMD_STABILITY | NM_CMD_THRESHOLD, "Report on stdout: human (a table) or json (one object)"},
    {"-summary_format", NM_CMD_SOLVE, "Summary on stdout: human (a table) or json (one object)"},
    {"-summary_format", NM_CMD_SWEEP, "Report on stdout: human (a few lines) or json (one object)"},
    {"-summary_format", NM_CMD_ANALYTIC, "Report on stdout: human or json"},
    {"-output", NM_CMD_STABILITY, "Write the eigenvalues and mode shapes to this HDF5 file"},
    {"-output", NM_CMD_SOLVE, "Write the fields and every minimum to this HDF5 file"},
    {"-strict", NM_CMD_STABILITY, "Exit with a non-zero status when the spectrum did not converge or the solved state is not converged (after printing and writing it)"},
    {"-strict", NM_CMD_SOLVE, "Exit with a non-zero status when the answer is not a converged minimum (after printing and writing it)"},
    {"-solve_richardson", NM_CMD_SOLVE, "Solve the answer again on 2n cells from its interpolation and report energy_2n, energy_extrapolated (Richardson, order 2k for -fe_order k) and the error estimate of energy_2n"},
    {"-solve_richardson", NM_CMD_THRESHOLD, "Find each critical value on 2n cells too and report critical_2n, critical_extrapolated (Richardson, order 2k for -fe_order k) and the error estimate of critical_2n"},
    {"-initial_state", NM_CMD_SOLVE, "Start from the state stored in FILE.h5[:PATH] (default PATH /state; /minima/K, /saddles/K, ...), interpolated linearly to other nodes: the only start unless -starts is given, then the first"},
    {"-initial_state", NM_CMD_STABILITY, "The spectrum of the state stored in FILE.h5[:PATH] (default PATH /state; /minima/K, /saddles/K, ...), interpolated linearly to other nodes; with -stability_state solved, the solve starts from it"},
    {"-strict", NM_CMD_THRESHOLD, "Exit with a non-zero status when a critical value was not found (no crossing in the range, an eigen-solve or Brent not converged) or a scan point's eigen-solve did not converge (after printing)"},
};

/* The defaults -help shows for the options it cannot show itself: PETSc prints only
   the first entry of a list ("-starts <flat>") and a default computed later as the
   placeholder it holds ("-sweep_sum <nan.>"). Each is the value the code takes when the
   option is not given (tests/cli/help_defaults.py runs both ways). */
static const struct {
  const char *name, *shown;
} help_defaults[] = {
    {"-starts", "flat,cone,dome,pointy,inverted"}, /* NMStartOptionsSetDefaults (src/solve/starts.c) */
    {"-start_phases", "0,0.8,1.5"},
    {"-threshold_range", "0,1"},               /* src/cli/threshold.c */
    {"-threshold_core_radii", "-core_radius"}, /* the scene's core radius */
    {"-sweep_range", "0,1"},                   /* src/sweep/grid.c */
    {"-sweep_range2", "0,pi/2"},
    {"-sweep_sum", "unset: see the text"}, /* the scene's k1+k3 for ratio, else 1 */
};

/*
  NMOptionHelpDefault - the default -help shows for an option whose list or computed
  default PETSc cannot print, NULL for every other option. Not collective.
*/
const char *NMOptionHelpDefault(const char *name)
{
  for (size_t k = 0; k < sizeof(help_defaults) / sizeof(help_defaults[0]); k++)
    if (!strcmp(help_defaults[k].name, name)) return help_defaults[k].shown;
  return NULL;
}

/*
  NMOptionsTableGet - the options of nemamorph outside the scene, and the PETSc
  options it checks. Not collective.

  Output:
+ n     - the number of entries
- table - the entries
*/
PetscErrorCode NMOptionsTableGet(PetscInt *n, const NMOptionInfo **table)
{
  PetscFunctionBeginUser;
  *n     = (PetscInt)(sizeof(options) / sizeof(options[0]));
  *table = options;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The entry of the option called name, NULL when the table has none. */
static const NMOptionInfo *find_option(const char *name)
{
  for (size_t k = 0; k < sizeof(options) / sizeof(options[0]); k++)
    if (!strcmp(options[k].name, name)) return &options[k];
  return NULL;
}

/*
  NMOptionHelp - the help of one of nemamorph's options of the table, the same for
  every command that lists it. Not collective.

  Input:
. name - the option, with its dash

  Output:
. help - its text for -help

  An option the table does not hold, one of PETSc's, or one whose help each command
  words its own way is an error of the program (PETSC_ERR_PLIB): a new option needs an
  entry before it can be registered.
*/
PetscErrorCode NMOptionHelp(const char *name, const char **help)
{
  const NMOptionInfo *o = find_option(name);

  PetscFunctionBeginUser;
  PetscCheck(o, PETSC_COMM_SELF, PETSC_ERR_PLIB, "Option %s is not in the table of options (src/sys/options_table.c): add it there, with its help", name);
  PetscCheck(o->source != NM_OPTION_PETSC, PETSC_COMM_SELF, PETSC_ERR_PLIB, "Option %s is PETSc's: its help is PETSc's", name);
  PetscCheck(o->help, PETSC_COMM_SELF, PETSC_ERR_PLIB, "Option %s has a help for each command: get it with NMOptionCommandHelp()", name);
  *help = o->help;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMOptionCommandHelp - the help of one of nemamorph's options of the table as a
  command lists it. Not collective.

  Input:
+ name    - the option, with its dash
- command - the command, one of NM_CMD_SOLVE, ..., NM_CMD_SWEEP

  Output:
. help - its text in that command's -help

  An option the table does not hold, or does not list for that command, is an error
  of the program (PETSC_ERR_PLIB).
*/
PetscErrorCode NMOptionCommandHelp(const char *name, unsigned command, const char **help)
{
  const NMOptionInfo *o = find_option(name);

  PetscFunctionBeginUser;
  PetscCheck(o, PETSC_COMM_SELF, PETSC_ERR_PLIB, "Option %s is not in the table of options (src/sys/options_table.c): add it there, with its help", name);
  PetscCheck(o->commands & command, PETSC_COMM_SELF, PETSC_ERR_PLIB, "Option %s is not one of command %u's in the table of options", name, command);
  if (o->help || o->source == NM_OPTION_PETSC) {
    PetscCall(NMOptionHelp(name, help));
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  for (size_t k = 0; k < sizeof(command_helps) / sizeof(command_helps[0]); k++)
    if (!strcmp(command_helps[k].name, name) && (command_helps[k].commands & command)) {
      *help = command_helps[k].help;
      PetscFunctionReturn(PETSC_SUCCESS);
    }
  SETERRQ(PETSC_COMM_SELF, PETSC_ERR_PLIB, "Option %s has no help for command %u in the table of options", name, command);
}

/*
  NMOptionsParseInt - the whole of text as a PetscInt: decimal digits with an optional
  sign, nothing else, and within [PETSC_MIN_INT, PETSC_MAX_INT]. PETSc's own reading
  (strtol, then a cast to PetscInt) wraps a value outside that range without a word
  (-n 4294967496 is 200 with 32-bit PetscInt). Not collective.

  Output:
. value - the integer (untouched when text is not one)

  Returns 0 for an integer, 1 for text that is not a decimal integer, 2 for an integer
  outside the range of PetscInt.
*/
int NMOptionsParseInt(const char *text, PetscInt *value)
{
  char     *end;
  long long v;

  if (!text[0] || text[0] == ' ' || text[0] == '\t') return 1;
  errno = 0;
  v     = strtoll(text, &end, 10);
  if (end == text || *end != '\0') return 1;
  if (errno == ERANGE || v < (long long)PETSC_MIN_INT || v > (long long)PETSC_MAX_INT) return 2;
  *value = (PetscInt)v;
  return 0;
}

/*
  NMOptionsCheckInt - an integer option, when given, must be a decimal integer within
  the range of PetscInt: an error naming the option and its text otherwise. Collective.

  Input:
+ comm    - where the error is raised
. options - the database (NULL: the global one)
. prefix  - the option's prefix (NULL: none)
- name    - the option, with its dash
*/
PetscErrorCode NMOptionsCheckInt(MPI_Comm comm, PetscOptions options, const char *prefix, const char *name)
{
  char      value[256] = "";
  PetscBool set;
  PetscInt  v;
  int       bad;

  PetscFunctionBeginUser;
  PetscCall(PetscOptionsGetString(options, prefix, name, value, sizeof(value), &set));
  if (!set) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCheck(value[0], comm, PETSC_ERR_USER_INPUT, "Option -%s%s needs a value", prefix ? prefix : "", name + 1);
  bad = NMOptionsParseInt(value, &v);
  PetscCheck(bad != 1, comm, PETSC_ERR_USER_INPUT, "Option -%s%s needs an integer (got \"%s\")", prefix ? prefix : "", name + 1, value);
  PetscCheck(bad != 2, comm, PETSC_ERR_USER_INPUT, "Option -%s%s: %s is outside the integers this build can hold, [%" PetscInt_FMT ", %" PetscInt_FMT "]", prefix ? prefix : "", name + 1, value, (PetscInt)PETSC_MIN_INT, (PetscInt)PETSC_MAX_INT);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMOptionsInt_Private - PetscOptionsInt() (register, help, read) after
  NMOptionsCheckInt(): every integer option of nemamorph is read through this (the
  macro NMOptionsInt, used as PetscOptionsInt inside PetscOptionsBegin/End), so that
  none wraps. Collective.
*/
PetscErrorCode NMOptionsInt_Private(PetscOptionItems *PetscOptionsObject, const char *name, const char *help, const char *man, PetscInt current, PetscInt *value, PetscBool *set)
{
  PetscFunctionBeginUser;
  PetscCall(NMOptionsCheckInt(PetscOptionsObject->comm, PetscOptionsObject->options, PetscOptionsObject->prefix, name));
  PetscCall(PetscOptionsInt(name, help, man, current, value, set));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMOptionsCheckNumbers - every option of `names` that is given must carry a number
  (an integer within the range of PetscInt when `integer`): PETSc's own message for
  "-n abc" does not name the option, a missing value ("-kB -sigma 1") would silently
  keep the default, and an integer beyond PetscInt would wrap.
*/
PetscErrorCode NMOptionsCheckNumbers(MPI_Comm comm, const char *const names[], PetscBool integer)
{
  PetscFunctionBeginUser;
  for (const char *const *name = names; *name; name++) {
    char      value[256] = "", *end;
    PetscBool set;
    if (integer) {
      PetscCall(NMOptionsCheckInt(comm, NULL, NULL, *name));
      continue;
    }
    PetscCall(PetscOptionsGetString(NULL, NULL, *name, value, sizeof(value), &set));
    if (!set) continue;
    PetscCheck(value[0], comm, PETSC_ERR_USER_INPUT, "Option %s needs a value", *name);
    (void)strtod(value, &end);
    PetscCheck(end != value && *end == '\0', comm, PETSC_ERR_USER_INPUT, "Option %s needs a number (got \"%s\")", *name, value);
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMOptionsTableCheckNumbers - every number of the table (outside the scene) whose name
  starts with prefix, nemamorph's (petsc false) or the PETSc ones nemamorph checks
  (true), must parse when given: the reals first, then the integers. Collective.
*/
PetscErrorCode NMOptionsTableCheckNumbers(MPI_Comm comm, const char *prefix, PetscBool petsc)
{
  const PetscInt n = (PetscInt)(sizeof(options) / sizeof(options[0]));
  const char    *names[sizeof(options) / sizeof(options[0]) + 1];
  const size_t   len = strlen(prefix);

  PetscFunctionBeginUser;
  for (int integer = 0; integer < 2; integer++) {
    PetscInt m = 0;
    for (PetscInt k = 0; k < n; k++)
      if (options[k].kind == (integer ? NM_OPTION_INT : NM_OPTION_REAL) && (options[k].source == NM_OPTION_PETSC) == petsc && !strncmp(options[k].name, prefix, len)) names[m++] = options[k].name;
    names[m] = NULL;
    PetscCall(NMOptionsCheckNumbers(comm, names, (PetscBool)integer));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMOptionsCheckListLength - a comma-separated list option, when given, must have at
  most max entries: PETSc's PetscOptions*Array reads the first max and drops the rest
  without a word. Collective.
*/
PetscErrorCode NMOptionsCheckListLength(MPI_Comm comm, const char *name, PetscInt max)
{
  char      value[PETSC_MAX_PATH_LEN] = "";
  PetscBool set;
  PetscInt  count = 1;

  PetscFunctionBeginUser;
  PetscCall(PetscOptionsGetString(NULL, NULL, name, value, sizeof(value), &set));
  if (!set || !value[0]) PetscFunctionReturn(PETSC_SUCCESS);
  for (const char *c = value; *c; c++) count += (*c == ',');
  PetscCheck(count <= max, comm, PETSC_ERR_USER_INPUT, "Option %s takes at most %" PetscInt_FMT " values (got %" PetscInt_FMT ": \"%s\")", name, max, count, value);
  PetscFunctionReturn(PETSC_SUCCESS);
}

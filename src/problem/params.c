/* NMParams: the scene read once from the options database and validated, from the
   scene-parameter table (one entry per option: field, kind, range, help). */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <sys/sysinfo.h>

#include "nemamorph/private/paramsimpl.h"

/* The table reaches the moduli (double) and the other reals (PetscReal) alike. */
_Static_assert(sizeof(PetscReal) == sizeof(double), "nemamorph is built with PetscReal double");

const char *const NMGridTypes[]  = {"log", "uniform", "NMGridType", "NM_GRID_", NULL};
const char *const NMSlopeBCs[]   = {"free", "clamped", "NMSlopeBC", "NM_SLOPE_", NULL};
const char *const NMPhaseBCs[]   = {"free", "fixed", "NMPhaseBC", "NM_EDGE_PHASE_", NULL};
const char *const NMPhaseModes[] = {"field", "prescribed", "NMPhaseMode", "NM_PHASE_", NULL};

const char *const NMParamNames[] = {"k1", "k2", "k3", "kB", "sigma", "phase", "phase_edge", "core_radius", "slope", "k", "NMParamName", "NM_PARAM_", NULL};

/* The smallest and largest number of cells accepted. */
#define NM_MIN_CELLS 4
#define NM_MAX_CELLS 100000000
/* The narrowest cell a scene may have, as a width in t = ln r (its relative width in r):
   the Hessian's stiffness grows like 1/h^2, and below h = sqrt(eps) it exceeds 1/eps,
   so that the order-one eigenvalues that decide stability, and the gradient a solve
   must drive to its tolerance, drown in the rounding eps lambda_max of the stiffest
   modes (docs/robustness.md, "Hardening: inputs"). */
#define NM_MIN_CELL_WIDTH 1.4901161193847656e-08 /* sqrt(DBL_EPSILON) = 2^-26 */
/* Memory of a grid cell, a lower bound: the peak resident size of `nemamorph stability`
   grows by about 970 bytes per cell, of `nemamorph solve` by about 1640 (n = 1e5 to 1e6). */
#define NM_MIN_BYTES_PER_CELL 900.0

/* Only the ratios of the moduli matter; a modulus times the curvatures of the grid (up
   to n^2) must stay far from overflow: at 1e308 the energy is inf and TAO and SLEPc
   fail without saying why (docs/robustness.md). */
#define NM_MAX_MODULUS 1e100

/* The admissible values of a scene parameter (NMParamsValidate). */
typedef enum {
  NM_RULE_NONE,         /* an enum: PETSc checks the name */
  NM_RULE_NONNEGATIVE,  /* finite, >= 0 */
  NM_RULE_MODULUS,      /* finite, in [0, NM_MAX_MODULUS] */
  NM_RULE_CORE_RADIUS,  /* in (0, 1) */
  NM_RULE_CELLS,        /* an integer in [NM_MIN_CELLS, NM_MAX_CELLS] */
  NM_RULE_PHASE,        /* in [0, pi/2] */
  NM_RULE_GAUGE_MARGIN, /* in (0, pi/4) */
  NM_RULE_SLOPE,        /* finite; clamped, no steeper than the gauge allows (the gauge margin checked first) */
} NMParamRule;

static PetscBool slope_clamped(const NMParams *p)
{
  return (PetscBool)(p->bc_slope == NM_SLOPE_CLAMPED);
}

static PetscBool phase_edge_fixed(const NMParams *p)
{
  return (PetscBool)(p->bc_phase == NM_EDGE_PHASE_FIXED);
}

static PetscBool phase_prescribed(const NMParams *p)
{
  return (PetscBool)(p->phase_mode == NM_PHASE_PRESCRIBED);
}

/* A boundary condition that gives a parameter its meaning: the test, in words
   ("-bc_slope clamped"), and why, as a sweep says it. */
typedef struct {
  PetscBool (*applies)(const NMParams *);
  const char *requirement, *why;
} NMRequirement;

static const NMRequirement with_clamped_slope    = {slope_clamped, "-bc_slope clamped", ""};
static const NMRequirement with_fixed_edge_phase = {phase_edge_fixed, "-bc_phase fixed", ""};
static const NMRequirement with_prescribed_phase = {phase_prescribed, "-phase_mode prescribed", " (the phase is otherwise an unknown field)"};

/* One scene parameter: its option, where it lives in NMParams, what it accepts. */
typedef struct {
  NMOptionInfo       option;
  size_t             offset;        /* of the field in NMParams (-k has none: it sets k1, k2, k3) */
  const char *const *choices;       /* NM_OPTION_ENUM: PETSc's list of names */
  PetscReal          default_value; /* NMParamsSetDefaults (an enum or an integer: its value) */
  NMParamRule        rule;
  PetscInt           param;      /* NMParamName, or -1 when not a real parameter */
  PetscBool          threshold;  /* a threshold search or scan can vary it */
  const NMRequirement *requires; /* NULL: meaningful in every scene */
} NMSceneParam;

/* An entry's option (every command reads the scene) and its field. */
#define NM_SCENE_OPTION NM_OPTION_SCENE, NM_CMD_ALL, PETSC_FALSE
#define NM_FIELD(f) offsetof(NMParams, f)
#define NM_NO_FIELD ((size_t)-1)

/* The scene, in the order of -help. */
static const NMSceneParam scene[] = {
    {{"-kB", NM_OPTION_REAL, NM_SCENE_OPTION, "Bending rigidity k_B"}, NM_FIELD(moduli.kB), NULL, 0.1, NM_RULE_MODULUS, NM_PARAM_KB, PETSC_TRUE, NULL},
    {{"-sigma", NM_OPTION_REAL, NM_SCENE_OPTION, "Surface tension sigma"}, NM_FIELD(moduli.sigma), NULL, 0.1, NM_RULE_MODULUS, NM_PARAM_SIGMA, PETSC_TRUE, NULL},
    {{"-k", NM_OPTION_REAL, NM_SCENE_OPTION, "One-constant Frank modulus: sets k1 = k2 = k3 = k/3"}, NM_NO_FIELD, NULL, 1.0, NM_RULE_NONNEGATIVE, NM_PARAM_K, PETSC_FALSE, NULL},
    {{"-k1", NM_OPTION_REAL, NM_SCENE_OPTION, "Splay modulus k_1"}, NM_FIELD(moduli.k1), NULL, 1.0 / 3.0, NM_RULE_MODULUS, NM_PARAM_K1, PETSC_TRUE, NULL},
    {{"-k2", NM_OPTION_REAL, NM_SCENE_OPTION, "Twist modulus k_2"}, NM_FIELD(moduli.k2), NULL, 1.0 / 3.0, NM_RULE_MODULUS, NM_PARAM_K2, PETSC_TRUE, NULL},
    {{"-k3", NM_OPTION_REAL, NM_SCENE_OPTION, "Bend modulus k_3"}, NM_FIELD(moduli.k3), NULL, 1.0 / 3.0, NM_RULE_MODULUS, NM_PARAM_K3, PETSC_TRUE, NULL},
    {{"-core_radius", NM_OPTION_REAL, NM_SCENE_OPTION, "Defect core radius Delta (membrane radius 1), a physical parameter independent of the grid"}, NM_FIELD(core_radius), NULL, 0.01, NM_RULE_CORE_RADIUS, NM_PARAM_CORE_RADIUS, PETSC_TRUE, NULL},
    {{"-grid", NM_OPTION_ENUM, NM_SCENE_OPTION, "Radial grid: log (uniform in t = ln r) or uniform (in r)"}, NM_FIELD(grid), NMGridTypes, NM_GRID_LOG, NM_RULE_NONE, -1, PETSC_FALSE, NULL},
    {{"-n", NM_OPTION_INT, NM_SCENE_OPTION, "Number of grid cells (n + 1 nodes)"}, NM_FIELD(n), NULL, 200, NM_RULE_CELLS, -1, PETSC_FALSE, NULL},
    {{"-bc_slope", NM_OPTION_ENUM, NM_SCENE_OPTION, "Slope at r = 1: free (natural) or clamped to -slope"}, NM_FIELD(bc_slope), NMSlopeBCs, NM_SLOPE_FREE, NM_RULE_NONE, -1, PETSC_FALSE, NULL},
    {{"-slope", NM_OPTION_REAL, NM_SCENE_OPTION, "Clamped edge slope zeta_r(1) (with -bc_slope clamped)"}, NM_FIELD(slope), NULL, 0.0, NM_RULE_SLOPE, NM_PARAM_SLOPE, PETSC_FALSE, &with_clamped_slope},
    {{"-bc_phase", NM_OPTION_ENUM, NM_SCENE_OPTION, "Director phase at r = 1: free (natural) or fixed to -phase_edge"}, NM_FIELD(bc_phase), NMPhaseBCs, NM_EDGE_PHASE_FREE, NM_RULE_NONE, -1, PETSC_FALSE, NULL},
    {{"-phase_edge", NM_OPTION_REAL, NM_SCENE_OPTION, "Fixed edge phase psi(1) in [0, pi/2] (with -bc_phase fixed)"}, NM_FIELD(phase_edge), NULL, 0.0, NM_RULE_PHASE, NM_PARAM_PHASE_EDGE, PETSC_FALSE, &with_fixed_edge_phase},
    {{"-phase_mode", NM_OPTION_ENUM, NM_SCENE_OPTION, "Director phase: field (psi(r) unknown) or prescribed (uniform -phase)"}, NM_FIELD(phase_mode), NMPhaseModes, NM_PHASE_FIELD, NM_RULE_NONE, -1, PETSC_FALSE, NULL},
    {{"-phase", NM_OPTION_REAL, NM_SCENE_OPTION, "Uniform phase psi in [0, pi/2] (with -phase_mode prescribed; for stability, the flat state's phase)"}, NM_FIELD(phase), NULL, 0.0, NM_RULE_PHASE, NM_PARAM_PHASE, PETSC_TRUE, &with_prescribed_phase},
    {{"-gauge_margin", NM_OPTION_REAL, NM_SCENE_OPTION, "Tangent angle bound: |phi| <= pi/2 - gauge_margin (radians; pi - gauge_margin with -gauge arclength)"}, NM_FIELD(gauge_margin), NULL, 1e-3, NM_RULE_GAUGE_MARGIN, -1, PETSC_FALSE, NULL},
};

#define NM_NSCENE ((PetscInt)(sizeof(scene) / sizeof(scene[0])))

/* The entry of a parameter (NULL for an invalid one). */
static const NMSceneParam *scene_param(NMParamName which)
{
  for (PetscInt k = 0; k < NM_NSCENE; k++)
    if (scene[k].param == (PetscInt)which) return &scene[k];
  return NULL;
}

static PetscReal *real_field(NMParams *p, const NMSceneParam *e)
{
  return (PetscReal *)((char *)p + e->offset);
}

static const PetscReal *const_real_field(const NMParams *p, const NMSceneParam *e)
{
  return (const PetscReal *)((const char *)p + e->offset);
}

/*
  NMParamsSetDefaults - the default scene: kB = sigma = 0.1, k1 = k2 = k3 = 1/3, core
  radius 0.01, free slope and edge phase, psi a field, on a 200-cell log grid (the
  moduli of the paper's Fig. 2c are options/fig2c.opts).

  Not collective.

  Output:
. p - the scene
*/
PetscErrorCode NMParamsSetDefaults(NMParams *p)
{
  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(p, sizeof(*p)));
  for (PetscInt k = 0; k < NM_NSCENE; k++) {
    const NMSceneParam *e = &scene[k];
    if (e->offset == NM_NO_FIELD) continue;
    switch (e->option.kind) {
    case NM_OPTION_REAL: *real_field(p, e) = e->default_value; break;
    case NM_OPTION_INT: *(PetscInt *)((char *)p + e->offset) = (PetscInt)e->default_value; break;
    default: *(PetscEnum *)((char *)p + e->offset) = (PetscEnum)e->default_value;
    }
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode check_finite(MPI_Comm comm, const char *name, PetscReal value)
{
  PetscFunctionBeginUser;
  PetscCheck(!PetscIsInfOrNanReal(value), comm, PETSC_ERR_USER_INPUT, "Option %s must be a finite number (got %g)", name, (double)value);
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode check_nonnegative(MPI_Comm comm, const char *name, PetscReal value)
{
  PetscFunctionBeginUser;
  PetscCall(check_finite(comm, name, value));
  PetscCheck(value >= 0.0, comm, PETSC_ERR_USER_INPUT, "Option %s must be >= 0 (got %g)", name, (double)value);
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode check_modulus(MPI_Comm comm, const char *name, PetscReal value)
{
  PetscFunctionBeginUser;
  PetscCall(check_nonnegative(comm, name, value));
  PetscCheck(value <= NM_MAX_MODULUS, comm, PETSC_ERR_USER_INPUT, "Option %s must be <= %g: only the ratios of the moduli matter, and larger values overflow the energy (got %g)", name, (double)NM_MAX_MODULUS, (double)value);
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode check_phase(MPI_Comm comm, const char *name, PetscReal value)
{
  PetscFunctionBeginUser;
  PetscCall(check_finite(comm, name, value));
  PetscCheck(value >= 0.0 && value <= PETSC_PI / 2, comm, PETSC_ERR_USER_INPUT, "Option %s must lie in [0, pi/2] (got %.17g; pi/2 = %.17g); by the symmetries psi -> -psi and psi -> pi - psi every phase maps into it", name, (double)value,
             (double)(PETSC_PI / 2));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* An option that only means something together with another one. */
static PetscErrorCode check_requires(MPI_Comm comm, const char *name, PetscBool given, PetscBool applies, const char *requirement)
{
  PetscFunctionBeginUser;
  PetscCheck(!given || applies, comm, PETSC_ERR_USER_INPUT, "Option %s is only meaningful with %s", name, requirement);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* A real value of the scene's option e against its rule. */
static PetscErrorCode check_real(MPI_Comm comm, const NMSceneParam *e, PetscReal value)
{
  const char *name = e->option.name;

  PetscFunctionBeginUser;
  switch (e->rule) {
  case NM_RULE_NONNEGATIVE: PetscCall(check_nonnegative(comm, name, value)); break;
  case NM_RULE_MODULUS: PetscCall(check_modulus(comm, name, value)); break;
  case NM_RULE_CORE_RADIUS:
    PetscCall(check_finite(comm, name, value));
    PetscCheck(value > 0.0 && value < 1.0, comm, PETSC_ERR_USER_INPUT, "Option %s must lie in (0, 1), the membrane radius being 1 (got %.17g)", name, (double)value);
    break;
  case NM_RULE_PHASE: PetscCall(check_phase(comm, name, value)); break;
  case NM_RULE_GAUGE_MARGIN:
    PetscCall(check_finite(comm, name, value));
    PetscCheck(value > 0.0 && value < PETSC_PI / 4, comm, PETSC_ERR_USER_INPUT, "Option %s must lie in (0, pi/4) radians (got %.17g; pi/4 = %.17g)", name, (double)value, (double)(PETSC_PI / 4));
    break;
  default: break;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The field of the scene's option e against its rule. */
static PetscErrorCode check_field(MPI_Comm comm, const NMSceneParam *e, const NMParams *p)
{
  PetscFunctionBeginUser;
  if (e->offset == NM_NO_FIELD) PetscFunctionReturn(PETSC_SUCCESS);
  if (e->rule == NM_RULE_SLOPE) {
    for (PetscInt k = 0; k < NM_NSCENE; k++)
      if (scene[k].rule == NM_RULE_GAUGE_MARGIN) PetscCall(check_field(comm, &scene[k], p));
    PetscCall(check_finite(comm, e->option.name, p->slope));
    if (p->bc_slope == NM_SLOPE_CLAMPED)
      PetscCheck(PetscAbsReal(PetscAtanReal(p->slope)) <= NMParamsPhiBound(p), comm, PETSC_ERR_USER_INPUT, "Option -slope %g is steeper than the gauge allows: |atan(slope)| must be <= pi/2 - gauge_margin = %g (lower -gauge_margin)", (double)p->slope,
                 (double)NMParamsPhiBound(p));
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  if (e->option.kind == NM_OPTION_REAL) PetscCall(check_real(comm, e, *const_real_field(p, e)));
  if (e->rule == NM_RULE_CELLS) {
    const PetscInt n = *(const PetscInt *)((const char *)p + e->offset);
    PetscCheck(n >= NM_MIN_CELLS && n <= NM_MAX_CELLS, comm, PETSC_ERR_USER_INPUT, "Option %s must lie in [%d, %d] cells (got %" PetscInt_FMT ")", e->option.name, NM_MIN_CELLS, NM_MAX_CELLS, n);
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMParamsValidate - reject every inconsistent or out-of-range scene with a sentence
  naming the option. Collective on comm (every rank checks the same scene).

  Input:
+ comm - where the error is raised
- p    - the scene
*/
PetscErrorCode NMParamsValidate(MPI_Comm comm, const NMParams *p)
{
  PetscFunctionBeginUser;
  for (PetscInt k = 0; k < NM_NSCENE; k++) PetscCall(check_field(comm, &scene[k], p));
  {
    /* the narrowest cell: t = ln r uniform (log), or the outermost cell (uniform) */
    const PetscReal width = p->grid == NM_GRID_LOG ? -PetscLogReal(p->core_radius) / (PetscReal)p->n : (1.0 - p->core_radius) / (PetscReal)p->n;
    PetscCheck(width >= NM_MIN_CELL_WIDTH, comm, PETSC_ERR_USER_INPUT,
               "Options -core_radius %.17g and -n %" PetscInt_FMT " (grid %s) make cells %.3g wide in t = ln r, narrower than double precision resolves (sqrt(eps) = %.3g: the Hessian's stiffness 1/h^2 would exceed 1/eps); use a core radius "
               "farther from 1 or fewer cells",
               (double)p->core_radius, p->n, NMGridTypes[p->grid], (double)width, (double)NM_MIN_CELL_WIDTH);
  }
  PetscCheck(!(p->phase_mode == NM_PHASE_PRESCRIBED && p->bc_phase == NM_EDGE_PHASE_FIXED), comm, PETSC_ERR_USER_INPUT, "Option -bc_phase fixed has no meaning with -phase_mode prescribed: the phase is then fixed everywhere by -phase");
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMParamsCheckMemory - the grid of the scene p must fit this machine: at least
  NM_MIN_BYTES_PER_CELL per cell against its memory and swap (sysinfo) and the process's
  address-space limit (RLIMIT_AS), so that a huge legal -n fails at once with the
  memory it needs rather than deep in an allocation. Collective.
*/
PetscErrorCode NMParamsCheckMemory(MPI_Comm comm, const NMParams *p)
{
  const double   need  = NM_MIN_BYTES_PER_CELL * (double)(p->n + 1);
  double         avail = -1.0;
  struct sysinfo si;
  struct rlimit  rl;
  PetscMPIInt    size;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_size(comm, &size));
  if (!sysinfo(&si)) avail = ((double)si.totalram + (double)si.totalswap) * (double)si.mem_unit;
  if (!getrlimit(RLIMIT_AS, &rl) && rl.rlim_cur != RLIM_INFINITY && (avail < 0 || (double)rl.rlim_cur * size < avail)) avail = (double)rl.rlim_cur * size;
  /* every rank decides alike: the largest estimate of any rank (nodes may differ) */
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, &avail, 1, MPI_DOUBLE, MPI_MAX, comm));
  PetscCheck(avail < 0 || need <= avail, comm, PETSC_ERR_USER_INPUT, "Option -n %" PetscInt_FMT " needs at least %.3g GB of memory (%.0f bytes per cell), more than the %.3g GB of memory and swap (or address-space limit) here: use fewer cells", p->n,
             need / 1e9, NM_MIN_BYTES_PER_CELL, avail / 1e9);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Register and read the scene's option e into p (-k: into *k). */
static PetscErrorCode read_option(PetscOptionItems *PetscOptionsObject, const NMSceneParam *e, NMParams *p, PetscReal *k, PetscBool *set)
{
  void *field = e->offset == NM_NO_FIELD ? (void *)k : (void *)((char *)p + e->offset);

  PetscFunctionBeginUser;
  switch (e->option.kind) {
  case NM_OPTION_REAL: PetscCall(PetscOptionsReal(e->option.name, e->option.help, "", *(PetscReal *)field, (PetscReal *)field, set)); break;
  case NM_OPTION_INT: PetscCall(NMOptionsInt(e->option.name, e->option.help, "", *(PetscInt *)field, (PetscInt *)field, set)); break;
  case NM_OPTION_ENUM: PetscCall(PetscOptionsEnum(e->option.name, e->option.help, "", e->choices, *(PetscEnum *)field, (PetscEnum *)field, set)); break;
  default: SETERRQ(PETSC_COMM_SELF, PETSC_ERR_PLIB, "Option %s of the scene has a kind the scene does not read", e->option.name);
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* -k sets k1 = k2 = k3 = k/3, and excludes -k1, -k2, -k3. */
static PetscErrorCode apply_one_constant(MPI_Comm comm, const PetscBool set[], PetscReal k, NMParams *p)
{
  PetscBool set_k = PETSC_FALSE, set_ki = PETSC_FALSE;

  PetscFunctionBeginUser;
  for (PetscInt q = 0; q < NM_NSCENE; q++) {
    if (scene[q].param == NM_PARAM_K) set_k = set[q];
    if (scene[q].param == NM_PARAM_K1 || scene[q].param == NM_PARAM_K2 || scene[q].param == NM_PARAM_K3) set_ki = (PetscBool)(set_ki || set[q]);
  }
  PetscCheck(!(set_k && set_ki), comm, PETSC_ERR_USER_INPUT, "Option -k sets k1 = k2 = k3 = k/3: give either -k or -k1/-k2/-k3, not both");
  if (set_k) {
    PetscCall(check_real(comm, scene_param(NM_PARAM_K), k));
    PetscCall(NMParamsSetValue(p, NM_PARAM_K, k));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Every number of the scene that is given must parse (reals first, then integers). */
static PetscErrorCode check_numbers(MPI_Comm comm)
{
  const char *names[NM_NSCENE + 1];

  PetscFunctionBeginUser;
  for (int integer = 0; integer < 2; integer++) {
    PetscInt n = 0;
    for (PetscInt k = 0; k < NM_NSCENE; k++)
      if (scene[k].option.kind == (integer ? NM_OPTION_INT : NM_OPTION_REAL)) names[n++] = scene[k].option.name;
    names[n] = NULL;
    PetscCall(NMOptionsCheckNumbers(comm, names, (PetscBool)integer));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMParamsSetFromOptions - read the scene from the options database (unprefixed
  physical options: -kB -sigma -k1 -k2 -k3 -k -core_radius -grid -n -bc_slope ...) and
  validate it.

  Collective.

  Input:
+ comm - communicator of the options and of the error
- p    - the scene to start from (NMParamsSetDefaults())

  Output:
. p - the scene with the options given
*/
PetscErrorCode NMParamsSetFromOptions(MPI_Comm comm, NMParams *p)
{
  PetscFunctionBeginUser;
  PetscCall(NMParamsSetFromOptionsFor(comm, PETSC_FALSE, p));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMParamsSetFromOptionsFor - as NMParamsSetFromOptions(); with flat_phase, -phase is
  also accepted with -phase_mode field, where it names the uniform phase of the flat
  state whose stability is asked for.

  Collective.

  Input:
+ comm       - communicator of the options and of the error
. flat_phase - whether -phase names the flat state's phase (nemamorph stability)
- p          - the scene to start from

  Output:
. p - the scene with the options given
*/
PetscErrorCode NMParamsSetFromOptionsFor(MPI_Comm comm, PetscBool flat_phase, NMParams *p)
{
  PetscReal k = scene_param(NM_PARAM_K)->default_value;
  PetscBool set[NM_NSCENE];

  PetscFunctionBeginUser;
  PetscCall(check_numbers(comm));
  PetscOptionsBegin(comm, NULL, "nemamorph scene: moduli, core, grid and boundary conditions", "");
  for (PetscInt q = 0; q < NM_NSCENE; q++) {
    PetscCall(read_option(PetscOptionsObject, &scene[q], p, &k, &set[q]));
    /* the moduli come first: -k with -k1 is reported before any later option */
    if (scene[q].param == NM_PARAM_K3) PetscCall(apply_one_constant(comm, set, k, p));
  }
  PetscOptionsEnd();
  for (PetscInt q = 0; q < NM_NSCENE; q++) {
    const NMSceneParam *e = &scene[q];
    if (!e->requires) continue;
    PetscCall(check_requires(comm, e->option.name, set[q], (PetscBool)(e->requires->applies(p) || (flat_phase && e->param == NM_PARAM_PHASE)), e->requires->requirement));
  }
  PetscCall(NMParamsValidate(comm, p));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMParamsSetValue - set one parameter of a scene (then NMParamsValidate() it); k sets
  k1 = k2 = k3 = k/3. Not collective.
*/
PetscErrorCode NMParamsSetValue(NMParams *p, NMParamName which, PetscReal value)
{
  const NMSceneParam *e = scene_param(which);

  PetscFunctionBeginUser;
  PetscCheck(e, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "Scene parameter %d does not exist", (int)which);
  if (e->offset == NM_NO_FIELD) p->moduli.k1 = p->moduli.k2 = p->moduli.k3 = value / 3.0;
  else *real_field(p, e) = value;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMParamsGetValue - one parameter of a scene (k: k1 + k2 + k3; NaN for an invalid one). Not collective. */
PetscReal NMParamsGetValue(const NMParams *p, NMParamName which)
{
  const NMSceneParam *e = scene_param(which);

  if (!e) return NAN;
  if (e->offset == NM_NO_FIELD) return p->moduli.k1 + p->moduli.k2 + p->moduli.k3;
  return *const_real_field(p, e);
}

/*
  NMParamsOptionGet - the k-th option of the scene-parameter table, NULL past the last.
  Not collective.
*/
PetscErrorCode NMParamsOptionGet(PetscInt k, const NMOptionInfo **info)
{
  PetscFunctionBeginUser;
  *info = (k >= 0 && k < NM_NSCENE) ? &scene[k].option : NULL;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMParamsOptionParam - the NMParamName of the k-th option of the table (-1: none). Not collective. */
PetscErrorCode NMParamsOptionParam(PetscInt k, PetscInt *param)
{
  PetscFunctionBeginUser;
  PetscCheck(k >= 0 && k < NM_NSCENE, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "The scene has %" PetscInt_FMT " options, not %" PetscInt_FMT, NM_NSCENE, k + 1);
  *param = scene[k].param;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMParamsOptionsEnum - PetscOptionsEnum() over the scene parameters, inside a
  PetscOptionsBegin() block: every NMParamName, or with threshold only those a
  threshold search varies. Collective.

  Input:
+ PetscOptionsObject - the block's
. opt, text          - the option and its help
- threshold          - only the parameters of a threshold search

  Output:
+ value - the parameter (unchanged when the option is not given)
- set   - whether it was given (may be NULL)
*/
PetscErrorCode NMParamsOptionsEnum(PetscOptionItems *PetscOptionsObject, const char *opt, const char *text, PetscBool threshold, NMParamName *value, PetscBool *set)
{
  static const char *names[2][NM_PARAM_K + 4];
  static NMParamName params[2][NM_PARAM_K + 1];
  const int          t      = threshold ? 1 : 0;
  PetscEnum          chosen = (PetscEnum)0;
  PetscInt           n      = 0;

  PetscFunctionBeginUser;
  for (PetscInt q = 0; q <= NM_PARAM_K; q++) {
    if (threshold && !scene_param((NMParamName)q)->threshold) continue;
    if (q == (PetscInt)*value) chosen = (PetscEnum)n;
    names[t][n]    = NMParamNames[q];
    params[t][n++] = (NMParamName)q;
  }
  names[t][n]     = "NMParamName";
  names[t][n + 1] = "NM_PARAM_";
  names[t][n + 2] = NULL;
  PetscCall(PetscOptionsEnum(opt, text, "", names[t], chosen, &chosen, set));
  *value = params[t][chosen];
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMParamsFind - the parameter called name (with threshold: one a threshold search varies). Not collective. */
PetscErrorCode NMParamsFind(const char *name, PetscBool threshold, NMParamName *which, PetscBool *found)
{
  PetscFunctionBeginUser;
  *found = PETSC_FALSE;
  for (PetscInt q = 0; q <= NM_PARAM_K && !*found; q++) {
    if (threshold && !scene_param((NMParamName)q)->threshold) continue;
    PetscCall(PetscStrcmp(name, NMParamNames[q], found));
    if (*found) *which = (NMParamName)q;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMParamsCheckInterval - both ends of range[] (an interval that option gives to the
  parameter `which`) must be admissible values of it; an upper end written as pi/2
  with fewer digits becomes pi/2. Collective.
*/
PetscErrorCode NMParamsCheckInterval(MPI_Comm comm, const char *option, NMParamName which, PetscReal range[2])
{
  const NMSceneParam *e = scene_param(which);

  PetscFunctionBeginUser;
  PetscCheck(e, comm, PETSC_ERR_ARG_OUTOFRANGE, "Scene parameter %d does not exist", (int)which);
  switch (e->rule) {
  case NM_RULE_PHASE:
    PetscCheck(range[0] >= 0.0 && range[1] <= PETSC_PI / 2 + 1e-12, comm, PETSC_ERR_USER_INPUT, "Option %s: a phase must lie in [0, pi/2] (got %.17g,%.17g; pi/2 = %.17g)", option, (double)range[0], (double)range[1], (double)(PETSC_PI / 2));
    range[1] = PetscMin(range[1], PETSC_PI / 2); /* pi/2 written with fewer digits */
    break;
  case NM_RULE_CORE_RADIUS: PetscCheck(range[0] > 0.0 && range[1] < 1.0, comm, PETSC_ERR_USER_INPUT, "Option %s: the core radius must lie in (0, 1) (got %.17g,%.17g)", option, (double)range[0], (double)range[1]); break;
  case NM_RULE_SLOPE: break;
  default: PetscCheck(range[0] >= 0.0, comm, PETSC_ERR_USER_INPUT, "Option %s: moduli must be >= 0 (got %.17g,%.17g)", option, (double)range[0], (double)range[1]);
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMParamsCheckApplies - a parameter that means something only with a boundary
  condition (slope, phase_edge, phase) can vary (through option) only when the scene
  `base` has it. Collective.
*/
PetscErrorCode NMParamsCheckApplies(MPI_Comm comm, const char *option, NMParamName which, const NMParams *base)
{
  const NMSceneParam *e = scene_param(which);

  PetscFunctionBeginUser;
  PetscCheck(e, comm, PETSC_ERR_ARG_OUTOFRANGE, "Scene parameter %d does not exist", (int)which);
  PetscCheck(!e->requires || e->requires->applies(base), comm, PETSC_ERR_USER_INPUT, "Option %s %s needs %s%s", option, NMParamNames[which], e->requires->requirement, e->requires->why);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The largest |phi| the Monge gauge allows. */
PetscReal NMParamsPhiBound(const NMParams *p)
{
  return PETSC_PI / 2 - p->gauge_margin;
}

/* True when zeta -> -zeta maps the problem onto itself (free slope, or clamped flat). */
PetscBool NMParamsReflectionSymmetric(const NMParams *p)
{
  return (PetscBool)(p->bc_slope == NM_SLOPE_FREE || p->slope == 0.0);
}

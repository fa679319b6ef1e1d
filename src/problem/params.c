/* NMParams: the scene read once from the options database and validated. */
#include <stdlib.h>

#include "nemamorph/problem.h"

const char *const NMGridTypes[]  = {"log", "uniform", "NMGridType", "NM_GRID_", NULL};
const char *const NMSlopeBCs[]   = {"free", "clamped", "NMSlopeBC", "NM_SLOPE_", NULL};
const char *const NMPhaseBCs[]   = {"free", "fixed", "NMPhaseBC", "NM_EDGE_PHASE_", NULL};
const char *const NMPhaseModes[] = {"field", "prescribed", "NMPhaseMode", "NM_PHASE_", NULL};

/* The numeric options of a scene. */
static const char *const real_options[]    = {"-kB", "-sigma", "-k", "-k1", "-k2", "-k3", "-core_radius", "-slope", "-phase_edge", "-phase", "-gauge_margin", NULL};
static const char *const integer_options[] = {"-n", NULL};

/* The smallest and largest number of cells accepted. */
#define NM_MIN_CELLS 4
#define NM_MAX_CELLS 100000000

/*
  NMParamsSetDefaults - the Fig. 2c scene of the paper on a 200-cell log grid.
*/
PetscErrorCode NMParamsSetDefaults(NMParams *p)
{
  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(p, sizeof(*p)));
  p->moduli.kB    = 0.1;
  p->moduli.sigma = 0.1;
  p->moduli.k1    = 1.0 / 3.0;
  p->moduli.k2    = 1.0 / 3.0;
  p->moduli.k3    = 1.0 / 3.0;
  p->core_radius  = 0.01;
  p->grid         = NM_GRID_LOG;
  p->n            = 200;
  p->bc_slope     = NM_SLOPE_FREE;
  p->slope        = 0.0;
  p->bc_phase     = NM_EDGE_PHASE_FREE;
  p->phase_edge   = 0.0;
  p->phase_mode   = NM_PHASE_FIELD;
  p->phase        = 0.0;
  p->gauge_margin = 1e-3;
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

/* Only the ratios of the moduli matter; a modulus times the curvatures of the grid (up
   to n^2) must stay far from overflow: at 1e308 the energy is inf and TAO and SLEPc
   fail without saying why (docs/robustness.md). */
#define NM_MAX_MODULUS 1e100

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
  PetscCheck(value >= 0.0 && value <= PETSC_PI / 2, comm, PETSC_ERR_USER_INPUT, "Option %s must lie in [0, pi/2] (got %g); by the symmetries psi -> -psi and psi -> pi - psi every phase maps into it", name, (double)value);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* An option that only means something together with another one. */
static PetscErrorCode check_requires(MPI_Comm comm, const char *name, PetscBool given, PetscBool applies, const char *requirement)
{
  PetscFunctionBeginUser;
  PetscCheck(!given || applies, comm, PETSC_ERR_USER_INPUT, "Option %s is only meaningful with %s", name, requirement);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMParamsValidate - reject every inconsistent or out-of-range scene with a sentence
  naming the option.

  Collective on comm (the communicator of the error).
*/
PetscErrorCode NMParamsValidate(MPI_Comm comm, const NMParams *p)
{
  PetscFunctionBeginUser;
  PetscCall(check_modulus(comm, "-kB", p->moduli.kB));
  PetscCall(check_modulus(comm, "-sigma", p->moduli.sigma));
  PetscCall(check_modulus(comm, "-k1", p->moduli.k1));
  PetscCall(check_modulus(comm, "-k2", p->moduli.k2));
  PetscCall(check_modulus(comm, "-k3", p->moduli.k3));
  PetscCall(check_finite(comm, "-core_radius", p->core_radius));
  PetscCheck(p->core_radius > 0.0 && p->core_radius < 1.0, comm, PETSC_ERR_USER_INPUT, "Option -core_radius must lie in (0, 1), the membrane radius being 1 (got %g)", (double)p->core_radius);
  PetscCheck(p->n >= NM_MIN_CELLS && p->n <= NM_MAX_CELLS, comm, PETSC_ERR_USER_INPUT, "Option -n must lie in [%d, %d] cells (got %" PetscInt_FMT ")", NM_MIN_CELLS, NM_MAX_CELLS, p->n);
  PetscCall(check_finite(comm, "-gauge_margin", p->gauge_margin));
  PetscCheck(p->gauge_margin > 0.0 && p->gauge_margin < PETSC_PI / 4, comm, PETSC_ERR_USER_INPUT, "Option -gauge_margin must lie in (0, pi/4) radians (got %g)", (double)p->gauge_margin);
  PetscCall(check_finite(comm, "-slope", p->slope));
  if (p->bc_slope == NM_SLOPE_CLAMPED)
    PetscCheck(PetscAbsReal(PetscAtanReal(p->slope)) <= NMParamsPhiBound(p), comm, PETSC_ERR_USER_INPUT, "Option -slope %g is steeper than the gauge allows: |atan(slope)| must be <= pi/2 - gauge_margin = %g (lower -gauge_margin)", (double)p->slope,
               (double)NMParamsPhiBound(p));
  PetscCall(check_phase(comm, "-phase_edge", p->phase_edge));
  PetscCall(check_phase(comm, "-phase", p->phase));
  PetscCheck(!(p->phase_mode == NM_PHASE_PRESCRIBED && p->bc_phase == NM_EDGE_PHASE_FIXED), comm, PETSC_ERR_USER_INPUT, "Option -bc_phase fixed has no meaning with -phase_mode prescribed: the phase is then fixed everywhere by -phase");
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode read_moduli(NMParams *p, PetscOptionItems *PetscOptionsObject)
{
  PetscReal k = 1.0;
  PetscBool set_k, set_k1, set_k2, set_k3;

  PetscFunctionBeginUser;
  PetscCall(PetscOptionsReal("-kB", "Bending rigidity k_B", "", p->moduli.kB, &p->moduli.kB, NULL));
  PetscCall(PetscOptionsReal("-sigma", "Surface tension sigma", "", p->moduli.sigma, &p->moduli.sigma, NULL));
  PetscCall(PetscOptionsReal("-k", "One-constant Frank modulus: sets k1 = k2 = k3 = k/3", "", k, &k, &set_k));
  PetscCall(PetscOptionsReal("-k1", "Splay modulus k_1", "", p->moduli.k1, &p->moduli.k1, &set_k1));
  PetscCall(PetscOptionsReal("-k2", "Twist modulus k_2", "", p->moduli.k2, &p->moduli.k2, &set_k2));
  PetscCall(PetscOptionsReal("-k3", "Bend modulus k_3", "", p->moduli.k3, &p->moduli.k3, &set_k3));
  PetscCheck(!(set_k && (set_k1 || set_k2 || set_k3)), PETSC_COMM_WORLD, PETSC_ERR_USER_INPUT, "Option -k sets k1 = k2 = k3 = k/3: give either -k or -k1/-k2/-k3, not both");
  if (set_k) {
    PetscCall(check_nonnegative(PETSC_COMM_WORLD, "-k", k));
    p->moduli.k1 = p->moduli.k2 = p->moduli.k3 = k / 3.0;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMParamsSetFromOptions - read the scene from the options database (unprefixed
  physical options) and validate it.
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
*/
PetscErrorCode NMParamsSetFromOptionsFor(MPI_Comm comm, PetscBool flat_phase, NMParams *p)
{
  PetscBool set_slope, set_phase_edge, set_phase;

  PetscFunctionBeginUser;
  PetscCall(NMOptionsCheckNumbers(comm, real_options, PETSC_FALSE));
  PetscCall(NMOptionsCheckNumbers(comm, integer_options, PETSC_TRUE));
  PetscOptionsBegin(comm, NULL, "nemamorph scene: moduli, core, grid and boundary conditions", "");
  PetscCall(read_moduli(p, PetscOptionsObject));
  PetscCall(PetscOptionsReal("-core_radius", "Defect core radius Delta (membrane radius 1), a physical parameter independent of the grid", "", p->core_radius, &p->core_radius, NULL));
  PetscCall(PetscOptionsEnum("-grid", "Radial grid: log (uniform in t = ln r) or uniform (in r)", "", NMGridTypes, (PetscEnum)p->grid, (PetscEnum *)&p->grid, NULL));
  PetscCall(PetscOptionsInt("-n", "Number of grid cells (n + 1 nodes)", "", p->n, &p->n, NULL));
  PetscCall(PetscOptionsEnum("-bc_slope", "Slope at r = 1: free (natural) or clamped to -slope", "", NMSlopeBCs, (PetscEnum)p->bc_slope, (PetscEnum *)&p->bc_slope, NULL));
  PetscCall(PetscOptionsReal("-slope", "Clamped edge slope zeta_r(1) (with -bc_slope clamped)", "", p->slope, &p->slope, &set_slope));
  PetscCall(PetscOptionsEnum("-bc_phase", "Director phase at r = 1: free (natural) or fixed to -phase_edge", "", NMPhaseBCs, (PetscEnum)p->bc_phase, (PetscEnum *)&p->bc_phase, NULL));
  PetscCall(PetscOptionsReal("-phase_edge", "Fixed edge phase psi(1) in [0, pi/2] (with -bc_phase fixed)", "", p->phase_edge, &p->phase_edge, &set_phase_edge));
  PetscCall(PetscOptionsEnum("-phase_mode", "Director phase: field (psi(r) unknown) or prescribed (uniform -phase)", "", NMPhaseModes, (PetscEnum)p->phase_mode, (PetscEnum *)&p->phase_mode, NULL));
  PetscCall(PetscOptionsReal("-phase", "Uniform phase psi in [0, pi/2] (with -phase_mode prescribed; for stability, the flat state's phase)", "", p->phase, &p->phase, &set_phase));
  PetscCall(PetscOptionsReal("-gauge_margin", "Tangent angle bound: |phi| <= pi/2 - gauge_margin (radians)", "", p->gauge_margin, &p->gauge_margin, NULL));
  PetscOptionsEnd();
  PetscCall(check_requires(comm, "-slope", set_slope, p->bc_slope == NM_SLOPE_CLAMPED, "-bc_slope clamped"));
  PetscCall(check_requires(comm, "-phase_edge", set_phase_edge, p->bc_phase == NM_EDGE_PHASE_FIXED, "-bc_phase fixed"));
  PetscCall(check_requires(comm, "-phase", set_phase, flat_phase || p->phase_mode == NM_PHASE_PRESCRIBED, "-phase_mode prescribed"));
  PetscCall(NMParamsValidate(comm, p));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMOptionsCheckNumbers - every option of `names` that is given must carry a number
  (an integer when `integer`): PETSc's own message for "-n abc" does not name the
  option, and a missing value ("-kB -sigma 1") would silently keep the default.
*/
PetscErrorCode NMOptionsCheckNumbers(MPI_Comm comm, const char *const names[], PetscBool integer)
{
  PetscFunctionBeginUser;
  for (const char *const *name = names; *name; name++) {
    char      value[256] = "", *end;
    PetscBool set;
    PetscCall(PetscOptionsGetString(NULL, NULL, *name, value, sizeof(value), &set));
    if (!set) continue;
    PetscCheck(value[0], comm, PETSC_ERR_USER_INPUT, "Option %s needs a value", *name);
    if (integer) (void)strtol(value, &end, 10);
    else (void)strtod(value, &end);
    PetscCheck(end != value && *end == '\0', comm, PETSC_ERR_USER_INPUT, "Option %s needs %s (got \"%s\")", *name, integer ? "an integer" : "a number", value);
  }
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

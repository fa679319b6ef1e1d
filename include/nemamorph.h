/* nemamorph: equilibrium shapes of a fluid membrane carrying nematic order with a
   +1 defect (Pearce, Thibault, Chaboche, Blanch-Mercader). The public API: every
   public header of the library (docs/architecture.md). Only programs (src/cli, tests,
   user programs) include this umbrella; library code includes the headers it needs. */
#ifndef NEMAMORPH_H
#define NEMAMORPH_H

#include "nemamorph/analytic.h"
#include "nemamorph/io.h"
#include "nemamorph/model.h"
#include "nemamorph/problem.h"
#include "nemamorph/solve.h"
#include "nemamorph/stability.h"
#include "nemamorph/sweep.h"
#include "nemamorph/sys.h"
#include "nemamorph/tao.h"
#include "nemamorph/version.h"

#endif

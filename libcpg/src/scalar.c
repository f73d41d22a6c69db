/* Scalar functions that are not inline: the fixed-point transcendental
 * functions. The float build uses libm through scalar.h and needs nothing here. */
#include "cpg/scalar.h"

#if defined(CPG_FIXED_POINT)
#error "the Q16.16 transcendental functions are not implemented yet (issue 5)"
#else
typedef int cpg_scalar_c_not_empty; /* ISO C forbids an empty translation unit */
#endif

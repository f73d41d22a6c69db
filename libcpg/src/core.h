/// @file core.h
/// Internal helpers shared by the libcpg sources. Never installed.
#ifndef CPG_CORE_H
#define CPG_CORE_H

#include "cpg/scalar.h"

/// True if every one of the n values is finite.
static inline bool cpg_all_finite(const cpg_scalar *x, int n)
{
    for (int i = 0; i < n; ++i)
        if (!cpg_isfinite(x[i]))
            return false;
    return true;
}

#endif /* CPG_CORE_H */

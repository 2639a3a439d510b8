#pragma once

#include <cstdio>
#include <cstdlib>

/// Always-armed invariant check. A failure is a programming error, not bad input (bad input
/// throws with a message instead), so it aborts with the condition, file and line.
#define DVE_DEMAND(condition)                                                      \
  do {                                                                             \
    if (!(condition)) {                                                            \
      std::fprintf(stderr, "%s:%d: invariant violated: %s\n", __FILE__, __LINE__, \
                   #condition);                                                    \
      std::abort();                                                                \
    }                                                                              \
  } while (false)

#pragma once
// NXTMAP_CHECK(cond, msg): a broken invariant is a bug; report where and abort, in every
// build type (unlike assert, which NDEBUG removes).

#include <cstdio>
#include <cstdlib>

#define NXTMAP_CHECK(cond, msg)                                                          \
  do {                                                                                   \
    if (!(cond)) {                                                                       \
      std::fprintf(stderr, "%s:%d: check failed: %s (%s)\n", __FILE__, __LINE__, #cond, \
                   msg);                                                                 \
      std::abort();                                                                      \
    }                                                                                    \
  } while (false)

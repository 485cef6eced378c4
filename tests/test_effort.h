#pragma once
// The short form of the long property and oracle tests. CI's sanitizer pass sets
// DISMANTLE_TEST_SHORT=1: instrumented code runs several times slower, and what it looks for
// (memory and undefined-behaviour errors) shows on every path a test walks, not on how many
// random scenes it draws. The normal pass (and a developer's plain ctest) runs the full form,
// where the counts matter. Tests pick (full, short) per loop and scale their count checks with it.
#include <cstdlib>

namespace dismantle::test {

inline bool shortTests() {
  const char* v = std::getenv("DISMANTLE_TEST_SHORT");
  return v && *v && *v != '0';
}

// `full` normally, `shortForm` under DISMANTLE_TEST_SHORT.
inline int effort(int full, int shortForm) { return shortTests() ? shortForm : full; }

}  // namespace dismantle::test

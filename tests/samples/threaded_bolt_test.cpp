// The threaded pair: interlocked along the axis as modelled, free once both are shrunk.
#include <doctest/doctest.h>

#include "mesh_checks_util.h"
#include "samples/builders/samples.h"

using namespace dismantle;

namespace {
const Vec3 Z(0, 0, 1);
Assembly pair(double clearance) { return buildAssembly(samples::threadedBoltParts(clearance), "threads", "memory"); }
}  // namespace

TEST_CASE("threaded_bolt: the nut is blocked along the axis both ways, and sideways") {
  const Assembly as = pair(0.0);
  const int nut = *as.findPart("nut");
  // Any axial shift that is not a multiple of the pitch (2) drives ridges into ridges.
  for (double t : {0.1, 0.25, 0.5, 1.0, 1.5}) {
    CAPTURE(t);
    CHECK(testing::firstBlocker(as, nut, Z, t, t) == "bolt");
    CHECK(testing::firstBlocker(as, nut, -Z, t, t) == "bolt");
  }
  CHECK(testing::firstBlocker(as, nut, Vec3(1, 0, 0), 0.05, 0.05) == "bolt");
  CHECK(testing::firstBlocker(as, *as.findPart("bolt"), -Z, 0.1, 0.1) == "nut");
}

TEST_CASE("threaded_bolt: with the surfaces moved in by more than the thread depth in total, the nut runs off") {
  // Depth h = 0.2: a total radial clearance of 0.24 frees it, 0.16 does not.
  const Assembly loose = pair(0.24);
  CHECK(testing::firstOverlap(loose, 1e-6 * loose.diameter) == "");
  CHECK(testing::firstBlocker(loose, *loose.findPart("nut"), Z, 0.25, 17.0) == "");  // off the tip after 16
  CHECK(testing::firstBlocker(loose, *loose.findPart("bolt"), -Z, 0.25, 17.0) == "");
  CHECK(testing::firstBlocker(loose, *loose.findPart("nut"), -Z, 0.1, 10.0) == "bolt");  // the head, 8 below
  const Assembly tight = pair(0.16);
  CHECK(testing::firstBlocker(tight, *tight.findPart("nut"), Z, 0.1, 2.0) == "bolt");
}

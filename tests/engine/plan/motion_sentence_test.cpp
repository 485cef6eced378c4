// motionSentence (engine/plan/plan_text.h, issue 13): a removal motion in words for printed steps.
#include <doctest/doctest.h>

#include "engine/plan/plan_text.h"

using namespace dismantle;

TEST_CASE("a removal motion in words: axes, up and down, two legs, other directions") {
  CHECK(motionSentence("lid", {Vec3(0, 0, 1)}, 2) == "Lift lid out upwards (+z)");
  CHECK(motionSentence("lid", {Vec3(0, 0, -3)}, 2) == "Lower lid out downwards (-z)");
  CHECK(motionSentence("lid", {Vec3(0, 0, 1)}, 1) == "Take lid out along +z");  // y is up here
  CHECK(motionSentence("nut", {Vec3(0, 0, 10.6), Vec3(-1, 0, 0)}, 2) ==
        "Lift nut up (+z) by 10.6 model units, then take it out along -x");
  CHECK(motionSentence("pin", {Vec3(2, 0, 0), Vec3(0, 0, 4), Vec3(0, 1, 0)}, 2) ==
        "Move pin along +x by 2 model units, then up (+z) by 4 model units, then take it out along +y");
  CHECK(motionSentence("arm", {Vec3(1, 0, 1)}, 2) == "Take arm out along (0.71, 0.00, 0.71)");
  CHECK(motionSentence("arm", {Vec3::Zero()}, 2) == "Take arm out");
}

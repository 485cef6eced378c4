// Fitting the view to a box (issue 5: the 64-block row ran off the screen at the iso angle): every
// corner lands inside the viewport with a margin, for long, flat and cubic boxes, both up axes,
// every preset; and the fit is snug — some corner comes close to the edge.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "ui/render/camera.h"

using namespace dismantle;
using dismantle::ui::OrbitCamera;
using dismantle::ui::ViewPreset;

TEST_CASE("fit frames every corner of the box inside the view, snugly") {
  const Aabb boxes[] = {Aabb{Vec3(0, 0, 0), Vec3(640, 10, 10)}, Aabb{Vec3(-5, -5, 0), Vec3(5, 5, 0.2)},
                        Aabb{Vec3(1, 2, 3), Vec3(2, 3, 4)}, Aabb{Vec3(0, 0, 0), Vec3(10, 300, 10)}};
  const float W = 900, H = 600;
  for (const Aabb& box : boxes)
    for (bool zUp : {false, true})
      for (ViewPreset p : {ViewPreset::Iso, ViewPreset::Front, ViewPreset::Left, ViewPreset::Top}) {
        OrbitCamera cam;
        cam.zUp = zUp;
        cam.setPreset(p);
        cam.fit(box, W / H);
        float worst = 0;  // largest |ndc| over the corners
        for (int k = 0; k < 8; ++k) {
          const Eigen::Vector3f c(float(k & 1 ? box.hi.x() : box.lo.x()), float(k & 2 ? box.hi.y() : box.lo.y()),
                                  float(k & 4 ? box.hi.z() : box.lo.z()));
          Eigen::Vector2f px;
          REQUIRE(cam.project(c, W, H, px));
          worst = std::max({worst, std::abs(px.x() / W * 2 - 1), std::abs(px.y() / H * 2 - 1)});
        }
        CAPTURE(zUp);
        CAPTURE(int(p));
        CHECK(worst <= 0.93f);
        CHECK(worst >= 0.85f);
      }
}

#include "ui/render/ground_plane.h"

#include <dismantle_shaders/shaders.h>

#include <algorithm>
#include <cmath>

namespace dismantle::ui {

GroundPlane groundUnder(const Aabb& box, bool zUp) {
  GroundPlane g;
  if (box.empty()) return g;
  const int up = zUp ? 2 : 1;
  const double size = std::max(box.diagonal(), 1e-9);
  g.shown = true;
  g.zUp = zUp;
  g.height = float(box.lo[up] - 0.01 * size);
  const Vec3 c = box.center();
  g.centre = Eigen::Vector3f(float(c.x()), float(c.y()), float(c.z()));
  g.centre[up] = g.height;
  g.radius = float(1.5 * size);
  double cell = std::pow(10.0, std::floor(std::log10(size / 10.0)));
  if (size / cell >= 40)
    cell *= 5;
  else if (size / cell >= 20)
    cell *= 2;
  g.cell = float(cell);
  return g;
}

GroundRenderer::GroundRenderer()
    : program_("ground", shaders::ground_vs_glsl, shaders::ground_fs_glsl), vao_(GlVertexArray::create()) {}

void GroundRenderer::draw(const GroundPlane& plane, const Eigen::Matrix4f& viewProj, const Eigen::Vector3f& eye) const {
  if (!plane.shown || eye[plane.zUp ? 2 : 1] <= plane.height) return;
  program_.use();
  program_.set("uViewProj", viewProj);
  program_.set("uCentre", plane.centre);
  program_.set("uRadius", plane.radius);
  program_.set("uCell", plane.cell);
  program_.set("uZUp", plane.zUp ? 1 : 0);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);  // keep the target's alpha
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glBindVertexArray(vao_.id());
  glDrawArrays(GL_TRIANGLES, 0, 6);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

}  // namespace dismantle::ui

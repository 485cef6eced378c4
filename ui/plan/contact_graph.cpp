#include "ui/plan/contact_graph.h"

namespace dismantle::ui {

void addContactGraph(OverlayRenderer& overlay, const Assembly& as, const StaticInfo& info) {
  const float r = float(as.diameter) * 0.0025f;
  auto centre = [&](int p) {
    const Vec3 c = as.partBox(p).center();
    return Eigen::Vector3f(float(c.x()), float(c.y()), float(c.z()));
  };
  for (const auto& [a, b] : info.contacts) overlay.addTube(centre(a), centre(b), r, {0.95f, 0.75f, 0.20f, 1});
  for (int p = 0; p < int(as.parts.size()); ++p) overlay.addSphere(centre(p), r * 2.2f, {0.95f, 0.85f, 0.45f, 1});
}

}  // namespace dismantle::ui

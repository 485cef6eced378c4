#include "ui/plan/screen_labels.h"

#include "engine/plan/plan_text.h"

namespace dismantle::ui {

bool placeLabel(const Assembly& as, const std::vector<int>& parts, const std::vector<Vec3>& offsets,
                const OrbitCamera& camera, float width, float height, std::string text, std::vector<ScreenLabel>& out) {
  Aabb b;
  for (int p : parts) {
    const Vec3 d = std::size_t(p) < offsets.size() ? offsets[std::size_t(p)] : Vec3::Zero();
    b.extend(as.partBox(p).translated(d));
  }
  Eigen::Vector2f px;
  if (b.empty() || !camera.project(b.center().cast<float>(), width, height, px)) return false;
  out.push_back({std::move(text), px.x(), px.y()});
  return true;
}

std::vector<ScreenLabel> stepLabels(const PlanResult& plan, const PartitionTree& tree, const Assembly& as,
                                    const std::vector<Vec3>& offsets, const OrbitCamera& camera, float width,
                                    float height, bool withNames) {
  std::vector<ScreenLabel> out;
  for (std::size_t k = 0; k < plan.sequence.size(); ++k) {
    const int x = plan.sequence[k].partition;
    std::string text = std::to_string(k + 1);
    if (withNames) text += "  " + partitionName(tree, as, x, 2);
    placeLabel(as, tree.node(x).parts, offsets, camera, width, height, std::move(text), out);
  }
  return out;
}

}  // namespace dismantle::ui

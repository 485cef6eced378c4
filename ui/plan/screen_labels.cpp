#include "ui/plan/screen_labels.h"

#include "engine/plan/plan_text.h"

namespace dismantle::ui {

bool placeLabel(const Assembly& as, const std::vector<int>& parts, const std::vector<PartAppearance>& look,
                const OrbitCamera& camera, float width, float height, std::string text, std::vector<ScreenLabel>& out) {
  Aabb b;
  for (int p : parts) {
    const Vec3 d = std::size_t(p) < look.size() ? Vec3(look[std::size_t(p)].displacement.cast<double>()) : Vec3::Zero();
    b.extend(as.partBox(p).translated(d));
  }
  Eigen::Vector2f px;
  if (b.empty() || !camera.project(b.center().cast<float>(), width, height, px)) return false;
  out.push_back({std::move(text), px.x(), px.y(), px.x(), px.y()});
  return true;
}

Eigen::Vector4f labelBox(const ScreenLabel& l, float x, float y, float charWidth, float lineHeight) {
  const float half = 0.5f * (float(l.text.size()) * charWidth + 14.0f);
  return {x - half, y - 0.5f * lineHeight - 2, x + half, y + 0.5f * lineHeight + 2};
}

bool overlapsAny(const Eigen::Vector4f& b, const std::vector<Eigen::Vector4f>& placed) {
  for (const Eigen::Vector4f& p : placed)
    if (b[0] < p[2] && p[0] < b[2] && b[1] < p[3] && p[1] < b[3]) return true;
  return false;
}

void spreadLabels(std::vector<ScreenLabel>& labels, float charWidth, float lineHeight) {
  std::vector<Eigen::Vector4f> placed;
  for (ScreenLabel& l : labels) {
    // Try the place itself, then one line down, one up, two down, ... (at most 40 lines away).
    const float y0 = l.y;
    for (int k = 0; k <= 80; ++k) {
      const float dy = float((k + 1) / 2) * (lineHeight + 4) * (k % 2 ? 1.0f : -1.0f);
      const Eigen::Vector4f b = labelBox(l, l.x, y0 + dy, charWidth, lineHeight);
      if (!overlapsAny(b, placed) || k == 80) {
        l.y = y0 + dy;
        placed.push_back(b);
        break;
      }
    }
  }
}

std::vector<ScreenLabel> stepLabels(const PlanResult& plan, const PartitionTree& tree, const Assembly& as,
                                    const std::vector<PartAppearance>& look, const OrbitCamera& camera, float width,
                                    float height, bool withNames) {
  std::vector<ScreenLabel> out;
  for (std::size_t k = 0; k < plan.sequence.size(); ++k) {
    const int x = plan.sequence[k].partition;
    std::string text = std::to_string(k + 1);
    if (withNames) text += "  " + partitionName(tree, as, x, 2);
    placeLabel(as, tree.node(x).parts, look, camera, width, height, std::move(text), out);
  }
  return out;
}

}  // namespace dismantle::ui

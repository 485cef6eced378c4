#include "ui/plan/action_arrows.h"

#include <algorithm>

#include "ui/plan/action_text.h"

namespace dismantle::ui {
namespace {

Eigen::Vector3f f(const Vec3& v) { return v.cast<float>(); }

// Distance from the box centre to its surface along unit u (the box's support in direction u).
double support(const Aabb& box, const Vec3& u) { return 0.5 * (box.hi - box.lo).cwiseProduct(u.cwiseAbs()).sum(); }

void arrow(OverlayRenderer& o, const Vec3& from, const Vec3& to, const ArrowStyle& s) {
  if ((to - from).norm() < 1e-12) return;
  o.addArrow(f(from), f(to), s.radius, s.colour);
}

}  // namespace

void addActionArrows(OverlayRenderer& overlay, const Aabb& box, const ChosenAction& a, double delta,
                     const ArrowStyle& style) {
  if (box.empty()) return;
  const Vec3 c = box.center();
  switch (a.type) {
    case ActionType::Singular: {
      const Vec3 u = (a.sampleDir.squaredNorm() > 0 ? a.sampleDir : a.dir).normalized();
      const double s = support(box, u);
      arrow(overlay, c + u * s, c + u * (s + style.outLength), style);
      break;
    }
    case ActionType::Dual: {
      const Vec3 p = a.primary.normalized(), q = a.secondary.normalized();
      const double first = std::max(0, a.stop) * delta;  // the chosen stop
      const double sp = support(box, p);
      arrow(overlay, c + p * sp, c + p * (sp + first), style);
      const Vec3 moved = c + p * first;
      const double sq = support(box, q);
      arrow(overlay, moved + q * sq, moved + q * (sq + style.outLength), style);
      break;
    }
    case ActionType::Extended: {
      Vec3 at = c;
      for (std::size_t k = 0; k < a.legs.size(); ++k) {
        const bool last = k + 1 == a.legs.size();
        const Vec3 leg = last ? Vec3(a.legs[k].normalized() * style.outLength) : a.legs[k];
        arrow(overlay, at, at + leg, style);
        at += leg;
      }
      break;
    }
  }
}

ChosenAction designatedMotion(const Designation& d, const PlanSession& session) {
  ChosenAction a;
  a.type = d.key.type;
  a.key = d.key;
  if (a.type == ActionType::Singular) {
    a.dir = keyDirection(d.key, 0).normalized();
    a.sample = d.sample.value_or(-1);
    a.sampleDir = d.sample ? session.planner().index().sampleDir(a.dir, *d.sample) : a.dir;
  } else if (a.type == ActionType::Dual) {
    a.primary = keyDirection(d.key, 0).normalized();
    a.secondary = keyDirection(d.key, 1).normalized();
    a.stop = d.stop.value_or(0);
  }
  return a;
}

void addPlanArrows(OverlayRenderer& overlay, PlanSession& session, const std::vector<int>& selected,
                   const std::vector<Vec3>& partOffset) {
  const PartitionTree& t = session.planner().tree();
  const double L = std::max(session.assembly().diameter, 1e-9), delta = session.info().delta;
  const auto boxOf = [&](int x) {
    Aabb box;
    for (int q : t.node(x).parts) {
      const Vec3 off = partOffset.empty() ? Vec3::Zero() : partOffset[std::size_t(q)];
      box.extend(session.assembly().partBox(q).translated(off));
    }
    return box;
  };
  const ArrowStyle designated{float(0.004 * L), float(0.12 * L), {1.0f, 0.62f, 0.18f, 1}};
  const ArrowStyle chosen{float(0.005 * L), float(0.15 * L), {1.0f, 0.86f, 0.25f, 1}};
  // A small partition gets an arrow per part: from the centre of a wide partition's box the
  // arrow would start inside whatever sits between its parts.
  auto draw = [&](int x, const ChosenAction& a, const ArrowStyle& style) {
    const auto& parts = t.node(x).parts;
    if (parts.size() > 8) {
      addActionArrows(overlay, boxOf(x), a, delta, style);
      return;
    }
    for (int q : parts) {
      const Vec3 off = partOffset.empty() ? Vec3::Zero() : partOffset[std::size_t(q)];
      addActionArrows(overlay, session.assembly().partBox(q).translated(off), a, delta, style);
    }
  };
  for (const PartitionNode& n : t.nodes()) {
    if (!n.alive || !n.designated || std::find(selected.begin(), selected.end(), n.id) != selected.end()) continue;
    const SequenceStep* step = session.stepOf(n.id);
    draw(n.id, step ? step->action : designatedMotion(*n.designated, session), designated);
  }
  for (int x : selected) {
    if (!t.valid(x) || x == PartitionTree::kRoot) continue;
    if (const SequenceStep* step = session.stepOf(x))
      draw(x, step->action, chosen);
    else if (const auto& d = t.node(x).designated)
      draw(x, designatedMotion(*d, session), chosen);
  }
}

}  // namespace dismantle::ui

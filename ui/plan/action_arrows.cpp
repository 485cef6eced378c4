#include "ui/plan/action_arrows.h"

#include <algorithm>
#include <optional>

#include "ui/plan/action_text.h"
#include "ui/plan/stop_runs.h"

namespace dismantle::ui {
namespace {

Eigen::Vector3f f(const Vec3& v) { return v.cast<float>(); }

// Distance from the box centre to its surface along unit u (the box's support in direction u).
double support(const Aabb& box, const Vec3& u) { return 0.5 * (box.hi - box.lo).cwiseProduct(u.cwiseAbs()).sum(); }

void arrow(OverlayRenderer& o, const Vec3& from, const Vec3& to, const ArrowStyle& s) {
  if ((to - from).norm() < 1e-12) return;
  o.addArrow(f(from), f(to), s.radius, s.colour);
}

const Eigen::Vector4f kFreeStop{0.20f, 0.90f, 0.30f, 1}, kBlockedStop{0.80f, 0.22f, 0.18f, 1};

// Stop k of a dual chain lies k·Δ along the primary direction from `start`; a run covers its
// stops' half-steps on both sides, so a single free stop still shows.
void stopMarks(OverlayRenderer& o, const Vec3& start, const Vec3& p, double delta, const std::vector<StopState>& stops,
               const ArrowStyle& s) {
  for (const StopRun& r : stopRuns(stops)) {
    if (r.state == StopState::Unreachable) continue;
    const Vec3 a = start + p * (std::max(0.0, r.first - 0.5) * delta), b = start + p * ((r.last + 0.5) * delta);
    const bool free = r.state == StopState::Free;
    o.addTube(f(a), f(b), s.radius * (free ? 1.9f : 0.6f), free ? kFreeStop : kBlockedStop);
  }
}

}  // namespace

void addActionArrows(OverlayRenderer& overlay, const Aabb& box, const ChosenAction& a, double delta,
                     const ArrowStyle& style, const std::vector<StopState>* stops) {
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
      if (stops) stopMarks(overlay, c + p * sp, p, delta, *stops, style);
      const Vec3 moved = c + p * first;
      const double sq = support(box, q);
      arrow(overlay, moved + q * sq, moved + q * (sq + style.outLength), style);
      break;
    }
    case ActionType::Extended: {
      // The polyline the partition's centre follows: tubes with a ball at every joint, so bends
      // read as a path rather than a chain of unrelated arrows; the last leg goes on (an arrow).
      Vec3 at = c;
      overlay.addSphere(f(at), style.radius * 1.8f, style.colour);
      for (std::size_t k = 0; k < a.legs.size(); ++k) {
        if (k + 1 == a.legs.size()) {
          arrow(overlay, at, at + a.legs[k].normalized() * style.outLength, style);
          break;
        }
        overlay.addTube(f(at), f(at + a.legs[k]), style.radius, style.colour);
        at += a.legs[k];
        overlay.addSphere(f(at), style.radius * 1.8f, style.colour);
      }
      break;
    }
  }
}

ChosenAction extendedMotion(const PartitionNode& node) {
  ChosenAction a;
  a.type = ActionType::Extended;
  a.key = extendedKey();
  a.legs = node.extendedLegs.value_or(std::vector<Vec3>{});
  return a;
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
                   const std::vector<Vec3>& partOffset, int focus) {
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
  auto draw = [&](int x, const ChosenAction& a, const ArrowStyle& style, const std::vector<StopState>* stops) {
    const auto& parts = t.node(x).parts;
    if (parts.size() > 8) {
      addActionArrows(overlay, boxOf(x), a, delta, style, stops);
      return;
    }
    for (int q : parts) {
      const Vec3 off = partOffset.empty() ? Vec3::Zero() : partOffset[std::size_t(q)];
      addActionArrows(overlay, session.assembly().partBox(q).translated(off), a, delta, style, stops);
    }
  };
  // What the partition's arrows show: the plan's motion, else the extended motion or designation.
  auto motionOf = [&](int x) -> std::optional<ChosenAction> {
    if (const SequenceStep* step = session.stepOf(x)) return step->action;
    const PartitionNode& n = t.node(x);
    if (n.extendedLegs && !n.extendedLegs->empty()) return extendedMotion(n);
    if (n.designated) return designatedMotion(*n.designated, session);
    return std::nullopt;
  };
  // Outside the focus partition the parts are context only: their arrows would be clutter.
  auto inFocus = [&](int x) {
    for (int y = x; y >= 0; y = t.node(y).parent)
      if (y == focus) return true;
    return false;
  };
  for (const PartitionNode& n : t.nodes()) {
    if (!n.alive || !(n.designated || n.extendedLegs) || !inFocus(n.id)) continue;
    if (std::find(selected.begin(), selected.end(), n.id) != selected.end()) continue;
    if (const auto a = motionOf(n.id)) draw(n.id, *a, designated, nullptr);
  }
  for (int x : selected) {
    if (!t.valid(x) || x == PartitionTree::kRoot) continue;
    const auto a = motionOf(x);
    if (!a) continue;
    // Free stops when the plan removes it (they contain the stop it chose), else in place.
    std::vector<StopState> stops;
    if (a->type == ActionType::Dual) {
      if (session.stepOf(x)) stops = session.dualStopsWhenRemoved(x, a->key);
      if (stops.empty()) stops = session.dualStops(x, a->key);
    }
    draw(x, *a, chosen, stops.empty() ? nullptr : &stops);
  }
}

}  // namespace dismantle::ui

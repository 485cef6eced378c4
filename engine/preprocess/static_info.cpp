#include "engine/preprocess/static_info.h"

namespace dismantle {
namespace {

template <class T, class Eq>
bool sameList(const std::vector<T>& x, const std::vector<T>& y, Eq eq) {
  if (x.size() != y.size()) return false;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!eq(x[i], y[i])) return false;
  return true;
}

bool sameStops(const std::vector<StopRange>& x, const std::vector<StopRange>& y) {
  return sameList(x, y, [](const StopRange& a, const StopRange& b) { return a.first == b.first && a.last == b.last; });
}

}  // namespace

bool sameRelations(const PartActions& x, const PartActions& y) {
  return x.directions == y.directions &&
         sameList(x.singular, y.singular,
                  [](const SingularAction& a, const SingularAction& b) {
                    return a.dir == b.dir && sameList(a.blockers, b.blockers, [](const auto& u, const auto& v) {
                             return u.part == v.part && u.mask == v.mask;
                           });
                  }) &&
         sameList(x.dual, y.dual, [](const DualAction& a, const DualAction& b) {
           return a.primary == b.primary && a.secondary == b.secondary &&
                  sameList(a.primaryBlockers, b.primaryBlockers,
                           [](const auto& u, const auto& v) {
                             return u.part == v.part && u.firstBlockedStop == v.firstBlockedStop;
                           }) &&
                  sameList(a.secondaryBlockers, b.secondaryBlockers,
                           [](const auto& u, const auto& v) { return u.part == v.part && sameStops(u.stops, v.stops); });
         });
}

bool sameRelations(const std::vector<PartActions>& x, const std::vector<PartActions>& y) {
  return sameList(x, y, [](const PartActions& a, const PartActions& b) { return sameRelations(a, b); });
}

}  // namespace dismantle

#include "engine/plan/constellations.h"

#include <algorithm>

namespace dismantle {

std::vector<std::vector<int>> constellationCopies(const Assembly& as, const std::vector<int>& parts) {
  std::vector<std::vector<int>> copies;
  if (parts.empty()) return copies;
  const double tol = 1e-6 * std::max(as.diameter, 1e-12);
  std::vector<char> taken(as.parts.size(), 0);
  for (int p : parts) taken[std::size_t(p)] = 1;
  const Part& anchor = as.parts[std::size_t(parts[0])];
  for (int candidate : as.groups[std::size_t(anchor.group)].members) {
    if (taken[std::size_t(candidate)]) continue;
    const Vec3 shift = as.parts[std::size_t(candidate)].offset - anchor.offset;
    std::vector<int> copy;
    for (int t : parts) {
      const Part& tp = as.parts[std::size_t(t)];
      const Vec3 want = tp.offset + shift;
      int found = -1;
      for (int q : as.groups[std::size_t(tp.group)].members)
        if (!taken[std::size_t(q)] && std::find(copy.begin(), copy.end(), q) == copy.end() &&
            (as.parts[std::size_t(q)].offset - want).cwiseAbs().maxCoeff() <= tol) {
          found = q;
          break;
        }
      if (found < 0) break;
      copy.push_back(found);
    }
    if (copy.size() != parts.size()) continue;
    for (int q : copy) taken[std::size_t(q)] = 1;
    copies.push_back(std::move(copy));
  }
  return copies;
}

}  // namespace dismantle

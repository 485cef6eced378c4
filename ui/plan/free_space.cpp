#include "ui/plan/free_space.h"

#include <algorithm>
#include <cmath>

namespace dismantle::ui {

FreeSpace::FreeSpace(float width, float height, const std::vector<Eigen::Vector4f>& taken)
    : width_(width),
      height_(height),
      cols_(std::max(1, int(std::ceil(width / kCell)))),
      rows_(std::max(1, int(std::ceil(height / kCell)))),
      sum_(std::size_t(cols_ + 1) * std::size_t(rows_ + 1), 0) {
  // Mark each rectangle's cells with +1/−1 at its corners (a 2D difference array), then two
  // passes of prefix sums give each cell's count and a third their sums over rectangles.
  std::vector<int> diff(std::size_t(cols_ + 1) * std::size_t(rows_ + 1), 0);
  auto d = [&](int c, int r) -> int& { return diff[std::size_t(r) * std::size_t(cols_ + 1) + std::size_t(c)]; };
  for (const Eigen::Vector4f& t : taken) {
    const int c0 = std::clamp(int(std::floor(t[0] / kCell)), 0, cols_), c1 = std::clamp(int(std::ceil(t[2] / kCell)), 0, cols_);
    const int r0 = std::clamp(int(std::floor(t[1] / kCell)), 0, rows_), r1 = std::clamp(int(std::ceil(t[3] / kCell)), 0, rows_);
    if (c0 >= c1 || r0 >= r1) continue;
    ++d(c0, r0), --d(c1, r0), --d(c0, r1), ++d(c1, r1);
  }
  for (int r = 0; r < rows_; ++r)
    for (int c = 0; c < cols_; ++c) {
      int& v = d(c, r);
      if (c > 0) v += d(c - 1, r);
      if (r > 0) v += d(c, r - 1);
      if (c > 0 && r > 0) v -= d(c - 1, r - 1);
    }
  // sum_(c, r): taken cells in columns < c and rows < r.
  for (int r = 1; r <= rows_; ++r)
    for (int c = 1; c <= cols_; ++c)
      sum_[std::size_t(r) * std::size_t(cols_ + 1) + std::size_t(c)] =
          (d(c - 1, r - 1) > 0) + at(c - 1, r) + at(c, r - 1) - at(c - 1, r - 1);
}

bool FreeSpace::free(const Eigen::Vector4f& r) const {
  if (r[0] < 0 || r[1] < 0 || r[2] > width_ || r[3] > height_ || !(r[0] < r[2]) || !(r[1] < r[3])) return false;
  // The cells the rectangle touches.
  const int c0 = std::clamp(int(std::floor(r[0] / kCell)), 0, cols_), c1 = std::clamp(int(std::ceil(r[2] / kCell)), 0, cols_);
  const int r0 = std::clamp(int(std::floor(r[1] / kCell)), 0, rows_), r1 = std::clamp(int(std::ceil(r[3] / kCell)), 0, rows_);
  return at(c1, r1) - at(c0, r1) - at(c1, r0) + at(c0, r0) == 0;
}

}  // namespace dismantle::ui

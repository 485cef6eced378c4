#pragma once
// Where a picture leaves room for a balloon (balloon_layout.h, issue 21 point 9: balloons over the
// model's edge when it fills the view): the image in cells of a few pixels, a cell taken when a
// rectangle of what is drawn touches it, with prefix sums so that whether a balloon's rectangle
// is free is a question of four lookups whatever its size (the workbench places its balloons
// every frame, trying many places when the drawing fills its view).
#include <Eigen/Core>
#include <vector>

namespace dismantle::ui {

class FreeSpace {
 public:
  // `taken`: rectangles (x0, y0, x1, y1) in pixels of a width × height image, x right, y down.
  FreeSpace(float width, float height, const std::vector<Eigen::Vector4f>& taken);
  // Inside the image and over no cell a taken rectangle touches (so over none of them).
  bool free(const Eigen::Vector4f& r) const;
  float width() const { return width_; }
  float height() const { return height_; }

  // Pixels: a free rectangle may be refused where it comes within two cells of a taken one.
  static constexpr float kCell = 4.0f;

 private:
  float width_, height_;
  int cols_, rows_;
  std::vector<int> sum_;  // (cols_ + 1) × (rows_ + 1): taken cells above and left of each corner
  int at(int c, int r) const { return sum_[std::size_t(r) * std::size_t(cols_ + 1) + std::size_t(c)]; }
};

}  // namespace dismantle::ui

#include "samples/builders/cell_solid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>

#include "samples/builders/primitives.h"

namespace dismantle::samples {
namespace {

constexpr double kPi = 3.14159265358979323846;
using Vec2 = Eigen::Vector2d;

std::vector<double> uniqueSorted(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }), v.end());
  return v;
}

int findLine(const std::vector<double>& lines, double x) {
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (std::abs(lines[i] - x) < 1e-9) return static_cast<int>(i);
  return -1;
}

// The n points where rays at angles 2*pi*i/n leave the square [-h, h]^2. Computed from one
// octant's tangents with signs and swaps, so mirrored cells get bit-identical coordinates.
std::vector<Vec2> squareRayPoints(double h, int n) {
  const int q = n / 8;
  std::vector<double> u(static_cast<std::size_t>(q) + 1);
  for (int m = 0; m <= q; ++m) u[m] = m == q ? h : snap(h * std::tan(m * 2.0 * kPi / n));
  std::vector<Vec2> pts;
  for (int i = 0; i < n; ++i) {
    const int o = i / q, j = i % q;
    const double a = u[j], b = u[q - j];
    switch (o) {
      case 0: pts.emplace_back(h, a); break;
      case 1: pts.emplace_back(b, h); break;
      case 2: pts.emplace_back(-a, h); break;
      case 3: pts.emplace_back(-h, b); break;
      case 4: pts.emplace_back(-h, -a); break;
      case 5: pts.emplace_back(-b, -h); break;
      case 6: pts.emplace_back(a, -h); break;
      default: pts.emplace_back(h, -b); break;
    }
  }
  return pts;
}

enum class Kind { Empty, Solid, Hole };

class Builder {
 public:
  explicit Builder(const CellSolidSpec& s) : spec_(s) {}

  Mesh build() {
    if (spec_.holeSegments % 8 != 0) throw std::logic_error("cellSolid: hole segments must be a multiple of 8");
    makeGrid();
    classify();
    makeSegments();
    emitHorizontal();
    emitWalls();
    orientOutward(mesh_);
    return std::move(mesh_);
  }

 private:
  const CellSolidSpec& spec_;
  std::vector<double> xs_, ys_, zs_;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<Kind> kind_;
  std::vector<int> holeOf_;       // per cell: index into spec_.holes, or -1
  std::vector<int> holeColumn_;   // per (i, j): the hole (any slab) whose square this cell is, or -1
  std::map<std::array<int, 3>, std::vector<Vec2>> segPts_;  // {axis, i, j}: interior points, ascending
  std::map<std::array<long long, 3>, std::uint32_t> index_;
  Mesh mesh_;

  int cell(int i, int j, int k) const { return (k * ny_ + j) * nx_ + i; }
  Kind kindAt(int i, int j, int k) const {
    if (i < 0 || j < 0 || k < 0 || i >= nx_ || j >= ny_ || k >= nz_) return Kind::Empty;
    return kind_[cell(i, j, k)];
  }

  void makeGrid() {
    std::vector<double> xs, ys, zs;
    for (const auto& b : spec_.boxes) {
      xs.insert(xs.end(), {b.lo.x(), b.hi.x()});
      ys.insert(ys.end(), {b.lo.y(), b.hi.y()});
      zs.insert(zs.end(), {b.lo.z(), b.hi.z()});
    }
    const double h = spec_.holeCell;
    for (const auto& hole : spec_.holes) {
      if (!(hole.r < h)) throw std::logic_error("cellSolid: hole radius must be below the hole cell half-size");
      xs.insert(xs.end(), {hole.cx - h, hole.cx + h});
      ys.insert(ys.end(), {hole.cy - h, hole.cy + h});
      zs.insert(zs.end(), {hole.z0, hole.z1});
    }
    xs_ = uniqueSorted(xs), ys_ = uniqueSorted(ys), zs_ = uniqueSorted(zs);
    nx_ = static_cast<int>(xs_.size()) - 1, ny_ = static_cast<int>(ys_.size()) - 1, nz_ = static_cast<int>(zs_.size()) - 1;
  }

  void classify() {
    kind_.assign(static_cast<std::size_t>(nx_ * ny_ * nz_), Kind::Empty);
    holeOf_.assign(kind_.size(), -1);
    holeColumn_.assign(static_cast<std::size_t>(nx_ * ny_), -1);
    const double h = spec_.holeCell;
    for (std::size_t hi = 0; hi < spec_.holes.size(); ++hi) {
      const auto& hole = spec_.holes[hi];
      const int i = findLine(xs_, hole.cx - h), j = findLine(ys_, hole.cy - h);
      if (i < 0 || j < 0 || i + 1 > nx_ || j + 1 > ny_ || std::abs(xs_[i + 1] - (hole.cx + h)) > 1e-9 ||
          std::abs(ys_[j + 1] - (hole.cy + h)) > 1e-9)
        throw std::logic_error("cellSolid: a grid line crosses the cell of a hole");
      const int prev = holeColumn_[j * nx_ + i];
      if (prev >= 0 && spec_.holes[prev].r != hole.r)
        throw std::logic_error("cellSolid: holes of different radius in one cell column");
      holeColumn_[j * nx_ + i] = static_cast<int>(hi);
    }
    for (int k = 0; k < nz_; ++k)
      for (int j = 0; j < ny_; ++j)
        for (int i = 0; i < nx_; ++i) {
          const Vec3 c(0.5 * (xs_[i] + xs_[i + 1]), 0.5 * (ys_[j] + ys_[j + 1]), 0.5 * (zs_[k] + zs_[k + 1]));
          bool filled = false;
          for (const auto& b : spec_.boxes)
            filled = filled || ((c.array() > b.lo.array()).all() && (c.array() < b.hi.array()).all());
          if (!filled) continue;
          kind_[cell(i, j, k)] = Kind::Solid;
          for (std::size_t hi = 0; hi < spec_.holes.size(); ++hi) {
            const auto& hole = spec_.holes[hi];
            if (std::abs(c.x() - hole.cx) < 1e-9 && std::abs(c.y() - hole.cy) < 1e-9 && c.z() > hole.z0 && c.z() < hole.z1) {
              kind_[cell(i, j, k)] = Kind::Hole;
              holeOf_[cell(i, j, k)] = static_cast<int>(hi);
            }
          }
        }
  }

  std::vector<Vec2> holeSquare(int hole) const {
    std::vector<Vec2> pts = squareRayPoints(spec_.holeCell, spec_.holeSegments);
    for (Vec2& p : pts) p += Vec2(spec_.holes[hole].cx, spec_.holes[hole].cy);
    return pts;
  }

  void setSegment(std::array<int, 3> key, std::vector<Vec2> pts) {
    auto [it, inserted] = segPts_.try_emplace(key, pts);
    if (!inserted && it->second != pts) throw std::logic_error("cellSolid: neighbouring hole cells disagree on a side");
  }

  // Interior points of the four sides of every hole cell; axis 0 = along x at y = ys[j].
  void makeSegments() {
    const double h = spec_.holeCell;
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i) {
        const int hole = holeColumn_[j * nx_ + i];
        if (hole < 0) continue;
        const Vec2 c(spec_.holes[hole].cx, spec_.holes[hole].cy);
        std::vector<Vec2> bottom, top, left, right;
        for (const Vec2& p : holeSquare(hole)) {
          const Vec2 l = p - c;
          const bool cx = std::abs(std::abs(l.x()) - h) < 1e-12, cy = std::abs(std::abs(l.y()) - h) < 1e-12;
          if (cx && cy) continue;  // corner: a grid node
          if (cy) (l.y() < 0 ? bottom : top).push_back(p);
          if (cx) (l.x() < 0 ? left : right).push_back(p);
        }
        auto byX = [](const Vec2& a, const Vec2& b) { return a.x() < b.x(); };
        auto byY = [](const Vec2& a, const Vec2& b) { return a.y() < b.y(); };
        std::sort(bottom.begin(), bottom.end(), byX), std::sort(top.begin(), top.end(), byX);
        std::sort(left.begin(), left.end(), byY), std::sort(right.begin(), right.end(), byY);
        setSegment({0, i, j}, bottom), setSegment({0, i, j + 1}, top);
        setSegment({1, i, j}, left), setSegment({1, i + 1, j}, right);
      }
  }

  std::vector<Vec2> segment(int axis, int i, int j) const {
    auto it = segPts_.find({axis, i, j});
    return it == segPts_.end() ? std::vector<Vec2>{} : it->second;
  }

  // Boundary of cell (i, j), counter-clockwise from its (lo, lo) corner.
  std::vector<Vec2> cellBoundary(int i, int j) const {
    std::vector<Vec2> b;
    b.emplace_back(xs_[i], ys_[j]);
    for (const Vec2& p : segment(0, i, j)) b.push_back(p);
    b.emplace_back(xs_[i + 1], ys_[j]);
    for (const Vec2& p : segment(1, i + 1, j)) b.push_back(p);
    b.emplace_back(xs_[i + 1], ys_[j + 1]);
    auto top = segment(0, i, j + 1);
    for (auto it = top.rbegin(); it != top.rend(); ++it) b.push_back(*it);
    b.emplace_back(xs_[i], ys_[j + 1]);
    auto left = segment(1, i, j);
    for (auto it = left.rbegin(); it != left.rend(); ++it) b.push_back(*it);
    return b;
  }

  std::vector<Vec2> holeCircle(int hole) const {
    const auto& hl = spec_.holes[hole];
    std::vector<Vec2> pts;
    for (const Vec3& p : circleRing(hl.r, 0, spec_.holeSegments)) pts.emplace_back(hl.cx + p.x(), hl.cy + p.y());
    return pts;
  }

  std::uint32_t vertex(const Vec2& p, double z) {
    const Vec3 v = snap(Vec3(p.x(), p.y(), z));
    const std::array<long long, 3> key{std::llround(v.x() / kGrid), std::llround(v.y() / kGrid), std::llround(v.z() / kGrid)};
    auto [it, inserted] = index_.try_emplace(key, static_cast<std::uint32_t>(mesh_.vertices.size()));
    if (inserted) mesh_.vertices.push_back(v);
    return it->second;
  }
  void tri(std::uint32_t a, std::uint32_t b, std::uint32_t c) { mesh_.triangles.push_back({a, b, c}); }
  void quad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) { tri(a, b, c), tri(a, c, d); }

  void fan(const Vec2& centre, const std::vector<Vec2>& ring, double z, bool up) {
    const std::uint32_t c = vertex(centre, z);
    for (std::size_t a = 0; a < ring.size(); ++a) {
      const std::uint32_t p = vertex(ring[a], z), q = vertex(ring[(a + 1) % ring.size()], z);
      up ? tri(c, p, q) : tri(c, q, p);
    }
  }
  void annulus(const std::vector<Vec2>& outer, const std::vector<Vec2>& inner, double z, bool up) {
    for (std::size_t a = 0; a < outer.size(); ++a) {
      const std::size_t b = (a + 1) % outer.size();
      const std::uint32_t o0 = vertex(outer[a], z), o1 = vertex(outer[b], z), i0 = vertex(inner[a], z), i1 = vertex(inner[b], z);
      up ? quad(o0, o1, i1, i0) : quad(o0, i0, i1, o1);
    }
  }

  void emitHorizontal() {
    for (int k = 0; k <= nz_; ++k)
      for (int j = 0; j < ny_; ++j)
        for (int i = 0; i < nx_; ++i) {
          const Kind below = kindAt(i, j, k - 1), above = kindAt(i, j, k);
          if (below == above && below != Kind::Hole) continue;
          const double z = zs_[k];
          const Vec2 centre(0.5 * (xs_[i] + xs_[i + 1]), 0.5 * (ys_[j] + ys_[j + 1]));
          if (below == Kind::Hole && above == Kind::Hole) {
            if (spec_.holes[holeOf_[cell(i, j, k - 1)]].r != spec_.holes[holeOf_[cell(i, j, k)]].r)
              throw std::logic_error("cellSolid: holes of different radius stacked");
            continue;
          }
          const bool up = below != Kind::Empty && (above == Kind::Empty || (below == Kind::Solid && above == Kind::Hole));
          if (below == Kind::Empty || above == Kind::Empty) {
            const Kind solid = below == Kind::Empty ? above : below;
            if (solid == Kind::Solid) {
              fan(centre, cellBoundary(i, j), z, up);
            } else {
              const int hole = holeOf_[cell(i, j, below == Kind::Empty ? k : k - 1)];
              annulus(holeSquare(hole), holeCircle(hole), z, up);
            }
          } else {  // solid against a hole: the hole's floor (up) or ceiling (down)
            const int hole = holeOf_[cell(i, j, below == Kind::Hole ? k - 1 : k)];
            fan(centre, holeCircle(hole), z, up);
          }
        }
  }

  void wall(const std::vector<Vec2>& side, double z0, double z1) {
    for (std::size_t a = 0; a + 1 < side.size(); ++a)
      quad(vertex(side[a], z0), vertex(side[a + 1], z0), vertex(side[a + 1], z1), vertex(side[a], z1));
  }

  void emitWalls() {
    for (int k = 0; k < nz_; ++k)
      for (int j = 0; j < ny_; ++j)
        for (int i = 0; i < nx_; ++i) {
          const Kind here = kindAt(i, j, k);
          if (here == Kind::Empty) continue;
          const double z0 = zs_[k], z1 = zs_[k + 1];
          const std::vector<Vec2> b = cellBoundary(i, j);
          // Split the CCW boundary into its four sides (corner to corner).
          std::array<std::size_t, 5> corner{};
          std::size_t c = 0;
          for (std::size_t a = 0; a < b.size() && c < 4; ++a)
            if ((std::abs(b[a].x() - xs_[i]) < 1e-12 || std::abs(b[a].x() - xs_[i + 1]) < 1e-12) &&
                (std::abs(b[a].y() - ys_[j]) < 1e-12 || std::abs(b[a].y() - ys_[j + 1]) < 1e-12))
              corner[c++] = a;
          corner[4] = b.size();
          const std::array<std::array<int, 2>, 4> neighbour{{{0, -1}, {1, 0}, {0, 1}, {-1, 0}}};
          for (int s = 0; s < 4; ++s) {
            if (kindAt(i + neighbour[s][0], j + neighbour[s][1], k) != Kind::Empty) continue;
            std::vector<Vec2> side(b.begin() + static_cast<long>(corner[s]), b.begin() + static_cast<long>(corner[s + 1]));
            side.push_back(b[corner[s + 1] % b.size()]);
            wall(side, z0, z1);
          }
          if (here == Kind::Hole) {
            const std::vector<Vec2> q = holeCircle(holeOf_[cell(i, j, k)]);
            for (std::size_t a = 0; a < q.size(); ++a) {
              const std::size_t n = (a + 1) % q.size();
              quad(vertex(q[n], z0), vertex(q[a], z0), vertex(q[a], z1), vertex(q[n], z1));
            }
          }
        }
  }
};

}  // namespace

Mesh cellSolid(const CellSolidSpec& spec) { return Builder(spec).build(); }

Mesh box(const Vec3& lo, const Vec3& hi) {
  CellSolidSpec s;
  s.boxes.push_back({lo, hi});
  return cellSolid(s);
}

Mesh plateWithHoles(const Vec3& lo, const Vec3& hi, const std::vector<PlateHole>& holes, double holeCell, int n) {
  CellSolidSpec s;
  s.boxes.push_back({lo, hi});
  s.holeCell = holeCell;
  s.holeSegments = n;
  for (const PlateHole& h : holes) s.holes.push_back({h.cx, h.cy, h.r, lo.z(), hi.z()});
  return cellSolid(s);
}

}  // namespace dismantle::samples

#include "engine/preprocess/sections.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/Geometry>

namespace dismantle {
namespace {

constexpr int kWall = -2, kUnset = -1;

// The voxel grid over BB0: cells of side h, kSectionCells along the longest side.
struct Grid {
  Vec3 lo = Vec3::Zero();
  double h = 1;
  int n[3] = {1, 1, 1};

  explicit Grid(const Aabb& box) {
    const Vec3 ext = box.hi - box.lo;
    const double longest = std::max({ext.x(), ext.y(), ext.z()});
    h = longest > 0 ? longest / kSectionCells : 1.0;
    lo = box.lo;
    for (int a = 0; a < 3; ++a) n[a] = std::clamp(static_cast<int>(std::ceil(ext[a] / h)), 1, kSectionCells);
  }
  long size() const { return long(n[0]) * n[1] * n[2]; }
  long index(int i, int j, int k) const { return (long(k) * n[1] + j) * n[0] + i; }
  long cellOf(const Vec3& p) const {
    int c[3];
    for (int a = 0; a < 3; ++a) c[a] = std::clamp(static_cast<int>(std::floor((p[a] - lo[a]) / h)), 0, n[a] - 1);
    return index(c[0], c[1], c[2]);
  }
  void coords(long id, int c[3]) const {
    c[0] = static_cast<int>(id % n[0]);
    c[1] = static_cast<int>((id / n[0]) % n[1]);
    c[2] = static_cast<int>(id / (long(n[0]) * n[1]));
  }
};

// Calls f(point) for points of triangle abc no farther than about `step` from any point of it:
// rows parallel to its longest edge, so a long thin triangle costs its area, not its length².
template <class F>
void sampleTriangle(Vec3 a, Vec3 b, Vec3 c, double step, F&& f) {
  const double ab = (b - a).squaredNorm(), bc = (c - b).squaredNorm(), ca = (a - c).squaredNorm();
  if (bc >= ab && bc >= ca) std::swap(a, c);  // longest edge becomes ab
  else if (ca >= ab && ca >= bc) std::swap(b, c);
  const double edge = (b - a).norm();
  const double height = edge > 0 ? (b - a).cross(c - a).norm() / edge : (c - a).norm();
  const int rows = std::max(1, static_cast<int>(std::ceil(height / step)));
  for (int r = 0; r <= rows; ++r) {
    const double v = double(r) / rows;
    const Vec3 p = a + v * (c - a), q = b + v * (c - b);  // the row, of length (1 − v)·|ab|
    const int cols = std::max(1, static_cast<int>(std::ceil((1 - v) * edge / step)));
    for (int s = 0; s <= cols; ++s) f(p + (double(s) / cols) * (q - p));
  }
}

template <class F>
void samplePart(const Assembly& as, int part, double step, F&& f) {
  const Mesh m = as.worldMesh(part);
  for (const Tri& t : m.triangles) sampleTriangle(m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]], step, f);
}

struct UnionFind {
  std::vector<int> up;
  explicit UnionFind(int n) : up(n) { std::iota(up.begin(), up.end(), 0); }
  int find(int x) {
    while (up[x] != x) x = up[x] = up[up[x]];
    return x;
  }
  void join(int a, int b) { up[find(a)] = find(b); }
};

}  // namespace

Sections separatorSections(const Assembly& as, const std::vector<bool>& separator,
                           const std::vector<std::pair<int, int>>& contacts) {
  const int np = static_cast<int>(as.parts.size());
  Sections out;
  out.ofPart.assign(np, 0);
  bool any = false;
  for (int p = 0; p < np; ++p)
    if (p < static_cast<int>(separator.size()) && separator[p]) out.ofPart[p] = -1, any = true;
  out.count = np > 0 ? 1 : 0;
  if (!any) return out;

  // Walls: every cell a separator's surface passes through.
  const Grid g(as.bbox);
  std::vector<int> label(static_cast<std::size_t>(g.size()), kUnset);
  for (int p = 0; p < np; ++p)
    if (out.ofPart[p] < 0) samplePart(as, p, g.h / 3, [&](const Vec3& x) { label[g.cellOf(x)] = kWall; });

  // Free space: 6-connected regions, flooded inside BB0 only.
  int regions = 0;
  std::vector<long> queue;
  for (long start = 0; start < g.size(); ++start) {
    if (label[start] != kUnset) continue;
    label[start] = regions;
    queue.assign(1, start);
    for (std::size_t q = 0; q < queue.size(); ++q) {
      int c[3];
      g.coords(queue[q], c);
      for (int a = 0; a < 3; ++a)
        for (int d : {-1, 1}) {
          int e[3] = {c[0], c[1], c[2]};
          e[a] += d;
          if (e[a] < 0 || e[a] >= g.n[a]) continue;
          const long id = g.index(e[0], e[1], e[2]);
          if (label[id] != kUnset) continue;
          label[id] = regions;
          queue.push_back(id);
        }
    }
    ++regions;
  }

  // Parts join the regions their surfaces pass through (those lying in wall cells only, e.g. a
  // gasket on a separator, the regions next to them), and parts in contact join each other.
  UnionFind uf(regions + np);
  std::vector<int> stamp(static_cast<std::size_t>(g.size()), -1);
  for (int p = 0; p < np; ++p) {
    if (out.ofPart[p] < 0) continue;
    std::vector<long> walls;
    bool joined = false;
    samplePart(as, p, g.h / 2, [&](const Vec3& x) {
      const long id = g.cellOf(x);
      if (stamp[id] == p) return;
      stamp[id] = p;
      if (label[id] >= 0) {
        uf.join(regions + p, label[id]);
        joined = true;
      } else {
        walls.push_back(id);
      }
    });
    for (std::size_t w = 0; !joined && w < walls.size(); ++w) {
      int c[3];
      g.coords(walls[w], c);
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int e[3] = {c[0] + dx, c[1] + dy, c[2] + dz};
            if (e[0] < 0 || e[1] < 0 || e[2] < 0 || e[0] >= g.n[0] || e[1] >= g.n[1] || e[2] >= g.n[2]) continue;
            const int l = label[g.index(e[0], e[1], e[2])];
            if (l >= 0) uf.join(regions + p, l), joined = true;
          }
    }
  }
  for (const auto& [i, j] : contacts)
    if (i >= 0 && j >= 0 && i < np && j < np && out.ofPart[i] >= 0 && out.ofPart[j] >= 0) uf.join(regions + i, regions + j);

  // Sections numbered in the order of their first part.
  std::vector<int> number(regions + np, -1);
  out.count = 0;
  for (int p = 0; p < np; ++p) {
    if (out.ofPart[p] < 0) continue;
    int& k = number[uf.find(regions + p)];
    if (k < 0) k = out.count++;
    out.ofPart[p] = k;
  }
  return out;
}

std::pair<int, int> crossingPair(const Sections& s, const std::vector<int>& parts) {
  int first = -1;
  for (int p : parts) {
    if (s.ofPart[p] < 0) continue;
    if (first < 0) first = p;
    else if (s.ofPart[p] != s.ofPart[first]) return {std::min(first, p), std::max(first, p)};
  }
  return {-1, -1};
}

std::string crossingSentence(const Assembly& as, const std::vector<bool>& separator, std::pair<int, int> pair) {
  std::string names;
  int shown = 0;
  for (std::size_t p = 0; p < separator.size() && p < as.parts.size(); ++p) {
    if (!separator[p]) continue;
    if (shown == 3) {
      names += ", ...";
      break;
    }
    names += (shown++ ? ", '" : "'") + as.parts[p].name + "'";
  }
  return "'" + as.parts[pair.first].name + "' and '" + as.parts[pair.second].name +
         "' lie in different sections, which the separator" + (shown > 1 ? "s " : " ") + names +
         " divide (§3.3.1): parts of different sections never leave as one";
}

}  // namespace dismantle

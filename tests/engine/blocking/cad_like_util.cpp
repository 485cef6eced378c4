#include "cad_like_util.h"

#include <cmath>
#include <numbers>

#include "tests/engine/geometry/test_shapes.h"

namespace dismantle::test {

Mesh patchedSolid(const std::function<Vec3(const Vec3&)>& map, const int n[6], double jitter, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> U(-1, 1);
  Mesh m;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int f = 2 * axis + side, k = std::max(1, n[f]);
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const auto base = static_cast<std::uint32_t>(m.vertices.size());
      for (int i = 0; i <= k; ++i)
        for (int j = 0; j <= k; ++j) {
          Vec3 s;
          s[axis] = side;
          s[u] = double(i) / k;
          s[v] = double(j) / k;
          m.vertices.push_back(map(s) + jitter * Vec3(U(rng), U(rng), U(rng)) / std::sqrt(3.0));
        }
      auto at = [&](int i, int j) { return base + static_cast<std::uint32_t>(i * (k + 1) + j); };
      for (int i = 0; i < k; ++i)
        for (int j = 0; j < k; ++j) {
          const std::uint32_t q[4] = {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
          appendBoxQuad(m, q, side);
        }
    }
  return m;
}

Mesh curvedShell(double R, double t, double phi0, double phi1, double w, const int n[6], double jitter,
                 std::mt19937_64& rng) {
  // (angle, radius, y) is a right-handed parametrisation (Jacobian determinant = radius > 0).
  return patchedSolid(
      [&](const Vec3& s) {
        const double phi = phi0 + s.x() * (phi1 - phi0), rho = R + s.y() * t;
        return Vec3(rho * std::cos(phi), s.z() * w, rho * std::sin(phi));
      },
      n, jitter, rng);
}

Mesh openCylinder(double r, double y0, double y1, int segments, bool inward) {
  Mesh m;
  const double tau = 2 * std::numbers::pi;
  for (double y : {y0, y1})
    for (int i = 0; i < segments; ++i)
      m.vertices.emplace_back(r * std::cos(tau * i / segments), y, r * std::sin(tau * i / segments));
  const auto S = static_cast<std::uint32_t>(segments);
  for (std::uint32_t i = 0; i < S; ++i) {
    const std::uint32_t a = i, b = (i + 1) % S, c = S + (i + 1) % S, d = S + i;
    if (!inward) {
      m.triangles.push_back({a, c, b});
      m.triangles.push_back({a, d, c});
    } else {
      m.triangles.push_back({a, b, c});
      m.triangles.push_back({a, c, d});
    }
  }
  return m;
}

Mesh closedCylinder(double r, double y0, double y1, int segments) {
  Mesh m = openCylinder(r, y0, y1, segments);
  const auto S = static_cast<std::uint32_t>(segments);
  const auto c0 = static_cast<std::uint32_t>(m.vertices.size());
  m.vertices.emplace_back(0, y0, 0);
  m.vertices.emplace_back(0, y1, 0);
  for (std::uint32_t i = 0; i < S; ++i) {
    m.triangles.push_back({c0, i, (i + 1) % S});              // y0 cap faces −y
    m.triangles.push_back({c0 + 1, S + (i + 1) % S, S + i});  // y1 cap faces +y
  }
  return m;
}

namespace {

struct Rand {
  std::mt19937_64& rng;
  double real(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }
  void resolutions(int n[6], int lo, int hi) {
    for (int f = 0; f < 6; ++f) n[f] = integer(lo, hi);
  }
};

RawPart part(const std::string& name, Mesh mesh, const Vec3& t) {
  RawPart p;
  p.name = name;
  p.mesh = std::move(mesh);
  p.t = t;
  return p;
}

Mesh patchedBox(Rand& r, const Vec3& lo, const Vec3& hi, double jitter) {
  int n[6];
  r.resolutions(n, 1, 4);
  return patchedSolid([&](const Vec3& s) { return lo + (hi - lo).cwiseProduct(s); }, n, jitter, r.rng);
}

// A thin shell clipped around a pin (a C of 200–300°), a block resting on its back.
void shellOnPin(Rand& r, std::vector<RawPart>& out, const Vec3& at, double jitter) {
  const double pin = 1.0, gap = r.integer(0, 1) ? 0.0 : r.real(0.01, 0.08), t = r.real(0.02, 0.3);
  const double open = r.real(0.2, 0.8) * std::numbers::pi;  // the C's opening, centred on +x
  int n[6];
  r.resolutions(n, 1, 3);                                // the end walls (constant angle)
  for (int f = 2; f < 6; ++f) n[f] = r.integer(12, 40);  // inner, outer, sides: each its own chords
  out.push_back(part("pin", closedCylinder(pin, -1, 4, r.integer(1, 3) * 12), at));
  out.push_back(
      part("shell", curvedShell(pin + gap, t, open / 2, 2 * std::numbers::pi - open / 2, 3.0, n, jitter, r.rng), at));
  const double top = pin + gap + t;
  out.push_back(part("block", patchedBox(r, Vec3(-1, 0.5, top), Vec3(1, 2.5, top + r.real(0.3, 1.0)), jitter), at));
}

// A base, two walls and a box nested between them, a lid over the walls.
void channel(Rand& r, std::vector<RawPart>& out, const Vec3& at, double jitter) {
  const double g = r.integer(0, 1) ? 0.0 : r.real(0.01, 0.1);
  out.push_back(part("base", patchedBox(r, Vec3(0, 0, 0), Vec3(4, 2, 0.5), jitter), at));
  out.push_back(part("wall_a", patchedBox(r, Vec3(0, 0, 0.5), Vec3(0.5, 2, 2.5), jitter), at));
  out.push_back(part("wall_b", patchedBox(r, Vec3(3.5, 0, 0.5), Vec3(4, 2, 2.5), jitter), at));
  out.push_back(part("nested", patchedBox(r, Vec3(0.5 + g, 0.2, 0.5 + g), Vec3(3.5 - g, 1.8, 2.0), jitter), at));
  if (r.integer(0, 1)) out.push_back(part("lid", patchedBox(r, Vec3(0, 0, 2.5 + g), Vec3(4, 2, 3.0), jitter), at));
}

// A pin in an open bore (a surface model of a hole), an open sleeve on a second pin.
void openSurfaces(Rand& r, std::vector<RawPart>& out, const Vec3& at) {
  const int seg = r.integer(1, 3) * 8;
  const double gap = r.integer(0, 1) ? 0.0 : r.real(0.02, 0.1);
  out.push_back(part("bore", openCylinder(1.0 + gap, 0, 2, r.integer(1, 3) * 8, /*inward=*/true), at));
  out.push_back(part("bore_pin", closedCylinder(1.0, -1, 3, seg), at));
  const Vec3 second = at + Vec3(4, 0, 0);
  out.push_back(part("sleeve_pin", closedCylinder(1.0, -1, 4, seg), second));
  out.push_back(part("sleeve", openCylinder(1.0 + gap, 0.5, 2.5, seg), second));
}

// A thin wing: top and bottom surfaces z = ±h·4u(1−u) over the chord u ∈ [0, 1] (x = c·u) and
// the span y ∈ [−w/2, w/2], meeting in knife edges at the leading and trailing edge, lens-shaped
// end caps; every face its own patch with its own chord and span resolution (long thin
// triangles, T-junctions along the knife edges), then bent around the x axis (radius R).
Mesh wingMesh(Rand& r, double c, double w, double h, double R, double jitter) {
  std::uniform_real_distribution<double> U(-1, 1);
  Mesh m;
  auto place = [&](double u, double y, double z) -> Vec3 {
    const double a = y / R;  // bend: orientation-preserving for R > h
    return Vec3(c * u, (R + z) * std::sin(a), (R + z) * std::cos(a) - R) +
           jitter * Vec3(U(r.rng), U(r.rng), U(r.rng)) / std::sqrt(3.0);
  };
  auto thickness = [&](double u) { return h * 4 * u * (1 - u); };
  // Matched faces sample the shared curves alike (crack repair then closes the jitter); the
  // others approximate them by different chords (cracks too wide to close: a surface model).
  const bool matched = r.integer(0, 1) == 1;
  const int chordSegments = r.integer(2, 6), spanSegments = r.integer(1, 8);
  auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t d, bool flip) {
    m.triangles.push_back(flip ? Tri{a, d, b} : Tri{a, b, d});
  };
  for (int side : {1, -1}) {  // top faces +z, bottom faces −z
    const int nu = matched ? chordSegments : r.integer(2, 6), nv = matched ? spanSegments : r.integer(1, 8);
    const auto base = static_cast<std::uint32_t>(m.vertices.size());
    for (int i = 0; i <= nu; ++i)
      for (int j = 0; j <= nv; ++j) {
        const double u = double(i) / nu;
        m.vertices.push_back(place(u, w * (double(j) / nv - 0.5), side * thickness(u)));
      }
    auto at = [&](int i, int j) { return base + static_cast<std::uint32_t>(i * (nv + 1) + j); };
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j < nv; ++j) {
        add(at(i, j), at(i + 1, j), at(i + 1, j + 1), side < 0);
        add(at(i, j), at(i + 1, j + 1), at(i, j + 1), side < 0);
      }
  }
  for (int end : {-1, 1}) {  // lens-shaped caps facing ∓y (before the bend)
    const int nu = matched ? chordSegments : r.integer(2, 6);
    const double y = end * w / 2;
    const auto centre = static_cast<std::uint32_t>(m.vertices.size());
    m.vertices.push_back(place(0.5, y, 0));
    std::vector<std::uint32_t> ring;
    for (int i = 0; i <= nu; ++i)
      ring.push_back(static_cast<std::uint32_t>(m.vertices.size())),
          m.vertices.push_back(place(double(i) / nu, y, thickness(double(i) / nu)));
    for (int i = nu - 1; i >= 1; --i)
      ring.push_back(static_cast<std::uint32_t>(m.vertices.size())),
          m.vertices.push_back(place(double(i) / nu, y, -thickness(double(i) / nu)));
    // The ring runs over the top from the leading edge, back under the bottom: clockwise seen
    // from −y, so fan triangles (centre, k, k+1) face +y; the −y cap flips them.
    for (std::size_t k = 0; k < ring.size(); ++k) add(centre, ring[k], ring[(k + 1) % ring.size()], end < 0);
  }
  return m;
}

// A thin wing held in a slot: bars just above and below it at mid-span, a post at each end of
// the slot.
void wingInSlot(Rand& r, std::vector<RawPart>& out, const Vec3& at, double jitter) {
  const double c = 2.0, w = r.real(3, 6), h = r.real(0.03, 0.15), gap = r.integer(0, 1) ? 0.0 : r.real(0.005, 0.03);
  out.push_back(part("wing", wingMesh(r, c, w, h, r.real(4, 20), jitter), at));
  const double top = h + gap, thick = 0.4;
  const Vec3 topLo(-0.3, -0.4, top), topHi(c + 0.3, 0.4, top + thick);
  const Vec3 bottomLo(-0.3, -0.4, -top - thick), bottomHi(c + 0.3, 0.4, -top);
  const Vec3 postLo(c + 0.3, -0.4, -top - thick), postHi(c + 0.7, 0.4, top + thick);
  out.push_back(part("bar_top", patchedBox(r, topLo, topHi, jitter), at));
  out.push_back(part("bar_bottom", patchedBox(r, bottomLo, bottomHi, jitter), at));
  out.push_back(part("post", patchedBox(r, postLo, postHi, jitter), at));
}

}  // namespace

std::vector<RawPart> cadLikeScene(std::mt19937_64& rng, int kind) {
  Rand r{rng};
  const double jitter = r.integer(0, 2) ? 1e-5 : 0.0;
  std::vector<RawPart> out;
  if (kind == 0 || kind == 3) shellOnPin(r, out, Vec3::Zero(), jitter);
  if (kind == 1 || kind == 3) channel(r, out, kind == 3 ? Vec3(-2, 0, 3.5) : Vec3::Zero(), jitter);
  if (kind == 2 || kind == 3) openSurfaces(r, out, kind == 3 ? Vec3(0, 5, 0) : Vec3::Zero());
  if (kind == 4) wingInSlot(r, out, Vec3::Zero(), jitter);
  for (std::size_t i = 0; i < out.size(); ++i) out[i].name += "_" + std::to_string(i);
  return out;
}

}  // namespace dismantle::test

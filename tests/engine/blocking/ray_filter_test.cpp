// The filter-only primitive tests (ray_primitive_impl.h, Eval::FilterOnly), which the CUDA
// kernels ask first: whenever they decide, they give the exact test's answer, and they give up
// (kUndecided) on the exactly degenerate configurations CAD contacts are full of. Checked on
// generic random triangles and on small-integer ones where rays run through edges, vertices
// and triangle planes.
#include <doctest/doctest.h>

#include <random>

#include "engine/preprocess/cspace/cspace_object.h"
#include "engine/preprocess/cspace/ray_primitive_impl.h"
#include "scene_util.h"

using namespace dismantle;
using namespace dismantle::cspace;

namespace {

struct Scene {
  double b[3][3], a[3][3];
  RayOrigin r;
  double d[3];
  // Rounded edge vectors of the C-space triangle (b_i − a_i).
  void edges(double* e1, double* e2) const {
    for (int c = 0; c < 3; ++c) {
      e1[c] = (b[1][c] - a[1][c]) - (b[0][c] - a[0][c]);
      e2[c] = (b[2][c] - a[2][c]) - (b[0][c] - a[0][c]);
    }
  }
  TriPoints tri() const {
    TriPoints t;
    for (int i = 0; i < 3; ++i) t.b[i] = b[i], t.a[i] = a[i];
    // Any axis in which the normal is non-zero (the C-space build picks one exactly; here the
    // largest rounded component is enough for non-degenerate triangles, and degenerate ones are
    // skipped below).
    double e1[3], e2[3], n[3];
    edges(e1, e2);
    n[0] = e1[1] * e2[2] - e1[2] * e2[1];
    n[1] = e1[2] * e2[0] - e1[0] * e2[2];
    n[2] = e1[0] * e2[1] - e1[1] * e2[0];
    t.dropAxis = 0;
    for (int c = 1; c < 3; ++c)
      if (std::abs(n[c]) > std::abs(n[t.dropAxis])) t.dropAxis = c;
    return t;
  }
  bool flat() const {
    double e1[3], e2[3];
    edges(e1, e2);
    const int k = tri().dropAxis, u = (k + 1) % 3, v = (k + 2) % 3;
    return e1[u] * e2[v] - e1[v] * e2[u] == 0;
  }
};

Scene randomScene(std::mt19937_64& rng, bool integer) {
  std::uniform_real_distribution<double> real(-1.0, 1.0);
  std::uniform_int_distribution<int> small(-2, 2);
  auto draw = [&] { return integer ? double(small(rng)) : real(rng); };
  Scene s;
  for (int i = 0; i < 3; ++i)
    for (int c = 0; c < 3; ++c) {
      s.b[i][c] = draw();
      s.a[i][c] = integer ? 0.0 : 0.25 * draw();
    }
  for (int c = 0; c < 3; ++c) {
    s.r.o[c] = draw();
    s.r.p[c] = draw();
    s.d[c] = draw();
  }
  s.r.T = integer ? double(small(rng) & 1) : 0.5 * (real(rng) + 1);
  if (s.d[0] == 0 && s.d[1] == 0 && s.d[2] == 0) s.d[2] = 1;
  return s;
}

struct Tally {
  int decided = 0, undecided = 0;
};

}  // namespace

TEST_CASE("filter-only ray tests answer exactly or kUndecided, on generic and degenerate triangles") {
  std::mt19937_64 rng(20261214);
  for (const bool integer : {false, true}) {
    CAPTURE(integer);
    Tally ray, point, segment;
    int hits = 0;
    for (int it = 0; it < 60000; ++it) {
      const Scene s = randomScene(rng, integer);
      if (s.flat()) continue;  // the C-space build never stores a triangle without a normal
      const TriPoints t = s.tri();
      const bool exact = openRayHitsTriangle(t, s.r, s.d);
      hits += exact;
      const int f = openRayHitsTriangleFiltered(t, s.r, s.d);
      if (f == kUndecided) {
        ++ray.undecided;
      } else {
        ++ray.decided;
        REQUIRE(f == int(exact));
      }
      const bool inside = pointInClosedTriangle(t, s.r);
      const int fp = pointInClosedTriangleFiltered(t, s.r);
      if (fp == kUndecided) {
        ++point.undecided;
      } else {
        ++point.decided;
        REQUIRE(fp == int(inside));
      }
      const double T = integer ? 1.0 : 0.75;
      const bool seg = segmentHitsTriangle(t, s.r.o, s.r.p, T);
      const int fs = segmentHitsTriangleFiltered(t, s.r.o, s.r.p, T);
      if (fs == kUndecided) {
        ++segment.undecided;
      } else {
        ++segment.decided;
        REQUIRE(fs == int(seg));
      }
    }
    MESSAGE("integer=" << integer << ": ray decided " << ray.decided << " undecided " << ray.undecided
                       << "; point " << point.decided << "/" << point.undecided << "; segment " << segment.decided
                       << "/" << segment.undecided << "; exact hits " << hits);
    CHECK(hits > 1000);  // both answers occur, so agreement is not trivial
    if (integer) {
      // Rays through vertices, edges and planes: the filter must give up on many (the exact
      // signs are zero), and still decide most.
      CHECK(ray.undecided > 100);
      CHECK(point.undecided > 100);
      CHECK(ray.decided > ray.undecided);
    } else {
      // Generic positions: the filter decides essentially everything (what makes the lean GPU
      // kernels pay); the point test is almost always "not on the plane", decided.
      CHECK(ray.undecided * 1000 < ray.decided);
      CHECK(point.undecided * 1000 < point.decided);
      CHECK(segment.undecided * 1000 < segment.decided);
    }
  }
}

// The walks the CUDA kernels run first (cspace_walk_impl.h with FilteredTests) against the CPU's
// exact queries, on C-space objects of touching grid boxes (rays in face planes, along shared
// edges, through vertices: where the filter must give up) and of random gapped scenes.
TEST_CASE("filtered any-hit and first-stop walks answer like the exact queries or say undecided") {
  std::mt19937_64 rng(314);
  std::uniform_int_distribution<int> cell(0, 2), axis(0, 5);
  std::normal_distribution<double> N(0, 1);
  // [0]: random gapped scenes, [1]: touching grid scenes (the ray origin lies on the C-space's
  // boundary, exactly in primitive planes: no error bound can decide those signs)
  long anyDecided[2] = {}, anyUndecided[2] = {}, stopDecided[2] = {}, stopUndecided[2] = {}, hits = 0, blocked = 0;
  for (int s = 0; s < 40; ++s) {
    const bool touching = s % 2 == 0;
    test::SceneSpec spec;
    if (touching) {
      for (int k = 0; k < 4; ++k) {
        RawPart p;
        p.name = "g" + std::to_string(k);
        p.mesh = k % 2 ? test::lPrismMesh(0.5, 1.0) : test::boxMesh(Vec3::Zero(), Vec3(1, 1, 1));
        p.t = Vec3(cell(rng), cell(rng), cell(rng));
        spec.parts.push_back(p);
      }
      spec.fixed.assign(spec.parts.size(), false);
    } else {
      spec = test::randomScene(rng, 4);
    }
    if (spec.parts.size() < 2) continue;
    const test::PreparedScene ps = test::prepareScene(spec, 3, 10.0, 15);
    std::vector<MeshTopology> topo;
    for (const Mesh& m : ps.info.shrunkShapes) topo.push_back(buildTopology(m));
    for (std::size_t a = 0; a < ps.as.parts.size(); ++a)
      for (std::size_t b = 0; b < ps.as.parts.size(); ++b) {
        if (a == b) continue;
        const CSpaceObject cs =
            CSpaceObject::build(topo[std::size_t(ps.as.parts[a].group)], topo[std::size_t(ps.as.parts[b].group)], true);
        const Vec3 o = ps.as.parts[a].offset - ps.as.parts[b].offset;
        for (int q = 0; q < 40; ++q) {
          double d[3], p[3], org[3];
          for (int c = 0; c < 3; ++c) org[c] = o[c];
          const int kind = touching ? 1 : 0;
          if (touching && q % 2 == 0) {
            const int k = axis(rng);  // axis rays from the grid origin: degenerate contacts
            for (int c = 0; c < 3; ++c) d[c] = p[c] = 0;
            d[k / 2] = p[k / 2] = k % 2 ? -1 : 1;
          } else {
            for (int c = 0; c < 3; ++c) d[c] = N(rng), p[c] = N(rng);
          }
          RayOrigin r;
          for (int c = 0; c < 3; ++c) r.o[c] = org[c], r.p[c] = p[c];
          r.T = q % 3 == 0 ? 0.25 : 0.0;
          const bool exact = cs.anyHit(r, d);
          hits += exact;
          const int f = anyHitWalk<FilteredTests>(cs.view(), r, d);
          if (f == kUndecided) {
            ++anyUndecided[kind];
          } else {
            ++anyDecided[kind];
            REQUIRE(f == int(exact));
          }
          const double delta = 0.1;
          const int stop = cs.firstBlockedStop(org, p, delta, 15);
          blocked += stop > 0;
          const int fs = firstBlockedStopWalk<FilteredTests>(cs.view(), org, p, delta, 15);
          if (fs == kStopUndecided) {
            ++stopUndecided[kind];
          } else {
            ++stopDecided[kind];
            REQUIRE(fs == stop);
          }
        }
      }
  }
  for (int kind = 0; kind < 2; ++kind)
    MESSAGE(std::string(kind ? "touching grids" : "gapped scenes") << ": any-hit " << anyDecided[kind] << " decided, "
                                                                  << anyUndecided[kind] << " undecided; first stop "
                                                                  << stopDecided[kind] << " decided, "
                                                                  << stopUndecided[kind] << " undecided");
  MESSAGE(hits << " exact hits, " << blocked << " blocked primaries");
  CHECK(hits > 100);
  CHECK(blocked > 100);
  // Contacts met exactly reach the exact pass; gapped scenes essentially never do.
  CHECK(anyUndecided[1] > 0);
  CHECK(stopUndecided[1] > 0);
  CHECK(anyDecided[0] > 100 * anyUndecided[0]);
  CHECK(stopDecided[0] > 100 * stopUndecided[0]);
}

// Li & McMains culling never drops a contributing primitive: culled and unculled C-space objects
// answer every ray identically — random rays, the actual sample/stop rays, and degenerate rays on
// touching axis-aligned scenes (rays in face planes, through shared edges and vertices).
// Exact hits on edges and vertices of a C-space (watertightness).
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <iterator>
#include <random>

#include "engine/io/load.h"
#include "engine/preprocess/cspace/blocking.h"
#include "engine/preprocess/cspace/cspace_object.h"
#include "engine/preprocess/cspace/culling_impl.h"
#include "samples/builders/samples.h"
#include "scene_util.h"
#include "test_effort.h"

using namespace dismantle;
using namespace dismantle::cspace;
using namespace dismantle::test;

namespace {

RayOrigin origin(const Vec3& o) {
  RayOrigin r;
  for (int c = 0; c < 3; ++c) r.o[c] = o[c], r.p[c] = 0;
  r.T = 0;
  return r;
}

// A touching scene: unit-grid boxes with zero gaps (exact binary coordinates).
SceneSpec touchingGrid(std::mt19937_64& rng) {
  SceneSpec s;
  std::uniform_int_distribution<int> I(0, 3);
  std::vector<Vec3> used;
  for (int k = 0; k < 5; ++k) {
    Vec3 lo(I(rng), I(rng), I(rng));
    bool dup = false;
    for (const Vec3& u : used) dup = dup || u == lo;
    if (dup) continue;
    used.push_back(lo);
    RawPart p;
    p.name = "g" + std::to_string(k);
    // boxes and L-prisms (reflex edges) on the half-unit grid
    p.mesh = k % 3 == 2 ? lPrismMesh(0.5, 1.0) : boxMesh(Vec3::Zero(), Vec3(1, 1, 1) * (k % 2 ? 1.0 : 0.5));
    p.t = lo;
    s.parts.push_back(p);
  }
  s.fixed.assign(s.parts.size(), false);
  return s;
}

// The Gauss-map buckets are only a prefilter: the kept primitive set must be the same.
bool samePrimitives(const CSpaceObject& x, const CSpaceObject& y) {
  auto key = [](const CSpaceObject& c) {
    std::vector<std::array<std::uint32_t, 6>> k;
    for (const CPrim& p : c.primitives()) k.push_back({p.b[0], p.b[1], p.b[2], p.a[0], p.a[1], p.a[2]});
    std::sort(k.begin(), k.end());
    return k;
  };
  const auto kx = key(x), ky = key(y);
  if (kx == ky) return true;
  std::vector<std::array<std::uint32_t, 6>> missing;
  std::set_difference(ky.begin(), ky.end(), kx.begin(), kx.end(), std::back_inserter(missing));
  for (std::size_t i = 0; i < missing.size() && i < 3; ++i)
    MESSAGE("bucketed set lacks b(" << missing[i][0] << "," << missing[i][1] << "," << missing[i][2] << ") a(" << missing[i][3]
                                    << "," << missing[i][4] << "," << missing[i][5] << ")");
  return false;
}

bool sameActions(const StaticInfo& x, const StaticInfo& y) {
  for (std::size_t p = 0; p < x.actions.size(); ++p) {
    const PartActions &a = x.actions[p], &b = y.actions[p];
    for (std::size_t k = 0; k < a.singular.size(); ++k) {
      if (a.singular[k].blockers.size() != b.singular[k].blockers.size()) {
        MESSAGE("part " << p << " S" << k << " blockers " << a.singular[k].blockers.size() << " vs " << b.singular[k].blockers.size());
        return false;
      }
      for (std::size_t i = 0; i < a.singular[k].blockers.size(); ++i)
        if (a.singular[k].blockers[i].part != b.singular[k].blockers[i].part ||
            a.singular[k].blockers[i].mask != b.singular[k].blockers[i].mask)
          return false;
    }
    for (std::size_t k = 0; k < a.dual.size(); ++k) {
      const DualAction &da = a.dual[k], &db = b.dual[k];
      if (da.primaryBlockers.size() != db.primaryBlockers.size() || da.secondaryBlockers.size() != db.secondaryBlockers.size()) {
        MESSAGE("part " << p << " D" << k << " primaries " << da.primaryBlockers.size() << " vs " << db.primaryBlockers.size() << " secondaries " << da.secondaryBlockers.size() << " vs " << db.secondaryBlockers.size());
        return false;
      }
      for (std::size_t i = 0; i < da.primaryBlockers.size(); ++i)
        if (da.primaryBlockers[i].part != db.primaryBlockers[i].part ||
            da.primaryBlockers[i].firstBlockedStop != db.primaryBlockers[i].firstBlockedStop) {
          MESSAGE("part " << p << " D" << k << " first " << da.primaryBlockers[i].part << ":" << da.primaryBlockers[i].firstBlockedStop << " vs " << db.primaryBlockers[i].part << ":" << db.primaryBlockers[i].firstBlockedStop);
          return false;
        }
      for (std::size_t i = 0; i < da.secondaryBlockers.size(); ++i) {
        if (da.secondaryBlockers[i].part != db.secondaryBlockers[i].part) return false;
        const auto &ra = da.secondaryBlockers[i].stops, &rb = db.secondaryBlockers[i].stops;
        if (ra.size() != rb.size()) return false;
        for (std::size_t j = 0; j < ra.size(); ++j)
          if (ra[j].first != rb[j].first || ra[j].last != rb[j].last) return false;
      }
    }
  }
  return true;
}

// Random and degenerate rays against the culled, unculled and bucket-free C-space of every
// ordered part pair of the scene; counts rays, hits of the culled set and disagreements.
void compareRayAnswers(const PreparedScene& ps, bool touching, std::mt19937_64& rng, CullStats& stats, long& rays,
                       long& hits, long& bad) {
  std::normal_distribution<double> N(0, 1);
  std::vector<MeshTopology> topo;
  for (const Mesh& m : ps.info.shrunkShapes) topo.push_back(buildTopology(m));
  for (std::size_t a = 0; a < ps.as.parts.size(); ++a)
    for (std::size_t b = 0; b < ps.as.parts.size(); ++b) {
      if (a == b) continue;
      const int ga = ps.as.parts[a].group, gb = ps.as.parts[b].group;
      const CSpaceObject culled = CSpaceObject::build(topo[ga], topo[gb], true, &stats);
      const CSpaceObject full = CSpaceObject::build(topo[ga], topo[gb], false);
      const CSpaceObject plain = CSpaceObject::build(topo[ga], topo[gb], true, nullptr, false);
      CHECK(samePrimitives(culled, plain));
      const Vec3 o = ps.as.parts[a].offset - ps.as.parts[b].offset;
      for (int r = 0; r < 60; ++r) {
        Vec3 org = o, d;
        if (touching) {
          // axis rays from grid-aligned origins: rays in face planes, along edges, through vertices
          static const Vec3 axes[6] = {Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitY(), Vec3::UnitZ(), -Vec3::UnitZ()};
          d = axes[r % 6];
          if (r >= 6) {
            org = o + Vec3(std::floor(N(rng) * 2), std::floor(N(rng) * 2), std::floor(N(rng) * 2)) * 0.5;
            if (r % 5 == 0) d = Vec3(1, 1, 0) * (r % 2 ? 1 : -1);
          }
        } else {
          d = Vec3(N(rng), N(rng), N(rng)).normalized();
          if (r % 2) org = o + Vec3(N(rng), N(rng), N(rng)) * 0.5;
        }
        const bool h1 = culled.anyHit(origin(org), d.data());
        const bool h2 = full.anyHit(origin(org), d.data());
        ++rays;
        hits += h1;
        bad += h1 != h2;
      }
    }
}

}  // namespace

TEST_CASE("culled and unculled C-space objects give identical ray answers") {
  std::mt19937_64 rng(99);
  long rays = 0, hits = 0, bad = 0;
  CullStats stats;
  for (int s = 0; s < effort(120, 30); ++s) {
    const bool touching = s % 3 == 2;
    SceneSpec spec = touching ? touchingGrid(rng) : randomScene(rng, 4);
    if (spec.parts.size() < 2) continue;
    PreparedScene ps = prepareScene(spec, 3, 10.0, 15);
    compareRayAnswers(ps, touching, rng, stats, rays, hits, bad);
    // the whole stage, culled vs unculled
    PreparedScene other = ps;
    NullTaskContext ctx;
    computeBlocking(ps.as, ps.info, ctx, {true, false});
    computeBlocking(other.as, other.info, ctx, {false, false});
    CHECK_MESSAGE(sameActions(ps.info, other.info), "scene " << s << (touching ? std::string(" touching") : std::string()));
  }
  const double cullT = 1.0 - static_cast<double>(stats.keptTriangles) / static_cast<double>(stats.candidateTriangles);
  const double cullQ = 1.0 - static_cast<double>(stats.keptQuads) / static_cast<double>(stats.candidateQuads);
  MESSAGE("rays " << rays << ", hits " << hits << ", disagreements " << bad << "; culled triangles " << cullT * 100
                  << "%, quads " << cullQ * 100 << "%");
  CHECK(hits > rays / 10);
  CHECK(bad == 0);
  CHECK(cullT > 0.3);
  CHECK(cullQ > 0.4);
}

TEST_CASE("rays that touch a C-space only at an edge or a vertex hit it (watertight, closed)") {
  // A and B unit cubes centred at their group origin: C = [−1, 1]^3 around o.
  SceneSpec spec;
  for (int k = 0; k < 2; ++k) {
    RawPart p;
    p.name = k ? "B" : "A";
    p.mesh = boxMesh(Vec3(-0.5, -0.5, -0.5), Vec3(0.5, 0.5, 0.5));
    p.t = Vec3(k * 8.0, 0, 0);
    spec.parts.push_back(p);
  }
  PreparedScene ps = prepareScene(spec, 1, 0, 3);
  const int g = ps.as.parts[0].group;
  const MeshTopology topo = buildTopology(ps.info.shrunkShapes[g]);
  for (bool cull : {true, false}) {
    const CSpaceObject c = CSpaceObject::build(topo, topo, cull);
    const double tiny = std::ldexp(1.0, -40);
    auto hit = [&](Vec3 o, Vec3 d) { return c.anyHit(origin(o), d.data()); };
    // along the face plane y = 1 (sliding contact), and just outside it
    CHECK(hit(Vec3(-3, 1, 0), Vec3(1, 0, 0)));
    CHECK_FALSE(hit(Vec3(-3, 1 + tiny, 0), Vec3(1, 0, 0)));
    // along the edge line y = 1, z = 1
    CHECK(hit(Vec3(-3, 1, 1), Vec3(1, 0, 0)));
    CHECK_FALSE(hit(Vec3(-3, 1, 1 + tiny), Vec3(1, 0, 0)));
    // touching only the vertex (1, 1, 1)
    CHECK(hit(Vec3(-1, 3, 1), Vec3(1, -1, 0)));
    CHECK_FALSE(hit(Vec3(-1, 3, 1 + tiny), Vec3(1, -1, 0)));
    // through a shared edge of two faces at a non-axis angle: x = −1, y = 0 crossing, diagonal in z
    CHECK(hit(Vec3(-3, -2, 0.25), Vec3(1, 1, 0)));
    // from a point on the boundary: into C hits, away from it does not
    CHECK(hit(Vec3(1, 0, 0), Vec3(-1, 0, 0)));
    CHECK_FALSE(hit(Vec3(1, 0, 0), Vec3(1, 0, 0)));
    // from inside: every direction hits
    CHECK(hit(Vec3(0.25, 0, 0), Vec3(1, 0.5, 0.25)));
    // first blocked stops along +x from x = −3: contact at distance 2 exactly
    const double o[3] = {-3, 0, 0}, p[3] = {1, 0, 0};
    CHECK(c.firstBlockedStop(o, p, 0.5, 100) == 4);   // 4·0.5 = 2 is the contact: unreachable
    CHECK(c.firstBlockedStop(o, p, 0.3, 100) == 7);   // ⌈2/0.3⌉ = 7
    CHECK(c.firstBlockedStop(o, p, 0.5, 3) == -1);    // contact beyond the last stop
    const double inside[3] = {0.5, 0, 0};
    CHECK(c.firstBlockedStop(inside, p, 0.5, 100) == 1);
  }
}

TEST_CASE("culling with Gauss-map buckets keeps every contributing primitive on engine meshes") {
  // curved meshes with many convex vertices and edges (the bucketed path), against the unculled set
  samples::SyntheticEngineParams sp;
  sp.parts = effort(12, 10);  // the generator makes at least 10
  sp.segments = 24;
  const Assembly as = buildAssembly(samples::syntheticEngineParts(sp), "engine", "memory");
  std::vector<MeshTopology> topo;
  for (const PartGroup& g : as.groups) topo.push_back(buildTopology(g.shape));
  std::mt19937_64 rng(5);
  std::normal_distribution<double> N(0, 1);
  long rays = 0, hits = 0, bad = 0;
  CullStats stats;
  const std::size_t ng = as.groups.size();
  for (std::size_t ga = 0; ga < ng; ++ga)
    for (std::size_t gb = 0; gb < ng; ++gb) {
      const CSpaceObject culled = CSpaceObject::build(topo[ga], topo[gb], true, &stats);
      const CSpaceObject full = CSpaceObject::build(topo[ga], topo[gb], false);
      const double reach = (as.groups[ga].box.diagonal() + as.groups[gb].box.diagonal()) * 0.3;
      for (int r = 0; r < effort(150, 45); ++r) {
        const Vec3 org = Vec3(N(rng), N(rng), N(rng)) * reach;
        Vec3 d = Vec3(N(rng), N(rng), N(rng)).normalized();
        if (r % 3 == 0) d = Vec3::Unit(r % 9 / 3) * (r % 2 ? 1 : -1);
        const bool h1 = culled.anyHit(origin(org), d.data());
        const bool h2 = full.anyHit(origin(org), d.data());
        ++rays;
        hits += h1;
        bad += h1 != h2;
      }
    }
  MESSAGE("groups " << ng << ", rays " << rays << ", hits " << hits << ", disagreements " << bad
                    << "; culled triangles "
                    << 100.0 * (1 - static_cast<double>(stats.keptTriangles) / static_cast<double>(stats.candidateTriangles))
                    << "%, quads "
                    << 100.0 * (1 - static_cast<double>(stats.keptQuads) / static_cast<double>(stats.candidateQuads)) << "%");
  CHECK(hits > rays / 10);
  CHECK(bad == 0);
}

namespace {
// Every triangle with its own three vertex copies, as CAD exports and glTF/OBJ files from STEP
// tessellators give them: the same solid with open boundaries everywhere until it is welded.
Mesh triangleSoup(const Mesh& m) {
  Mesh soup;
  for (const Tri& t : m.triangles) {
    const auto base = static_cast<std::uint32_t>(soup.vertices.size());
    for (int k = 0; k < 3; ++k) soup.vertices.push_back(m.vertices[t[k]]);
    soup.triangles.push_back({base, base + 1, base + 2});
  }
  return soup;
}
}  // namespace

TEST_CASE("a triangle soup is welded for culling and blocks exactly like the welded solid") {
  std::mt19937_64 rng(2024);
  int scenes = 0;
  for (int s = 0; s < 40; ++s) {
    SceneSpec spec = s % 3 == 2 ? touchingGrid(rng) : randomScene(rng, 4);
    if (spec.parts.size() < 2) continue;
    ++scenes;
    PreparedScene welded = prepareScene(spec, 3, 10.0, 15);
    PreparedScene soup = welded;
    for (Mesh& m : soup.info.shrunkShapes) {
      m = triangleSoup(m);
      const MeshTopology topo = buildTopology(m);
      CHECK(topo.cullable);  // culling applies to the soup (it did not before welding)
      CHECK(topo.vertexCount() < m.vertices.size());
    }
    NullTaskContext ctx;
    computeBlocking(welded.as, welded.info, ctx, {true, false});
    computeBlocking(soup.as, soup.info, ctx, {true, false});
    CHECK_MESSAGE(sameActions(welded.info, soup.info), "scene " << s);
  }
  CHECK(scenes > 20);
}

namespace {
// Stop k of a dual is free of blocker `part` iff the primary reaches it (k below the first blocked
// stop) and the secondary ray from there misses.
std::vector<bool> freeStops(const DualAction& d, int part, int stops) {
  std::vector<bool> free(stops + 1, true);
  for (const PrimaryBlocker& pb : d.primaryBlockers)
    if (pb.part == part)
      for (int k = std::max(1, pb.firstBlockedStop); k <= stops; ++k) free[k] = false;
  for (const SecondaryBlocker& sb : d.secondaryBlockers)
    if (sb.part == part)
      for (const auto& r : sb.stops)
        for (int k = r.first; k <= r.last; ++k) free[k] = false;
  return free;
}

// Masks, secondary stops and the free stops of every dual equal (CHECKs); returns how many
// primary first-blocked stops differ.
int checkSameFreeStops(const StaticInfo& x, const StaticInfo& y, int scene) {
  const int stops = x.params.stops;
  int differing = 0;
  for (std::size_t p = 0; p < x.actions.size(); ++p) {
    const PartActions &a = x.actions[p], &b = y.actions[p];
    for (std::size_t k = 0; k < a.singular.size(); ++k) {
      REQUIRE(a.singular[k].blockers.size() == b.singular[k].blockers.size());
      for (std::size_t i = 0; i < a.singular[k].blockers.size(); ++i) {
        CHECK(a.singular[k].blockers[i].part == b.singular[k].blockers[i].part);
        CHECK_MESSAGE(a.singular[k].blockers[i].mask == b.singular[k].blockers[i].mask, "scene " << scene);
      }
    }
    for (std::size_t k = 0; k < a.dual.size(); ++k) {
      const DualAction &da = a.dual[k], &db = b.dual[k];
      REQUIRE(da.secondaryBlockers.size() == db.secondaryBlockers.size());
      for (std::size_t i = 0; i < da.secondaryBlockers.size(); ++i) {
        CHECK(da.secondaryBlockers[i].part == db.secondaryBlockers[i].part);
        CHECK(da.secondaryBlockers[i].stops.size() == db.secondaryBlockers[i].stops.size());
      }
      for (std::size_t q = 0; q < x.actions.size(); ++q) {
        if (q == p) continue;
        const bool same = freeStops(da, int(q), stops) == freeStops(db, int(q), stops);
        CHECK_MESSAGE(same, "scene " << scene << " part " << p << " dual " << k << " blocker " << q);
      }
      for (std::size_t i = 0; i < da.primaryBlockers.size() && i < db.primaryBlockers.size(); ++i)
        differing += da.primaryBlockers[i].firstBlockedStop != db.primaryBlockers[i].firstBlockedStop;
    }
  }
  return differing;
}
}  // namespace

// When two parts interpenetrate (the origin lies inside C, which shrinking normally prevents),
// the culled set has only boundary-side primitives left near the origin, so the walk alone would
// give the culled and unculled obstacles different primary answers (the exit from C against
// some interior primitive). The start check (start_overlap.h) decides those on the meshes, so
// every relation is the same, first blocked stops included.
TEST_CASE("interpenetrating parts: culled and unculled agree on every relation, first blocked stops included") {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> U(0, 1);
  int scenes = 0, differing = 0, startBlocked = 0;
  for (int s = 0; s < 30; ++s) {
    SceneSpec spec;
    for (int k = 0; k < 3; ++k) {
      RawPart p;
      p.name = "p" + std::to_string(k);
      p.mesh = k == 2 ? lPrismMesh(0.5, 1.0) : boxMesh(Vec3::Zero(), Vec3(1.0, 0.7, 0.4 + 0.5 * k));
      p.t = Vec3(U(rng), U(rng), U(rng)) * 0.9;  // close enough to overlap often
      spec.parts.push_back(p);
    }
    spec.fixed.assign(spec.parts.size(), false);
    PreparedScene culled = prepareScene(spec, 3, 10.0, 15);
    PreparedScene full = culled;
    NullTaskContext ctx;
    computeBlocking(culled.as, culled.info, ctx, {true, false});
    computeBlocking(full.as, full.info, ctx, {false, false});
    ++scenes;
    differing += checkSameFreeStops(culled.info, full.info, s);
    for (const PartActions& pa : culled.info.actions)
      for (const DualAction& d : pa.dual)
        for (const PrimaryBlocker& pb : d.primaryBlockers) startBlocked += pb.firstBlockedStop == 1;
  }
  MESSAGE(scenes << " scenes, " << startBlocked << " primaries blocked at stop 1, " << differing
                 << " first blocked stops that differ between culled and unculled");
  CHECK(differing == 0);
  CHECK(startBlocked > 0);  // the scenes do exercise the case
}

// CAD exports give every face patch its own vertex copies; the C-space topology welds them, so the
// closed solids of the STEP-derived models are culled (as1-oc-214 went from 0 % to 98 % culled).
TEST_CASE("the closed groups of the CAD data models are cullable") {
  const std::string data = std::string(DISMANTLE_SOURCE_DIR) + "/tests/data/";
  for (const char* m : {"step_as1-oc-214/derived/as1-oc-214.glb", "brep_mal_nut_rod_screw/derived/mal_assembly.obj"}) {
    const Assembly as = loadAssembly(data + m);
    for (const PartGroup& g : as.groups) CHECK_MESSAGE(buildTopology(g.shape).cullable, m);
  }
}

namespace {
// Opens a closed mesh (drops 1..3 triangles: holes, so it bounds no solid) or, now and then, makes
// it non-manifold (a second box sharing one edge: four faces at that edge).
Mesh surfaceVariant(const Mesh& m, std::mt19937_64& rng) {
  Mesh out = m;
  std::uniform_int_distribution<int> kind(0, 4);
  if (kind(rng) == 0) {
    const Aabb box = [&] {
      Aabb b;
      for (const Vec3& v : m.vertices) b.extend(v);
      return b;
    }();
    const Vec3 size = box.hi - box.lo;
    // shares the bounding box's edge x = hi.x, y = hi.y (a mesh edge for the axis-aligned boxes)
    const Mesh extra = boxMesh(Vec3(box.hi.x(), box.hi.y(), box.lo.z()),
                               Vec3(box.hi.x() + 0.5 * size.x(), box.hi.y() + 0.5 * size.y(), box.hi.z()));
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    out.vertices.insert(out.vertices.end(), extra.vertices.begin(), extra.vertices.end());
    for (const Tri& t : extra.triangles) out.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    return out;
  }
  std::uniform_int_distribution<int> drop(1, 3);
  for (int k = drop(rng); k > 0 && out.triangles.size() > 4; --k) {
    std::uniform_int_distribution<std::size_t> pick(0, out.triangles.size() - 1);
    out.triangles.erase(out.triangles.begin() + static_cast<std::ptrdiff_t>(pick(rng)));
  }
  return out;
}

// An open cup (a box without its top face: only a surface) with one or two small parts inside it:
// rays from inside meet the walls from the back side, where the solid rules would be wrong.
SceneSpec cupScene(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> U(0, 1);
  SceneSpec s;
  RawPart cup;
  cup.name = "cup";
  cup.mesh = boxMesh(Vec3::Zero(), Vec3(2, 2, 2));
  std::erase_if(cup.mesh.triangles, [&](const Tri& t) {
    return cup.mesh.vertices[t[0]].z() == 2 && cup.mesh.vertices[t[1]].z() == 2 && cup.mesh.vertices[t[2]].z() == 2;
  });
  s.parts.push_back(cup);
  const int inner = 1 + static_cast<int>(U(rng) * 2);
  for (int k = 0; k < inner; ++k) {
    RawPart p;
    p.name = "in" + std::to_string(k);
    const double size = 0.3 + 0.3 * U(rng);
    p.mesh = k % 2 ? tetraMesh(Vec3::Zero(), Vec3(size, 0, 0), Vec3(0, size, 0), Vec3(0, 0, size))
                   : boxMesh(Vec3::Zero(), Vec3(size, size, size));
    // inside the cup, parts side by side in x so they do not overlap
    p.t = Vec3(0.1 + k * 0.95 + U(rng) * (0.85 - size), 0.1 + U(rng) * (1.8 - size), 0.1 + U(rng) * (1.8 - size));
    s.parts.push_back(p);
  }
  s.fixed.assign(s.parts.size(), false);
  return s;
}

}  // namespace

// The surface rules (culling_impl.h) for pairs where a mesh is open or non-manifold: the same ray
// answers as the unculled set, and the same masks, secondary stops and free stops for the stage.
TEST_CASE("surface culling on open and non-manifold meshes keeps every ray answer") {
  std::mt19937_64 rng(4242);
  long rays = 0, hits = 0, bad = 0;
  CullStats stats;
  int scenes = 0, surfaces = 0;
  for (int s = 0; s < effort(90, 24); ++s) {
    const bool touching = s % 3 == 2, cup = s % 3 == 1;
    SceneSpec spec = touching ? touchingGrid(rng) : cup ? cupScene(rng) : randomScene(rng, 4);
    if (spec.parts.size() < 2) continue;
    PreparedScene ps = prepareScene(spec, 3, 10.0, 15);
    for (Mesh& m : ps.info.shrunkShapes)
      if (!cup && rng() % 3 != 0) {
        m = surfaceVariant(m, rng);
        surfaces += !buildTopology(m).cullable;
      }
    surfaces += cup;
    ++scenes;
    compareRayAnswers(ps, touching, rng, stats, rays, hits, bad);
    PreparedScene full = ps;
    NullTaskContext ctx;
    computeBlocking(ps.as, ps.info, ctx, {true, false});
    computeBlocking(full.as, full.info, ctx, {false, false});
    checkSameFreeStops(ps.info, full.info, s);
  }
  const double cullT = 1.0 - static_cast<double>(stats.keptTriangles) / static_cast<double>(stats.candidateTriangles);
  const double cullQ = 1.0 - static_cast<double>(stats.keptQuads) / static_cast<double>(stats.candidateQuads);
  MESSAGE(scenes << " scenes, " << surfaces << " open or non-manifold meshes; rays " << rays << ", hits " << hits
                 << ", disagreements " << bad << "; culled triangles " << cullT * 100 << "%, quads " << cullQ * 100 << "%");
  CHECK(surfaces > effort(60, 15));
  CHECK(hits > rays / 10);
  CHECK(bad == 0);
  CHECK(cullT > 0.1);  // the surface rules do remove primitives
  CHECK(cullQ > 0.3);
}

TEST_CASE("rule 2's fast form answers exactly like edgeEdgeMayContribute") {
  std::mt19937_64 rng(31);
  std::uniform_int_distribution<int> I(-2, 2);
  std::normal_distribution<double> N(0, 1);
  long kept = 0, n = 0, filteredKept = 0;
  for (int t = 0; t < 200000; ++t) {
    double p[8][3];
    for (auto& q : p)
      for (double& x : q) {
        // small integers (exact zeros: coplanar and parallel cases), tiny perturbations of them,
        // and plain random doubles
        const int kind = t % 3;
        x = kind == 2 ? N(rng) : I(rng) + (kind == 1 ? std::ldexp(N(rng), -45) : 0.0);
      }
    const bool fast = edgeEdgeMayContributeFast(p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7]);
    const bool exact = edgeEdgeMayContribute(p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7]);
    // The filtered form (the GPU's build) keeps at least what the exact rule keeps.
    const bool filtered = edgeEdgeMayContributeFast<false>(p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7]);
    ++n;
    kept += exact;
    filteredKept += filtered;
    if (exact && !filtered) {
      FAIL_CHECK("the filtered rule 2 dropped a pair the exact rule keeps, input " << t);
      break;
    }
    if (fast != exact) {
      FAIL_CHECK("disagreement at input " << t);
      break;
    }
  }
  MESSAGE(n << " edge pairs, " << kept << " kept, " << filteredKept << " by the filtered form");
  CHECK(kept > n / 10);
  CHECK(kept < n * 9 / 10);
  CHECK(filteredKept > kept);  // the near-degenerate inputs do reach undecided signs
}

// The surface rules' Gauss-map buckets (surface_gauss.h) are only a prefilter: on the open and
// non-manifold groups of the CAD data models they keep exactly what the unbucketed surface rules
// keep, while evaluating the exact rules on a small part of the candidates.
TEST_CASE("surface buckets keep exactly the unbucketed surface primitives on open CAD groups") {
  const std::string data = std::string(DISMANTLE_SOURCE_DIR) + "/tests/data/";
  CullStats bucketed, plain;
  int pairs = 0;
  for (const char* m : {"iv_vise/vise.iv", "gltf_2CylinderEngine/2CylinderEngine.gltf"}) {
    const Assembly as = loadAssembly(data + m);
    std::vector<MeshTopology> topo;
    for (const PartGroup& g : as.groups) topo.push_back(buildTopology(g.shape));
    const std::size_t ng = topo.size();
    int open = 0;
    for (std::size_t ga = 0; ga < ng; ++ga) {
      if (topo[ga].cullable) continue;
      ++open;
      // every open group against a spread of partners, the unbucketed reference kept affordable
      const std::size_t stride = static_cast<std::size_t>(effort(3, 11));
      for (std::size_t gb = ga % stride; gb < ng; gb += stride) {
        if (topo[ga].edges.size() * topo[gb].edges.size() > 4'000'000) continue;
        const CSpaceObject x = CSpaceObject::build(topo[ga], topo[gb], true, &bucketed);
        const CSpaceObject y = CSpaceObject::build(topo[ga], topo[gb], true, &plain, false);
        CHECK_MESSAGE(samePrimitives(x, y), m << " groups " << ga << ", " << gb);
        ++pairs;
      }
    }
    CHECK_MESSAGE(open > 0, m);
  }
  auto share = [](std::uint64_t a, std::uint64_t b) { return static_cast<double>(a) / static_cast<double>(b); };
  MESSAGE(pairs << " group pairs; exact tests with buckets: triangles "
                << 100 * share(bucketed.testedTriangles, bucketed.candidateTriangles) << "%, quads "
                << 100 * share(bucketed.testedQuads, bucketed.candidateQuads) << "% of the candidates");
  CHECK(pairs > effort(30, 8));
  CHECK(plain.testedQuads == plain.candidateQuads);  // the reference does test everything
  // the buckets do rule candidates out (rim edges, 15 % of these groups' edges, test every partner)
  CHECK(share(bucketed.testedTriangles, bucketed.candidateTriangles) < 0.75);
  CHECK(share(bucketed.testedQuads, bucketed.candidateQuads) < 0.5);
}

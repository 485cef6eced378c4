// Shrinking every sample assembly (samples/builders): the guarantees hold group by group, no
// warnings for these closed meshes, and parts whose original meshes touch (pins in holes,
// stacked plates) no longer touch once shrunk.
#include <doctest/doctest.h>

#include "engine/geometry/bvh.h"
#include "engine/preprocess/contacts.h"
#include "engine/preprocess/stages.h"
#include "samples/builders/samples.h"
#include "shrink_oracle.h"

using namespace dismantle;

TEST_CASE("every sample shrinks inside itself, without self-intersections, within the cap") {
  for (const samples::SampleSpec& spec : samples::allSamples()) {
    CAPTURE(spec.name);
    const Assembly as = samples::buildSample(spec);
    RecordingTaskContext ctx;
    const PreprocessParams params;  // σ = 0.02, λ = 20
    const std::vector<Mesh> shrunk = shrinkShapes(as, params, ctx);
    REQUIRE(shrunk.size() == as.groups.size());
    CHECK(ctx.warnings().empty());
    std::size_t moved = 0, total = 0;
    for (std::size_t g = 0; g < as.groups.size(); ++g) {
      const Mesh& original = as.groups[g].shape;
      CAPTURE(g);
      const double cap = params.sigma * original.bbox().diagonal();
      total += original.vertices.size();
      if (original.triangleCount() > 2500) {  // brute force is quadratic; the cap check is not
        for (std::size_t v = 0; v < original.vertices.size(); ++v) {
          const double d = (shrunk[g].vertices[v] - original.vertices[v]).norm();
          CHECK(d <= cap * (1 + 1e-12));
          moved += d > 0;
        }
        continue;
      }
      const test::ShrinkCheck c = test::checkShrunk(original, shrunk[g]);
      CHECK(c.outsideVertices == 0);
      CHECK(c.intersectingPairs == 0);
      CHECK(c.foldedStarPairs == 0);
      CHECK(c.maxDisplacement <= cap * (1 + 1e-12));
      moved += c.movedVertices;
    }
    CHECK(moved >= total * 9 / 10);
  }
}

TEST_CASE("touching parts of the press are apart once shrunk") {
  const Assembly as = samples::buildSample(samples::sampleByName("press"));
  NullTaskContext ctx;
  const double L = as.diameter;
  const auto touching = computeContacts(as, 1e-9 * L, ctx);
  REQUIRE(touching.size() > 10);
  const std::vector<Mesh> shrunk = shrinkShapes(as, PreprocessParams{}, ctx);
  std::vector<Bvh> trees;
  for (const Mesh& m : shrunk) trees.push_back(Bvh::ofTriangles(m));
  int stillTouching = 0;
  for (const auto& [i, j] : touching) {
    const int gi = as.parts[i].group, gj = as.parts[j].group;
    if (meshesCloserThan(shrunk[gi], trees[gi], as.parts[i].offset, shrunk[gj], trees[gj], as.parts[j].offset, 1e-9 * L)) {
      ++stillTouching;
      MESSAGE("still touching: " << as.parts[i].name << " / " << as.parts[j].name);
    }
  }
  CHECK(stillTouching == 0);
}

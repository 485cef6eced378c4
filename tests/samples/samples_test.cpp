// Every sample: intended part/group counts, closed outward meshes, no volume overlap, and the
// committed samples/<name>.obj equal to what the builders produce now.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "engine/io/load.h"
#include "engine/io/obj_writer.h"
#include "mesh_checks_util.h"
#include "samples/builders/samples.h"

using namespace dismantle;
namespace fs = std::filesystem;

namespace {

fs::path committed(const std::string& name) { return fs::path(DISMANTLE_SOURCE_DIR) / "samples" / (name + ".obj"); }

fs::path tempDir() {
  fs::path d = fs::temp_directory_path() / ("dismantle_samples_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

void checkSameLoaded(const Assembly& a, const Assembly& b) {
  REQUIRE(a.parts.size() == b.parts.size());
  CHECK(a.groups.size() == b.groups.size());
  CHECK(a.meshes.size() == b.meshes.size());
  CHECK(a.triangleCount() == b.triangleCount());
  for (std::size_t i = 0; i < a.parts.size(); ++i) {
    CAPTURE(a.parts[i].name);
    CHECK(a.parts[i].name == b.parts[i].name);
    CHECK(a.parts[i].group == b.parts[i].group);
    const Mesh ma = a.worldMesh(static_cast<int>(i)), mb = b.worldMesh(static_cast<int>(i));
    REQUIRE(ma.vertices.size() == mb.vertices.size());
    CHECK(ma.triangles == mb.triangles);
    double worst = 0;
    for (std::size_t v = 0; v < ma.vertices.size(); ++v) worst = std::max(worst, (ma.vertices[v] - mb.vertices[v]).norm());
    CHECK(worst <= 1e-9 * a.diameter);
  }
}

}  // namespace

TEST_CASE("every sample has its intended parts and groups, and closed outward meshes") {
  for (const samples::SampleSpec& spec : samples::allSamples()) {
    CAPTURE(spec.name);
    const Assembly as = samples::buildSample(spec);
    CHECK(as.warnings.empty());
    CHECK(static_cast<int>(as.parts.size()) == spec.expectedParts);
    CHECK(static_cast<int>(as.groups.size()) == spec.expectedGroups);
    for (const PartGroup& g : as.groups) {
      CAPTURE(g.index);
      CHECK(testing::closedOrientedProblem(g.shape) == "");
    }
    for (const std::string& f : spec.fixed) {
      bool found = false;
      for (const Part& p : as.parts) found = found || (p.fixed && p.name.substr(0, p.name.find('#')) == f);
      CHECK_MESSAGE(found, "fixed part " << f);
    }
    for (const std::string& s : spec.separators) {
      bool found = false;
      for (const Part& p : as.parts) found = found || (p.separator && p.fixed && p.name == s);
      CHECK_MESSAGE(found, "separator " << s);
    }
  }
}

TEST_CASE("no two parts of a sample share volume (touching is allowed)") {
  for (const samples::SampleSpec& spec : samples::allSamples()) {
    CAPTURE(spec.name);
    const Assembly as = samples::buildSample(spec);
    CHECK(testing::firstOverlap(as, 1e-6 * as.diameter) == "");
  }
}

TEST_CASE("the committed sample files equal what the generator writes now") {
  const fs::path dir = tempDir();
  for (const samples::SampleSpec& spec : samples::allSamples()) {
    CAPTURE(spec.name);
    const Assembly built = samples::buildSample(spec);
    const fs::path fresh = dir / (spec.name + ".obj");
    {
      std::ofstream out(fresh);
      writeObj(out, built);
    }
    REQUIRE_MESSAGE(fs::exists(committed(spec.name)), "run ./build/samples/dismantle_samples_gen");
    const Assembly now = loadAssembly(fresh.string());
    const Assembly file = loadAssembly(committed(spec.name).string());
    checkSameLoaded(now, file);
    // And the file holds the builders' geometry (float precision of the OBJ reader aside).
    REQUIRE(file.parts.size() == built.parts.size());
    for (std::size_t i = 0; i < built.parts.size(); ++i) {
      CHECK(file.parts[i].name == built.parts[i].name);
      CHECK((file.partBox(static_cast<int>(i)).lo - built.partBox(static_cast<int>(i)).lo).norm() < 1e-4);
    }
    CHECK(static_cast<int>(file.groups.size()) == (spec.expectedObjGroups ? spec.expectedObjGroups : spec.expectedGroups));
  }
  fs::remove_all(dir);
}

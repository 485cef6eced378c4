// Read once, in the reader process (issue 15): for every Open Inventor, VRML, STEP and IGES model
// in tests/data, the assembly loadAssemblyCrashProof builds from the child's result is the one
// loadAssembly reads here, field by field and bit for bit, with the same model key; options reach
// the child; a refusal keeps loadAssembly's message; the child's progress arrives in order.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/error.h"
#include "engine/io/child_reader.h"
#include "engine/io/load.h"
#include "engine/io/model_key.h"
#include "engine/io/step_reader.h"
#include "task_reports_util.h"

using namespace dismantle;
using dismantle::test::TaskReports;

namespace {

const std::string kData = DISMANTLE_TEST_DATA;

template <class A>
bool sameBits(const A& a, const A& b) {
  return std::memcmp(&a, &b, sizeof(A)) == 0;
}

void checkSameMesh(const Mesh& a, const Mesh& b) {
  REQUIRE(a.vertices.size() == b.vertices.size());
  for (std::size_t v = 0; v < a.vertices.size(); ++v) CHECK(sameBits(a.vertices[v], b.vertices[v]));
  CHECK(a.triangles == b.triangles);
}

void checkSameBox(const Aabb& a, const Aabb& b) {
  CHECK(sameBits(a.lo, b.lo));
  CHECK(sameBits(a.hi, b.hi));
}

void checkSameAssembly(const Assembly& a, const Assembly& b) {
  CHECK(a.file == b.file);
  CHECK(a.format == b.format);
  CHECK(a.warnings == b.warnings);
  REQUIRE(a.meshes.size() == b.meshes.size());
  for (std::size_t m = 0; m < a.meshes.size(); ++m) checkSameMesh(a.meshes[m], b.meshes[m]);
  REQUIRE(a.parts.size() == b.parts.size());
  for (std::size_t p = 0; p < a.parts.size(); ++p) {
    const Part &x = a.parts[p], &y = b.parts[p];
    CAPTURE(x.name);
    CHECK(x.index == y.index);
    CHECK(x.name == y.name);
    CHECK(x.group == y.group);
    CHECK(sameBits(x.offset, y.offset));
    CHECK(sameBits(x.fileRotation, y.fileRotation));
    CHECK(sameBits(x.fileTranslation, y.fileTranslation));
    CHECK(x.fixed == y.fixed);
    CHECK(x.separator == y.separator);
  }
  REQUIRE(a.groups.size() == b.groups.size());
  for (std::size_t g = 0; g < a.groups.size(); ++g) {
    const PartGroup &x = a.groups[g], &y = b.groups[g];
    CHECK(x.index == y.index);
    CHECK(x.mesh == y.mesh);
    CHECK(sameBits(x.R, y.R));
    CHECK(x.members == y.members);
    checkSameMesh(x.shape, y.shape);
    checkSameBox(x.box, y.box);
    CHECK(sameBits(x.principalAxes, y.principalAxes));
    CHECK(x.axesFromFile == y.axesFromFile);
  }
  REQUIRE(a.subassemblies.size() == b.subassemblies.size());
  for (std::size_t s = 0; s < a.subassemblies.size(); ++s) {
    CHECK(a.subassemblies[s].name == b.subassemblies[s].name);
    CHECK(a.subassemblies[s].parent == b.subassemblies[s].parent);
    CHECK(a.subassemblies[s].parts == b.subassemblies[s].parts);
    CHECK(a.subassemblies[s].children == b.subassemblies[s].children);
  }
  checkSameBox(a.bbox, b.bbox);
  CHECK(sameBits(a.diameter, b.diameter));
}

// The data models read through Coin or Open CASCADE (fuzz_regressions/ holds the refused ones).
std::vector<std::string> crashProneModels() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kData)) {
    const std::string path = entry.path().string();
    if (entry.is_regular_file() && readerMayCrash(path) && path.find("/fuzz_regressions/") == std::string::npos)
      files.push_back(path);
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST_CASE("every Inventor, VRML and STEP data model loads through the reader process exactly as in process") {
  const std::vector<std::string> models = crashProneModels();
  CHECK(models.size() >= 5);  // the two SGI models, their ASCII copies, AS1
  for (const std::string& model : models) {
    CAPTURE(model);
    if (isTessellatedFormat(model) && !stepImportBuiltIn()) continue;
    const Assembly here = loadAssembly(model), there = loadAssemblyCrashProof(model);
    checkSameAssembly(here, there);
    CHECK(modelHash(model, {}) == modelHash(there.file, {}));
  }
}

TEST_CASE("load options reach the reader process") {
  LoadOptions shapes;
  shapes.partLevel = LoadOptions::PartLevel::Shape;
  const std::string engine = kData + "/iv_simpleEngine/simpleEngine.iv";
  const Assembly inventor = loadAssemblyCrashProof(engine, shapes);
  CHECK(inventor.parts.size() == 23);
  checkSameAssembly(loadAssembly(engine, shapes), inventor);
  if (!stepImportBuiltIn()) return;
  LoadOptions coarse;
  coarse.partLevel = LoadOptions::PartLevel::TopLevel;
  coarse.tessellation.deflection = 0.01;
  const std::string as1 = kData + "/step_as1-oc-214/as1-oc-214.stp";
  const Assembly step = loadAssemblyCrashProof(as1, coarse);
  CHECK(step.parts.size() == 4);
  CHECK(step.triangleCount() < loadAssembly(as1).triangleCount());
  checkSameAssembly(loadAssembly(as1, coarse), step);
  LoadOptions small;
  small.maxTriangles = 1000;
  CHECK_THROWS_WITH_AS(loadAssemblyCrashProof(engine, small), doctest::Contains("more than 1000 triangles (the limit)"),
                       InputError);
}

TEST_CASE("a file refused in the reader process gives loadAssembly's message") {
  // ASCII Inventor files that our checks refuse before Coin triangulates (safe to read here too).
  for (const char* name : {"inventor_strip_index_past_coordinates.iv", "inventor_strip_material_per_face_indexed.iv",
                           "inventor_face_set_rest_after_count.iv"}) {
    const std::string file = kData + "/fuzz_regressions/" + name;
    CAPTURE(file);
    std::string here, there;
    try {
      loadAssembly(file);
    } catch (const InputError& e) {
      here = e.what();
    }
    try {
      loadAssemblyCrashProof(file);
    } catch (const InputError& e) {
      there = e.what();
    }
    CHECK_FALSE(here.empty());
    CHECK(here == there);
  }
  CHECK_THROWS_WITH_AS(loadAssemblyCrashProof(kData + "/no_such_model.iv"), doctest::Contains("no such file"), InputError);
}

TEST_CASE("the reader process's progress arrives in order, then the assembling") {
  if (!stepImportBuiltIn()) return;
  TaskReports reports;
  LoadOptions options;
  options.task = &reports;
  loadAssemblyCrashProof(kData + "/step_as1-oc-214/as1-oc-214.stp", options);
  REQUIRE(reports.stages.size() >= 9);
  CHECK(reports.stages.front().second == "reading the file in a separate process");
  CHECK(reports.hasStage("reading the STEP file"));
  for (int shape = 1; shape <= 5; ++shape) CHECK(reports.hasStage("tessellating " + std::to_string(shape) + " of 5 shapes"));
  CHECK(reports.stages.back() == std::pair<double, std::string>(1.0, "assembling parts"));
  for (std::size_t i = 1; i < reports.stages.size(); ++i) CHECK(reports.stages[i - 1].first <= reports.stages[i].first);
}

// The file's product structure survives loading (issue 21): glTF nodes, STEP assembly instances
// and Inventor groups named by a Label become Assembly::subassemblies, nested and named as in
// the file; formats without structure have none.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <unistd.h>

#include "engine/io/load.h"
#include "engine/io/step_reader.h"

using namespace dismantle;
namespace fs = std::filesystem;

namespace {

const std::string kData = DISMANTLE_TEST_DATA;

// "name{child{...} part part}" for each top-level subassembly, then the parts in none.
std::string outline(const Assembly& as) {
  std::vector<char> inSub(as.parts.size(), 0);
  std::function<std::string(int)> one = [&](int s) {
    const Subassembly& x = as.subassemblies[std::size_t(s)];
    std::string text = x.name + "{";
    for (int c : x.children) text += one(c) + " ";
    for (int p : x.parts) {
      text += as.parts[std::size_t(p)].name + " ";
      inSub[std::size_t(p)] = 1;
    }
    text.back() = '}';
    return text;
  };
  std::string out;
  for (std::size_t s = 0; s < as.subassemblies.size(); ++s)
    if (as.subassemblies[s].parent < 0) out += one(int(s)) + " ";
  for (const Part& p : as.parts)
    if (!inSub[std::size_t(p.index)]) out += p.name + " ";
  if (!out.empty()) out.pop_back();
  return out;
}

// AS1 (CAx-IF): rod, two l-brackets with three nut-bolt assemblies each, and the plate.
const std::string kAs1Outline =
    "rod-assembly_1{nut_1 nut_2 rod_1} "
    "l-bracket-assembly_1{nut-bolt-assembly_1{bolt_1 nut_3} nut-bolt-assembly_2{bolt_1#2 nut_3#2} "
    "nut-bolt-assembly_3{bolt_1#3 nut_3#3} l-bracket_1} "
    "l-bracket-assembly_2{nut-bolt-assembly_1#2{bolt_1#4 nut_3#4} nut-bolt-assembly_2#2{bolt_1#5 nut_3#5} "
    "nut-bolt-assembly_3#2{bolt_1#6 nut_3#6} l-bracket_1#2} "
    "plate_1";

}  // namespace

TEST_CASE("AS1 glb: the glTF node hierarchy is the named, nested subassembly tree") {
  const Assembly as = loadAssembly(kData + "/step_as1-oc-214/derived/as1-oc-214.glb");
  CHECK(as.subassemblies.size() == 9);
  CHECK(outline(as) == kAs1Outline);
  for (std::size_t s = 0; s < as.subassemblies.size(); ++s) CHECK(as.subassemblies[s].parent < int(s));
}

TEST_CASE("AS1 STEP: the product structure's assembly instances are the same tree") {
  if (!stepImportBuiltIn()) return;  // a build without Open CASCADE (step_reader_test.cpp covers the refusal)
  const Assembly as = loadAssembly(kData + "/step_as1-oc-214/as1-oc-214.stp");
  CHECK(outline(as) == kAs1Outline);
}

TEST_CASE("Inventor: groups named by a Label above the part groups are subassemblies") {
  const fs::path dir = fs::temp_directory_path() / ("dismantle_cad_tree_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "arm.iv").string();
  // Auto part level: the nearest named group is a part (pin, link, base); "arm" and "hand" hold
  // parts, the unnamed wrapper holds everything (it is the common node).
  std::ofstream(path) << R"(#Inventor V2.1 ascii
Separator {
  Separator { Label { label "arm" }
    Separator { Label { label "pin" } Cube {} }
    Separator { Label { label "hand" }
      Separator { Label { label "link" } Translation { translation 3 0 0 } Cube {} }
      Separator { Label { label "finger" } Translation { translation 6 0 0 } Cube {} }
    }
  }
  Separator { Label { label "base" } Translation { translation 0 5 0 } Cube {} }
  Separator { Label { label "lonely" } Separator { Label { label "nut" } Translation { translation 0 9 0 } Cube {} } }
}
)";
  const Assembly as = loadAssembly(path);
  CHECK(outline(as) == "arm{hand{link finger} pin} base nut");  // "lonely" holds one part: no subassembly
  // TopLevel parts leave nothing above them.
  LoadOptions top;
  top.partLevel = LoadOptions::PartLevel::TopLevel;
  CHECK(loadAssembly(path, top).subassemblies.empty());
  fs::remove_all(dir);
}

TEST_CASE("OBJ has no structure") {
  CHECK(loadAssembly(kData + "/step_as1-oc-214/derived/as1-oc-214.obj").subassemblies.empty());
}

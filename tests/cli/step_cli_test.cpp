// `dismantle info` on STEP files (issue 13): the AS1 assembly opens from the command line; a cut
// copy gives one line naming the file and the problem, exit status 1; damaged data never crashes.
#include <doctest/doctest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <random>

#include "engine/io/step_reader.h"
#include "preprocess_cli_util.h"

using namespace dismantle::preprocess_cli;

namespace {
const std::string kStep = std::string(DISMANTLE_TEST_DATA) + "/step_as1-oc-214/as1-oc-214.stp";
}

TEST_CASE("info opens the AS1 STEP file") {
  const RunResult r = runDismantle("info " + quote(kStep) + " --json");
  CAPTURE(r.err);
  if (!dismantle::stepImportBuiltIn()) {
    CHECK(r.exitCode == 1);
    CHECK(r.err.find("STEP import is not built in") != std::string::npos);
    return;
  }
  REQUIRE(r.exitCode == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["format"] == "step");
  CHECK(j["parts"].size() == 18);
  CHECK(j["groups"] == 9);
  CHECK(j["meshes"] == 5);
  CHECK(j["parts"][0]["name"] == "nut_1");
  CHECK(j["warnings"].empty());
  const RunResult top = runDismantle("info " + quote(kStep) + " --json --part-level top");
  REQUIRE(top.exitCode == 0);
  CHECK(nlohmann::json::parse(top.out)["parts"].size() == 4);
}

TEST_CASE("info on a truncated STEP file: one clear line") {
  ScratchDir dir;
  const std::string text = readFile(kStep);
  const std::string cut = dir.file("cut.step");
  writeFile(cut, text.substr(0, text.size() / 3));
  const RunResult r = runDismantle("info " + quote(cut));
  CAPTURE(r.err);
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("dismantle: " + cut + ": the STEP file is truncated") == 0);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK(r.out.empty());
}

TEST_CASE("info on damaged STEP data: loads with a warning or one clear line, never a crash") {
  if (!dismantle::stepImportBuiltIn()) return;
  // Characters of the DATA section replaced at random, header and terminator kept: OCCT meets
  // mistyped and dangling references, and its translators dereference null handles on most such
  // files (29 of 40 crashed the process before step_reader installed OCCT's fault handlers). One
  // process per file: OCCT recovers from a fault by a long jump that skips destructors, and a
  // process that has done so many times is not to be trusted (step_reader.h).
  ScratchDir dir;
  const std::string text = readFile(kStep);
  const std::size_t begin = text.find("DATA;") + 6, end = text.rfind("ENDSEC;");
  const std::string alphabet = "0123456789#(),;'.=EAZ ";
  int loaded = 0, refused = 0, faulted = 0;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    std::mt19937 rng(seed);
    std::string mutated = text;
    const int changes = seed % 3 == 0 ? 200 : 8;
    for (int k = 0; k < changes; ++k) mutated[begin + rng() % (end - begin)] = alphabet[rng() % alphabet.size()];
    const std::string path = dir.file("mutated" + std::to_string(seed) + ".stp");
    writeFile(path, mutated);
    const RunResult r = runDismantle("info " + quote(path) + " --json");
    CAPTURE(path);
    CAPTURE(r.err);
    REQUIRE((r.exitCode == 0 || r.exitCode == 1));
    if (r.exitCode == 0) {
      ++loaded;
      const nlohmann::json j = nlohmann::json::parse(r.out);
      CHECK(j["parts"].size() <= 18);
      CHECK(!j["warnings"].empty());  // what OCCT could not translate is said
    } else {
      ++refused;
      faulted += r.err.find("faulted") != std::string::npos;
      CHECK(r.err.find("dismantle: " + path + ": ") == 0);
      CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    }
  }
  MESSAGE(loaded << " loaded with warnings, " << refused << " refused (" << faulted << " after a fault in OCCT)");
}

// Issue 13: the tessellation is part of the model's key. Static information made from AS1 meshed
// at one deflection serves `plan` loading it the same way, and is refused, naming the deflection
// and the option to pass, for any other (the defaults included).
TEST_CASE("preprocess --deflection, then plan: the same deflection uses the file, another is refused") {
  if (!dismantle::stepImportBuiltIn()) return;
  ScratchDir dir;
  const std::string info = dir.file("as1.dstat");
  // Coarse and few samples: this is about which file serves, not about the relations.
  const RunResult pre = runDismantle("preprocess " + quote(kStep) + " -o " + quote(info) +
                                     " --deflection 0.004 --res 1 --stops 8 --lambda 4 --quiet");
  CAPTURE(pre.err);
  REQUIRE(pre.exitCode == 0);
  const RunResult shown = runDismantle("info " + quote(info) + " --json");
  REQUIRE(shown.exitCode == 0);
  CHECK(nlohmann::json::parse(shown.out)["tessellation"]["deflection"] == 0.004);

  const RunResult same = runDismantle("plan " + quote(info) + " --require nut_1 --json --deflection 0.004");
  CAPTURE(same.err);
  CHECK((same.exitCode == 0 || same.exitCode == 4));  // planned (solved or not), not refused
  CHECK(nlohmann::json::parse(same.out).contains("phases"));

  for (const std::string other : {"", " --deflection 0.002"}) {
    const RunResult r = runDismantle("plan " + quote(info) + " --require nut_1" + other);
    CAPTURE(other);
    CAPTURE(r.err);
    CHECK(r.exitCode == 1);
    CHECK(r.err.find("another tessellation") != std::string::npos);
    CHECK(r.err.find("pass --deflection 0.004") != std::string::npos);
  }
}

TEST_CASE("--deflection and --mesh-angle: bad values refused, the triangle count follows, no effect said for OBJ") {
  for (const std::string bad : {"--deflection 0", "--deflection 0.5", "--deflection fine", "--mesh-angle 2"}) {
    const RunResult r = runDismantle("info " + quote(kStep) + " " + bad);
    CAPTURE(bad);
    CHECK(r.exitCode == 2);
    CHECK(r.err.find(bad.substr(0, bad.find(' '))) != std::string::npos);
  }
  const std::string obj = std::string(DISMANTLE_TEST_DATA) + "/step_as1-oc-214/derived/as1-oc-214.obj";
  const RunResult r = runDismantle("info " + quote(obj) + " --deflection 0.002 --json");
  CHECK(r.exitCode == 0);
  CHECK(r.err.find("no effect") != std::string::npos);
  if (!dismantle::stepImportBuiltIn()) return;
  const RunResult coarse = runDismantle("info " + quote(kStep) + " --json --deflection 0.004 --mesh-angle 1");
  const RunResult standard = runDismantle("info " + quote(kStep) + " --json");
  REQUIRE(coarse.exitCode == 0);
  REQUIRE(standard.exitCode == 0);
  CHECK(nlohmann::json::parse(coarse.out)["triangles"] < nlohmann::json::parse(standard.out)["triangles"]);
  CHECK(coarse.err.find("no effect") == std::string::npos);
}

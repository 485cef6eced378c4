// `dismantle blocking --json`, `export` and `info` on a static-information file written here
// from known stage results (the real stages are exercised end to end in preprocess_cli_e2e_test).
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "engine/io/load.h"
#include "engine/preprocess/pipeline.h"
#include "engine/preprocess/stages.h"
#include "engine/store/content_hash.h"
#include "engine/store/static_info_file.h"
#include "preprocess_cli_util.h"

using namespace dismantle;
using namespace dismantle::preprocess_cli;
namespace fs = std::filesystem;

namespace {

// Known stage results: shapes shrunk to half size, lid blocked downwards by the base, one dual
// chain of the lid with a primary and a secondary blocker.
PreprocessStages knownStages() {
  PreprocessStages s;
  s.shrink = [](const Assembly& as, const PreprocessParams&, TaskContext&) {
    std::vector<Mesh> shapes;
    for (const PartGroup& g : as.groups) shapes.push_back(g.shape.transformed(0.5 * Mat3::Identity(), Vec3::Zero()));
    return shapes;
  };
  s.contacts = [](const Assembly&, double, TaskContext&) { return std::vector<std::pair<int, int>>{{0, 1}}; };
  s.directions = prepareActions;
  s.blocking = [](const Assembly&, StaticInfo& info, TaskContext&) {
    PartActions& lid = info.actions[1];
    lid.singular[5].blockers.push_back({0, fullMask(info.params.res)});  // S(−z)
    lid.singular[0].blockers.push_back({2, 0x1});
    lid.dual[0].primaryBlockers.push_back({2, 7});
    lid.dual[0].secondaryBlockers.push_back({0, {{0, 3}, {10, 10}}});
  };
  s.unities = [](const StaticInfo&) { return std::vector<std::pair<int, int>>{}; };
  return s;
}

struct Fixture {
  ScratchDir dir;
  std::string model = dir.file("boxes.obj");
  std::string info = dir.file("boxes.dsi");
  Fixture() {
    writeFile(model, threeBoxObj());
    const Assembly as = loadAssembly(model);
    PreprocessParams params;
    params.fixed = {"base"};
    NullTaskContext ctx;
    StaticInfo si = runPipeline(as, params, ctx, store::modelContentHash(model), knownStages(), "cpu");
    si.modelFile = fs::absolute(model).string();
    writeStaticInfo(info, si);
  }
};

const nlohmann::json* find(const nlohmann::json& list, int part, int action) {
  for (const auto& e : list)
    if (e["part"] == part && e["action"] == action) return &e;
  return nullptr;
}

}  // namespace

TEST_CASE("blocking --json prints every stored relation in SPEC §6's shape") {
  Fixture f;
  RunResult r = runDismantle("blocking " + quote(f.info) + " --json");
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  REQUIRE(j["parts"].size() == 3);
  CHECK(j["parts"][1]["name"] == "lid");
  CHECK(j["parts"][0]["fixed"] == true);
  CHECK(j["parts"][0]["separator"] == false);
  CHECK(j["params"]["res"] == 5);
  CHECK(j["params"]["stops"] == 255);
  CHECK(j["params"]["fixed"] == nlohmann::json::array({"base"}));
  CHECK(j["samples"]["res"] == 5);
  CHECK(j["samples"]["fov_deg"] == 2.0);
  CHECK(j["singular"].size() == 12);  // lid and peg, 6 world axes each; the fixed base has none
  CHECK(j["dual"].size() == 48);

  const nlohmann::json* down = find(j["singular"], 1, 5);
  REQUIRE(down);
  CHECK((*down)["dir"] == nlohmann::json::array({-0.0, -0.0, -1.0}));
  REQUIRE((*down)["blockers"].size() == 1);
  CHECK((*down)["blockers"][0]["part"] == 0);
  CHECK((*down)["blockers"][0]["mask"] == "0x1ffffff");
  CHECK((*find(j["singular"], 1, 0))["blockers"][0]["mask"] == "0x1");
  CHECK((*find(j["singular"], 2, 0))["blockers"].empty());

  const nlohmann::json* chain = find(j["dual"], 1, 0);
  REQUIRE(chain);
  CHECK((*chain)["primary"] == nlohmann::json::array({1.0, 0.0, 0.0}));
  CHECK((*chain)["secondary"] == nlohmann::json::array({0.0, 1.0, 0.0}));
  CHECK((*chain)["stops"] == 255);
  CHECK((*chain)["delta"].get<double>() == doctest::Approx(std::sqrt(6.0 * 6 + 4 * 4 + 3 * 3) / 255));
  CHECK((*chain)["primary_blockers"] == nlohmann::json::parse(R"([{"part":2,"first_blocked_stop":7}])"));
  CHECK((*chain)["secondary_blockers"] == nlohmann::json::parse(R"([{"part":0,"stops":[[0,3],[10,10]]}])"));
  CHECK(j["contacts"] == nlohmann::json::parse("[[0,1]]"));

  RunResult one = runDismantle("blocking " + quote(f.info) + " --part lid --json");
  REQUIRE(one.exitCode == 0);
  const nlohmann::json k = nlohmann::json::parse(one.out);
  CHECK(k["singular"].size() == 6);
  CHECK(k["dual"].size() == 24);
  CHECK(k["parts"].size() == 3);  // the part table stays complete so indices resolve

  RunResult none = runDismantle("blocking " + quote(f.info) + " --part nosuch --json");
  CHECK(none.exitCode == 1);
  CHECK(none.err.find("no part named 'nosuch'") != std::string::npos);

  RunResult text = runDismantle("blocking " + quote(f.info) + " --part lid");
  CHECK(text.exitCode == 0);
  CHECK(text.out.find("lid") != std::string::npos);
}

TEST_CASE("export writes the shrunk or original meshes in world placement, one object per part") {
  Fixture f;
  for (bool shrunk : {true, false}) {
    const std::string out = f.dir.file(shrunk ? "shrunk.obj" : "original.obj");
    RunResult r = runDismantle("export " + quote(f.info) + (shrunk ? " --shrunk" : " --original") + " -o " + quote(out));
    REQUIRE_MESSAGE(r.exitCode == 0, r.err);
    const Assembly exported = loadAssembly(out), model = loadAssembly(f.model);
    REQUIRE(exported.parts.size() == 3);
    for (int p = 0; p < 3; ++p) {
      CHECK(exported.parts[p].name == model.parts[p].name);
      const Aabb a = exported.partBox(p), b = model.partBox(p);
      const double scale = shrunk ? 0.5 : 1.0;
      CHECK((a.center() - b.center()).norm() < 1e-12);
      CHECK(((a.hi - a.lo) - scale * (b.hi - b.lo)).norm() < 1e-12);
    }
  }
  // A model file works for --original, not for --shrunk.
  CHECK(runDismantle("export " + quote(f.model) + " --original -o " + quote(f.dir.file("m.obj"))).exitCode == 0);
  RunResult r = runDismantle("export " + quote(f.model) + " --shrunk -o " + quote(f.dir.file("m2.obj")));
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("--shrunk needs the output of `dismantle preprocess`") != std::string::npos);
  CHECK(runDismantle("export " + quote(f.info) + " --shrunk --original -o x.obj").exitCode == 2);
  CHECK(runDismantle("export " + quote(f.info) + " --shrunk").exitCode == 2);
}

TEST_CASE("export refuses a stale file and finds a model moved along with it") {
  Fixture f;
  ScratchDir moved;
  fs::copy_file(f.info, moved.file("boxes.dsi"));
  fs::copy_file(f.model, moved.file("boxes.obj"));
  writeFile(f.model, threeBoxObj() + "# edited\n");  // the recorded model changed
  RunResult stale = runDismantle("export " + quote(f.info) + " --original -o " + quote(f.dir.file("x.obj")));
  CHECK(stale.exitCode == 1);
  CHECK(stale.err.find("stale static information") != std::string::npos);
  CHECK_FALSE(fs::exists(f.dir.file("x.obj")));
  // --model points at the right one.
  CHECK(runDismantle("export " + quote(f.info) + " --original --model " + quote(moved.file("boxes.obj")) + " -o " +
                     quote(f.dir.file("y.obj")))
            .exitCode == 0);
  fs::remove(f.model);  // gone: the copy beside the moved file is found
  CHECK(runDismantle("export " + quote(moved.file("boxes.dsi")) + " --shrunk -o " + quote(moved.file("z.obj"))).exitCode == 0);
  fs::remove(moved.file("boxes.obj"));
  RunResult lost = runDismantle("export " + quote(moved.file("boxes.dsi")) + " --shrunk -o " + quote(moved.file("w.obj")));
  CHECK(lost.exitCode == 1);
  CHECK(lost.err.find("cannot find the model") != std::string::npos);
}

TEST_CASE("info accepts a static-information file, corrupt files are refused cleanly") {
  Fixture f;
  RunResult text = runDismantle("info " + quote(f.info));
  REQUIRE_MESSAGE(text.exitCode == 0, text.err);
  CHECK(text.out.find("dismantle static information") != std::string::npos);
  RunResult js = runDismantle("info " + quote(f.info) + " --json");
  REQUIRE(js.exitCode == 0);
  const nlohmann::json j = nlohmann::json::parse(js.out);
  CHECK(j["format"] == "static-info");
  CHECK(j["parts"].size() == 3);
  CHECK(j["blocking_relations"]["singular"] == 2);

  std::string bytes = readFile(f.info);
  writeFile(f.dir.file("cut.dsi"), bytes.substr(0, bytes.size() / 2));
  bytes[bytes.size() - 5] ^= 0x40;
  writeFile(f.dir.file("flip.dsi"), bytes);
  for (const char* bad : {"cut.dsi", "flip.dsi"})
    for (const char* cmd : {"blocking", "info"}) {
      RunResult r = runDismantle(std::string(cmd) + " " + quote(f.dir.file(bad)) + " --json");
      CHECK(r.exitCode == 1);
      CHECK(r.err.find(std::string(bad) + ": ") != std::string::npos);
    }
}

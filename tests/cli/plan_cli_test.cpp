// `dismantle plan FILE --require NAME… [--designate NAME=ACTION] [--workspace W] --json` (SPEC §6)
// on the crate and dual-bolt samples: the JSON shape, the known answers, designations of every
// kind, workspaces, the exit status of an unsolved problem, and clear errors on bad input.
#include <doctest/doctest.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "preprocess_cli_util.h"

using namespace dismantle::preprocess_cli;
using nlohmann::json;

namespace {

std::string sample(const std::string& name) { return std::string(DISMANTLE_SOURCE_DIR) + "/samples/" + name; }

std::vector<std::string> names(const json& parts) { return parts.get<std::vector<std::string>>(); }

// SPEC §6 shape of `plan --json`, and its internal consistency: phases are the sequence grouped
// by phase, the layers are the phases in reverse, actions carry their type's fields.
void checkShape(const json& j) {
  REQUIRE(j.is_object());
  for (const char* k : {"solved", "phases", "layers", "sequence", "problems"}) REQUIRE_MESSAGE(j.contains(k), k);
  CHECK(j["solved"].is_boolean());
  auto checkAction = [](const json& a, bool withDistance) {
    const std::string type = a.at("type");
    if (type == "singular") {
      CHECK(a.at("dir").size() == 3);
    } else if (type == "dual") {
      CHECK(a.at("primary").size() == 3);
      CHECK(a.at("secondary").size() == 3);
      CHECK(a.at("stop").get<int>() >= 0);
    } else {
      REQUIRE(type == "extended");
      CHECK(a.at("path").size() >= 1);
      for (const json& v : a["path"]) CHECK(v.size() == 3);
    }
    if (withDistance) CHECK(a.at("distance").get<double>() >= 0);
  };
  std::map<int, std::set<int>> byPhase;
  std::set<int> inSequence;
  for (const json& s : j["sequence"]) {
    CHECK(s.at("partition").is_number_integer());
    CHECK(!s.at("parts").empty());
    checkAction(s.at("action"), true);
    byPhase[s.at("phase").get<int>()].insert(s["partition"].get<int>());
    CHECK(inSequence.insert(s["partition"].get<int>()).second);  // each partition once
  }
  REQUIRE(j["phases"].size() == byPhase.size());
  REQUIRE(j["layers"].size() == j["phases"].size());
  int lastPhase = -1;
  for (const json& s : j["sequence"]) {  // removal order: phases never go back
    CHECK(s["phase"].get<int>() >= lastPhase);
    lastPhase = s["phase"].get<int>();
  }
  for (std::size_t k = 0; k < j["phases"].size(); ++k) {
    std::set<int> actors;
    for (const json& a : j["phases"][k].at("actors")) {
      actors.insert(a.at("partition").get<int>());
      CHECK(!a.at("parts").empty());
      checkAction(a.at("action"), false);
    }
    CHECK(actors == byPhase[static_cast<int>(k)]);
    const json& layer = j["layers"][j["layers"].size() - 1 - k];
    CHECK(std::set<int>(layer.begin(), layer.end()) == actors);
  }
  for (const json& p : j["problems"]) {
    CHECK(p.at("partition").is_number_integer());
    CHECK(p.at("reason").is_string());
    CHECK(p.at("blockers").is_array());
  }
  CHECK(j["solved"].get<bool>() == j["problems"].empty());
}

std::vector<std::vector<std::string>> sequenceParts(const json& j) {
  std::vector<std::vector<std::string>> out;
  for (const json& s : j["sequence"]) out.push_back(names(s["parts"]));
  return out;
}

struct Crate {
  ScratchDir dir;
  std::string info = dir.file("crate.dsi");
  Crate() {
    const RunResult pre = runDismantle("preprocess " + quote(sample("crate.obj")) + " -o " + quote(info) + " --fixed crate");
    REQUIRE_MESSAGE(pre.exitCode == 0, pre.err);
  }
  RunResult plan(const std::string& args) const { return runDismantle("plan " + quote(info) + " " + args); }
};

}  // namespace

TEST_CASE("plan --json on the crate: lid, then the small cargo, then the large one") {
  Crate c;
  const RunResult r = c.plan("--require cargo_large --json");
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  const json j = json::parse(r.out);
  checkShape(j);
  CHECK(j["solved"] == true);
  CHECK(sequenceParts(j) == std::vector<std::vector<std::string>>{{"lid"}, {"cargo_small"}, {"cargo_small#2"}, {"cargo_large"}});
  REQUIRE(j["phases"].size() == 3);
  CHECK(j["phases"][1]["actors"].size() == 2);  // both small ones in one phase, next to each other
  for (const json& s : j["sequence"]) {
    CHECK(s["action"]["type"] == "singular");
    CHECK(s["action"]["dir"] == json::array({0.0, 0.0, 1.0}));
    // SPEC §3.2: lifted straight out of a box, nothing passes through anything.
    CHECK(s["interference"] == 0.0);
    CHECK(s["interference_with"].is_null());
    CHECK(s["within_tolerance"] == true);
  }
  CHECK(j["tolerance"].get<double>() > 0);  // the default, 0.0075 of the diagonal
  CHECK(j["max_interference"] == 0.0);
  CHECK(j["tolerance_relations"].empty());
  // With the tolerance off the plan is the same and the interference only reported.
  const json off = json::parse(c.plan("--require cargo_large --json --tolerance off").out);
  CHECK(off["tolerance"] == "off");
  CHECK(off["sequence"] == j["sequence"]);
  CHECK(c.plan("--require cargo_large --tolerance -1").exitCode == 2);
  // Without --json: a summary, same exit status.
  const RunResult text = c.plan("--require cargo_large");
  CHECK(text.exitCode == 0);
  CHECK(text.out.find("solved, 4 steps in 3 phases") != std::string::npos);
}

TEST_CASE("plan --designate: singular, extended and an explosion, a futile one exits 4 with problems") {
  Crate c;
  SUBCASE("the lid slides off along +x") {
    const RunResult r = c.plan("--require cargo_large --designate 'lid=S(+x)' --json");
    REQUIRE_MESSAGE(r.exitCode == 0, r.err);
    const json j = json::parse(r.out);
    checkShape(j);
    REQUIRE(j["sequence"][0]["parts"] == json::array({"lid"}));
    CHECK(j["sequence"][0]["action"]["dir"] == json::array({1.0, 0.0, 0.0}));
  }
  SUBCASE("an extended motion for the lid, with the explosion layout") {
    const RunResult r = c.plan("--require cargo_large --designate 'lid=E(0,0,10,1,0,0)' --explode --json");
    REQUIRE_MESSAGE(r.exitCode == 0, r.err);
    const json j = json::parse(r.out);
    checkShape(j);
    const json& a = j["sequence"][0]["action"];
    CHECK(a["type"] == "extended");
    CHECK(a["path"] == json::parse("[[0.0,0.0,10.0],[1.0,0.0,0.0]]"));
    CHECK(a["distance"].get<double>() == doctest::Approx(10.0));
    const json& off = j.at("explosion").at("part_offsets");
    for (const char* part : {"lid", "cargo_small", "cargo_small#2", "cargo_large"}) CHECK_MESSAGE(off.contains(part), part);
    CHECK_FALSE(off.contains("crate"));
    CHECK(off["lid"][0].get<double>() > 0);  // along its last leg, +x
    // The view it is laid out for (what render draws): the crate is Z-up, seen from the iso camera.
    const json& view = j.at("explosion").at("view");
    CHECK(view["up_axis"] == "z");
    CHECK(view["right"].size() == 3);
    CHECK(view["up"][2].get<double>() > 0.5);  // the screen's up leans on +z
    CHECK(view["spread"][0].get<double>() > 0);
  }
  SUBCASE("down through the fixed crate is futile") {
    const RunResult r = c.plan("--require cargo_large --designate 'lid=S(-z)' --json");
    CHECK(r.exitCode == 4);
    const json j = json::parse(r.out);
    checkShape(j);
    CHECK(j["solved"] == false);
    CHECK(j["sequence"].empty());
    std::map<std::string, std::string> reasons;
    for (const json& p : j["problems"]) reasons[names(p["parts"])[0] + ":" + p["reason"].get<std::string>()] = "";
    CHECK(reasons.count("cargo_large:stuck"));
    CHECK(reasons.count("lid:futile"));
    CHECK_FALSE(reasons.count("lid:problem"));  // designated: followed, not blamed
  }
}

TEST_CASE("plan --json on the dual bolts: the bolts need dual motions, distance is stop times delta") {
  ScratchDir dir;
  const std::string info = dir.file("bolts.dsi");
  const RunResult pre = runDismantle("preprocess " + quote(sample("dual_bolts.obj")) + " -o " + quote(info));
  REQUIRE_MESSAGE(pre.exitCode == 0, pre.err);
  const RunResult r = runDismantle("plan " + quote(info) + " --require A --json");
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  const json j = json::parse(r.out);
  checkShape(j);
  CHECK(j["solved"] == true);
  const RunResult blk = runDismantle("blocking " + quote(info) + " --json");
  REQUIRE(blk.exitCode == 0);
  const double delta = json::parse(blk.out)["dual"][0]["delta"].get<double>();
  int duals = 0;
  for (const json& s : j["sequence"])
    if (s["action"]["type"] == "dual") {
      ++duals;
      CHECK(names(s["parts"])[0].rfind("bolt", 0) == 0);
      CHECK(s["action"]["distance"].get<double>() == doctest::Approx(s["action"]["stop"].get<int>() * delta));
    }
  CHECK(duals == 2);
}

TEST_CASE("plan --workspace writes the problem, planning the workspace gives the same plan") {
  Crate c;
  const std::string ws = c.dir.file("crate.workspace.json");
  const RunResult first = c.plan("--require cargo_large --designate 'lid=S(+y)' --workspace " + quote(ws) + " --json");
  REQUIRE_MESSAGE(first.exitCode == 0, first.err);
  const json a = json::parse(first.out);
  const RunResult again = runDismantle("plan " + quote(ws) + " --json");
  REQUIRE_MESSAGE(again.exitCode == 0, again.err);
  json b = json::parse(again.out);
  CHECK(b["sequence"] == a["sequence"]);
  CHECK(b["phases"] == a["phases"]);
  CHECK(b["sequence"][0]["action"]["dir"] == json::array({0.0, 1.0, 0.0}));
  // A workspace that is not JSON: a clear error naming it, and it is left as it was.
  const std::string bad = c.dir.file("bad.json");
  writeFile(bad, "{\"parts\": [");
  const RunResult e = runDismantle("plan " + quote(bad) + " --json");
  CHECK(e.exitCode == 1);
  CHECK(e.err.find("bad.json") != std::string::npos);
  CHECK(readFile(bad) == "{\"parts\": [");
}

TEST_CASE("plan: bad input gets a clear message and the documented exit status, never a crash") {
  Crate c;
  struct Case {
    std::string args;
    int exit;
    std::string says;
  };
  const std::vector<Case> cases = {
      {"--json", 2, "at least one --require"},
      {"--require nosuch --json", 2, "no part named 'nosuch'"},
      {"--require lid --designate lid --json", 2, "NAME=ACTION"},
      {"--require lid --designate 'lid=S(bogus)' --json", 2, "bogus"},
      {"--require lid --designate 'nosuch=S(+z)' --json", 2, "no part named 'nosuch'"},
      {"--require lid --designate 'lid=S(1,1,0)' --json", 1, "no evaluated removal action"},
      {"--require lid --designate 'lid=S(+z)#99' --json", 1, "sample"},
      {"--require lid --fuse lid,nosuch --json", 2, "no part named 'nosuch'"},
  };
  for (const Case& k : cases) {
    const RunResult r = c.plan(k.args);
    CHECK_MESSAGE(r.exitCode == k.exit, k.args << ": " << r.err);
    CHECK_MESSAGE(r.err.find(k.says) != std::string::npos, k.args << ": " << r.err);
    CHECK_MESSAGE(r.out.empty(), k.args);
  }
  // Missing, empty, truncated and foreign files.
  const std::string empty = c.dir.file("empty.dsi"), trunc = c.dir.file("trunc.dsi"), text = c.dir.file("notes.txt");
  writeFile(empty, "");
  writeFile(trunc, readFile(c.info).substr(0, 100));
  writeFile(text, "hello");
  const std::vector<std::pair<std::string, std::string>> files = {
      {c.dir.file("missing.dsi"), "cannot open"}, {empty, "empty file"}, {trunc, "truncated"}, {text, "not"}};
  for (const auto& [f, says] : files) {
    const RunResult r = runDismantle("plan " + quote(f) + " --require lid --json");
    CHECK_MESSAGE(r.exitCode == 1, f << ": " << r.err);
    CHECK_MESSAGE(r.err.find(std::filesystem::path(f).filename().string()) != std::string::npos, r.err);
    CHECK_MESSAGE(r.err.find(says) != std::string::npos, r.err);
    CHECK(r.out.empty());
  }
  CHECK(runDismantle("plan").exitCode == 2);
}

// Issue 12 / SPEC §6: where peeling stalls, --suggest names the subassembly that leaves as one,
// and --auto-fuse fuses it and plans inside it (fused_pair, Fig. 3.5: B and C interlock in the
// fixed tunnel A; fused they slide out along +x, then B lifts off C).
TEST_CASE("plan --suggest names the interlocked combs, --auto-fuse solves with them") {
  ScratchDir dir;
  const std::string info = dir.file("pair.dsi");
  const RunResult pre =
      runDismantle("preprocess " + quote(sample("fused_pair.obj")) + " --fixed A -o " + quote(info));
  REQUIRE_MESSAGE(pre.exitCode == 0, pre.err);

  const RunResult stuck = runDismantle("plan " + quote(info) + " --require B --suggest --json");
  CHECK(stuck.exitCode == 4);
  const json s = json::parse(stuck.out);
  CHECK(s["solved"] == false);
  REQUIRE(s["suggestions"].size() >= 1);
  const json& first = s["suggestions"][0];
  CHECK(names(first["parts"]) == std::vector<std::string>{"B", "C"});
  CHECK(names(first["frees"]) == std::vector<std::string>{"B"});
  CHECK(first["action"]["type"] == "singular");
  CHECK(first["action"]["dir"] == json::array({1.0, 0.0, 0.0}));
  CHECK(first["contact_connected"] == true);
  // Without --suggest the field is not there (SPEC §6: the flag adds it) ...
  const RunResult plain = runDismantle("plan " + quote(info) + " --require B --json");
  CHECK_FALSE(json::parse(plain.out).contains("suggestions"));
  // ... and the summary lists the suggestion as a sentence.
  const RunResult text = runDismantle("plan " + quote(info) + " --require B");
  CHECK(text.out.find("suggestion: fuse B with C") != std::string::npos);

  const RunResult fused = runDismantle("plan " + quote(info) + " --require B --auto-fuse --json");
  REQUIRE_MESSAGE(fused.exitCode == 0, fused.err);
  const json f = json::parse(fused.out);
  CHECK(f["solved"] == true);
  REQUIRE(f["auto_fused"].size() == 1);
  CHECK(names(f["auto_fused"][0]["parts"]) == std::vector<std::string>{"B", "C"});
  REQUIRE(f["sequence"].size() == 2);
  CHECK(names(f["sequence"][0]["parts"]) == std::vector<std::string>{"B", "C"});  // the fused set moves as one
  CHECK(f["sequence"][0]["action"]["dir"] == json::array({1.0, 0.0, 0.0}));
  CHECK(names(f["sequence"][1]["parts"]) == std::vector<std::string>{"B"});
  CHECK(f["within_tolerance"] == true);
}

// Issue 12, repeated constellations: one --fuse-all-like on the first cylinder's piston and
// valves fuses the same set in every cylinder of the synthetic engine.
TEST_CASE("plan --fuse-all-like fuses the piston and valves of every cylinder") {
  ScratchDir dir;
  const std::string info = dir.file("engine.dsi");
  const RunResult pre = runDismantle("preprocess " + quote(sample("synthetic_engine.obj")) + " -o " + quote(info));
  REQUIRE_MESSAGE(pre.exitCode == 0, pre.err);
  const RunResult r = runDismantle("plan " + quote(info) +
                                   " --require piston_2 --fuse-all-like piston_1,intake_valve_1,exhaust_valve_1 --json");
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  const json j = json::parse(r.out);
  REQUIRE(j["fused_like"].size() >= 2);
  CHECK(names(j["fused_like"][0]["parts"]) == std::vector<std::string>{"piston_1", "intake_valve_1", "exhaust_valve_1"});
  for (const json& f : j["fused_like"]) {
    const std::vector<std::string> parts = names(f["parts"]);
    REQUIRE(parts.size() == 3);
    const std::string k = parts[0].substr(parts[0].find('_') + 1);
    CHECK(parts == std::vector<std::string>{"piston_" + k, "intake_valve_" + k, "exhaust_valve_" + k});
  }
  CHECK(j["solved"] == true);
}

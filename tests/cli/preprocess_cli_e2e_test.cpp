// End to end with the real stages: preprocess → blocking --json → export → info, and Ctrl-C.
#include <doctest/doctest.h>

#include <fcntl.h>

#include <csignal>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "engine/io/load.h"
#include "engine/io/obj_writer.h"
#include "preprocess_cli_util.h"
#include "samples/builders/samples.h"

using namespace dismantle;
using namespace dismantle::preprocess_cli;
namespace fs = std::filesystem;

namespace {

const nlohmann::json* singularOf(const nlohmann::json& j, int part, const Vec3& dir) {
  for (const auto& e : j["singular"])
    if (e["part"] == part && (Vec3(e["dir"][0], e["dir"][1], e["dir"][2]) - dir).norm() < 1e-12) return &e;
  return nullptr;
}

}  // namespace

TEST_CASE("preprocess → blocking --json → export on a small model") {
  ScratchDir dir;
  const std::string model = dir.file("boxes.obj"), info = dir.file("boxes.dsi");
  writeFile(model, threeBoxObj());
  RunResult pre = runDismantle("preprocess " + quote(model) + " -o " + quote(info) + " --fixed base");
  REQUIRE_MESSAGE(pre.exitCode == 0, pre.err);
  CHECK(pre.err.find("5/5 unities") != std::string::npos);  // progress per stage on stderr
  CHECK(pre.err.find("wrote") != std::string::npos);

  RunResult blk = runDismantle("blocking " + quote(info) + " --json");
  REQUIRE_MESSAGE(blk.exitCode == 0, blk.err);
  const nlohmann::json j = nlohmann::json::parse(blk.out);
  CHECK(j["params"]["sigma"] == 0.02);
  CHECK(j["params"]["fixed"] == nlohmann::json::array({"base"}));
  CHECK(j["params"]["contact"].get<double>() == doctest::Approx(0.001 * std::sqrt(6.0 * 6 + 4 * 4 + 3 * 3)));
  CHECK(j["contacts"] == nlohmann::json::parse("[[0,1]]"));  // the lid rests on the base; the peg has a gap
  CHECK(j["singular"].size() == 12);
  CHECK(j["dual"].size() == 48);
  // The lid (part 1) lies on the base: down is blocked for every sample, up is free.
  const nlohmann::json* down = singularOf(j, 1, -Vec3::UnitZ());
  const nlohmann::json* up = singularOf(j, 1, Vec3::UnitZ());
  REQUIRE(down);
  REQUIRE(up);
  REQUIRE((*down)["blockers"].size() == 1);
  CHECK((*down)["blockers"][0]["part"] == 0);
  CHECK((*down)["blockers"][0]["mask"] == "0x1ffffff");
  CHECK((*up)["blockers"].empty());
  // The peg (part 2) moving −x runs into the base.
  const nlohmann::json* pegLeft = singularOf(j, 2, -Vec3::UnitX());
  REQUIRE(pegLeft);
  REQUIRE((*pegLeft)["blockers"].size() >= 1);
  CHECK((*pegLeft)["blockers"][0]["part"] == 0);
  for (const auto& d : j["dual"])
    for (const auto& s : d["secondary_blockers"])
      for (const auto& r : s["stops"]) {
        CHECK(r[0].get<int>() <= r[1].get<int>());
        CHECK(r[1].get<int>() < 255);
      }

  const std::string shrunk = dir.file("shrunk.obj"), original = dir.file("original.obj");
  REQUIRE(runDismantle("export " + quote(info) + " --shrunk -o " + quote(shrunk)).exitCode == 0);
  REQUIRE(runDismantle("export " + quote(info) + " --original -o " + quote(original)).exitCode == 0);
  const Assembly a = loadAssembly(shrunk), b = loadAssembly(original), m = loadAssembly(model);
  REQUIRE(a.parts.size() == 3);
  for (int p = 0; p < 3; ++p) {
    CHECK(b.parts[p].name == m.parts[p].name);
    CHECK((b.partBox(p).lo - m.partBox(p).lo).norm() < 1e-12);
    CHECK((b.partBox(p).hi - m.partBox(p).hi).norm() < 1e-12);
    // Shrunk: strictly inside the original box, by no more than σ·diagonal.
    const Aabb s = a.partBox(p), o = m.partBox(p);
    CHECK((s.lo.array() > o.lo.array()).all());
    CHECK((s.hi.array() < o.hi.array()).all());
    CHECK((s.lo - o.lo).maxCoeff() <= 0.02 * o.diagonal() + 1e-12);
  }
  RunResult inf = runDismantle("info " + quote(info) + " --json");
  REQUIRE(inf.exitCode == 0);
  CHECK(nlohmann::json::parse(inf.out)["parts"][0]["fixed"] == true);
}

TEST_CASE("Ctrl-C cancels preprocessing cleanly: exit 130, no output, a previous file untouched") {
  ScratchDir dir;
  const std::string model = dir.file("engine.obj"), out = dir.file("engine.dsi"), err = dir.file("err.txt");
  {
    samples::SyntheticEngineParams p;
    p.parts = 128;
    std::ofstream obj(model);
    writeObj(obj, buildAssembly(samples::syntheticEngineParts(p), "engine", "memory"));
  }
  for (bool previous : {false, true}) {
    if (previous) writeFile(out, "a previous good file");
    fs::remove(err);  // the previous round's progress must not be mistaken for this one's
    const pid_t pid = fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(fd, 2);
      ::execl(DISMANTLE_BINARY, DISMANTLE_BINARY, "preprocess", model.c_str(), "-o", out.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    // Wait until the model is loaded and the stages run (minutes of work at this size).
    bool started = false;
    for (int t = 0; t < 12000 && !started; ++t) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      started = readFile(err).find("128 parts") != std::string::npos;
    }
    CHECK(started);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    ::kill(pid, SIGINT);
    int status = 0;
    ::waitpid(pid, &status, 0);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 130);
    CHECK(readFile(err).find("cancelled") != std::string::npos);
    if (previous) CHECK(readFile(out) == "a previous good file");
    else CHECK_FALSE(fs::exists(out));
    for (const auto& e : fs::directory_iterator(dir.path))  // no temporary file left behind
      CHECK(e.path().filename().string().find(".tmp") == std::string::npos);
  }
}

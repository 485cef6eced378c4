// The pipeline with injected stages: order, parameters, progress, warnings, cancel, backends.
#include <doctest/doctest.h>

#include <mutex>

#include "engine/core/error.h"
#include "engine/preprocess/backend.h"
#include "engine/preprocess/pipeline.h"
#include "engine/preprocess/stages.h"

using namespace dismantle;

namespace {

Mesh tetra() {
  Mesh m;
  m.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

Assembly threeParts() {
  std::vector<RawPart> raw = {{"a", tetra(), Mat3::Identity(), Vec3::Zero()},
                              {"b", tetra(), Mat3::Identity(), Vec3(2, 0, 0)},
                              {"c", tetra(), Mat3::Identity(), Vec3(0, 3, 0)}};
  return buildAssembly(std::move(raw), "three.obj", "memory");
}

// Records every progress report and warning.
class Log : public RecordingTaskContext {
 public:
  void progress(double fraction, std::string_view stage) override {
    RecordingTaskContext::progress(fraction, stage);
    std::lock_guard lock(m_);
    reports.emplace_back(fraction, std::string(stage));
  }
  std::vector<std::pair<double, std::string>> reports;
  std::mutex m_;
};

struct Fakes {
  std::vector<std::string> calls;
  double seenD = -2;
  PreprocessStages stages() {
    PreprocessStages s;
    s.shrink = [this](const Assembly& as, const PreprocessParams&, TaskContext& ctx) {
      calls.push_back("shrink");
      ctx.progress(0.5, "whatever the stage calls itself");
      ctx.warn("shape 0 is open");
      std::vector<Mesh> shapes;
      for (const PartGroup& g : as.groups) shapes.push_back(g.shape);
      return shapes;
    };
    s.contacts = [this](const Assembly&, double D, TaskContext&) {
      calls.push_back("contacts");
      seenD = D;
      return std::vector<std::pair<int, int>>{{0, 1}, {1, 2}};
    };
    s.directions = [this](const Assembly& as, const PreprocessParams& p, StaticInfo& info) {
      calls.push_back("directions");
      prepareActions(as, p, info);
    };
    s.blocking = [this](const Assembly&, StaticInfo& info, TaskContext&) {
      calls.push_back("blocking");
      info.actions[0].singular[0].blockers.push_back({1, 3});
    };
    s.unities = [this](const StaticInfo&) {
      calls.push_back("unities");
      return std::vector<std::pair<int, int>>{{0, 2}};
    };
    return s;
  }
};

}  // namespace

TEST_CASE("the pipeline runs the stages in order and assembles the static information") {
  Assembly as = threeParts();
  Fakes fakes;
  Log log;
  PreprocessParams params;
  params.stops = 100;
  StaticInfo info = runPipeline(as, params, log, "fnv1a64:1234", fakes.stages(), "cpu");
  CHECK(fakes.calls == std::vector<std::string>{"shrink", "contacts", "directions", "blocking", "unities"});
  CHECK(fakes.seenD == doctest::Approx(0.001 * as.diameter));  // D default 0.001·L
  CHECK(info.params.contactD == fakes.seenD);                  // recorded as used
  CHECK(info.diameter == as.diameter);
  CHECK(info.delta == as.diameter / 100);                       // Δ = L / n
  CHECK(info.modelHash == "fnv1a64:1234");
  CHECK(info.modelFile == "three.obj");
  CHECK(info.backendUsed == "cpu");
  CHECK(info.partNames == std::vector<std::string>{"a", "b", "c"});
  CHECK(info.partGroups == std::vector<int>{0, 0, 0});
  CHECK(info.shrunkShapes.size() == 1);
  CHECK(info.contacts.size() == 2);
  CHECK(info.unities == std::vector<std::pair<int, int>>{{0, 2}});
  CHECK(info.actions[0].singular[0].blockers.size() == 1);
  CHECK(info.warnings == std::vector<std::string>{"shape 0 is open"});
  CHECK(log.warnings() == info.warnings);

  // Each stage reports 0 and 1 under the pipeline's label; a stage's own reports are relabelled.
  std::vector<std::string> labels;
  for (const auto& [f, s] : log.reports)
    if (labels.empty() || labels.back() != s) labels.push_back(s);
  CHECK(labels == std::vector<std::string>{"1/5 shrinking", "2/5 contacts", "3/5 directions", "4/5 blocking", "5/5 unities"});
  CHECK(log.reports[1] == std::pair<double, std::string>{0.5, "1/5 shrinking"});
  CHECK(log.reports.back().first == 1.0);

  params.contactD = 0.25;
  CHECK(runPipeline(as, params, log, "h", fakes.stages(), "cpu").params.contactD == 0.25);
  CHECK(fakes.seenD == 0.25);
}

TEST_CASE("invalid parameters and unknown part names fail before any stage runs") {
  Assembly as = threeParts();
  NullTaskContext ctx;
  auto expectRefused = [&](PreprocessParams p, const char* text) {
    Fakes fakes;
    CHECK_THROWS_WITH_AS(runPipeline(as, p, ctx, "h", fakes.stages(), "cpu"), doctest::Contains(text), Error);
    CHECK(fakes.calls.empty());
  };
  PreprocessParams p;
  p.sigma = -0.1;
  expectRefused(p, "--sigma");
  p = {};
  p.res = 4;
  expectRefused(p, "--res must be odd");
  p = {};
  p.stops = 0;
  expectRefused(p, "--stops");
  p = {};
  p.fixed = {"a", "zz"};
  expectRefused(p, "three.obj: no part named 'zz'");
  p = {};
  p.extraDirections = {Vec3::Zero()};
  expectRefused(p, "--direction");
}

TEST_CASE("fixed parts flagged in the model are recorded by name in the parameters") {
  Assembly as = threeParts();
  as.parts[1].separator = true;
  as.parts[2].fixed = true;
  Fakes fakes;
  NullTaskContext ctx;
  StaticInfo info = runPipeline(as, {}, ctx, "h", fakes.stages(), "cpu");
  CHECK(info.params.separators == std::vector<std::string>{"b"});
  CHECK(info.params.fixed == std::vector<std::string>{"c"});
  CHECK(info.fixed == std::vector<bool>{false, true, true});
  CHECK(info.actions[1].singular.empty());
}

TEST_CASE("cancelling stops the pipeline with Cancelled, whether or not the stage polls") {
  Assembly as = threeParts();
  for (bool stagePolls : {true, false}) {
    Fakes fakes;
    Log log;
    PreprocessStages s = fakes.stages();
    s.contacts = [&](const Assembly&, double, TaskContext& ctx) {
      fakes.calls.push_back("contacts");
      log.cancel();  // the user pressed Ctrl-C during this stage
      if (stagePolls) ctx.throwIfCancelled();
      return std::vector<std::pair<int, int>>{};
    };
    CHECK_THROWS_AS(runPipeline(as, {}, log, "h", s, "cpu"), Cancelled);
    CHECK(fakes.calls == std::vector<std::string>{"shrink", "contacts"});
  }
}

TEST_CASE("stage results that break the contract are internal errors, not silent corruption") {
  Assembly as = threeParts();
  NullTaskContext ctx;
  Fakes fakes;
  PreprocessStages s = fakes.stages();
  s.shrink = [](const Assembly&, const PreprocessParams&, TaskContext&) { return std::vector<Mesh>{}; };
  CHECK_THROWS_WITH_AS(runPipeline(as, {}, ctx, "h", s, "cpu"), doctest::Contains("shrinking returned 0 shapes"), Error);
  s = fakes.stages();
  s.contacts = [](const Assembly&, double, TaskContext&) { return std::vector<std::pair<int, int>>{{1, 2}, {0, 1}}; };
  CHECK_THROWS_WITH_AS(runPipeline(as, {}, ctx, "h", s, "cpu"), doctest::Contains("contacts stage"), Error);
  s = fakes.stages();
  s.unities = [](const StaticInfo&) { return std::vector<std::pair<int, int>>{{2, 2}}; };
  CHECK_THROWS_WITH_AS(runPipeline(as, {}, ctx, "h", s, "cpu"), doctest::Contains("unities stage"), Error);
  s = fakes.stages();
  s.blocking = nullptr;
  CHECK_THROWS_AS(runPipeline(as, {}, ctx, "h", s, "cpu"), Error);
}

TEST_CASE("backend choice: cpu always, auto falls back with a note, cuda without a backend is an error") {
  Fakes fakes;
  const PreprocessStages cpu = fakes.stages();
  CHECK(chooseBackend("cpu", cpu).name == "cpu");
  for (const std::string& name : registeredPreprocessBackends()) unregisterPreprocessBackend(name);
  BackendChoice autoChoice = chooseBackend("auto", cpu);
  CHECK(autoChoice.name == "cpu");
  CHECK(autoChoice.note.find("no GPU backend built in") != std::string::npos);
  CHECK_THROWS_WITH_AS(chooseBackend("cuda", cpu), doctest::Contains("this build has no cuda backend"), Error);

  // A registered backend without a device: auto says why it fell back; asking for it is an error.
  bool deviceThere = false;
  int gpuBlockingRuns = 0;
  registerPreprocessBackend({"cuda", [&] { return deviceThere ? std::string{} : std::string("no CUDA device"); },
                             [&](const PreprocessStages& base) {
                               PreprocessStages s = base;
                               s.blocking = [&](const Assembly&, StaticInfo&, TaskContext&) { ++gpuBlockingRuns; };
                               return s;
                             }});
  autoChoice = chooseBackend("auto", cpu);
  CHECK(autoChoice.name == "cpu");
  CHECK(autoChoice.note.find("cuda: no CUDA device") != std::string::npos);
  CHECK_THROWS_WITH_AS(chooseBackend("cuda", cpu), doctest::Contains("not usable: no CUDA device"), Error);

  deviceThere = true;
  autoChoice = chooseBackend("auto", cpu);
  CHECK(autoChoice.name == "cuda");
  CHECK(autoChoice.note.empty());
  Assembly as = threeParts();
  NullTaskContext ctx;
  StaticInfo info = runPipeline(as, {}, ctx, "h", autoChoice.stages, autoChoice.name);
  CHECK(gpuBlockingRuns == 1);
  CHECK(info.backendUsed == "cuda");
  CHECK(fakes.calls == std::vector<std::string>{"shrink", "contacts", "directions", "unities"});  // cpu for the rest
  unregisterPreprocessBackend("cuda");
  CHECK(registeredPreprocessBackends().empty());
}

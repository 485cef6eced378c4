// The tessellation of a STEP / IGES model is part of its key (engine/io/model_key.h, issue 13):
// AS1 meshed at two deflections has other triangle counts and other keys but the same parts; a
// static-information file made with one is refused for the other with the option to pass; the
// reader reports its progress shape by shape and stops when cancelled.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/io/load.h"
#include "engine/io/model_key.h"
#include "engine/io/step_reader.h"

using namespace dismantle;

namespace {

const std::string kData = DISMANTLE_TEST_DATA;
const std::string kStep = kData + "/step_as1-oc-214/as1-oc-214.stp";
const std::string kObj = kData + "/step_as1-oc-214/derived/as1-oc-214.obj";

LoadOptions meshedAt(double deflection) {
  LoadOptions o;
  o.tessellation.deflection = deflection;
  return o;
}

// Records every report; cancels at the first one whose stage starts with `cancelAt`.
class Recorder final : public TaskContext {
 public:
  explicit Recorder(std::string cancelAt = "") : cancelAt_(std::move(cancelAt)) {}
  void progress(double fraction, std::string_view stage) override {
    std::lock_guard lock(mutex_);
    fractions.push_back(fraction);
    stages.emplace_back(stage);
    if (!cancelAt_.empty() && stage.substr(0, cancelAt_.size()) == cancelAt_) cancel_ = true;
  }
  bool cancelled() const override { return cancel_; }
  void cancel() { cancel_ = true; }
  void warn(std::string) override {}
  std::vector<double> fractions;
  std::vector<std::string> stages;

 private:
  std::string cancelAt_;
  bool cancel_ = false;
  std::mutex mutex_;
};

}  // namespace

TEST_CASE("the model key adds the tessellation for STEP and IGES only") {
  const std::string fine = modelHash(kStep, meshedAt(0.0005)), standard = modelHash(kStep, {});
  CHECK(fine != standard);
  CHECK(standard.rfind("fnv1a64:", 0) == 0);
  CHECK(modelHash(kStep, meshedAt(0.001)) == standard);  // the defaults, written out
  REQUIRE(tessellationOfKey(fine));
  CHECK(tessellationOfKey(fine)->deflection == 0.0005);
  CHECK(tessellationOfKey(fine)->angle == 0.5);
  // A format that is not tessellated: the options change nothing, so neither does its key.
  CHECK(modelHash(kObj, meshedAt(0.0005)) == modelHash(kObj, {}));
  CHECK_FALSE(tessellationOfKey(modelHash(kObj, {})));
  CHECK(isTessellatedFormat("a/B.STEP"));
  CHECK(isTessellatedFormat("x.igs"));
  CHECK_FALSE(isTessellatedFormat("x.glb"));
  // Hostile keys (a damaged static-information file's) are no tessellation, never a crash.
  for (const char* key : {"fnv1a64:00+mesh:", "fnv1a64:00+mesh:0.1", "fnv1a64:00+mesh:0.1,", "fnv1a64:00+mesh:x,1",
                          "fnv1a64:00+mesh:0.1,0.5junk", "+mesh:1e999,0.5"})
    CHECK_FALSE(tessellationOfKey(key));
}

TEST_CASE("static information made with another tessellation is refused with the option to pass") {
  StaticInfo info;
  info.modelHash = modelHash(kStep, meshedAt(0.002));
  CHECK_NOTHROW(checkModelKey(info, "as1.dstat", modelHash(kStep, meshedAt(0.002))));
  try {
    checkModelKey(info, "as1.dstat", modelHash(kStep, {}));
    FAIL("accepted information made with another tessellation");
  } catch (const InputError& e) {
    const std::string m = e.what();
    CHECK(m.find("another tessellation") != std::string::npos);
    CHECK(m.find("deflection 0.002") != std::string::npos);
    CHECK(m.find("pass --deflection 0.002 ") != std::string::npos);
    CHECK(m.find("--mesh-angle") == std::string::npos);  // the angle is the same
  }
  // Another file altogether: the plain stale message.
  info.modelHash = "fnv1a64:0000000000000000+mesh:0.002,0.5";
  try {
    checkModelKey(info, "as1.dstat", modelHash(kStep, {}));
    FAIL("accepted information of another model");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("stale static information") != std::string::npos);
  }
}

TEST_CASE("tessellation values out of range are refused") {
  Tessellation t;
  CHECK(t.problem().empty());
  for (double d : {0.0, -0.001, 0.2, std::nan("")}) {
    t.deflection = d;
    CHECK(t.problem().find("deflection must be in (0, 0.1]") != std::string::npos);
  }
  t.deflection = 0.1;
  CHECK(t.problem().empty());
  t.angle = 1.6;
  CHECK(t.problem().find("angle must be in (0, 1.5]") != std::string::npos);
}

TEST_CASE("AS1 at two deflections: other triangle counts, the same parts") {
  if (!stepImportBuiltIn()) return;
  const Assembly coarse = loadAssembly(kStep, meshedAt(0.004)), standard = loadAssembly(kStep, {});
  CHECK(coarse.triangleCount() < standard.triangleCount());
  CHECK(modelHash(kStep, meshedAt(0.004)) != modelHash(kStep, {}));
  REQUIRE(coarse.parts.size() == standard.parts.size());
  for (std::size_t i = 0; i < coarse.parts.size(); ++i) CHECK(coarse.parts[i].name == standard.parts[i].name);
  CHECK(coarse.groups.size() == standard.groups.size());
}

TEST_CASE("reading a STEP file reports each shape tessellated, in order, and stops when cancelled") {
  if (!stepImportBuiltIn()) return;
  Recorder rec;
  LoadOptions options;
  options.task = &rec;
  const Assembly as = loadAssembly(kStep, options);
  CHECK(as.parts.size() == 18);
  REQUIRE(rec.fractions.size() >= 7);  // start, read, translate, 5 shapes, end
  for (std::size_t i = 1; i < rec.fractions.size(); ++i) CHECK(rec.fractions[i] >= rec.fractions[i - 1]);
  CHECK(rec.fractions.front() == 0.0);
  CHECK(rec.fractions.back() == 1.0);
  CHECK(std::find(rec.stages.begin(), rec.stages.end(), "tessellating 1 of 5 shapes") != rec.stages.end());
  CHECK(std::find(rec.stages.begin(), rec.stages.end(), "tessellating 5 of 5 shapes") != rec.stages.end());

  Recorder cancelling("tessellating 2 of");
  options.task = &cancelling;
  CHECK_THROWS_AS(loadAssembly(kStep, options), Cancelled);
  CHECK(std::find(cancelling.stages.begin(), cancelling.stages.end(), "tessellating 3 of 5 shapes") ==
        cancelling.stages.end());
  // The reader's lock and OCCT's state are released: the next read works.
  CHECK(loadAssembly(kStep, meshedAt(0.004)).parts.size() == 18);
}

TEST_CASE("other readers report the start and the end") {
  Recorder rec;
  LoadOptions options;
  options.task = &rec;
  CHECK(loadAssembly(kObj, options).parts.size() == 18);
  REQUIRE(rec.fractions.size() == 2);
  CHECK(rec.fractions.front() == 0.0);
  CHECK(rec.fractions.back() == 1.0);
  Recorder cancelled;
  cancelled.cancel();  // before it starts: nothing is read
  options.task = &cancelled;
  CHECK_THROWS_AS(loadAssembly(kObj, options), Cancelled);
  CHECK(cancelled.fractions.empty());
}

// Bounded memory (issue 15): under a memory limit the blocking stage would pass, preprocessing
// stops with an Error naming the part groups and the option, while building the obstacles; an
// obstacle's build charges exactly what it keeps, so one that fits is built as without a limit.
#include <doctest/doctest.h>

#include "engine/core/error.h"
#include "engine/core/task.h"
#include "engine/io/load.h"
#include "engine/preprocess/cspace/cspace_object.h"
#include "engine/preprocess/cspace/mesh_topology.h"
#include "engine/preprocess/memory_limit.h"
#include "engine/preprocess/pipeline.h"

using namespace dismantle;

namespace {

// Restores the machine's default however the test ends.
struct LimitScope {
  explicit LimitScope(std::uint64_t bytes) { setMemoryLimit(bytes); }
  ~LimitScope() { setMemoryLimit(0); }
};

}  // namespace

TEST_CASE("memory sizes read as the option spells them") {
  CHECK(parseMemorySize("8G") == 8ull << 30);
  CHECK(parseMemorySize("512M") == 512ull << 20);
  CHECK(parseMemorySize("1.5G") == 3ull << 29);
  CHECK(parseMemorySize("4096") == 4096);
  CHECK_THROWS_AS(parseMemorySize("lots"), Error);
  CHECK_THROWS_AS(parseMemorySize("-1G"), Error);
  CHECK_THROWS_AS(parseMemorySize("8X"), Error);
  CHECK(memoryText(3ull << 29) == "1.5 GiB");
  // The default comes from the machine: positive, and not more than it has.
  CHECK(memoryLimit() > 0);
  CHECK(residentBytes() > 0);
}

TEST_CASE("preprocessing over the memory limit stops with the group pair named, and runs under a sufficient one") {
  const Assembly as = loadAssembly(std::string(DISMANTLE_SOURCE_DIR) + "/samples/press.obj");
  PreprocessParams params;
  params.backend = "cpu";
  NullTaskContext ctx;
  {
    // What is resident now plus a little: the first batch of obstacles does not fit.
    LimitScope tight(residentBytes() + (1u << 20));
    try {
      preprocess(as, params, ctx, "memory-limit");
      FAIL("preprocessing ran past the memory limit");
    } catch (const Error& e) {
      const std::string what = e.what();
      CHECK(what.find("more than the memory limit") != std::string::npos);
      CHECK(what.find("the C-space of part group '") != std::string::npos);
      CHECK(what.find("--max-memory") != std::string::npos);
    }
  }
  LimitScope generous(residentBytes() + (8ull << 30));
  CHECK_NOTHROW(preprocess(as, params, ctx, "memory-limit"));
}

TEST_CASE("an obstacle's build charges what it keeps: one primitive short stops it, exactly enough builds it whole") {
  const Assembly as = loadAssembly(std::string(DISMANTLE_SOURCE_DIR) + "/samples/press.obj");
  REQUIRE(as.groups.size() >= 2);
  const cspace::MeshTopology a = cspace::buildTopology(as.groups[0].shape);
  const cspace::MeshTopology b = cspace::buildTopology(as.groups[1].shape);
  const cspace::CSpaceObject free = cspace::CSpaceObject::build(a, b, true);
  const std::uint64_t n = free.primitiveCount();
  REQUIRE(n > 1000);
  ObstacleAllowance enough(n * kBytesPerKeptPrimitive);
  const cspace::CSpaceObject charged = cspace::CSpaceObject::build(a, b, true, nullptr, true, nullptr, &enough);
  CHECK(charged.primitiveCount() == n);
  CHECK(enough.usedBytes() == n * kBytesPerKeptPrimitive);
  ObstacleAllowance shortByOne(n * kBytesPerKeptPrimitive - 1);
  try {
    (void)cspace::CSpaceObject::build(a, b, true, nullptr, true, nullptr, &shortByOne);
    FAIL("the build went past its allowance");
  } catch (const ObstacleAllowanceExceeded& e) {
    CHECK(e.kept > 0);
    CHECK(e.kept <= n);
  }
}

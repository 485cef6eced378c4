// The Workbench in process on EGL: frames run with no window; closing during a background task
// neither crashes nor hangs; a failed open keeps the previous model; preprocessing runs in the
// background (frames keep coming), cancel keeps the previous results, and a model preprocessed
// before loads its cached static information at once. Small samples only: the 2-core CI machine
// takes minutes for the big test models.
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "engine/io/load.h"
#include "engine/preprocess/pipeline.h"
#include "engine/store/content_hash.h"
#include "engine/store/static_info_cache.h"
#include "ui/render/gl_context.h"
#include "ui/workbench/workbench.h"
#include "ui_test_util.h"
#include "workbench_util.h"

using namespace dismantle::ui;

namespace {
const std::string kBlocks = DISMANTLE_SOURCE_DIR "/samples/blocks_3x2x2.obj";
const std::string kPress = DISMANTLE_SOURCE_DIR "/samples/press.obj";
const std::string kVise = DISMANTLE_TEST_DATA "/iv_vise/derived/vise.obj";

}  // namespace

TEST_CASE("closing the workbench while a model loads or preprocesses neither crashes nor hangs") {
  freshCache("cache_close");
  auto context = createHeadlessContext(800, 600);
  const auto t0 = std::chrono::steady_clock::now();
  {
    Workbench wb(*context, "");
    wb.openFile(kPress);
    wb.frame();
  }  // destroyed with the load task possibly running
  {
    Workbench wb(*context, "");
    wb.openFile(kPress);
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!wb.preprocessing() && std::chrono::steady_clock::now() < end) wb.frame();
    CHECK(wb.preprocessing());
  }  // destroyed midway through preprocessing
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60));
}

TEST_CASE("a failed open keeps the previous model and says why") {
  freshCache("cache_failed_open");
  auto context = createHeadlessContext(800, 600);
  Workbench wb(*context, "");
  wb.setAutoPreprocess(false);
  wb.openFile(kVise);
  frameUntilIdle(wb);
  REQUIRE(wb.document().hasModel());
  const int parts = wb.document().partCount();
  wb.selectByName({"T04__S016_Cube"}, false);
  for (const std::string& bad : {std::string("/nonexistent/other.obj"), testOutput("garbage.obj")}) {
    if (bad != "/nonexistent/other.obj") writeFileForTest(bad, "v 1 2\nf 1 2 3 4 5\nnot obj at all\n");
    wb.openFile(bad);
    frameUntilIdle(wb);
    CHECK(wb.lastLoadFailed());
    CHECK(wb.document().partCount() == parts);
    CHECK(wb.selection().size() == 1);
    bool named = false;
    for (const auto& e : wb.logEntries())
      named |= e.level == LogEntry::Level::Error && e.text.find(bad) != std::string::npos;
    CHECK_MESSAGE(named, "no error naming " << bad);
  }
  // Opening a second model replaces the first.
  wb.openFile(kBlocks);
  frameUntilIdle(wb);
  CHECK(wb.document().path == kBlocks);
  CHECK(wb.selection().empty());
}

TEST_CASE("preprocessing runs in the background, cancel keeps the previous results") {
  freshCache("cache_preprocess");
  auto context = createHeadlessContext(800, 600);
  Workbench wb(*context, "");
  wb.openFile(kPress);
  // Frames keep coming while preprocessing runs: the UI never waits for it.
  int framesWhileBusy = 0;
  double worstMs = 0;
  std::vector<double> frameMs;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(180);
  do {
    const bool wasRunning = wb.preprocessing();  // the frame that loads the model uploads its meshes
    wb.frame();
    if (wasRunning && wb.preprocessing())
      ++framesWhileBusy, worstMs = std::max(worstMs, wb.frameMs()), frameMs.push_back(wb.frameMs());
  } while (wb.busy() && std::chrono::steady_clock::now() < end);
  wb.frame();
  REQUIRE(wb.document().info != nullptr);
  CHECK(framesWhileBusy > 5);
  std::sort(frameMs.begin(), frameMs.end());
  // Reported, not asserted: frame times on a shared 2-core CI machine with llvmpipe say little.
  MESSAGE("frames while preprocessing: " << framesWhileBusy << ", median " << frameMs[frameMs.size() / 2]
                                         << " ms, 90th percentile " << frameMs[frameMs.size() * 9 / 10] << " ms, worst "
                                         << worstMs << " ms");
  const auto* first = wb.document().info.get();
  REQUIRE(std::filesystem::exists(wb.staticInfoFile()));

  // Re-run with another σ, cancel midway: the first results stay in use.
  dismantle::PreprocessParams sigma = wb.document().params;
  sigma.sigma = 0.03;
  wb.setPreprocessParams(sigma, "sigma");
  wb.runPreprocess();
  for (int i = 0; i < 3; ++i) wb.frame();
  REQUIRE(wb.preprocessing());
  wb.cancelPreprocess();
  frameUntilIdle(wb, 60);
  CHECK_FALSE(wb.preprocessing());
  CHECK(wb.document().info.get() == first);
  CHECK(logged(wb, "preprocessing cancelled"));
}

TEST_CASE("a model preprocessed before loads its cached static information at once") {
  freshCache("cache_reopen");
  auto context = createHeadlessContext(800, 600);
  {
    Workbench wb(*context, "");
    wb.openFile(kBlocks);
    frameUntilIdle(wb);
    REQUIRE(wb.document().info != nullptr);
  }
  // A second workbench (one ImGui context at a time) opening the same model finds the cache.
  Workbench wb2(*context, "");
  wb2.openFile(kBlocks);
  const auto t0 = std::chrono::steady_clock::now();
  frameUntilIdle(wb2, 60);
  CHECK(wb2.document().info != nullptr);
  CHECK(logged(wb2, "static information loaded from"));
  CHECK_FALSE(logged(wb2, "preprocessing blocks"));
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(10));
}

TEST_CASE("a broken cached static-information file is ignored: preprocessing runs again") {
  freshCache("cache_broken");
  const dismantle::Assembly blocks = dismantle::loadAssembly(kBlocks);
  const std::string cached = staticInfoCachePath(dismantle::store::modelContentHash(kBlocks),
                                                 dismantle::resolveParams(blocks, dismantle::PreprocessParams{}));
  std::filesystem::create_directories(std::filesystem::path(cached).parent_path());
  writeFileForTest(cached, "DSTAT this is not a static-information file");
  auto context = createHeadlessContext(800, 600);
  Workbench wb(*context, "");
  wb.openFile(kBlocks);
  frameUntilIdle(wb);
  CHECK(wb.document().info != nullptr);
  CHECK(logged(wb, "preprocessed in"));
}

TEST_CASE("the up axis: the press stands on its base (+Z), a choice in Display is remembered per model") {
  freshCache("cache_up");
  const std::string settings = testOutput("up_settings/workbench.json");
  std::filesystem::remove_all(testOutput("up_settings"));
  auto context = createHeadlessContext(800, 600);
  {
    Workbench wb(*context, settings);
    wb.setAutoPreprocess(false);
    wb.openFile(kPress);
    frameUntilIdle(wb);
    CHECK(wb.camera().zUp);
    wb.setUpAxis(UpAxis::Y);
    CHECK_FALSE(wb.camera().zUp);
  }
  Workbench wb(*context, settings);
  wb.setAutoPreprocess(false);
  wb.openFile(kPress);
  frameUntilIdle(wb);
  CHECK_FALSE(wb.camera().zUp);  // remembered for this model
  wb.openFile(kBlocks);
  frameUntilIdle(wb);
  CHECK(wb.upAxis() == UpAxis::Auto);  // not for another one
}

TEST_CASE("a cache file of the previous build (named by the model hash alone) is still found") {
  freshCache("cache_legacy");
  auto context = createHeadlessContext(800, 600);
  std::string keyed;
  {
    Workbench wb(*context, "");
    wb.openFile(kBlocks);
    frameUntilIdle(wb);
    REQUIRE(wb.document().info != nullptr);
    keyed = wb.staticInfoFile();
  }
  // What the previous build wrote: <hash>.dstat, no parameter key.
  const std::string hash = dismantle::store::modelContentHash(kBlocks);
  std::string stem = hash;
  for (char& c : stem)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  std::filesystem::rename(keyed, std::filesystem::path(keyed).parent_path() / (stem + ".dstat"));
  Workbench wb(*context, "");
  wb.openFile(kBlocks);
  frameUntilIdle(wb, 60);
  CHECK(wb.document().info != nullptr);
  CHECK(logged(wb, "static information loaded from"));
  CHECK_FALSE(logged(wb, "preprocessing blocks"));
}

// Saves survive kill -9 at any moment (issue 15, SPEC §8): a child process saves two versions of a
// file in turn, as fast as it can, and is killed at a random moment, hundreds of times; after
// each kill the file must be exactly one of the two versions and its reader must accept it. Every
// file the program replaces goes through store::writeFileAtomically (static information, the
// workbench's cache and settings, workspaces, saved models, exports): each writer is tried here
// through its own save function.
#include <doctest/doctest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <random>
#include <sstream>
#include <thread>

#include "engine/io/load.h"
#include "engine/io/obj_writer.h"
#include "engine/io/save.h"
#include "engine/plan/workspace.h"
#include "engine/store/atomic_file.h"
#include "engine/store/static_info_file.h"
#include "random_static_info_util.h"
#include "test_effort.h"

using namespace dismantle;
namespace fs = std::filesystem;

namespace {

// One kind of file: how to save version 0 or 1 of it, the bytes each version is, and its reader.
struct Writer {
  std::string name;
  std::function<void(const std::string& path, int version)> save;
  std::string bytes[2];
  std::function<void(const std::string& path)> read;
};

// A child saves the version the file does not hold, over and over, until it is killed after a
// random delay, `kills` times; after each kill the file must hold one version exactly and read
// back. Returns how often the kill came before the first save was in place and how often after:
// both must occur, or the kills missed the saves.
std::pair<int, int> killWhileSaving(const Writer& w, const std::string& path, int kills, std::mt19937& rng) {
  w.save(path, 0);
  // The delay is drawn up to a few saves' time, so kills land in every phase: writing the
  // temporary file, fsync, rename, the folder's fsync, and between saves. The range adapts (the
  // child's first save is slower than the parent's, its pages copied as it writes, and the
  // machine's load varies): longer after a kill that came before the rename, shorter after one
  // that came after, so both kinds keep coming.
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 4; ++i) w.save(path, i % 2);
  const double perSaveNs = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / 4;
  double range = 2.0;  // saves
  int before = 0, after = 0;
  int held = 0;  // the version in the file
  for (int k = 0; k < kills; ++k) {
    int started[2];
    REQUIRE(::pipe(started) == 0);
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      [[maybe_unused]] const ssize_t n = ::write(started[1], "s", 1);  // the delay counts from here, not from fork
      for (;;) w.save(path, 1 - held);  // until killed
    }
    char c;
    REQUIRE(::read(started[0], &c, 1) == 1);
    ::close(started[0]);
    ::close(started[1]);
    std::uniform_real_distribution<double> delayNs(0, range * perSaveNs);
    std::this_thread::sleep_for(std::chrono::nanoseconds(static_cast<long>(delayNs(rng))));
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    REQUIRE(WIFSIGNALED(status));
    const std::string now = store::readWholeFile(path, std::size_t{1} << 30);
    INFO(w.name << " after kill " << k << ": " << now.size() << " bytes");
    REQUIRE((now == w.bytes[0] || now == w.bytes[1]));
    CHECK_NOTHROW(w.read(path));
    const int found = now == w.bytes[1] ? 1 : 0;
    (found == held ? before : after)++;
    range *= found == held ? 1.25 : 0.8;
    held = found;
  }
  return {before, after};
}

std::string objText(const Assembly& as) {
  std::ostringstream out;
  writeObj(out, as);
  return out.str();
}

}  // namespace

TEST_CASE("kill -9 at random moments never leaves a broken or mixed file behind") {
  const fs::path dir = fs::temp_directory_path() / ("dismantle_kill_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::mt19937 rng(15);
  const int kills = test::effort(75, 25);  // per writer: 300 kills in all (100 in the sanitizer pass)

  std::mt19937_64 infoRng(7);
  const StaticInfo infos[2] = {testing::randomStaticInfo(infoRng, 40), testing::randomStaticInfo(infoRng, 60)};
  Workspace spaces[2];
  for (int v = 0; v < 2; ++v) {
    spaces[v].modelFile = "model" + std::to_string(v) + ".obj";
    spaces[v].viewJson = "{\"note\":\"" + std::string(200'000 + 1000 * v, 'a' + v) + "\"}";  // long enough to take a while
  }
  const Assembly models[2] = {loadAssembly(std::string(DISMANTLE_SOURCE_DIR) + "/samples/press.obj"),
                              loadAssembly(std::string(DISMANTLE_SOURCE_DIR) + "/samples/crate.obj")};
  const std::string blobs[2] = {std::string(1 << 20, 'x'), std::string((1 << 20) + 7, 'y')};

  std::vector<Writer> writers;
  writers.push_back({"raw bytes (writeFileAtomically)", [&](const std::string& p, int v) { store::writeFileAtomically(p, blobs[v]); },
                     {blobs[0], blobs[1]}, [](const std::string& p) { store::readWholeFile(p, 1 << 24); }});
  writers.push_back({"static information", [&](const std::string& p, int v) { writeStaticInfo(p, infos[v]); },
                     {encodeStaticInfo(infos[0]), encodeStaticInfo(infos[1])}, [](const std::string& p) { readStaticInfo(p); }});
  writers.push_back({"workspace", [&](const std::string& p, int v) { saveWorkspace(p, spaces[v]); },
                     {encodeWorkspace(spaces[0]), encodeWorkspace(spaces[1])}, [](const std::string& p) { peekWorkspace(p); }});
  writers.push_back({"saved model (.obj)", [&](const std::string& p, int v) { saveAssembly(models[v], p); },
                     {objText(models[0]), objText(models[1])}, [](const std::string& p) { loadAssembly(p); }});

  for (const Writer& w : writers) {
    const std::string path = (dir / ("target_" + std::to_string(&w - writers.data()))).string() +
                             (w.name.find(".obj") != std::string::npos ? ".obj" : ".bin");
    const auto [before, after] = killWhileSaving(w, path, kills, rng);
    MESSAGE(w.name << ": " << kills << " kills, " << before << " before the new version was in place, " << after << " after");
    CHECK(before > 0);  // the kills landed on both sides of a rename
    CHECK(after > 0);
  }
  fs::remove_all(dir);
}

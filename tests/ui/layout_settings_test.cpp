// The docked layout and settings survive a round trip; broken settings fall back to defaults.
#include <doctest/doctest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "ui/layout/dock_layout.h"
#include "ui/workbench/settings.h"
#include "ui_test_util.h"

using namespace dismantle::ui;

TEST_CASE("layout reconcile places new panels, drops unknown ones and keeps moves") {
  DockLayout layout;
  layout.reconcile({{"parts", DockEdge::Left}, {"properties", DockEdge::Right}, {"log", DockEdge::Bottom}});
  CHECK(layout.region(DockEdge::Left).tabs == std::vector<std::string>{"parts"});
  layout.move("log", DockEdge::Right);
  CHECK(layout.region(DockEdge::Right).tabs == std::vector<std::string>{"properties", "log"});
  CHECK(layout.region(DockEdge::Right).active == "log");
  CHECK(layout.region(DockEdge::Bottom).tabs.empty());
  layout.region(DockEdge::Left).size = 333;
  DockLayout back = DockLayout::fromJson(layout.toJson());
  back.reconcile({{"parts", DockEdge::Left}, {"properties", DockEdge::Right}, {"plan", DockEdge::Bottom}});
  CHECK(back.region(DockEdge::Left).size == doctest::Approx(333));
  CHECK(back.region(DockEdge::Right).tabs == std::vector<std::string>{"properties"});  // "log" is gone
  CHECK(back.region(DockEdge::Bottom).tabs == std::vector<std::string>{"plan"});       // new panel placed
  CHECK(back.show("plan"));
  CHECK_FALSE(back.show("nope"));
}

TEST_CASE("settings are saved atomically and broken files give defaults") {
  const std::string path = testOutput("settings/workbench.json");
  Settings s;
  s.addRecent("/a/b.obj");
  s.addRecent("/c/d.obj");
  s.addRecent("/a/b.obj");
  CHECK(s.recentFiles == std::vector<std::string>{"/a/b.obj", "/c/d.obj"});
  s.style = "transparent";
  s.layout.region(DockEdge::Bottom).size = 199;
  saveSettings(s, path);
  const Settings t = loadSettings(path);
  CHECK(t.recentFiles == s.recentFiles);
  CHECK(t.style == "transparent");
  CHECK(t.layout.region(DockEdge::Bottom).size == doctest::Approx(199));
  CHECK(t.explosionBlur == kDefaultExplosionBlur);
  s.explosionBlur = {24, 0.75f};
  saveSettings(s, path);
  CHECK(loadSettings(path).explosionBlur == MotionBlurParams{24, 0.75f});
  // Out of range: clamped; of the wrong type: the default, the rest of the file kept.
  std::ofstream(path) << R"({"style": "transparent", "blur": {"frames": 500, "persistence": "high"}})";
  const Settings odd = loadSettings(path);
  CHECK(odd.style == "transparent");
  CHECK(odd.explosionBlur == MotionBlurParams{MotionBlurParams::kMaxFrames, kDefaultExplosionBlur.persistence});
  std::ofstream(path) << "{ this is not json";
  const Settings broken = loadSettings(path);
  CHECK(broken.recentFiles.empty());
  CHECK(broken.style == "opaque");
  CHECK(loadSettings(testOutput("does/not/exist.json")).recentFiles.empty());
  CHECK_THROWS(writeFileAtomically("/proc/definitely/not/writable.json", "x"));
}

#include "ui/workbench/run_workbench.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "engine/core/error.h"
#include "ui/render/gl_context.h"
#include "ui/workbench/first_run.h"
#include "ui/workbench/script.h"
#include "ui/workbench/settings.h"
#include "ui/workbench/workbench.h"

namespace dismantle::ui {

int runWorkbench(const WorkbenchOptions& options) {
  std::unique_ptr<ScriptRunner> script;
  if (!options.script.empty()) script = std::make_unique<ScriptRunner>(options.script, parseScript(options.script));

  std::string screenshot = options.screenshot;
  std::unique_ptr<GlContext> context;
  std::string settingsFile;
  if (!options.headless) {
    const Settings remembered = loadSettings(settingsPath());
    try {
      context = createWindowContext(options.width ? options.width : remembered.windowWidth,
                                    options.height ? options.height : remembered.windowHeight, "Dismantle");
      settingsFile = settingsPath();
    } catch (const Error& e) {
      std::fprintf(stderr, "dismantle: %s; running the workbench headless instead\n", e.what());
      if (screenshot.empty() && !script) screenshot = options.fallbackScreenshot;
    }
  }
  if (!context) context = createHeadlessContext(options.width ? options.width : 1600, options.height ? options.height : 960);
  const bool headless = context->headless();
  if (headless && screenshot.empty() && !script)
    throw Error("the workbench needs a display; without one, give --screenshot OUT.png or --script FILE");

  Workbench wb(*context, settingsFile);
  if (!options.model.empty())
    wb.openFile(options.model, options.firstRun ? std::optional(pressStarter()) : std::nullopt);
  const bool hadScript = script != nullptr;
  wb.setScript(std::move(script));

  int exitCode = 0;
  int settledFrames = 0;
  bool shotRequested = false;
  // Frames are paced (frame_pacer.h): nothing else caps them where there is no vsync (Xvfb, EGL),
  // and a loop redrawing flat out takes the CPU the preprocessing threads need (on 2 cores it
  // left them ~5%); while a task runs and nothing but its progress changes, a few per second.
  auto frameStart = std::chrono::steady_clock::now();
  while (wb.frame()) {
    const FramePace pace = framePace(wb.paceState());
    const auto due = frameStart + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                      std::chrono::duration<double>(pace.seconds));
    if (pace.untilEvent) {
      wb.waitForEvents(std::chrono::duration<double>(due - std::chrono::steady_clock::now()).count());
    } else {
      // In slices: a task that ends (or a script command that falls due) ends a long wait early.
      constexpr auto kSlice = std::chrono::milliseconds(10);
      for (auto left = due - std::chrono::steady_clock::now(); left.count() > 0; left = due - std::chrono::steady_clock::now()) {
        if (framePace(wb.paceState()).seconds < pace.seconds) break;
        std::this_thread::sleep_for(std::min<std::chrono::steady_clock::duration>(left, kSlice));
      }
    }
    frameStart = std::chrono::steady_clock::now();
    if (wb.lastLoadFailed() && !wb.document().hasModel() && (headless || !screenshot.empty()) && !hadScript) {
      exitCode = 1;  // nothing to show; the error is in the log and on stderr
      break;
    }
    if (!wb.scriptFinished()) continue;
    if (!screenshot.empty()) {
      if (shotRequested) break;  // the frame that saved it has been presented
      // "First complete frame": model loaded, no background task, and a couple of frames for
      // ImGui to lay the panels out.
      settledFrames = wb.settled() ? settledFrames + 1 : 0;
      if (settledFrames >= 3) {
        wb.requestScreenshot(screenshot);
        shotRequested = true;
      }
      continue;
    }
    if (headless) break;  // a scripted headless run ends with its script
  }
  if (hadScript) {
    // setScript moved the runner in; ask the workbench whether it failed.
    if (wb.scriptFailed()) exitCode = 1;
  }
  if (shotRequested) {
    std::error_code ec;
    if (std::filesystem::exists(screenshot, ec))
      std::fprintf(stderr, "dismantle: saved %s\n", std::filesystem::absolute(screenshot, ec).string().c_str());
    else
      exitCode = 1;
  }
  return exitCode;
}

}  // namespace dismantle::ui

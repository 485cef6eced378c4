#include "ui/workbench/script.h"

#include <cstdio>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "engine/core/error.h"
#include "engine/preprocess/pipeline.h"
#include "ui/render/png_writer.h"
#include "ui/workbench/frame_stats.h"
#include "ui/workbench/settings.h"
#include "ui/workbench/shortcuts.h"
#include "ui/workbench/script_commands.h"
#include "ui/workbench/workbench.h"

namespace dismantle::ui {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false, any = false;
  for (char ch : line) {
    if (ch == '"') {
      quoted = !quoted;
      any = true;
    } else if (!quoted && (ch == ' ' || ch == '\t')) {
      if (any) out.push_back(cur);
      cur.clear();
      any = false;
    } else {
      cur += ch;
      any = true;
    }
  }
  if (any) out.push_back(cur);
  return out;
}

// Prints what was recorded since `frame-stats start` (stdout: scripts and benchmarks read it)
// and writes it as JSON when a path is given.
void reportFrameStats(Workbench& wb, const std::string& path) {
  FrameStats& stats = wb.frameStats();
  stats.stop();
  std::printf("frame-stats all: %s\nframe-stats while busy: %s\n", FrameStats::line(stats.all()).c_str(),
              FrameStats::line(stats.whileBusy()).c_str());
  std::fflush(stdout);
  if (!path.empty()) writeFileAtomically(path, stats.json() + "\n");
}

// Prints the orbit benchmark's line (stdout, like frame-stats) and writes its JSON when asked.
void reportOrbit(Workbench& wb, const std::string& path) {
  const OrbitBenchmark::Result r = wb.orbitBenchmark().result();
  std::printf("%s\n", OrbitBenchmark::line(r).c_str());
  std::fflush(stdout);
  if (!path.empty()) writeFileAtomically(path, OrbitBenchmark::json(r, wb.context().rendererName()) + "\n");
}

}  // namespace

const char* scriptHelp() {
  static const std::string text = [] {
    std::string s;
    for (const auto& [name, spec] : scriptSpecs()) s += std::string("  ") + spec.help + "\n";
    return s;
  }();
  return text.c_str();
}

std::vector<ScriptCommand> parseScriptText(const std::string& text, const std::string& file) {
  std::vector<ScriptCommand> out;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto words = split(line);
    if (words.empty() || words[0][0] == '#') continue;
    const auto it = scriptSpecs().find(words[0]);
    if (it == scriptSpecs().end())
      throw InputError(file, "line " + std::to_string(number) + ": unknown command '" + words[0] + "'");
    const int n = int(words.size()) - 1;
    if (n < it->second.minArgs || (it->second.maxArgs >= 0 && n > it->second.maxArgs))
      throw InputError(file, "line " + std::to_string(number) + ": usage: " + it->second.help);
    out.push_back({number, words[0], std::vector<std::string>(words.begin() + 1, words.end())});
  }
  return out;
}

std::vector<ScriptCommand> parseScript(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, "cannot open script");
  std::stringstream text;
  text << in.rdbuf();
  return parseScriptText(text.str(), file);
}

bool ScriptRunner::stageReached(const Workbench& wb, const std::string& stage) {
  bool known = false;
  for (const char* s : kPipelineStages) known |= stage == s;
  if (!known) throw Error("wait-stage: no preprocessing stage '" + stage + "'");
  if (const BackgroundTask* t = wb.preprocessTask(); t && wb.preprocessing())
    for (const auto& s : t->progress().stages())  // labelled "4/5 blocking" by the pipeline
      if (s.name == stage || (s.name.size() > stage.size() && s.name.ends_with(" " + stage))) return true;
  // Still loading the model (preprocessing starts after it): keep waiting; else it is too late.
  if (wb.loadTask() && wb.loadTask()->running()) return false;
  if (!wb.preprocessing()) throw Error("wait-stage " + stage + ": preprocessing is not running");
  return false;
}

bool ScriptRunner::keyArrived(const Workbench& wb, const ScriptCommand& c) {
  const auto now = std::chrono::steady_clock::now();
  if (!waitingKey_) {
    bool known = false;
    for (const Shortcut& s : shortcuts()) known |= s.name == c.args[0];
    if (!known) throw Error("wait-key: no shortcut '" + c.args[0] + "' (see Help > Shortcuts)");
    const double seconds = c.args.size() > 1 ? std::atof(c.args[1].c_str()) : 30.0;
    if (!(seconds > 0)) throw Error("wait-key: SECONDS must be a positive number, got '" + c.args[1] + "'");
    waitingKey_ = true;
    keyDeadline_ = now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                             std::chrono::duration<double>(seconds));
  }
  if (wb.keyboardShortcutSince(c.args[0], keysSeen_)) {
    waitingKey_ = false;
    return true;
  }
  if (now > keyDeadline_) {
    waitingKey_ = false;
    throw Error("wait-key " + c.args[0] + ": the key was not pressed in time");
  }
  return false;
}

bool ScriptRunner::selectionArrived(const Workbench& wb, const ScriptCommand& c) {
  const auto now = std::chrono::steady_clock::now();
  if (!waitingSelection_) {
    const double seconds = c.args.empty() ? 30.0 : std::atof(c.args[0].c_str());
    if (!(seconds > 0)) throw Error("wait-selection: SECONDS must be a positive number, got '" + c.args[0] + "'");
    waitingSelection_ = true;
    selectionDeadline_ = now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                   std::chrono::duration<double>(seconds));
  }
  if (!wb.selection().empty()) {
    waitingSelection_ = false;
    return true;
  }
  if (now > selectionDeadline_) {
    waitingSelection_ = false;
    throw Error("wait-selection: no part was selected in time");
  }
  return false;
}

ScriptRunner::ScriptRunner(std::string file, std::vector<ScriptCommand> commands)
    : file_(std::move(file)), commands_(std::move(commands)) {}

bool ScriptRunner::waitingOnTasks(const Workbench& wb) const {
  if (orbitPending_ || waitFrames_ > 0 || next_ >= commands_.size() || !wb.busy()) return false;
  // Every command waits for background work, except those meant to act while it runs.
  const std::string& name = commands_[next_].name;
  const bool actsWhileBusy = name == "cancel" || name == "close" || name == "answer" || name == "wait-stage" ||
                             name == "frame-stats";
  return !actsWhileBusy;
}

void ScriptRunner::step(Workbench& wb) {
  if (orbitPending_) {
    if (wb.orbitBenchmark().running()) return;
    orbitPending_ = false;
    reportOrbit(wb, orbitReport_);
  }
  if (waitFrames_ > 0) {
    if (--waitFrames_ == 0) {
      // Screenshots are taken after the scene had frames to settle (ImGui lays out lazily).
      for (const auto& p : pendingScreenshots_) wb.requestScreenshot(p);
      for (const auto& p : pendingViewShots_) {
        try {
          writePng(p, wb.scene().target().read());
          wb.log(LogEntry::Level::Info, "saved view " + p);
        } catch (const std::exception& e) {
          wb.log(LogEntry::Level::Error, e.what());
          failed_ = true;
        }
      }
      pendingScreenshots_.clear();
      pendingViewShots_.clear();
    }
    return;
  }
  if (next_ >= commands_.size()) return;
  if (waitingOnTasks(wb)) return;
  const std::string& name = commands_[next_].name;
  const ScriptCommand& c = commands_[next_];
  try {
    if (name == "wait-stage" && !stageReached(wb, c.args[0])) return;  // not yet: try next frame
    if (name == "wait-key" && !keyArrived(wb, c)) return;
    if (name == "wait-selection" && !selectionArrived(wb, c)) return;
    // A key pressed after the previous command ran counts for a wait-key after it: whoever sends
    // the key may react to that command's output (a file, a screenshot) before wait-key begins.
    if (name != "wait-key") keysSeen_ = wb.keyboardShortcutCount();
    ++next_;
    run(wb, c);
  } catch (const std::exception& e) {
    wb.log(LogEntry::Level::Error, file_ + ": line " + std::to_string(c.line) + ": " + e.what());
    failed_ = true;
    next_ = commands_.size();  // stop at the first failure
    wb.requestQuit();
  }
}

std::vector<int> scriptParts(const Workbench& wb, const std::vector<std::string>& names) {
  if (names.empty()) return wb.selection();
  std::vector<int> out;
  for (const std::string& n : names) {
    if (!wb.document().hasModel()) throw Error("no model is open");
    const auto p = wb.document().assembly->findPart(n);
    if (!p) throw Error("no part named '" + n + "'");
    out.push_back(*p);
  }
  return out;
}

void ScriptRunner::run(Workbench& wb, const ScriptCommand& c) {
  const auto& a = c.args;
  auto parts = [&]() { return scriptParts(wb, a); };
  if (c.name == "open") {
    wb.openFile(a[0]);
  } else if (c.name == "select" || c.name == "select+") {
    wb.selectByName(a, c.name == "select+");
  } else if (c.name == "deselect") {
    wb.clearSelection();
  } else if (c.name == "require" || c.name == "unrequire") {
    wb.setRequired(parts(), c.name == "require");
  } else if (c.name == "fix" || c.name == "unfix") {
    wb.setFixed(parts(), c.name == "fix");
  } else if (c.name == "separator") {
    wb.setSeparator(parts(), true);
  } else if (c.name == "style") {
    RenderStyle s;
    if (!parseStyle(a[0], s)) throw Error("unknown style '" + a[0] + "' (transparent, opaque, involved)");
    wb.setStyle(s);
  } else if (c.name == "view") {
    static const std::map<std::string, ViewPreset> presets = {
        {"iso", ViewPreset::Iso},      {"front", ViewPreset::Front}, {"back", ViewPreset::Back},
        {"left", ViewPreset::Left},    {"right", ViewPreset::Right}, {"top", ViewPreset::Top},
        {"bottom", ViewPreset::Bottom}};
    const auto it = presets.find(a[0]);
    if (it == presets.end()) throw Error("unknown view '" + a[0] + "'");
    wb.setViewPreset(it->second);
  } else if (c.name == "fit") {
    wb.fitView(!a.empty() && a[0] == "selection");
  } else if (c.name == "contacts") {
    if ((a[0] == "on") != wb.contactGraphShown()) wb.toggleContactGraph();
  } else if (c.name == "ground") {
    if (a[0] != "on" && a[0] != "off") throw Error("ground on|off, got '" + a[0] + "'");
    wb.setGround(a[0] == "on");
  } else if (c.name == "panel") {
    wb.showPanel(wb.panelId(a[0]));
  } else if (c.name == "key") {
    if (!wb.runShortcut(a[0])) throw Error("unknown key '" + a[0] + "'");
  } else if (c.name == "wait") {
    // every command already waits for background tasks; this one just marks the point
  } else if (c.name == "frames") {
    waitFrames_ = std::max(1, std::atoi(a[0].c_str()));
  } else if (c.name == "screenshot") {
    pendingScreenshots_.push_back(a[0]);
    waitFrames_ = 3;
  } else if (c.name == "screenshot-view") {
    pendingViewShots_.push_back(a[0]);
    waitFrames_ = 3;
  } else if (c.name == "dump-state") {
    writeFileAtomically(a[0], wb.stateJson() + "\n");
  } else if (c.name == "preprocess") {
    wb.runPreprocess();
  } else if (c.name == "cancel") {
    wb.cancelPreprocess();
    wb.cancelLoading();
  } else if (c.name == "wait-key") {
    // pressed (step checked it)
  } else if (c.name == "wait-stage" || c.name == "wait-selection") {
    // reached (step checked it)
  } else if (c.name == "close") {
    wb.requestQuitChecked();
  } else if (c.name == "answer") {
    static const std::map<std::string, UnsavedChoice> choices = {
        {"save", UnsavedChoice::Save}, {"discard", UnsavedChoice::Discard}, {"cancel", UnsavedChoice::Cancel}};
    const auto it = choices.find(a[0]);
    if (it == choices.end()) throw Error("answer save|discard|cancel, got '" + a[0] + "'");
    if (!wb.unsavedPromptOpen()) throw Error("answer: no unsaved-changes prompt is open");
    // Save would open a file dialog no script can fill in.
    if (it->second == UnsavedChoice::Save && wb.document().workspacePath.empty())
      throw Error("answer save: the problem has no workspace file yet (save PATH first)");
    wb.resolveUnsaved(it->second);
  } else if (c.name == "orbit") {
    const int n = std::atoi(a[0].c_str());
    if (n < 1 || n > 100000) throw Error("orbit N: N must be a frame count in 1..100000, got '" + a[0] + "'");
    wb.orbitBenchmark().start(n);
    orbitReport_ = a.size() > 1 ? a[1] : "";
    orbitPending_ = true;
  } else if (c.name == "frame-stats") {
    if (a[0] == "start")
      wb.frameStats().start();
    else if (a[0] == "stop")
      reportFrameStats(wb, a.size() > 1 ? a[1] : "");
    else
      throw Error("frame-stats start|stop [PATH], got '" + a[0] + "'");
  } else if (runDocumentCommand(wb, c)) {
    // parameters, autopreprocess, background (script_document.cpp)
  } else if (runVisibilityCommand(wb, c)) {
    // what the view shows (script_visibility.cpp)
  } else if (runAnimationCommand(wb, c)) {
    // the animation view (script_animation.cpp)
  } else if (runPlanCommand(wb, c)) {
    // a planning edit (script_plan.cpp)
  } else if (c.name == "explode") {
    wb.setExplosion(a[0] == "on");
  } else if (c.name == "blur") {
    char* end = nullptr;
    const long n = std::strtol(a[0].c_str(), &end, 10);
    if (a[0].empty() || *end != '\0' || n < 0 || n > MotionBlurParams::kMaxFrames)
      throw Error("blur N: N must be a frame count in 0..64, got '" + a[0] + "'");
    float persistence = kDefaultExplosionBlur.persistence;
    if (a.size() > 1) {
      persistence = std::strtof(a[1].c_str(), &end);
      if (a[1].empty() || *end != '\0' || !(persistence >= 0 && persistence <= 1))
        throw Error("blur N PERSISTENCE: PERSISTENCE must be a number in 0..1, got '" + a[1] + "'");
    }
    wb.setExplosionBlur(MotionBlurParams{int(n), persistence});
  } else if (c.name == "up") {
    UpAxis up;
    if (!parseUpAxis(a[0], up)) throw Error("up auto|y|z, got '" + a[0] + "'");
    wb.setUpAxis(up);
  } else if (c.name == "export-instructions") {
    wb.exportInstructions(a[0]);
  } else if (c.name == "save") {
    if (!wb.saveWorkspaceAs(a[0])) throw Error("save " + a[0] + " failed (see the log)");
  } else if (c.name == "quit") {
    wb.requestQuit();
  }
}

}  // namespace dismantle::ui

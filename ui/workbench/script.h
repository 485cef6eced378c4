#pragma once
// `dismantle --script FILE` (SPEC §6): replays UI actions, one command per line, so tests and
// demos drive the real workbench. Commands run in order; each waits until background tasks
// (loading, preprocessing) are done, except those meant to act while they run (cancel, close,
// answer, wait-stage, frame-stats). wait-key waits for a real key press (demos; tests that send
// X key events). Blank lines and lines starting with # are ignored. The
// language is documented in docs/script.md (and `dismantle --help-script`).
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace dismantle::ui {

class Workbench;

struct ScriptCommand {
  int line = 0;
  std::string name;
  std::vector<std::string> args;
};

// Throws dismantle::InputError(file, "line N: ...") for unreadable files and unknown commands.
std::vector<ScriptCommand> parseScript(const std::string& file);
std::vector<ScriptCommand> parseScriptText(const std::string& text, const std::string& file);
// The command reference, one line per command.
const char* scriptHelp();

class ScriptRunner {
 public:
  ScriptRunner(std::string file, std::vector<ScriptCommand> commands);
  // Runs what is due this frame (at most one command that changes the scene).
  void step(Workbench& wb);
  bool finished() const { return next_ >= commands_.size() && waitFrames_ == 0 && !orbitPending_; }
  bool failed() const { return failed_; }
  // The next command waits until the background tasks end (the frames meanwhile may be slow).
  bool waitingOnTasks(const Workbench& wb) const;

 private:
  void run(Workbench& wb, const ScriptCommand& c);
  // wait-stage: true once the running preprocessing has reported `stage`; throws when it cannot
  // come any more (no preprocessing running or pending).
  static bool stageReached(const Workbench& wb, const std::string& stage);
  // wait-key: true once the shortcut was pressed on the keyboard since the previous command ran;
  // throws after its time is up.
  bool keyArrived(const Workbench& wb, const ScriptCommand& c);
  // wait-selection: true once some part is selected; throws after its time is up.
  bool selectionArrived(const Workbench& wb, const ScriptCommand& c);
  std::string file_;
  std::vector<ScriptCommand> commands_;
  std::size_t next_ = 0;
  int waitFrames_ = 0;
  std::vector<std::string> pendingScreenshots_;
  std::vector<std::string> pendingViewShots_;
  bool failed_ = false;
  bool waitingKey_ = false;
  bool orbitPending_ = false;  // `orbit` runs: report when its frames are done
  std::string orbitReport_;
  std::uint64_t keysSeen_ = 0;
  std::chrono::steady_clock::time_point keyDeadline_;
  bool waitingSelection_ = false;
  std::chrono::steady_clock::time_point selectionDeadline_;
};

}  // namespace dismantle::ui

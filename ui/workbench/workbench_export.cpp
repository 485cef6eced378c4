// File > Export Instructions (issue 13): the current problem, saved beside the pages as
// DIR/workspace.json, handed to `dismantle instructions` in a process of its own. That process
// renders with its own headless GL context, so the workbench's context is never switched, and
// the window stays responsive while the pictures are drawn.
#include <spawn.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "engine/core/error.h"
#include "ui/workbench/workbench.h"

extern char** environ;

namespace dismantle::ui {
namespace {

// This executable, unless $DISMANTLE_BINARY names another (tests drive a Workbench in their own
// process, whose /proc/self/exe is no dismantle).
std::string selfExecutable() {
  const char* env = std::getenv("DISMANTLE_BINARY");
  return env && *env ? env : "/proc/self/exe";
}

// Runs this executable with `args`; its stderr goes to `logFile`. Returns the exit status
// (128 + signal when it died).
int runSelf(const std::vector<std::string>& args, const std::string& logFile) {
  std::vector<char*> argv;
  std::vector<std::string> all = {"dismantle"};
  all.insert(all.end(), args.begin(), args.end());
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, logFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const std::string exe = selfExecutable();
  const int rc = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw Error("cannot start dismantle instructions: " + std::string(std::strerror(rc)));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw Error("waiting for dismantle instructions failed");
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string lastLine(const std::string& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

}  // namespace

void Workbench::exportInstructions(const std::string& dir) {
  if (!doc_.plan) {
    log(LogEntry::Level::Error, "export instructions: no plan before preprocessing has produced static information");
    return;
  }
  if (DocumentTasks::running(tasks_.exportPages)) {
    log(LogEntry::Level::Error, "export instructions: an export is still running");
    return;
  }
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string workspace = (std::filesystem::path(dir) / "workspace.json").string();
  try {
    saveWorkspace(workspace, currentWorkspace());
  } catch (const std::exception& e) {
    log(LogEntry::Level::Error, std::string("export instructions: ") + e.what());
    return;
  }
  const std::string logFile = (std::filesystem::path(dir) / "instructions.log").string();
  auto status = std::make_shared<int>(-1);
  tasks_.exportPages = std::make_unique<BackgroundTask>(
      "Exporting instructions", tasks_.queue,
      [workspace, dir, logFile, status](TaskContext&) { *status = runSelf({"instructions", workspace, "-o", dir}, logFile); },
      [this, dir, logFile, status](BackgroundTask::Outcome outcome, const std::string& message) {
        if (outcome != BackgroundTask::Outcome::Done) {
          log(LogEntry::Level::Error, "export instructions: " + message);
          return;
        }
        // 0: written; 3: written, the plan not solved (the page says why); else it failed.
        const std::string what = lastLine(logFile);
        if (*status == 0 || *status == 3)
          log(*status == 0 ? LogEntry::Level::Info : LogEntry::Level::Warning,
              "instructions: " + (what.empty() ? dir + "/index.html" : what));
        else
          log(LogEntry::Level::Error, "export instructions failed (" + std::to_string(*status) + "): " + what);
      });
}

}  // namespace dismantle::ui

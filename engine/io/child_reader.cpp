#include "engine/io/child_reader.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/task.h"
#include "engine/preprocess/memory_limit.h"

extern char** environ;

// Where the build puts dismantle-read (app/read/CMakeLists.txt): the last place looked, for
// programs that run from the build tree without it beside them (the test executables).
#ifndef DISMANTLE_READER_BUILT_AT
#define DISMANTLE_READER_BUILT_AT ""
#endif

namespace dismantle {
namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::string library(const std::string& path) {
  const std::string ext = lowerExtension(path);
  return ext == ".iv" || ext == ".wrl" ? "the Open Inventor reader (Coin3D)" : "the STEP/IGES reader (Open CASCADE)";
}

bool underAddressSanitizer() {
#if defined(__SANITIZE_ADDRESS__)
  return true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  return true;
#endif
#endif
  return false;
}

bool executable(const std::filesystem::path& p) { return !p.empty() && ::access(p.c_str(), X_OK) == 0; }

// The reader program's arguments: FILE and every LoadOptions field that changes what is read, and
// the memory limit. Doubles are written with 17 digits, so the child reads exactly what we would.
std::vector<std::string> readerArguments(const std::string& program, const std::string& path, const LoadOptions& o) {
  char deflection[40], angle[40];
  std::snprintf(deflection, sizeof deflection, "%.17g", o.tessellation.deflection);
  std::snprintf(angle, sizeof angle, "%.17g", o.tessellation.angle);
  return {program,
          std::to_string(static_cast<int>(o.partLevel)),
          std::to_string(o.maxTriangles),
          std::to_string(o.maxParts),
          std::to_string(o.maxFileBytes),
          deflection,
          angle,
          std::to_string(memoryLimit()),
          path};
}

template <class T>
bool parseNumber(const char* text, T& value) {
  const char* end = text + std::strlen(text);
  const auto [rest, error] = std::from_chars(text, end, value);
  return error == std::errc() && rest == end;
}

void writeAll(int fd, const std::string& message) {
  for (std::size_t done = 0; done < message.size();) {
    const ssize_t n = ::write(fd, message.data() + done, message.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
}

// Polls the child until it exits, collecting what it writes; a cancel kills it.
int waitForChild(pid_t child, int channel, TaskContext* task, std::string& message) {
  char buffer[4096];
  int status = 0;
  for (bool exited = false; !exited;) {
    if (task && task->cancelled()) {
      ::kill(child, SIGKILL);
      ::waitpid(child, &status, 0);
      ::close(channel);
      throw Cancelled();
    }
    exited = ::waitpid(child, &status, WNOHANG) == child;
    // The message is short; read what there is without blocking the cancel check.
    for (;;) {
      pollfd p{channel, POLLIN, 0};
      if (::poll(&p, 1, exited ? 0 : 20) <= 0) break;
      const ssize_t n = ::read(channel, buffer, sizeof buffer);
      if (n <= 0) break;
      message.append(buffer, static_cast<std::size_t>(n));
    }
  }
  ::close(channel);
  return status;
}

}  // namespace

bool readerMayCrash(const std::string& path) {
  const std::string ext = lowerExtension(path);
  for (const char* e : {".iv", ".wrl", ".stp", ".step", ".igs", ".iges"})
    if (ext == e) return true;
  return false;
}

std::string readerProgram() {
  if (const char* chosen = std::getenv("DISMANTLE_READER"); chosen && *chosen) return executable(chosen) ? chosen : "";
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error && executable(self.parent_path() / "dismantle-read")) return (self.parent_path() / "dismantle-read").string();
  if (executable(DISMANTLE_READER_BUILT_AT)) return DISMANTLE_READER_BUILT_AT;
  return "";
}

std::string readInChildProcess(const std::string& path, const LoadOptions& options) {
  const std::string program = readerProgram();
  if (program.empty()) throw Error(path + ": cannot start a reader process: dismantle-read is not next to this program");
  // A fresh process (posix_spawn = fork + exec), never a bare fork: this process has other threads
  // (the UI, the GL driver's, the task pool) and a forked copy inherits whatever lock one of them
  // held at that instant, malloc's and the sanitizers' included; a read in such a copy can hang.
  int channel[2];
  if (::pipe2(channel, O_CLOEXEC) != 0) throw Error(path + ": cannot start a reader process: " + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, channel[1], STDOUT_FILENO);  // the report; dup2 clears CLOEXEC
  const std::vector<std::string> args = readerArguments(program, path, options);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t child = 0;
  const int spawned = ::posix_spawn(&child, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(channel[1]);
  if (spawned != 0) {
    ::close(channel[0]);
    throw Error(path + ": cannot start the reader process " + program + ": " + std::strerror(spawned));
  }
  std::string message;
  const int status = waitForChild(child, channel[0], options.task, message);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  if (WIFEXITED(status) && WEXITSTATUS(status) == 1 && !message.empty()) return message;  // a clean refusal
  // A signal, or a sanitizer's report (it exits with a status of its own and no message of ours).
  const std::string how = WIFSIGNALED(status) ? strsignal(WTERMSIG(status)) : "exit status " + std::to_string(WEXITSTATUS(status));
  return library(path) + " crashed on it (" + how +
         "): the file is malformed in a way that cannot be checked before reading; nothing else was affected";
}

int readerChildMain(int argc, char** argv) {
  // Coin and Open CASCADE print their warnings on stdout: the report goes to the pipe we were
  // given there, and stdout becomes stderr.
  const int report = ::dup(STDOUT_FILENO);
  ::dup2(STDERR_FILENO, STDOUT_FILENO);
  LoadOptions options;
  int level = 0;
  std::uint64_t limit = 0;
  if (argc != 9 || report < 0 || !parseNumber(argv[1], level) || level < 0 || level > 3 ||
      !parseNumber(argv[2], options.maxTriangles) || !parseNumber(argv[3], options.maxParts) ||
      !parseNumber(argv[4], options.maxFileBytes) || !parseNumber(argv[5], options.tessellation.deflection) ||
      !parseNumber(argv[6], options.tessellation.angle) || !parseNumber(argv[7], limit)) {
    std::cerr << "dismantle-read: the reader process of dismantle (started by it, not by hand): "
                 "LEVEL MAX-TRIANGLES MAX-PARTS MAX-FILE-BYTES DEFLECTION ANGLE MAX-MEMORY FILE\n";
    return 2;
  }
  options.partLevel = static_cast<LoadOptions::PartLevel>(level);
  setMemoryLimit(limit);
  // Bounded like preprocessing, so an absurd count fails as bad_alloc instead of swapping (not
  // under ASan, whose shadow memory needs far more address space than it uses).
  if (!underAddressSanitizer()) {
    const rlimit bound{limit, limit};
    ::setrlimit(RLIMIT_AS, &bound);
  }
  std::string message;
  try {
    loadAssembly(argv[8], options);
  } catch (const InputError& e) {
    message = e.problem();
  } catch (const std::bad_alloc&) {
    message = "reading it needs more memory than the limit of " + memoryText(limit) + " (--max-memory)";
  } catch (const std::exception& e) {
    message = std::string("the reader failed: ") + e.what();
  }
  writeAll(report, message);
  // Leave without the libraries' exit-time teardown: a reader that corrupted its state may fault
  // there, and nothing of this process outlives it.
  std::fflush(nullptr);
  ::_exit(message.empty() ? 0 : 1);
}

Assembly loadAssemblyCrashProof(const std::string& path, const LoadOptions& options) {
  if (readerMayCrash(path) && readerProgram().empty()) {
    static std::once_flag said;
    std::call_once(said, [] {
      std::cerr << "dismantle: dismantle-read is not next to this program, so Open Inventor, VRML, STEP and IGES "
                   "files are read in this process (a reader crash would end it)\n";
    });
  } else if (readerMayCrash(path)) {
    if (options.task) options.task->progress(0.0, "reading the file in a separate process");
    if (const std::string problem = readInChildProcess(path, options); !problem.empty()) throw InputError(path, problem);
  }
  return loadAssembly(path, options);
}

}  // namespace dismantle

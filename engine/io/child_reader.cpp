#include "engine/io/child_reader.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/task.h"
#include "engine/io/raw_assembly_codec.h"
#include "engine/io/reader_channel.h"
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

// The spawned reader: killed and reaped however the parent leaves it (Cancel, a malformed
// stream, an exception), so no reader outlives the load that started it.
class ReaderProcess {
 public:
  ReaderProcess(pid_t pid, int channel, int errors) : pid_(pid), fds_{channel, errors} {}
  ReaderProcess(const ReaderProcess&) = delete;
  ReaderProcess& operator=(const ReaderProcess&) = delete;
  ~ReaderProcess() {
    for (int fd : fds_)
      if (fd >= 0) ::close(fd);
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }

  // Hands what the child sends to `stream` as it comes and keeps the end of what it prints,
  // polling Cancel at least every 20 ms, until the child has closed both and exited; returns
  // its wait status.
  int collect(TaskContext* task, ReaderStream& stream) {
    std::vector<char> buffer(std::size_t{1} << 20);
    for (;;) {
      if (task && task->cancelled()) throw Cancelled();
      if (fds_[0] >= 0 || fds_[1] >= 0) {
        pollfd p[2] = {{fds_[0], POLLIN, 0}, {fds_[1], POLLIN, 0}};  // a closed one is -1: skipped
        if (::poll(p, 2, 20) <= 0) continue;
        for (int k = 0; k < 2; ++k) {
          if (p[k].revents == 0) continue;
          const ssize_t n = ::read(fds_[k], buffer.data(), buffer.size());
          if (n > 0) {
            const std::string_view got(buffer.data(), static_cast<std::size_t>(n));
            if (k == 0) {
              stream.take(got);
            } else {
              printed_.append(got);
              if (printed_.size() > kPrintedKept) printed_.erase(0, printed_.size() - kPrintedKept);
            }
          } else if (n == 0 || (errno != EINTR && errno != EAGAIN)) {
            ::close(fds_[k]);
            fds_[k] = -1;
          }
        }
        continue;
      }
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = 0;
        return status;
      }
      ::poll(nullptr, 0, 20);
    }
  }

  // What the child said as it died: a sanitizer's SUMMARY line (its report ends with a legend),
  // else the last line it printed (glibc's "malloc(): corrupted top size"); printable characters
  // only, at most 200; "" when it printed nothing.
  std::string lastWords() const {
    std::string_view text(printed_);
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
    if (const std::size_t summary = text.rfind("SUMMARY: "); summary != std::string_view::npos)
      text = text.substr(summary, text.find('\n', summary) - summary);
    else if (const std::size_t newline = text.rfind('\n'); newline != std::string_view::npos)
      text.remove_prefix(newline + 1);
    std::string line(text.substr(0, 200));
    for (char& c : line)
      if (!std::isprint(static_cast<unsigned char>(c))) c = '?';
    return line;
  }

 private:
  pid_t pid_;
  int fds_[2];           // the frames (its stdout), what it prints (its stderr)
  static constexpr std::size_t kPrintedKept = 16 * 1024;  // a sanitizer's report from its SUMMARY on
  std::string printed_;  // the end of what it printed
};

std::string crashed(const std::string& path, int status, const std::string& lastWords) {
  // A signal, or a sanitizer's report (it exits with a status of its own and no refusal of ours).
  std::string how = WIFSIGNALED(status) ? strsignal(WTERMSIG(status)) : "exit status " + std::to_string(WEXITSTATUS(status));
  if (!lastWords.empty()) how += ", after printing '" + lastWords + "'";
  return library(path) + " crashed on it (" + how +
         "): the file is malformed in a way that cannot be checked before reading; nothing else was affected";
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

RawAssembly readInChildProcess(const std::string& path, const LoadOptions& options) {
  const std::string program = readerProgram();
  if (program.empty()) throw Error(path + ": cannot start a reader process: dismantle-read is not next to this program");
  // A fresh process (posix_spawn = fork + exec), never a bare fork: this process has other threads
  // (the UI, the GL driver's, the task pool) and a forked copy inherits whatever lock one of them
  // held at that instant, malloc's and the sanitizers' included; a read in such a copy can hang.
  int channel[2], errors[2];
  if (::pipe2(channel, O_CLOEXEC) != 0) throw Error(path + ": cannot start a reader process: " + std::strerror(errno));
  if (::pipe2(errors, O_CLOEXEC) != 0) {
    const int error = errno;
    ::close(channel[0]);
    ::close(channel[1]);
    throw Error(path + ": cannot start a reader process: " + std::strerror(error));
  }
  ::fcntl(channel[0], F_SETPIPE_SZ, 1 << 20);  // a large result in fewer reads; the default (64 KiB) when refused
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  // The frames on its stdout; what it prints (Coin's stray messages, glibc's or a sanitizer's
  // last words) on its stderr, kept here rather than shown: a crash's is named in the error.
  posix_spawn_file_actions_adddup2(&actions, channel[1], STDOUT_FILENO);  // dup2 clears CLOEXEC
  posix_spawn_file_actions_adddup2(&actions, errors[1], STDERR_FILENO);
  const std::vector<std::string> args = readerArguments(program, path, options);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t child = 0;
  const int spawned = ::posix_spawn(&child, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(channel[1]);
  ::close(errors[1]);
  if (spawned != 0) {
    ::close(channel[0]);
    ::close(errors[0]);
    throw Error(path + ": cannot start the reader process " + program + ": " + std::strerror(spawned));
  }
  ReaderProcess reader(child, channel[0], errors[0]);
  ReaderStream stream(path, memoryLimit(), options.task);
  const int status = reader.collect(options.task, stream);
  const bool clean = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 1 && stream.refused()) throw InputError(path, stream.refusal());
  if (!clean) throw InputError(path, crashed(path, status, reader.lastWords()));
  stream.finish();
  if (stream.refused()) throwMalformedResult(path, "it refused the file but exited with status 0");
  // The child held all of it within the memory limit: a longer result is not one it made.
  return decodeRawAssembly(stream.result(), path, options, memoryLimit());
}

Assembly loadAssemblyCrashProof(const std::string& path, const LoadOptions& options) {
  if (!readerMayCrash(path)) return loadAssembly(path, options);
  if (readerProgram().empty()) {
    static std::once_flag said;
    std::call_once(said, [] {
      std::cerr << "dismantle: dismantle-read is not next to this program, so Open Inventor, VRML, STEP and IGES "
                   "files are read in this process (a reader crash would end it)\n";
    });
    return loadAssembly(path, options);
  }
  if (options.task) options.task->progress(0.0, "reading the file in a separate process");
  return assembleRawAssembly(readInChildProcess(path, options), path, options);
}

}  // namespace dismantle

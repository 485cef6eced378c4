#include "engine/io/child_reader.h"

#include <signal.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <thread>

#include "engine/core/error.h"
#include "engine/core/task.h"
#include "engine/preprocess/memory_limit.h"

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

// The child: read, report, leave without running the parent's atexit handlers or destructors.
[[noreturn]] void childRead(int out, const std::string& path, LoadOptions options) {
  // Bounded like preprocessing, so an absurd count fails as bad_alloc instead of swapping (not
  // under ASan, whose shadow memory needs far more address space than it uses).
  if (!underAddressSanitizer()) {
    const rlimit limit{memoryLimit(), memoryLimit()};
    ::setrlimit(RLIMIT_AS, &limit);
  }
  options.task = nullptr;  // the parent's context: its queue and locks are not this process's
  std::string message;
  int status = 0;
  try {
    loadAssembly(path, options);
  } catch (const InputError& e) {
    message = e.problem(), status = 1;
  } catch (const std::bad_alloc&) {
    message = "reading it needs more memory than the limit of " + memoryText(memoryLimit()) + " (--max-memory)", status = 1;
  } catch (const std::exception& e) {
    message = std::string("the reader failed: ") + e.what(), status = 1;
  }
  for (std::size_t done = 0; done < message.size();) {
    const ssize_t n = ::write(out, message.data() + done, message.size() - done);
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  ::_exit(status);
}

}  // namespace

bool readerMayCrash(const std::string& path) {
  const std::string ext = lowerExtension(path);
  for (const char* e : {".iv", ".wrl", ".stp", ".step", ".igs", ".iges"})
    if (ext == e) return true;
  return false;
}

std::string readInChildProcess(const std::string& path, const LoadOptions& options) {
  int channel[2];
  if (::pipe(channel) != 0) throw Error(path + ": cannot start a reader process: " + std::strerror(errno));
  // fork, not a fresh executable: the child needs only this library. The load path takes no lock
  // another thread could hold across the fork but Coin's own (one file at a time) and starts no
  // threads (no TBB there).
  const pid_t child = ::fork();
  if (child < 0) {
    ::close(channel[0]);
    ::close(channel[1]);
    throw Error(path + ": cannot start a reader process: " + std::strerror(errno));
  }
  if (child == 0) {
    ::close(channel[0]);
    childRead(channel[1], path, options);
  }
  ::close(channel[1]);
  std::string message;
  char buffer[4096];
  int status = 0;
  bool exited = false;
  while (!exited) {
    if (options.task && options.task->cancelled()) {
      ::kill(child, SIGKILL);
      ::waitpid(child, &status, 0);
      ::close(channel[0]);
      throw Cancelled();
    }
    exited = ::waitpid(child, &status, WNOHANG) == child;
    // The message is short; read what there is without blocking the cancel check.
    for (;;) {
      pollfd p{channel[0], POLLIN, 0};
      if (::poll(&p, 1, exited ? 0 : 20) <= 0) break;
      const ssize_t n = ::read(channel[0], buffer, sizeof buffer);
      if (n <= 0) break;
      message.append(buffer, static_cast<std::size_t>(n));
    }
  }
  ::close(channel[0]);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  if (WIFEXITED(status) && WEXITSTATUS(status) == 1 && !message.empty()) return message;  // a clean refusal
  // A signal, or a sanitizer's report (it exits with a status of its own and no message of ours).
  const std::string how = WIFSIGNALED(status) ? strsignal(WTERMSIG(status)) : "exit status " + std::to_string(WEXITSTATUS(status));
  return library(path) + " crashed on it (" + how +
         "): the file is malformed in a way that cannot be checked before reading; nothing else was affected";
}

Assembly loadAssemblyCrashProof(const std::string& path, const LoadOptions& options) {
  if (readerMayCrash(path)) {
    if (options.task) options.task->progress(0.0, "reading the file in a separate process");
    if (const std::string problem = readInChildProcess(path, options); !problem.empty()) throw InputError(path, problem);
  }
  return loadAssembly(path, options);
}

}  // namespace dismantle

#include "app/cli_task_context.h"

#include <algorithm>
#include <cstdio>
#include <unistd.h>

namespace dismantle::app {
namespace {

volatile std::sig_atomic_t gInterrupted = 0;

extern "C" void onInterrupt(int) { gInterrupted = 1; }

}  // namespace

InterruptGuard::InterruptGuard() {
  gInterrupted = 0;
  struct sigaction sa {};
  sa.sa_handler = onInterrupt;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &sa, &previous_);
}

InterruptGuard::~InterruptGuard() { sigaction(SIGINT, &previous_, nullptr); }

CliTaskContext::CliTaskContext(bool quiet) : quiet_(quiet), tty_(::isatty(STDERR_FILENO) != 0) {}

void CliTaskContext::progress(double fraction, std::string_view stage) {
  std::lock_guard lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  if (stage != stage_) {
    finishLine(now);
    stage_ = std::string(stage);
    start_ = now;
    percent_ = -1;
  }
  const int percent = static_cast<int>(100 * std::clamp(fraction, 0.0, 1.0));
  if (!quiet_ && tty_ && percent != percent_) {
    std::fprintf(stderr, "\rpreprocess: %-16s %3d%%", stage_.c_str(), percent);
    std::fflush(stderr);
  }
  percent_ = percent;
}

bool CliTaskContext::cancelled() const { return gInterrupted != 0; }

void CliTaskContext::warn(std::string message) {
  std::lock_guard lock(mutex_);
  if (tty_ && !stage_.empty() && !quiet_) std::fprintf(stderr, "\n");
  std::fprintf(stderr, "warning: %s\n", message.c_str());
}

void CliTaskContext::finish() {
  std::lock_guard lock(mutex_);
  finishLine(std::chrono::steady_clock::now());
}

void CliTaskContext::finishLine(std::chrono::steady_clock::time_point now) {
  if (stage_.empty() || quiet_) return;
  const double s = std::chrono::duration<double>(now - start_).count();
  std::fprintf(stderr, "%spreprocess: %-16s done in %.3f s\n", tty_ ? "\r" : "", stage_.c_str(), s);
  stage_.clear();
}

}  // namespace dismantle::app

#pragma once
// The pipe from the reader process to dismantle (child_reader.h): framed messages, each a kind
// byte, a little-endian u64 payload length and the payload.
//   Progress  f64 fraction + the stage text, as the readers report it (TaskContext::progress)
//   Warning   a TaskContext::warn text
//   Result    the readers' output (raw_assembly_codec.h); the last frame
//   Refused   the InputError's problem, why the file was not read; the last frame
// The parent reads it as it arrives (progress shows while the child reads) and trusts nothing:
// a frame's kind and length are checked before its payload is kept, and a stream that is not
// progress and warnings ending in one Result or Refused frame is an InputError ("the reader
// process sent a malformed result: ...").
#include <cstdint>
#include <mutex>
#include <string>
#include <string_view>

#include "engine/core/task.h"

namespace dismantle {

enum class ReaderFrame : std::uint8_t { Progress = 1, Warning = 2, Result = 3, Refused = 4 };

inline constexpr std::size_t kReaderFrameHeaderBytes = 9;
// The longest Progress, Warning or Refused payload; the child cuts longer texts to this.
inline constexpr std::size_t kReaderMessageBytes = 64 * 1024;

// Writes one frame to fd (the child's end), whole; false when the pipe is gone.
bool writeReaderFrame(int fd, ReaderFrame kind, std::string_view payload);

// The reader process's TaskContext: progress and warnings go to the parent as frames, one whole
// frame at a time whichever thread reports; cancel is the parent's to decide (it kills the
// child), so cancelled() is always false here.
class ReaderFrameTask final : public TaskContext {
 public:
  explicit ReaderFrameTask(int fd) : fd_(fd) {}
  void progress(double fraction, std::string_view stage) override;
  bool cancelled() const override { return false; }
  void warn(std::string message) override;

 private:
  int fd_;
  std::mutex mutex_;
};

// The parent's side: take() the bytes as they arrive, finish() at the end of the stream.
class ReaderStream {
 public:
  // Progress and warnings go to `task` (may be null); a Result longer than maxResultBytes is refused.
  ReaderStream(std::string file, std::uint64_t maxResultBytes, TaskContext* task);

  void take(std::string_view bytes);
  // Throws unless the stream ended with a whole Result or Refused frame.
  void finish() const;

  bool refused() const { return done_ == ReaderFrame::Refused; }
  const std::string& refusal() const { return message_; }
  // The Result frame's payload (after finish(), when not refused).
  std::string_view result() const;

 private:
  void frame(ReaderFrame kind, std::string_view payload);
  std::string file_;
  std::uint64_t maxResultBytes_;
  TaskContext* task_;
  std::string pending_;        // an unfinished frame, header first
  std::size_t consumed_ = 0;   // bytes of pending_ already handled
  ReaderFrame done_{};         // Result or Refused once the last frame came
  std::string message_;
  std::size_t resultAt_ = 0;   // where the Result payload starts in pending_
};

}  // namespace dismantle

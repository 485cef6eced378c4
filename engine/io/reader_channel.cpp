#include "engine/io/reader_channel.h"

#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cerrno>

#include "engine/io/raw_assembly_codec.h"

namespace dismantle {
namespace {

void putLittleEndian(char* out, std::uint64_t v) {
  for (int k = 0; k < 8; ++k) out[k] = static_cast<char>(v >> (8 * k));
}

std::uint64_t getLittleEndian(const char* in) {
  std::uint64_t v = 0;
  for (int k = 0; k < 8; ++k) v |= std::uint64_t{static_cast<unsigned char>(in[k])} << (8 * k);
  return v;
}

bool writeAll(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

std::string_view cut(std::string_view text, std::size_t most) { return text.substr(0, std::min(text.size(), most)); }

const char* kindName(ReaderFrame kind) {
  switch (kind) {
    case ReaderFrame::Progress: return "progress";
    case ReaderFrame::Warning: return "warning";
    case ReaderFrame::Result: return "result";
    case ReaderFrame::Refused: return "refusal";
  }
  return "unknown";
}

}  // namespace

bool writeReaderFrame(int fd, ReaderFrame kind, std::string_view payload) {
  char header[kReaderFrameHeaderBytes];
  header[0] = static_cast<char>(kind);
  putLittleEndian(header + 1, payload.size());
  return writeAll(fd, std::string_view(header, sizeof header)) && writeAll(fd, payload);
}

void ReaderFrameTask::progress(double fraction, std::string_view stage) {
  std::string payload(8, '\0');
  putLittleEndian(payload.data(), std::bit_cast<std::uint64_t>(fraction));
  payload += cut(stage, kReaderMessageBytes - 8);
  std::lock_guard lock(mutex_);
  writeReaderFrame(fd_, ReaderFrame::Progress, payload);
}

void ReaderFrameTask::warn(std::string message) {
  std::lock_guard lock(mutex_);
  writeReaderFrame(fd_, ReaderFrame::Warning, cut(message, kReaderMessageBytes));
}

ReaderStream::ReaderStream(std::string file, std::uint64_t maxResultBytes, TaskContext* task)
    : file_(std::move(file)), maxResultBytes_(maxResultBytes), task_(task) {}

void ReaderStream::take(std::string_view bytes) {
  if (bytes.empty()) return;
  if (done_ != ReaderFrame{}) throwMalformedResult(file_, "bytes after its " + std::string(kindName(done_)));
  pending_.append(bytes);
  while (done_ == ReaderFrame{} && pending_.size() - consumed_ >= kReaderFrameHeaderBytes) {
    const char* header = pending_.data() + consumed_;
    const auto kind = static_cast<ReaderFrame>(static_cast<unsigned char>(header[0]));
    if (kind < ReaderFrame::Progress || kind > ReaderFrame::Refused)
      throwMalformedResult(file_, "unknown frame kind " + std::to_string(static_cast<int>(kind)));
    const std::uint64_t length = getLittleEndian(header + 1);
    const std::uint64_t most = kind == ReaderFrame::Result ? maxResultBytes_ : kReaderMessageBytes;
    if (length > most)
      throwMalformedResult(file_, std::string("a ") + kindName(kind) + " of " + std::to_string(length) +
                                      " bytes, more than the " + std::to_string(most) + " allowed");
    const std::size_t start = consumed_ + kReaderFrameHeaderBytes;
    if (pending_.size() - start < length) {
      // A long result arrives in many pieces: room for some of it now, the rest as it comes
      // (never the declared length at once, which a broken child could make anything).
      pending_.reserve(start + std::min<std::uint64_t>(length, std::uint64_t{64} << 20));
      break;
    }
    frame(kind, std::string_view(pending_).substr(start, length));
    if (kind == ReaderFrame::Result) resultAt_ = start;
    consumed_ = start + length;
  }
  if (done_ == ReaderFrame::Result) {
    if (consumed_ != pending_.size()) throwMalformedResult(file_, "bytes after its result");
    return;
  }
  pending_.erase(0, consumed_);
  consumed_ = 0;
  if (done_ == ReaderFrame::Refused && !pending_.empty()) throwMalformedResult(file_, "bytes after its refusal");
}

void ReaderStream::frame(ReaderFrame kind, std::string_view payload) {
  switch (kind) {
    case ReaderFrame::Progress: {
      if (payload.size() < 8) throwMalformedResult(file_, "a progress report without its fraction");
      const double fraction = std::bit_cast<double>(getLittleEndian(payload.data()));
      if (!(fraction >= 0 && fraction <= 1)) throwMalformedResult(file_, "a progress fraction of " + std::to_string(fraction));
      if (task_) task_->progress(fraction, payload.substr(8));
      return;
    }
    case ReaderFrame::Warning:
      if (task_) task_->warn(std::string(payload));
      return;
    case ReaderFrame::Refused:
      if (payload.empty()) throwMalformedResult(file_, "a refusal without its reason");
      message_ = payload;
      break;
    case ReaderFrame::Result: break;
  }
  done_ = kind;
}

void ReaderStream::finish() const {
  if (done_ != ReaderFrame{}) return;
  throwMalformedResult(file_, pending_.empty() ? "it ended without a result"
                                               : "it ends inside a frame (" + std::to_string(pending_.size()) +
                                                     " bytes of it came)");
}

std::string_view ReaderStream::result() const {
  if (done_ != ReaderFrame::Result) throwMalformedResult(file_, "it sent no result");
  return std::string_view(pending_).substr(resultAt_);
}

}  // namespace dismantle

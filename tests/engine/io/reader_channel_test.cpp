// The reader process's pipe (engine/io/reader_channel.h): frames arrive in whatever pieces the
// pipe gives, progress and warnings reach the task in order, and a stream a broken child could
// write (unknown kinds, lengths past the bounds, fractions outside [0, 1], bytes after the last
// frame, a cut) is an InputError "the reader process sent a malformed result: ...".
#include <doctest/doctest.h>

#include <unistd.h>

#include <bit>
#include <cmath>
#include <limits>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "engine/core/error.h"
#include "engine/io/reader_channel.h"
#include "task_reports_util.h"

using namespace dismantle;
using dismantle::test::TaskReports;

namespace {

// What the child writes, through a real pipe and ReaderFrameTask.
std::string childWrites(const std::vector<std::pair<double, std::string>>& progress, const std::string& warning,
                        ReaderFrame last, const std::string& payload) {
  int fd[2];
  REQUIRE(::pipe(fd) == 0);
  std::string bytes;
  std::thread parent([&] {  // reads while the child writes: a result may be longer than the pipe holds
    char buffer[4096];
    for (ssize_t n; (n = ::read(fd[0], buffer, sizeof buffer)) > 0;) bytes.append(buffer, static_cast<std::size_t>(n));
  });
  ReaderFrameTask task(fd[1]);
  for (const auto& [fraction, stage] : progress) task.progress(fraction, stage);
  task.warn(warning);
  const bool written = writeReaderFrame(fd[1], last, payload);
  ::close(fd[1]);
  parent.join();
  ::close(fd[0]);
  CHECK(written);
  return bytes;
}

std::string frame(ReaderFrame kind, std::string_view payload) {
  std::string f(1, static_cast<char>(kind));
  for (int k = 0; k < 8; ++k) f += static_cast<char>(static_cast<std::uint64_t>(payload.size()) >> (8 * k));
  return f + std::string(payload);
}

std::string progressFrame(double fraction, std::string_view stage) {
  std::string payload;
  for (int k = 0; k < 8; ++k) payload += static_cast<char>(std::bit_cast<std::uint64_t>(fraction) >> (8 * k));
  return frame(ReaderFrame::Progress, payload + std::string(stage));
}

// The stream's answer to `bytes` taken whole: "" when it ended well, else its problem.
std::string problemOf(const std::string& bytes, std::uint64_t maxResult = 1 << 20) {
  try {
    ReaderStream stream("model.iv", maxResult, nullptr);
    stream.take(bytes);
    stream.finish();
    return "";
  } catch (const InputError& e) {
    CHECK(e.file() == "model.iv");
    CHECK(e.problem().rfind("the reader process sent a malformed result: ", 0) == 0);
    return e.problem();
  }
}

}  // namespace

TEST_CASE("the reader stream takes frames in any pieces and forwards progress and warnings in order") {
  const std::vector<std::pair<double, std::string>> progress = {
      {0.0, "reading"}, {0.5, "tessellating 1 of 2 shapes"}, {0.75, "tessellating 2 of 2 shapes"}};
  const std::string result(70'000, 'r');  // longer than one read of the default pipe
  const std::string bytes = childWrites(progress, "a warning", ReaderFrame::Result, result);
  for (std::size_t cut = 0; cut <= bytes.size(); cut += cut < 64 ? 1 : 997) {
    CAPTURE(cut);
    TaskReports reports;
    ReaderStream stream("model.iv", 1 << 20, &reports);
    stream.take(std::string_view(bytes).substr(0, cut));
    stream.take(std::string_view(bytes).substr(cut));
    stream.finish();
    CHECK_FALSE(stream.refused());
    CHECK(stream.result() == result);
    CHECK(reports.stages == progress);
    CHECK(reports.warnings == std::vector<std::string>{"a warning"});
  }
  TaskReports oneByte;
  ReaderStream stream("model.iv", 1 << 20, &oneByte);
  const std::string refusal = childWrites(progress, "w", ReaderFrame::Refused, "coordIndex[11] = 29999");
  for (char c : refusal) stream.take(std::string_view(&c, 1));
  stream.finish();
  CHECK(stream.refused());
  CHECK(stream.refusal() == "coordIndex[11] = 29999");
  CHECK(oneByte.stages == progress);
}

TEST_CASE("a reader stream that is not progress ending in one result or refusal is a malformed-result error") {
  const std::string result = frame(ReaderFrame::Result, "DRAW");
  CHECK(problemOf(result).empty());
  CHECK(problemOf("").find("it ended without a result") != std::string::npos);
  CHECK(problemOf(progressFrame(0.5, "reading")).find("it ended without a result") != std::string::npos);
  CHECK(problemOf(result.substr(0, 5)).find("it ends inside a frame (5 bytes of it came)") != std::string::npos);
  CHECK(problemOf(result.substr(0, result.size() - 1)).find("it ends inside a frame") != std::string::npos);
  CHECK(problemOf(result + result).find("bytes after its result") != std::string::npos);
  CHECK(problemOf(frame(ReaderFrame::Refused, "no") + "x").find("bytes after its refusal") != std::string::npos);
  CHECK(problemOf(frame(ReaderFrame::Refused, "")).find("a refusal without its reason") != std::string::npos);
  CHECK(problemOf(frame(ReaderFrame{9}, "")).find("unknown frame kind 9") != std::string::npos);
  CHECK(problemOf(frame(ReaderFrame{0}, "")).find("unknown frame kind 0") != std::string::npos);
  CHECK(problemOf(result, 3).find("a result of 4 bytes, more than the 3 allowed") != std::string::npos);
  // A length past the bound is refused from the header, before any of the payload is kept.
  std::string header = frame(ReaderFrame::Warning, "");
  header[8] = 1;  // 2^56 bytes
  CHECK(problemOf(header).find("a warning of 72057594037927936 bytes, more than the 65536 allowed") != std::string::npos);
  CHECK(problemOf(frame(ReaderFrame::Progress, "abc")).find("a progress report without its fraction") != std::string::npos);
  for (double bad : {-0.25, 1.5, std::nan(""), std::numeric_limits<double>::infinity()}) {
    CAPTURE(bad);
    CHECK(problemOf(progressFrame(bad, "reading") + result).find("a progress fraction of") != std::string::npos);
  }
}

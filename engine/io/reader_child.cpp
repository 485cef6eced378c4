// dismantle-read's work (child_reader.h): read the file with the readers, send what they made
// (or why not) to the parent as frames (reader_channel.h), leave.
#include <sys/resource.h>
#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "engine/core/error.h"
#include "engine/io/child_reader.h"
#include "engine/io/raw_assembly_codec.h"
#include "engine/io/reader_channel.h"
#include "engine/preprocess/memory_limit.h"

namespace dismantle {
namespace {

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

template <class T>
bool parseNumber(const char* text, T& value) {
  const char* end = text + std::strlen(text);
  const auto [rest, error] = std::from_chars(text, end, value);
  return error == std::errc() && rest == end;
}

}  // namespace

// The arguments are readInChildProcess's (child_reader.cpp, readerArguments), in that order.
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
  ReaderFrameTask task(report);
  options.task = &task;  // progress goes to the parent, which forwards it
  std::string problem;
  try {
    const std::string result = encodeRawAssembly(readRawAssembly(argv[8], options));
    writeReaderFrame(report, ReaderFrame::Result, result);
  } catch (const InputError& e) {
    problem = e.problem().empty() ? "the reader refused it" : e.problem();
  } catch (const std::bad_alloc&) {
    problem = "reading it needs more memory than the limit of " + memoryText(limit) + " (--max-memory)";
  } catch (const std::exception& e) {
    problem = std::string("the reader failed: ") + e.what();
  }
  if (!problem.empty()) writeReaderFrame(report, ReaderFrame::Refused, problem.substr(0, kReaderMessageBytes));
  // Leave without the libraries' exit-time teardown: a reader that corrupted its state may fault
  // there, and nothing of this process outlives it.
  std::fflush(nullptr);
  ::_exit(problem.empty() ? 0 : 1);
}

}  // namespace dismantle

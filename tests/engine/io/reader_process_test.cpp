// What dismantle makes of its reader process's end (engine/io/child_reader.h), with stand-in
// readers ($DISMANTLE_READER) that die or misbehave on purpose: a death is named with the last
// line the reader printed (kept from the terminal), an exit without a result or with bytes that
// are not frames is a malformed result, an exit 1 without a refusal is a crash.
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "engine/core/error.h"
#include "engine/io/child_reader.h"
#include "temp_file_util.h"

using namespace dismantle;

namespace {

const std::string kModel = std::string(DISMANTLE_TEST_DATA) + "/iv_vise/vise.iv";

// A shell script as the reader program while it lives.
class StandInReader {
 public:
  StandInReader(const std::string& name, const std::string& body) {
    const std::string path = test::writeTempFile("dismantle_reader_process", name, "#!/bin/sh\n" + body + "\n");
    std::filesystem::permissions(path, std::filesystem::perms::owner_all);
    ::setenv("DISMANTLE_READER", path.c_str(), 1);
  }
  ~StandInReader() { ::unsetenv("DISMANTLE_READER"); }
};

std::string problemOf(const std::string& name, const std::string& body) {
  StandInReader reader(name, body);
  try {
    readInChildProcess(kModel, {});
  } catch (const InputError& e) {
    CHECK(e.file() == kModel);
    return e.problem();
  }
  FAIL("the stand-in reader's end was taken for a result");
  return "";
}

}  // namespace

TEST_CASE("a reader process that dies is named with the last line it printed") {
  const std::string problem = problemOf("dies.sh", "echo 'Coin: something' >&2\necho 'free(): invalid pointer' >&2\nkill -SEGV $$");
  CHECK(problem.find("the Open Inventor reader (Coin3D) crashed on it (Segmentation fault, after printing "
                     "'free(): invalid pointer'): the file is malformed") == 0);
  // A sanitizer's report: its SUMMARY line, not the legend after it.
  CHECK(problemOf("report.sh", "echo '==1==ERROR: AddressSanitizer: heap-buffer-overflow' >&2\n"
                               "echo 'SUMMARY: AddressSanitizer: heap-buffer-overflow in memcpy' >&2\n"
                               "echo '  Heap left redzone: fa' >&2\necho '==1==ABORTING' >&2\nexit 1")
            .find("(exit status 1, after printing 'SUMMARY: AddressSanitizer: heap-buffer-overflow in memcpy')") !=
        std::string::npos);
  CHECK(problemOf("quiet.sh", "kill -ABRT $$").rfind("the Open Inventor reader (Coin3D) crashed on it (Aborted): ", 0) == 0);
}

TEST_CASE("a reader process that ends without a result, with no frames or without a refusal is an error") {
  CHECK(problemOf("nothing.sh", "exit 0") == "the reader process sent a malformed result: it ended without a result");
  CHECK(problemOf("garbage.sh", "printf 'garbage frames'\nexit 0") ==
        "the reader process sent a malformed result: unknown frame kind 103");
  CHECK(problemOf("refuses.sh", "exit 1").rfind("the Open Inventor reader (Coin3D) crashed on it (exit status 1): ", 0) == 0);
}

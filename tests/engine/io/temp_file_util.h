#pragma once
// Test inputs written to a per-process folder under the system's temporary directory.
#include <string>

namespace dismantle::test {

// Writes `text` to <tmp>/<folder>_<pid>/<name> and returns that path.
std::string writeTempFile(const std::string& folder, const std::string& name, const std::string& text);

}  // namespace dismantle::test

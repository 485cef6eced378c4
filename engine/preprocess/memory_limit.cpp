#include "engine/preprocess/memory_limit.h"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "engine/core/error.h"

namespace dismantle {
namespace {

std::atomic<std::uint64_t> chosenLimit{0};

std::uint64_t machineDefault() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
  if (pages <= 0 || pageSize <= 0) return ~std::uint64_t{0};
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(pageSize) / 5 * 4;
}

// A part group's name for messages: its first part's.
std::string groupName(const Assembly& as, int group) {
  for (const Part& p : as.parts)
    if (p.group == group) return p.name;
  return "group " + std::to_string(group);
}

std::string countText(std::uint64_t n) {
  char b[32];
  if (n >= 10'000'000) std::snprintf(b, sizeof b, "%lluM", static_cast<unsigned long long>(n / 1'000'000));
  else std::snprintf(b, sizeof b, "%llu", static_cast<unsigned long long>(n));
  return b;
}

}  // namespace

std::uint64_t memoryLimit() {
  const std::uint64_t chosen = chosenLimit.load();
  return chosen ? chosen : machineDefault();
}

void setMemoryLimit(std::uint64_t bytes) { chosenLimit.store(bytes); }

std::uint64_t parseMemorySize(const std::string& text) {
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  const std::string unit = text.substr(used);
  double scale = 0;
  if (unit.empty() || unit == "B") scale = 1;
  else if (unit == "K" || unit == "KiB") scale = 1024.0;
  else if (unit == "M" || unit == "MiB") scale = 1024.0 * 1024;
  else if (unit == "G" || unit == "GiB") scale = 1024.0 * 1024 * 1024;
  else if (unit == "T" || unit == "TiB") scale = 1024.0 * 1024 * 1024 * 1024;
  if (used == 0 || scale == 0 || !(value > 0) || value * scale > 1e18)
    throw Error("'" + text + "' is not a memory size (examples: 8G, 512M, 1.5G)");
  return static_cast<std::uint64_t>(value * scale);
}

std::string memoryText(std::uint64_t bytes) {
  char b[32];
  const double mib = static_cast<double>(bytes) / (1024.0 * 1024);
  if (mib >= 1024) std::snprintf(b, sizeof b, "%.1f GiB", mib / 1024);
  else std::snprintf(b, sizeof b, "%.0f MiB", mib);
  return b;
}

std::uint64_t residentBytes() {
  std::ifstream statm("/proc/self/statm");
  std::uint64_t size = 0, resident = 0;
  if (!(statm >> size >> resident)) return 0;
  return resident * static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
}

Error obstacleMemoryError(const Assembly& as, int groupA, int groupB, std::uint64_t kept) {
  const std::string pair = "the C-space of part group '" + groupName(as, groupA) + "' × '" + groupName(as, groupB) + "'";
  const std::string where = kept ? pair + " had kept " + countText(kept) + " primitives when it stopped"
                                 : pair + " was next, with " + memoryText(residentBytes()) + " resident already";
  return Error("preprocessing would need more than the memory limit of " + memoryText(memoryLimit()) + ": " + where +
               " (pass --max-memory SIZE to allow more, or simplify those meshes)");
}

}  // namespace dismantle

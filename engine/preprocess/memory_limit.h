#pragma once
// Bounded memory (issue 15): preprocessing stops with a clear message naming the group pair
// before it would make the machine swap. The blocking stage is where memory grows with the model
// (two batches of C-space obstacles, README "The blocking stage"), so each batch's obstacles
// charge what they keep as they are built (ObstacleAllowance). One limit per process, like an
// rlimit: `--max-memory SIZE` on the command line, else 80 % of the machine's physical memory.
#include <atomic>
#include <cstdint>
#include <string>

#include "engine/assembly/assembly.h"
#include "engine/core/error.h"

namespace dismantle {

std::uint64_t memoryLimit();
void setMemoryLimit(std::uint64_t bytes);  // 0: the machine's default again

// "8G", "512M", "1.5G", "64K", "123456" (bytes; K, M, G, T are powers of 1024). Throws Error.
std::uint64_t parseMemorySize(const std::string& text);
// "1.5 GiB", "300 MiB".
std::string memoryText(std::uint64_t bytes);

// The process's resident memory now (/proc/self/statm; 0 where it cannot be read).
std::uint64_t residentBytes();

// What building and keeping one kept C-space primitive costs at most while its obstacle is built:
// the primitive in its scan slice and in the obstacle (28 bytes each, vectors up to twice full),
// its hierarchy's node (64) and buildBvh's scratch (box 48, order 16, the sorted copy 28). After the
// build about 92 bytes stay until the batch is cast.
inline constexpr std::uint64_t kBytesPerKeptPrimitive = 240;

// The memory one batch of C-space obstacles may still take (blocking.cpp): the limit less what
// was resident when the batch started (the batch being cast included), charged by the obstacles'
// builds as they keep primitives (cspace_object.h), from any thread. Culling and the query regions
// keep about 1 % of the candidates on real CAD, so the charge is what is kept, not a guess from
// the candidates (which refused 2CylinderEngine at 2 GiB though it peaks at 0.5 GiB).
class ObstacleAllowance {
 public:
  explicit ObstacleAllowance(std::uint64_t bytes) : left_(bytes) {}
  // Charges `primitives` more kept primitives; false once the batch has passed its allowance.
  bool charge(std::uint64_t primitives) {
    const std::uint64_t bytes = primitives * kBytesPerKeptPrimitive;
    return (used_ += bytes) <= left_;
  }
  std::uint64_t usedBytes() const { return used_.load(); }

 private:
  std::uint64_t left_;
  std::atomic<std::uint64_t> used_{0};
};

// What an obstacle's build throws when charge() says no (blocking.cpp names the pair).
struct ObstacleAllowanceExceeded {
  std::uint64_t kept = 0;  // primitives the obstacle had kept when it stopped
};

// The Error for a batch past the limit: "preprocessing would need more than the memory limit of
// 8 GiB: the C-space of part group 'bolt' × 'nut' had kept 31M primitives when it stopped (pass
// --max-memory SIZE to allow more, or simplify those meshes)"; kept 0: the limit was reached
// before the pair's batch began.
Error obstacleMemoryError(const Assembly& as, int groupA, int groupB, std::uint64_t kept);

}  // namespace dismantle

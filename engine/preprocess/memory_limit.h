#pragma once
// Bounded memory (issue 15): preprocessing stops with a clear message naming the group pair
// before it would make the machine swap. The blocking stage is where memory grows with the model
// (two batches of C-space obstacles, README "The blocking stage"), so it asks here before each
// batch. One limit per process, like an rlimit: `--max-memory SIZE` on the command line, else 80 %
// of the machine's physical memory.
#include <cstdint>
#include <string>

#include "engine/assembly/assembly.h"

namespace dismantle {

std::uint64_t memoryLimit();
void setMemoryLimit(std::uint64_t bytes);  // 0: the machine's default again

// "8G", "512M", "1.5G", "64K", "123456" (bytes; K, M, G, T are powers of 1024). Throws Error.
std::uint64_t parseMemorySize(const std::string& text);
// "1.5 GiB", "300 MiB".
std::string memoryText(std::uint64_t bytes);

// The process's resident memory now (/proc/self/statm; 0 where it cannot be read).
std::uint64_t residentBytes();

// Bytes that building C-space obstacles of this many candidate primitives takes, estimated: each
// kept primitive is about 28 bytes with its hierarchy, but culling and the query regions keep few.
std::uint64_t obstacleBytes(std::uint64_t candidates);

// Throws Error when the resident memory plus obstacles of `candidates` candidate primitives would
// pass the limit, naming the largest group pair of them (groupA, groupB, largest candidates):
// "preprocessing would need about 9.1 GiB, more than the memory limit of 8 GiB: the C-space of
// part group 'bolt' × 'nut' has 310M candidate primitives (pass --max-memory SIZE to allow more)".
void checkObstacleMemory(const Assembly& as, std::uint64_t candidates, int groupA, int groupB, std::uint64_t largest);

}  // namespace dismantle

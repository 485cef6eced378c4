#pragma once
// Content hashes: FNV-1a 64 over bytes. Used for the model file a static-information file was
// computed from (to refuse stale files) and for the file's own payload checksum.
#include <cstdint>
#include <string>
#include <string_view>

namespace dismantle::store {

inline constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ull;

// Continues an FNV-1a 64 hash over more bytes (start with kFnvOffset).
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t hash = kFnvOffset);

// "fnv1a64:<16 hex digits>" of the file's bytes; throws InputError(path, ...) when unreadable.
std::string modelContentHash(const std::string& path);

}  // namespace dismantle::store

#pragma once
// The static-information file (SPEC §6, thesis §4.1.6): one binary file per model holding a
// StaticInfo. Layout (all little-endian):
//
//   bytes 0..7    magic "DISMSTAT"
//   bytes 8..11   format version (StaticInfo::kFormatVersion)
//   bytes 12..15  reserved, 0
//   bytes 16..23  payload length in bytes
//   bytes 24..31  FNV-1a 64 checksum of the payload
//   bytes 32..    payload: varint-encoded fields in StaticInfo order (static_info_codec.cpp);
//                 doubles as exact bit patterns, part indices delta-coded, stop ranges as runs.
//
// Writes are atomic and refuse an inconsistent StaticInfo; reads refuse truncated, corrupted,
// foreign, wrong-version and stale files with an InputError naming the file, never a crash.
#include <optional>
#include <string>
#include <string_view>

#include "engine/assembly/assembly.h"
#include "engine/preprocess/static_info.h"

namespace dismantle {

inline constexpr std::string_view kStaticInfoMagic = "DISMSTAT";
inline constexpr std::size_t kStaticInfoHeaderBytes = 32;

// Empty when the info is internally consistent (sizes, ranges, ordering); else the first problem.
std::string validateStaticInfo(const StaticInfo& info);

// The complete file contents / the info they describe (file names the source in errors).
std::string encodeStaticInfo(const StaticInfo& info);
StaticInfo decodeStaticInfo(std::string_view bytes, const std::string& file);

// Validates, encodes and writes atomically (the previous file survives any failure).
void writeStaticInfo(const std::string& path, const StaticInfo& info);

// Reads and verifies the file. With expectedModelHash, a file computed from a different model
// is refused as stale.
StaticInfo readStaticInfo(const std::string& path, const std::optional<std::string>& expectedModelHash = {});

// Throws InputError(file, "stale ...") unless info was computed from a model with this hash.
void checkModelHash(const StaticInfo& info, const std::string& file, const std::string& modelHash);

// True when the file starts with the static-information magic (cheap; for `info` dispatch).
bool isStaticInfoFile(const std::string& path);

// Throws InputError(file, ...) unless info was computed for an assembly shaped like as
// (part count, names and groups).
void checkStaticInfoMatches(const StaticInfo& info, const Assembly& as, const std::string& file);

}  // namespace dismantle

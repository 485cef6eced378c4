#pragma once
// The reader process's result (child_reader.h) in a compact binary form of our own: what the
// readers produced (raw_assembly.h), so the parent never parses the file itself. Doubles are
// copied bit for bit (the model's meshes, part groups and every later result depend on them).
// Fixed-size numbers are little-endian (on such a machine the arrays are copied as they lie).
//
//   "DRAW" u32 version | str format | n, n × str warning
//   n meshes, each: u64 vertices, u64 triangles, vertices × 3 f64, triangles × 3 u32
//   n parts, each: str name, mesh index, R 9 f64 (column-major), t 3 f64, f64 precision,
//                  n, n × (id, str name) enclosing nodes
//   counts, indices and ids are LEB128 varints, str = varint length + bytes (store/byte_codec.h)
// A mesh that several parts share (instances) is sent once: STEP instances share their
// tessellation, and a screw used 200 times is one mesh on the wire.
#include <cstdint>
#include <string>
#include <string_view>

#include "engine/io/load.h"
#include "engine/io/raw_assembly.h"

namespace dismantle {

std::string encodeRawAssembly(const RawAssembly& raw);

// The decoder trusts nothing it reads (a reader that corrupted its memory can write anything):
// every count and size is checked against the bytes left before anything is allocated, the parts
// against limits.maxParts, their triangles (instances counted, as the readers count them) against
// limits.maxTriangles, the memory the decoded parts take against maxDecodedBytes (the reader
// process held them all within that), every index against its array. Anything else is an
// InputError(file, "the reader process sent a malformed result: ...").
RawAssembly decodeRawAssembly(std::string_view bytes, const std::string& file, const LoadOptions& limits,
                              std::uint64_t maxDecodedBytes);

// The one message for a reader process's stream that is not what it must be.
[[noreturn]] void throwMalformedResult(const std::string& file, const std::string& what);

}  // namespace dismantle

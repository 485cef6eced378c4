// libFuzzer target: what dismantle takes from its reader process (engine/io/child_reader.h), as
// loadAssemblyCrashProof takes it: the framed stream (reader_channel.h) in two pieces, the result
// in it (raw_assembly_codec.h), then the assembly built from that. A reader that corrupted its
// memory can write anything; none of it may crash dismantle or make it allocate without bound.
// Seeds: what dismantle-read wrote for small models (seeds/reader, tests/fuzz/README.md).
#include <string_view>

#include "engine/core/task.h"
#include "engine/io/raw_assembly_codec.h"
#include "engine/io/reader_channel.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dismantle;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  LoadOptions small;  // as fuzz_model's, so every input is quick
  small.maxTriangles = 200'000;
  small.maxParts = 2'000;
  fuzz::expectCleanRefusal([&] {
    NullTaskContext task;  // progress and warnings are forwarded to it
    ReaderStream stream("fuzz.iv", std::uint64_t{64} << 20, &task);
    // The pipe hands over any pieces: a cut inside a frame header or a payload.
    stream.take(bytes.substr(0, size / 3));
    stream.take(bytes.substr(size / 3));
    stream.finish();
    if (stream.refused()) return;
    assembleRawAssembly(decodeRawAssembly(stream.result(), "fuzz.iv", small, std::uint64_t{256} << 20), "fuzz.iv", small);
  });
  return 0;
}

// libFuzzer target for one model reader, picked by the file extension it is compiled with
// (FUZZ_MODEL_EXTENSION: fuzz_obj ".obj", fuzz_inventor ".iv", fuzz_gltf ".gltf", fuzz_step
// ".stp"): loadAssembly reads the input as `dismantle info FILE` would (content sniffing, the
// reader, part grouping), with limits small enough that every input is quick.
#include <algorithm>
#include <string_view>

#include "engine/io/load.h"
#include "fuzz_input.h"

namespace {
// Binary Inventor is parsed by Coin's own field readers, which act on counts as they read them
// (SoMField::allocValues overflows its heap on some: tests/fuzz/README.md). No check of ours can
// run before that code, so such files are read in a child process (engine/io/child_reader.h),
// and fuzzing them in process only finds Coin's parser bugs again.
bool coinParsesAlone(const std::uint8_t* data, std::size_t size) {
  const std::string_view header(reinterpret_cast<const char*>(data), std::min<std::size_t>(size, 40));
  return header.starts_with("#Inventor") && header.find("binary") != std::string_view::npos;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dismantle;
  if (std::string_view(FUZZ_MODEL_EXTENSION) == ".iv" && coinParsesAlone(data, size)) return 0;
  const std::string path = fuzz::inputFile(data, size, FUZZ_MODEL_EXTENSION);
  LoadOptions small;
  small.maxTriangles = 200'000;
  small.maxParts = 2'000;
  small.maxFileBytes = 8u << 20;
  fuzz::expectCleanRefusal([&] { loadAssembly(path, small); });
  return 0;
}

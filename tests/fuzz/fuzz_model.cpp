// libFuzzer target for one model reader, picked by the file extension it is compiled with
// (FUZZ_MODEL_EXTENSION: fuzz_obj ".obj", fuzz_inventor ".iv", fuzz_gltf ".gltf", fuzz_step
// ".stp"): loadAssembly reads the input as `dismantle info FILE` would (content sniffing, the
// reader, part grouping), with limits small enough that every input is quick.
#include "engine/io/load.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dismantle;
  const std::string path = fuzz::inputFile(data, size, FUZZ_MODEL_EXTENSION);
  LoadOptions small;
  small.maxTriangles = 200'000;
  small.maxParts = 2'000;
  small.maxFileBytes = 8u << 20;
  fuzz::expectCleanRefusal([&] { loadAssembly(path, small); });
  return 0;
}

// libFuzzer target: the static-information decoder (engine/store), which must refuse truncated,
// corrupted or inconsistent bytes with an InputError and never trust a count it has not checked.
#include "engine/store/static_info_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dismantle;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  fuzz::expectCleanRefusal([&] {
    const StaticInfo info = decodeStaticInfo(bytes, "fuzz.dstat");
    // What decoding accepted must be consistent, or the planner would trust it.
    if (!validateStaticInfo(info).empty()) std::abort();
  });
  return 0;
}

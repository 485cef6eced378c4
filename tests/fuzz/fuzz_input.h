#pragma once
// What every fuzz target shares: the readers take paths, so each input is written to one file per
// process (in /dev/shm when it exists: no disk traffic per execution), and every reader must
// answer bad input with dismantle::Error. Any other exception escaping a reader is a finding
// (the user would see "internal error" or lose the session), so it aborts and libFuzzer keeps the
// input.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

namespace dismantle::fuzz {

// Writes the input to <tmp>/dismantle_fuzz_<pid><extension> and returns the path.
std::string inputFile(const std::uint8_t* data, std::size_t size, std::string_view extension);

// Runs read(); dismantle::Error is the expected answer to bad input, anything else aborts.
void expectCleanRefusal(const std::function<void()>& read);

}  // namespace dismantle::fuzz

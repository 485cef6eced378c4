// The real-key-press test needs xdotool (setup.sh installs it). Without it the whole executable
// reports itself skipped to ctest (exit code 77 = SKIP_RETURN_CODE in tests/CMakeLists.txt), so a
// machine that cannot send X key events shows "Skipped", never a silent pass.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  if (std::system("command -v xdotool >/dev/null 2>&1") != 0) {
    std::fprintf(stderr, "xdotool is missing (apt-get install xdotool, or ./setup.sh): skipped\n");
    return 77;
  }
  doctest::Context context(argc, argv);
  return context.run();
}

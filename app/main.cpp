// dismantle: the workbench (no subcommand) and the headless subcommands (SPEC §6).
#include <cstdio>
#include <exception>
#include <filesystem>

#include "app/args.h"
#include "app/commands.h"
#include "engine/core/error.h"
#include "engine/preprocess/memory_limit.h"
#ifdef DISMANTLE_HAS_CUDA
#include "gpu/cuda_backend.h"
#endif

namespace dismantle::app {

std::string defaultSamplePath() {
  namespace fs = std::filesystem;
  // Installed next to the binary's source tree; DISMANTLE_SAMPLES_DIR is set by CMake.
  return (fs::path(DISMANTLE_SAMPLES_DIR) / "press.obj").string();
}

int runInfo(const std::vector<std::string>& args);
int runPreprocess(const std::vector<std::string>& args);
int runBlocking(const std::vector<std::string>& args);
int runExport(const std::vector<std::string>& args);
int runPlan(const std::vector<std::string>& args);
int runRender(const std::vector<std::string>& args);
int runAndOr(const std::vector<std::string>& args);
int runInstructions(const std::vector<std::string>& args);
int runWorkbenchCommand(const std::vector<std::string>& args);

const std::vector<Command>& commands() {
  static const std::vector<Command> table = {
      {"info", "FILE|MODEL [--json] [--part-level auto|shape|top|named] [--deflection F] [--mesh-angle RAD]", runInfo},
      {"preprocess",
       "MODEL -o FILE [--tolerance T|off] [--sigma S] [--lambda N] [--crack-tolerance F] [--fov DEG] [--res R] [--contact D] [--stops N] [--fixed NAME]... "
       "[--separator NAME]... [--direction X,Y,Z]... [--backend auto|cpu|cuda] [--deflection F] [--mesh-angle RAD] [--quiet]",
       runPreprocess},
      {"blocking", "FILE [--part NAME] [--json]", runBlocking},
      {"export", "FILE --shrunk|--original -o OUT.obj [--model PATH] [--deflection F] [--mesh-angle RAD]", runExport},
      {"andor", "FILE [--root NAME,...] [--singular-only] [--max-arcs N] [-o OUT.json] [--json]", runAndOr},
      {"plan", "FILE --require NAME... [--designate NAME=ACTION] [--workspace W] [--deflection F] [--json] (plan --help)", runPlan},
      {"render", "FILE|WORKSPACE [--view planning|explosion] -o OUT.png [--blur N --persistence P] [--require NAME]... [--ground] [--contacts] [--style S] [--camera iso|front|...] [--width W --height H] [--deflection F] (render --help)", runRender},
      {"instructions", "FILE|WORKSPACE -o DIR [--require NAME]... [--fixed NAME]... [--width W --height H] [--deflection F] (instructions --help)",
       runInstructions},
  };
  return table;
}

}  // namespace dismantle::app

namespace {

void printUsage(std::FILE* to) {
  std::fprintf(to, "usage: dismantle [MODEL|WORKSPACE] [--script FILE] [--screenshot OUT.png] [--headless] [--help-script]\n");
  std::fprintf(to, "       any command: --max-memory SIZE (8G, 512M: preprocessing stops, naming the part groups, before it\n"
                   "       would pass SIZE; default 80%% of the machine's memory)\n");
  for (const auto& c : dismantle::app::commands()) std::fprintf(to, "       dismantle %s %s\n", c.name, c.usage);
}

// --max-memory SIZE (or =SIZE) holds for every command that may preprocess (engine/preprocess/
// memory_limit.h): taken out of the arguments here, before a command sees them.
std::vector<std::string> takeMemoryLimit(std::vector<std::string> args) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const bool joined = args[i].rfind("--max-memory=", 0) == 0;
    if (args[i] != "--max-memory" && !joined) continue;
    if (!joined && i + 1 == args.size()) throw dismantle::app::UsageError{"--max-memory needs a SIZE (8G, 512M)"};
    const std::string size = joined ? args[i].substr(13) : args[i + 1];
    try {
      dismantle::setMemoryLimit(dismantle::parseMemorySize(size));
    } catch (const dismantle::Error& e) {
      throw dismantle::app::UsageError{std::string("--max-memory: ") + e.what()};
    }
    args.erase(args.begin() + static_cast<std::ptrdiff_t>(i), args.begin() + static_cast<std::ptrdiff_t>(i) + (joined ? 1 : 2));
    --i;
  }
  return args;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace dismantle::app;
#ifdef DISMANTLE_HAS_CUDA
  dismantle::gpu::registerCudaBackend();  // `--backend auto|cuda` (SPEC §6); says why when unusable
#endif
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    args = takeMemoryLimit(std::move(args));
  } catch (const UsageError& e) {
    std::fprintf(stderr, "dismantle: %s\n", e.message.c_str());
    return 2;
  }
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h" || args[0] == "help")) {
    printUsage(stdout);
    return 0;
  }
  const Command* command = nullptr;
  if (!args.empty())
    for (const auto& c : commands())
      if (args[0] == c.name) command = &c;
  try {
    if (command) return command->run(std::vector<std::string>(args.begin() + 1, args.end()));
    // No subcommand: the workbench (app/cmd_workbench.cpp).
    return runWorkbenchCommand(args);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "dismantle: %s\n", e.message.c_str());
    printUsage(stderr);
    return 2;
  } catch (const dismantle::Error& e) {
    std::fprintf(stderr, "dismantle: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dismantle: internal error: %s\n", e.what());
    return 3;
  }
}

#include "app/load_options_arg.h"

#include <cstdio>
#include <filesystem>

namespace dismantle::app {

std::set<std::string> withLoadOptions(std::set<std::string> valueOptions) {
  valueOptions.insert({"deflection", "mesh-angle"});
  return valueOptions;
}

const char* const kLoadOptionsHelp =
    "  --deflection F       STEP / IGES: tessellate each shape within F of its bounding-box\n"
    "                       diagonal, F in (0, 0.1] (default 0.001); static information made\n"
    "                       with one deflection serves only models loaded with the same\n"
    "  --mesh-angle RAD     STEP / IGES: largest angle between neighbouring facets along a curved\n"
    "                       surface, in (0, 1.5] radians (default 0.5)\n";

std::optional<Tessellation> tessellationArg(const Args& args) {
  if (!args.value("deflection") && !args.value("mesh-angle")) return std::nullopt;
  Tessellation t;
  t.deflection = args.number("deflection", t.deflection);
  t.angle = args.number("mesh-angle", t.angle);
  if (const std::string problem = t.problem(); !problem.empty()) {
    Tessellation deflectionOnly;
    deflectionOnly.deflection = t.deflection;
    const std::string option = deflectionOnly.problem().empty() ? "mesh-angle" : "deflection";
    throw UsageError{"--" + option + " " + args.value(option).value_or("") + ": " + problem};
  }
  return t;
}

LoadOptions loadOptionsFor(const std::optional<Tessellation>& asked, const std::string& model) {
  LoadOptions options;
  if (!asked) return options;
  options.tessellation = *asked;
  if (!isTessellatedFormat(model))
    std::fprintf(stderr, "dismantle: note: --deflection / --mesh-angle have no effect for %s (only STEP and IGES are tessellated)\n",
                 std::filesystem::path(model).filename().string().c_str());
  return options;
}

}  // namespace dismantle::app

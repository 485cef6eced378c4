// `dismantle andor FILE [--root NAME,...] [--singular-only] [--max-arcs N] [-o OUT.json] [--json]`: counts the
// two-handed, contact-coherent, geometrically feasible partitionings of the AND/OR graph (thesis
// §3.1.4, Table 3.1; engine/plan/andor.h) from a static-information file; with -o, writes the
// first N hyperarcs (default 10,000) as JSON with part names.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/args.h"
#include "app/cli_task_context.h"
#include "app/static_info_cli.h"
#include "engine/core/error.h"
#include "engine/plan/andor.h"
#include "engine/store/atomic_file.h"
#include "engine/store/static_info_file.h"

namespace dismantle::app {
namespace {

std::vector<int> rootParts(const StaticInfo& info, const Args& args, const std::string& file) {
  std::vector<int> parts;
  for (const std::string& list : args.values("root")) {
    std::stringstream in(list);
    for (std::string name; std::getline(in, name, ',');) {
      int found = -1;
      for (std::size_t p = 0; p < info.partNames.size(); ++p)
        if (info.partNames[p] == name) found = static_cast<int>(p);
      if (found < 0) throw InputError(file, "--root: no part named '" + name + "'");
      parts.push_back(found);
    }
  }
  if (parts.empty())
    for (std::size_t p = 0; p < info.partNames.size(); ++p) parts.push_back(static_cast<int>(p));
  return parts;
}

nlohmann::json names(const AndOrGraph& g, const StaticInfo& info, std::uint64_t node) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = 0; i < g.parts.size(); ++i)
    if ((node >> i) & 1) out.push_back(info.partNames[g.parts[i]]);
  return out;
}

}  // namespace

int runAndOr(const std::vector<std::string>& argv) {
  Args args(expandShortOptions(argv), {"root", "max-arcs", "output"}, {"json", "quiet", "singular-only"});
  if (args.positionals().size() != 1) throw UsageError{"andor needs exactly one static-information FILE"};
  const std::string& file = args.positionals()[0];
  const StaticInfo info = readStaticInfo(file);
  const std::vector<int> root = rootParts(info, args, file);
  const int maxArcs = args.integer("max-arcs", 10000);
  if (maxArcs < 0) throw UsageError{"--max-arcs must be >= 0"};
  const auto out = args.value("output");
  CliTaskContext ctx(args.flag("quiet") || args.flag("json"));
  const auto t0 = std::chrono::steady_clock::now();
  AndOrOptions options;
  options.keepArcs = out ? static_cast<std::uint64_t>(maxArcs) : 0;
  options.dual = !args.flag("singular-only");
  const AndOrGraph g = buildAndOrGraph(info, root, options, ctx);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ctx.finish();
  nlohmann::json j{{"file", file},
                   {"root_parts", g.parts.size()},
                   {"partitionings", g.partitionings},
                   {"nodes", g.nodes},
                   {"actions", options.dual ? "singular and dual" : "singular"},
                   {"seconds", seconds}};
  if (out) {
    nlohmann::json arcs = nlohmann::json::array();
    for (const AndOrArc& a : g.arcs)
      arcs.push_back({{"node", names(g, info, a.node)}, {"split", {names(g, info, a.left), names(g, info, a.right)}}});
    nlohmann::json graph = j;
    graph["arcs"] = std::move(arcs);
    graph["arcs_written"] = g.arcs.size();
    store::writeFileAtomically(*out, graph.dump() + "\n");
  }
  if (args.flag("json")) {
    std::cout << j.dump() << "\n";
  } else {
    std::printf("AND/OR graph of %zu parts: %llu partitionings (two-handed, contact-coherent, feasible by %s "
                "translations), %llu partitions, %.3f s\n",
                g.parts.size(), static_cast<unsigned long long>(g.partitionings), options.dual ? "singular or dual" : "singular",
                static_cast<unsigned long long>(g.nodes), seconds);
    if (out) std::printf("wrote %zu hyperarcs to %s\n", g.arcs.size(), out->c_str());
  }
  return 0;
}

}  // namespace dismantle::app

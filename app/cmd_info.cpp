// `dismantle info FILE|MODEL [--json]`: parts, groups, meshes, triangles, bbox (Table 5.1 columns).
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/args.h"
#include "app/load_options_arg.h"
#include "app/static_info_cli.h"
#include "engine/store/static_info_file.h"
#include "engine/io/child_reader.h"
#include "engine/io/load.h"

namespace dismantle::app {
namespace {

nlohmann::json vec(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
nlohmann::json box(const Aabb& b) { return {vec(b.lo), vec(b.hi)}; }

LoadOptions::PartLevel partLevel(const std::optional<std::string>& v) {
  if (!v || *v == "auto") return LoadOptions::PartLevel::Auto;
  if (*v == "shape") return LoadOptions::PartLevel::Shape;
  if (*v == "top") return LoadOptions::PartLevel::TopLevel;
  if (*v == "named") return LoadOptions::PartLevel::NamedNode;
  throw UsageError{"--part-level must be auto, shape, top or named (engine/io/README.md)"};
}

}  // namespace

int runInfo(const std::vector<std::string>& argv) {
  Args args(argv, withLoadOptions({"part-level"}), {"json"});
  if (args.positionals().size() != 1) throw UsageError{"info needs exactly one FILE"};
  const std::string& file = args.positionals()[0];
  if (isStaticInfoFile(file)) return runInfoOnStaticInfo(file, args.flag("json"));
  LoadOptions options = loadOptionsFor(tessellationArg(args), file);
  options.partLevel = partLevel(args.value("part-level"));
  Assembly as = loadAssemblyCrashProof(file, options);
  if (args.flag("json")) {
    nlohmann::json j;
    j["file"] = file;
    j["format"] = as.format;
    j["parts"] = nlohmann::json::array();
    for (const Part& p : as.parts)
      j["parts"].push_back({{"index", p.index},
                            {"name", p.name},
                            {"group", p.group},
                            {"triangles", as.shapeOf(p.index).triangleCount()},
                            {"bbox", box(as.partBox(p.index))}});
    // The file's assembly tree (issue 21): each subassembly by name, its parent's index (−1: the
    // whole assembly) and the parts directly in it; the planner's initial partitions.
    j["subassemblies"] = nlohmann::json::array();
    for (const Subassembly& sub : as.subassemblies) {
      nlohmann::json parts = nlohmann::json::array();
      for (int q : sub.parts) parts.push_back(as.parts[std::size_t(q)].name);
      j["subassemblies"].push_back({{"name", sub.name}, {"parent", sub.parent}, {"parts", parts}});
    }
    j["groups"] = as.groups.size();
    j["meshes"] = as.meshes.size();
    j["triangles"] = as.triangleCount();
    j["bbox"] = box(as.bbox);
    j["diameter"] = as.diameter;
    j["warnings"] = as.warnings;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::printf("%s (%s)\n", file.c_str(), as.format.c_str());
  std::printf("  parts %zu  groups %zu  meshes %zu  triangles %zu\n", as.parts.size(), as.groups.size(),
              as.meshes.size(), as.triangleCount());
  std::printf("  bbox [%g %g %g] .. [%g %g %g]  diameter L = %g\n", as.bbox.lo.x(), as.bbox.lo.y(), as.bbox.lo.z(),
              as.bbox.hi.x(), as.bbox.hi.y(), as.bbox.hi.z(), as.diameter);
  if (!as.subassemblies.empty()) std::printf("  subassemblies %zu (the file's assembly tree)\n", as.subassemblies.size());
  for (const std::string& w : as.warnings) std::printf("  warning: %s\n", w.c_str());
  return 0;
}

}  // namespace dismantle::app

#include "app/static_info_cli.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/load_options_arg.h"
#include "engine/core/error.h"
#include "engine/io/child_reader.h"
#include "engine/io/load.h"
#include "engine/io/model_key.h"
#include "engine/store/static_info_file.h"

namespace dismantle::app {

std::vector<std::string> expandShortOptions(const std::vector<std::string>& argv) {
  std::vector<std::string> out;
  for (const std::string& a : argv) out.push_back(a == "-o" ? "--output" : a);
  return out;
}

nlohmann::json vecJson(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

std::string maskHex(SampleMask mask) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "0x%llx", static_cast<unsigned long long>(mask));
  return buf;
}

nlohmann::json partJson(const StaticInfo& info, std::size_t p) {
  return {{"index", p},
          {"name", info.partNames[p]},
          {"group", info.partGroups[p]},
          {"fixed", static_cast<bool>(info.fixed[p])},
          {"separator", static_cast<bool>(info.separator[p])}};
}

nlohmann::json paramsJson(const StaticInfo& info) {
  const PreprocessParams& p = info.params;
  nlohmann::json directions = nlohmann::json::array();
  for (const Vec3& d : p.extraDirections) directions.push_back(vecJson(d));
  return {{"sigma", p.sigma},
          {"tolerance", p.toleranceOff() ? nlohmann::json("off") : nlohmann::json(p.tolerance)},
          {"lambda", p.lambda},
          {"fov_deg", p.fovDeg},
          {"res", p.res},
          {"contact", p.contactD},
          {"stops", p.stops},
          {"fixed", p.fixed},
          {"separators", p.separators},
          {"directions", directions},
          {"backend", p.backend},
          {"backend_used", info.backendUsed},
          {"diameter", info.diameter},
          {"delta", info.delta}};
}

std::string locateModel(const StaticInfo& info, const std::string& infoFile, const std::optional<std::string>& explicitModel) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (explicitModel) return *explicitModel;  // its own errors name it when it is loaded
  if (!info.modelFile.empty() && fs::is_regular_file(info.modelFile, ec)) return info.modelFile;
  const fs::path beside = fs::path(infoFile).parent_path() / fs::path(info.modelFile).filename();
  if (!info.modelFile.empty() && fs::is_regular_file(beside, ec)) return beside.string();
  throw InputError(infoFile, "cannot find the model it was computed from ('" + info.modelFile + "'); pass --model PATH");
}

Assembly loadModelFor(const StaticInfo& info, const std::string& infoFile, const std::optional<std::string>& explicitModel,
                      const std::optional<Tessellation>& tessellation) {
  const std::string model = locateModel(info, infoFile, explicitModel);
  const LoadOptions options = loadOptionsFor(tessellation, model);
  checkModelKey(info, infoFile, modelHash(model, options));
  Assembly as = loadAssemblyCrashProof(model, options);
  checkStaticInfoMatches(info, as, infoFile);
  return as;
}

int runInfoOnStaticInfo(const std::string& file, bool json) {
  const StaticInfo info = readStaticInfo(file);
  std::size_t singular = 0, dual = 0, singularRelations = 0, primaryRelations = 0, secondaryRelations = 0;
  for (const PartActions& a : info.actions) {
    singular += a.singular.size();
    dual += a.dual.size();
    for (const SingularAction& s : a.singular) singularRelations += s.blockers.size();
    for (const DualAction& d : a.dual) {
      primaryRelations += d.primaryBlockers.size();
      secondaryRelations += d.secondaryBlockers.size();
    }
  }
  const auto count = [](const std::vector<bool>& v) { return static_cast<std::size_t>(std::count(v.begin(), v.end(), true)); };
  if (json) {
    nlohmann::json j;
    j["file"] = file;
    j["format"] = "static-info";
    j["format_version"] = StaticInfo::kFormatVersion;
    j["model_file"] = info.modelFile;
    j["model_hash"] = info.modelHash;
    if (const auto t = tessellationOfKey(info.modelHash))
      j["tessellation"] = {{"deflection", t->deflection}, {"angle", t->angle}};
    j["parts"] = nlohmann::json::array();
    for (std::size_t p = 0; p < info.partNames.size(); ++p) {
      nlohmann::json part = partJson(info, p);
      part.update(nlohmann::json{{"singular", info.actions[p].singular.size()}, {"dual", info.actions[p].dual.size()}});
      j["parts"].push_back(std::move(part));
    }
    j["groups"] = info.shrunkShapes.size();
    j["contacts"] = info.contacts.size();
    j["unities"] = info.unities.size();
    j["singular_actions"] = singular;
    j["dual_actions"] = dual;
    j["blocking_relations"] = {{"singular", singularRelations}, {"primary", primaryRelations}, {"secondary", secondaryRelations}};
    j["params"] = paramsJson(info);
    j["warnings"] = info.warnings;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  const PreprocessParams& p = info.params;
  std::printf("%s (dismantle static information, format %d)\n", file.c_str(), StaticInfo::kFormatVersion);
  std::printf("  model %s (%s), backend %s\n", info.modelFile.c_str(), info.modelHash.c_str(), info.backendUsed.c_str());
  std::printf("  parts %zu (fixed %zu, separators %zu)  groups %zu  contacts %zu  unities %zu\n", info.partNames.size(),
              count(info.fixed), count(info.separator), info.shrunkShapes.size(), info.contacts.size(), info.unities.size());
  std::printf("  tolerance %g  sigma %g  lambda %d  fov %g deg  res %d  D %g  stops %d  delta %g  L %g\n", p.tolerance, p.sigma,
              p.lambda, p.fovDeg, p.res, p.contactD, p.stops, info.delta, info.diameter);
  std::printf("  actions: %zu singular, %zu dual; blocking relations: %zu singular, %zu primary, %zu secondary\n", singular,
              dual, singularRelations, primaryRelations, secondaryRelations);
  if (const auto t = tessellationOfKey(info.modelHash))
    std::printf("  tessellation: deflection %g of each part's size, angle %g rad (--deflection %g --mesh-angle %g)\n",
                t->deflection, t->angle, t->deflection, t->angle);
  for (const std::string& w : info.warnings) std::printf("  warning: %s\n", w.c_str());
  return 0;
}

}  // namespace dismantle::app

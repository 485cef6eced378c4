// `dismantle blocking FILE [--part NAME] [--json]`: every pair's blocking relations as stored in
// a static-information file (SPEC §6), so other tools can check them. Masks are hex strings
// (bit k = sample (i, j), k = j·res + i); secondary stop ranges are inclusive.
#include <cstdio>
#include <iostream>

#include "app/args.h"
#include "app/static_info_cli.h"
#include "engine/core/error.h"
#include "engine/store/static_info_file.h"

namespace dismantle::app {
namespace {

nlohmann::json blockingJson(const StaticInfo& info, const std::string& file, int onlyPart) {
  nlohmann::json j;
  j["file"] = file;
  j["model_file"] = info.modelFile;
  j["model_hash"] = info.modelHash;
  j["parts"] = nlohmann::json::array();
  for (std::size_t p = 0; p < info.partNames.size(); ++p)
    j["parts"].push_back(partJson(info, p));
  j["params"] = paramsJson(info);
  j["samples"] = {{"res", info.params.res}, {"fov_deg", info.params.fovDeg}};
  nlohmann::json singular = nlohmann::json::array(), dual = nlohmann::json::array();
  for (std::size_t p = 0; p < info.actions.size(); ++p) {
    if (onlyPart >= 0 && static_cast<int>(p) != onlyPart) continue;
    const PartActions& a = info.actions[p];
    for (std::size_t k = 0; k < a.singular.size(); ++k) {
      nlohmann::json blockers = nlohmann::json::array();
      for (const SingularBlocker& b : a.singular[k].blockers) blockers.push_back({{"part", b.part}, {"mask", maskHex(b.mask)}});
      singular.push_back({{"part", p}, {"action", k}, {"dir", vecJson(a.singular[k].dir)}, {"blockers", blockers}});
    }
    for (std::size_t k = 0; k < a.dual.size(); ++k) {
      const DualAction& d = a.dual[k];
      nlohmann::json primary = nlohmann::json::array(), secondary = nlohmann::json::array();
      for (const PrimaryBlocker& b : d.primaryBlockers) primary.push_back({{"part", b.part}, {"first_blocked_stop", b.firstBlockedStop}});
      for (const SecondaryBlocker& b : d.secondaryBlockers) {
        nlohmann::json runs = nlohmann::json::array();
        for (const StopRange& r : b.stops) runs.push_back({r.first, r.last});
        secondary.push_back({{"part", b.part}, {"stops", runs}});
      }
      dual.push_back({{"part", p},
                      {"action", k},
                      {"primary", vecJson(d.primary)},
                      {"secondary", vecJson(d.secondary)},
                      {"stops", info.params.stops},
                      {"delta", info.delta},
                      {"primary_blockers", primary},
                      {"secondary_blockers", secondary}});
    }
  }
  j["singular"] = std::move(singular);
  j["dual"] = std::move(dual);
  j["contacts"] = info.contacts;
  j["unities"] = info.unities;
  j["warnings"] = info.warnings;
  return j;
}

void printText(const StaticInfo& info, int onlyPart) {
  auto names = [&](const auto& blockers) {
    std::string s;
    for (const auto& b : blockers) s += " " + info.partNames[b.part];
    return s.empty() ? std::string(" (free)") : s;
  };
  for (std::size_t p = 0; p < info.actions.size(); ++p) {
    if (onlyPart >= 0 && static_cast<int>(p) != onlyPart) continue;
    const PartActions& a = info.actions[p];
    std::printf("%s%s\n", info.partNames[p].c_str(), info.fixed[p] ? (info.separator[p] ? " (separator)" : " (fixed)") : "");
    for (const SingularAction& s : a.singular)
      std::printf("  S(%.4g %.4g %.4g):%s\n", s.dir.x(), s.dir.y(), s.dir.z(), names(s.blockers).c_str());
    for (const DualAction& d : a.dual)
      std::printf("  D(%.4g %.4g %.4g | %.4g %.4g %.4g): primary%s; secondary%s\n", d.primary.x(), d.primary.y(),
                  d.primary.z(), d.secondary.x(), d.secondary.y(), d.secondary.z(), names(d.primaryBlockers).c_str(),
                  names(d.secondaryBlockers).c_str());
  }
}

}  // namespace

int runBlocking(const std::vector<std::string>& argv) {
  Args args(argv, {"part"}, {"json"});
  if (args.positionals().size() != 1) throw UsageError{"blocking needs exactly one static-information FILE"};
  const std::string& file = args.positionals()[0];
  const StaticInfo info = readStaticInfo(file);
  int onlyPart = -1;
  if (auto name = args.value("part")) {
    for (std::size_t p = 0; p < info.partNames.size(); ++p)
      if (info.partNames[p] == *name) onlyPart = static_cast<int>(p);
    if (onlyPart < 0) throw InputError(file, "no part named '" + *name + "'");
  }
  if (args.flag("json")) std::cout << blockingJson(info, file, onlyPart).dump() << "\n";
  else printText(info, onlyPart);
  return 0;
}

}  // namespace dismantle::app

#pragma once
// Shared by the commands that read a static-information file (blocking, export, info): JSON
// pieces, `-o` handling, and finding + verifying the model a file was computed from.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/assembly/assembly.h"
#include "engine/io/load.h"
#include "engine/preprocess/static_info.h"

namespace dismantle::app {

// Args only knows long options: maps "-o" to "--output".
std::vector<std::string> expandShortOptions(const std::vector<std::string>& argv);

nlohmann::json vecJson(const Vec3& v);
std::string maskHex(SampleMask mask);  // "0x1ffffff"
nlohmann::json paramsJson(const StaticInfo& info);
// {"index","name","group","fixed","separator"} of part p (SPEC §6 `blocking --json` parts entry).
nlohmann::json partJson(const StaticInfo& info, std::size_t p);

// The model file the info was computed from: explicit (--model) if given, else the recorded
// path, else a file of the same name next to infoFile. InputError(infoFile, ...) when none exists.
std::string locateModel(const StaticInfo& info, const std::string& infoFile, const std::optional<std::string>& explicitModel);

// Loads that model, tessellated as asked (--deflection, app/load_options_arg.h), and checks it is
// the one the info was computed from (model key with its tessellation, engine/io/model_key.h; parts).
Assembly loadModelFor(const StaticInfo& info, const std::string& infoFile, const std::optional<std::string>& explicitModel,
                      const std::optional<Tessellation>& tessellation);

// `dismantle info FILE [--json]` for a static-information file (called by cmd_info.cpp).
int runInfoOnStaticInfo(const std::string& file, bool json);

}  // namespace dismantle::app

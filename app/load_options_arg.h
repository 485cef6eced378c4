#pragma once
// --deflection F and --mesh-angle RAD: how a STEP / IGES model is tessellated (LoadOptions,
// engine/io/load.h), parsed here for every command that loads a model, so each takes them alike.
#include <optional>
#include <set>
#include <string>

#include "app/args.h"
#include "engine/io/load.h"

namespace dismantle::app {

// The command's value options with these two added.
std::set<std::string> withLoadOptions(std::set<std::string> valueOptions);

// The lines of --help that describe them.
extern const char* const kLoadOptionsHelp;

// The tessellation asked for (defaults filled in for the one not given); nullopt when neither
// option is given. UsageError when a value is not a number or out of range.
std::optional<Tessellation> tessellationArg(const Args& args);

// LoadOptions for `model` with the tessellation asked for (defaults when none). When one is asked
// for a format that is not tessellated, says once on stderr that it has no effect there.
LoadOptions loadOptionsFor(const std::optional<Tessellation>& asked, const std::string& model);

}  // namespace dismantle::app

#pragma once
// What the readers hand over, before part groups are made: loadAssembly is readRawAssembly then
// assembleRawAssembly. The cut lets a reader run in another process (child_reader.h) and send
// only this back (raw_assembly_codec.h); grouping, naming and the subassembly tree are made in
// one place, buildAssembly, whichever process read the file.
#include <string>
#include <vector>

#include "engine/assembly/assembly.h"
#include "engine/io/load.h"

namespace dismantle {

struct RawAssembly {
  std::string format;                 // Assembly::format: "iv", "wrl", "step", ...
  std::vector<RawPart> parts;         // in file order
  std::vector<std::string> warnings;  // the readers' own, before buildAssembly's
};

// The file checks, the content sniffing and the reader (load.h, engine/io/README.md), including
// the parts limit; reports "reading" and polls the cancel check first. InputError on bad input.
RawAssembly readRawAssembly(const std::string& path, const LoadOptions& options);

// buildAssembly, with the readers' warnings before its own; reports "assembling parts" at the end.
Assembly assembleRawAssembly(RawAssembly raw, const std::string& path, const LoadOptions& options);

}  // namespace dismantle

#pragma once
// STEP (AP203 / AP214 / AP242, .stp .step) and IGES (.igs .iges) reader through Open CASCADE's
// XCAF (names, product structure, placements). Built only where OCCT was found at configure time
// (DISMANTLE_WITH_OCCT); otherwise both readers throw an InputError saying the import is not built in.
#include <string>
#include <vector>

#include "engine/assembly/assembly.h"
#include "engine/io/load.h"

namespace dismantle {

// True when this build can read STEP and IGES.
bool stepImportBuiltIn();

// Every leaf shape occurrence of the product structure is a part (LoadOptions::PartLevel Auto and
// Shape; TopLevel: each child of the deepest common assembly). A part's name is its instance name
// in the product structure (the product's name where the instance has none); its (R, t) is the
// occurrence's placement and its mesh the shape's tessellation in the shape's own frame, computed
// once per shape, so instances of one shape under equal rotations form one part group.
// Tessellation: linear deflection LoadOptions::meshDeflection × the shape's bounding-box diagonal,
// angular deflection LoadOptions::meshAngle. Vertices shared by faces are welded, so each closed
// shell gives a closed mesh; a shell that is not closed after tessellation is reported in
// `warnings` with the part's name. Coordinates are in the file's length unit converted to mm.
// Damaged data: what OCCT could not read or translate is a warning ("parts may be missing"); a
// fault inside OCCT (it dereferences null handles on mistyped references) becomes an InputError,
// through OCCT's own signal conversion, installed for SIGSEGV/SIGBUS/SIGILL/SIGFPE during the read
// only. That conversion long-jumps past destructors: a process that survived many such faults may
// be left in a bad state (seen once: a hang in the 12th damaged file read by one ASan process).
std::vector<RawPart> readStepParts(const std::string& path, const LoadOptions& options,
                                   std::vector<std::string>* warnings = nullptr);
std::vector<RawPart> readIgesParts(const std::string& path, const LoadOptions& options,
                                   std::vector<std::string>* warnings = nullptr);

// Content checks made before OCCT sees a file (also used by the loader's sniffing): a STEP
// exchange file starts with "ISO-10303-21;", an IGES file's first record has 'S' (start section)
// or 'G' (global section) in column 73.
bool looksLikeStep(const std::string& head);
bool looksLikeIges(const std::string& head);

}  // namespace dismantle

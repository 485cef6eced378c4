#pragma once
// The sample assemblies (issue 2, thesis figures in each builder's header comment). Each builder
// returns the raw parts in file order; repeated parts share one mesh placed by translation
// (rotation too where a sample is about rotated repeats), so part grouping finds them.
// What is true of each sample (expected groups, fixed parts, planning answer): samples/README.md.
#include <functional>
#include <string>
#include <vector>

#include "engine/assembly/assembly.h"

namespace dismantle::samples {

struct SampleSpec {
  std::string name;                     // file name without .obj
  std::string summary;                  // one line
  std::vector<std::string> fixed;       // parts the notes say to mark fixed
  std::vector<std::string> separators;  // parts the notes say to mark as separators (also fixed)
  std::function<std::vector<RawPart>()> build;
  int expectedParts = 0;
  int expectedGroups = 0;     // in memory (buildAssembly of build())
  int expectedObjGroups = 0;  // after a round trip through OBJ (rotations baked), 0 = same
};

// Every committed sample, in a fixed order (the generator writes samples/<name>.obj for each).
const std::vector<SampleSpec>& allSamples();
const SampleSpec& sampleByName(const std::string& name);  // throws std::out_of_range

// buildAssembly(spec.build()) with the fixed and separator flags set.
Assembly buildSample(const SampleSpec& spec);

// Builders (one file each).
std::vector<RawPart> pressParts();          // default sample, §5.2.1 / Fig. 3.18
std::vector<RawPart> crateParts();          // Fig. 2.7
std::vector<RawPart> dualBoltParts();       // Fig. 3.3
std::vector<RawPart> fusedPairParts();      // Fig. 3.5
std::vector<RawPart> separatorParts();      // Fig. 3.7 / 3.15
std::vector<RawPart> heavyPartParts();      // Fig. 3.6
std::vector<RawPart> blockGridParts(int nx, int ny, int nz);  // Table 3.1
std::vector<RawPart> wheelParts(int rollers);                 // §5.2.5 (mecanum-like)
std::vector<RawPart> threadedBoltParts();   // §3.3.4: separable only after shrinking
std::vector<RawPart> rockerCoverParts();    // issue 17: a required part in a three-part unity
std::vector<RawPart> trappedKeyParts();     // issue 12: freed only by detaching a set without it
// The same pair built as if both were shrunk radially by clearance/2 (for tests of the claim).
std::vector<RawPart> threadedBoltParts(double clearance);

// Synthetic engine for benchmarks: a fixed crankcase carrying rows of cylinder units (block,
// piston, head, 2 valves, 4 head bolts = 9 parts), plus dowel pins to reach the exact count.
struct SyntheticEngineParams {
  int parts = 512;       // 10 .. 100,000
  int segments = 24;     // tessellation of round features; multiple of 24, >= 24
  int pistonLevels = 1;  // rings along each piston's side (fine control of the triangle count)
};
std::vector<RawPart> syntheticEngineParts(const SyntheticEngineParams& params);
// Exact triangle count syntheticEngineParts would produce (without building every part).
std::size_t syntheticEngineTriangles(const SyntheticEngineParams& params);
// Tessellation (segments, then piston levels) whose triangle total is closest to
// targetTriangles for this part count (never below the coarsest: segments 24, one level).
SyntheticEngineParams syntheticEngineParamsFor(int parts, std::size_t targetTriangles);
// Only the segment count (multiple of 24, one piston level) closest to targetTriangles.
int syntheticEngineSegmentsFor(int parts, std::size_t targetTriangles);

}  // namespace dismantle::samples

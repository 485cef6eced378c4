// The list of committed samples and how to build them with their fixed/separator flags.
#include <stdexcept>

#include "samples/builders/samples.h"

namespace dismantle::samples {

const std::vector<SampleSpec>& allSamples() {
  static const std::vector<SampleSpec> list = {
      {"press", "screw press, 23 parts, base fixed (default sample; thesis §5.2.1)", {"base"}, {}, pressParts, 23, 14},
      {"crate", "crate with lid and cargo (Fig. 2.7)", {"crate"}, {}, crateParts, 5, 4},
      {"dual_bolts", "two parts held by nuts and bolts that need dual motions (Fig. 3.3)", {}, {}, dualBoltParts, 6, 4},
      {"fused_pair", "three parts that only come apart when two are fused (Fig. 3.5)", {"A"}, {}, fusedPairParts, 3, 3},
      {"separator_stacks", "two stacks in a separator with an elevated panel (Fig. 3.7/3.15)", {}, {"separator"},
       separatorParts, 9, 2},
      {"heavy_part", "five parts on a fixed base, E required, D heavy (Fig. 3.6)", {"base"}, {}, heavyPartParts, 6, 4},
      {"blocks_64x1x1", "64 x 1 x 1 touching cubes (Table 3.1)", {}, {}, [] { return blockGridParts(64, 1, 1); }, 64, 1},
      {"blocks_3x2x2", "3 x 2 x 2 touching cubes (Table 3.1)", {}, {}, [] { return blockGridParts(3, 2, 2); }, 12, 1},
      {"blocks_3x3x2", "3 x 3 x 2 touching cubes (Table 3.1)", {}, {}, [] { return blockGridParts(3, 3, 2); }, 18, 1},
      {"wheel", "hub with 8 rotated roller units (mecanum-like, §5.2.5)", {"hub"}, {}, [] { return wheelParts(8); }, 33, 25},
      {"threaded_bolt", "threaded bolt and nut, separable only after shrinking (§3.3.4)", {}, {},
       [] { return threadedBoltParts(); }, 2, 2},
      {"rocker_cover", "rocker arm, shaft and spacer that come out as one, under a cover (issue 17)", {"head"}, {},
       rockerCoverParts, 10, 9},
      {"trapped_key", "a key under interlocked combs in a fixed frame, freed once the combs leave together (issue 12)",
       {"A"}, {}, trappedKeyParts, 4, 4},
      {"synthetic_engine", "synthetic engine, 66 parts at the lowest tessellation (benchmarks scale it)", {"crankcase"}, {},
       [] { return syntheticEngineParts({66, 24, 1}); }, 66, 7},
  };
  return list;
}

const SampleSpec& sampleByName(const std::string& name) {
  for (const SampleSpec& s : allSamples())
    if (s.name == name) return s;
  throw std::out_of_range("no sample named '" + name + "'");
}

Assembly buildSample(const SampleSpec& spec) {
  Assembly as = buildAssembly(spec.build(), spec.name, "memory");
  for (Part& p : as.parts) {
    // Names the notes give match a part's name or its "#k"-less base name (repeated parts).
    const std::string base = p.name.substr(0, p.name.find('#'));
    for (const std::string& f : spec.fixed)
      if (f == p.name || f == base) p.fixed = true;
    for (const std::string& s : spec.separators)
      if (s == p.name || s == base) p.fixed = p.separator = true;
  }
  return as;
}

}  // namespace dismantle::samples

// The list of committed samples and how to build them with their fixed/separator flags.
#include <stdexcept>

#include "samples/builders/samples.h"

namespace dismantle::samples {

const std::vector<SampleSpec>& allSamples() {
  static const std::vector<SampleSpec> list = {
      {"press", "screw press, 23 parts, base fixed (default sample; thesis §5.2.1)", {"base"}, {}, pressParts, 23, 14},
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

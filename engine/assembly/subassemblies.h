#pragma once
// The file's product structure as a tree of named subassemblies (issue 21): made from each part's
// chain of enclosing named nodes (RawPart::enclosing), so the tree cannot have a cycle. A node is
// a subassembly only when at least two parts lie below it and fewer than all of them; a chain of
// nodes around the same parts is one subassembly, the outermost (the file's instance name, e.g.
// "nut-bolt-assembly_1", not the product inside it).
#include <string>
#include <vector>

#include "engine/assembly/assembly.h"

namespace dismantle {

// Chains deeper than this keep their outermost levels (a warning says so).
inline constexpr std::size_t kMaxSubassemblyDepth = 64;
inline constexpr std::size_t kMaxSubassemblyName = 256;  // longer names are cut (with "...")

// chains[p] is part p's enclosing chain, outermost first. A node id that reappears under another
// parent or twice in one chain is not a tree: the structure is dropped with a warning, the parts
// stay. Names are made unique with "#k".
std::vector<Subassembly> buildSubassemblies(const std::vector<std::vector<RawAssemblyNode>>& chains,
                                            std::vector<std::string>& warnings);

// Every part in subassembly `s` and below it, ascending.
std::vector<int> subassemblyParts(const std::vector<Subassembly>& subs, int s);

}  // namespace dismantle

#include "engine/assembly/subassemblies.h"

#include <algorithm>
#include <map>
#include <unordered_map>

namespace dismantle {
namespace {

struct RawNode {
  std::string name;
  int parent = -1;
  std::size_t parts = 0;  // parts below it
  int kept = -1;          // index of its subassembly, −1 when it is none
  int keptAncestor = -1;  // nearest raw ancestor that is a subassembly
};

std::string shortened(const std::string& name) {
  return name.size() <= kMaxSubassemblyName ? name : name.substr(0, kMaxSubassemblyName - 3) + "...";
}

// "#k" for repeated names, as buildAssembly does for parts (the AS1 file has a
// "nut-bolt-assembly_1" in each l-bracket assembly).
void makeNamesUnique(std::vector<Subassembly>& subs) {
  std::map<std::string, int> count;
  for (Subassembly& s : subs) {
    const int seen = count[s.name]++;
    if (seen > 0) s.name += "#" + std::to_string(seen + 1);
  }
  for (bool changed = true; changed;) {  // a made name may equal one from the file
    changed = false;
    std::map<std::string, int> seen;
    for (Subassembly& s : subs)
      if (seen[s.name]++ > 0) {
        s.name += "#" + std::to_string(seen[s.name]);
        changed = true;
      }
  }
}

}  // namespace

std::vector<Subassembly> buildSubassemblies(const std::vector<std::vector<RawAssemblyNode>>& chains,
                                            std::vector<std::string>& warnings) {
  std::vector<RawNode> nodes;
  std::unordered_map<std::uint64_t, int> indexOf;
  std::vector<int> innermost(chains.size(), -1);
  bool truncated = false;
  for (std::size_t p = 0; p < chains.size(); ++p) {
    const std::vector<RawAssemblyNode>& chain = chains[p];
    truncated = truncated || chain.size() > kMaxSubassemblyDepth;
    int parent = -1;
    for (std::size_t k = 0; k < chain.size() && k < kMaxSubassemblyDepth; ++k) {
      auto [it, inserted] = indexOf.try_emplace(chain[k].id, static_cast<int>(nodes.size()));
      if (inserted) {
        nodes.push_back({shortened(chain[k].name), parent});
      } else if (nodes[std::size_t(it->second)].parent != parent) {
        // Also catches an id repeated within one chain: its second place has another parent.
        warnings.push_back("the file's assembly structure is not a tree (node '" + shortened(chain[k].name) +
                           "' sits under two parents): its subassemblies are ignored, the parts are kept");
        return {};
      }
      parent = it->second;
      ++nodes[std::size_t(parent)].parts;
    }
    innermost[p] = parent;
  }
  if (truncated)
    warnings.push_back("the file's assembly structure is deeper than " + std::to_string(kMaxSubassemblyDepth) +
                       " levels: the deeper levels are ignored");

  // Nodes come after their parents, so one pass decides each with its ancestors decided.
  std::vector<Subassembly> subs;
  for (RawNode& n : nodes) {
    if (n.parent >= 0) {
      const RawNode& up = nodes[std::size_t(n.parent)];
      n.keptAncestor = up.kept >= 0 ? n.parent : up.keptAncestor;
    }
    const std::size_t around = n.keptAncestor < 0 ? chains.size() : nodes[std::size_t(n.keptAncestor)].parts;
    if (n.name.empty() || n.parts < 2 || n.parts >= around) continue;  // equal count: the same parts
    n.kept = static_cast<int>(subs.size());
    Subassembly s;
    s.name = n.name;
    s.parent = n.keptAncestor < 0 ? -1 : nodes[std::size_t(n.keptAncestor)].kept;
    subs.push_back(std::move(s));
  }
  for (std::size_t p = 0; p < chains.size(); ++p) {
    int r = innermost[p];
    if (r >= 0 && nodes[std::size_t(r)].kept < 0) r = nodes[std::size_t(r)].keptAncestor;
    if (r >= 0) subs[std::size_t(nodes[std::size_t(r)].kept)].parts.push_back(static_cast<int>(p));
  }
  for (std::size_t s = 0; s < subs.size(); ++s)
    if (subs[s].parent >= 0) subs[std::size_t(subs[s].parent)].children.push_back(static_cast<int>(s));
  makeNamesUnique(subs);
  return subs;
}

std::vector<int> subassemblyParts(const std::vector<Subassembly>& subs, int s) {
  std::vector<int> out, stack{s};
  while (!stack.empty()) {
    const Subassembly& x = subs.at(std::size_t(stack.back()));
    stack.pop_back();
    out.insert(out.end(), x.parts.begin(), x.parts.end());
    stack.insert(stack.end(), x.children.begin(), x.children.end());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace dismantle

#pragma once
// Separator sections (§3.3.1): a separator is a fixed part that divides the assembly into
// isolated spatial sections; parts of different sections never form one removable partition
// (Fig. 3.7). Without a separator the whole assembly is one section.
//
// A section is a region of free space that the separators enclose, found by flood fill on a
// voxel grid of the assembly's bounding box BB0 (kSectionCells cells along its longest side):
// the separators' triangles mark the wall cells, the other cells are flooded 6-connected. The
// flood stays inside BB0, so compartments that open only onto BB0's faces (a shelf, a rack) are
// sections of their own, as the thesis's stacks are. Each other part joins the regions its
// surface passes through (a bolt through a separator's wall joins the two sides), and parts in
// contact join each other (SPEC §3.5 contacts). Walls are marked by sampling their triangles, so
// a wall can leak where a triangle clips a cell's corner: a leak merges sections, which only
// lifts the rule where it would apply; it never splits one.
#include <string>
#include <utility>
#include <vector>

#include "engine/assembly/assembly.h"

namespace dismantle {

inline constexpr int kSectionCells = 128;

struct Sections {
  std::vector<int> ofPart;  // per part; −1 for separators (they belong to no section)
  int count = 1;            // sections among the other parts
  bool same(int a, int b) const { return ofPart[a] < 0 || ofPart[b] < 0 || ofPart[a] == ofPart[b]; }
};

// `separator` and `contacts` as the static information has them (StaticInfo::separator,
// ::contacts: i < j).
Sections separatorSections(const Assembly& as, const std::vector<bool>& separator,
                           const std::vector<std::pair<int, int>>& contacts);

// Two parts of `parts` in different sections (the first such pair in part order), or {−1, −1}.
std::pair<int, int> crossingPair(const Sections& s, const std::vector<int>& parts);

// "'A' and 'B' lie in different sections, which the separators 'S' … divide (§3.3.1)".
std::string crossingSentence(const Assembly& as, const std::vector<bool>& separator, std::pair<int, int> pair);

}  // namespace dismantle

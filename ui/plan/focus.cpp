#include "ui/plan/focus.h"

#include <algorithm>

namespace dismantle::ui {

bool focusable(const PartitionTree& t, int x) { return t.valid(x) && !t.isLeaf(x) && !t.node(x).children.empty(); }

std::vector<int> focusPath(const PartitionTree& t, int focus) {
  std::vector<int> path;
  for (int x = focus; t.valid(x); x = t.node(x).parent) path.push_back(x);
  std::reverse(path.begin(), path.end());
  return path;
}

bool insideFocus(const PartitionTree& t, int focus, int x) {
  for (; t.valid(x); x = t.node(x).parent)
    if (x == focus) return true;
  return false;
}

int childInFocus(const PartitionTree& t, int focus, int part) {
  if (part < 0 || part >= t.partCount()) return -1;
  return t.childOfAncestorContaining(focus, t.leafOf(part));
}

std::vector<char> partsInFocus(const PartitionTree& t, int focus) {
  std::vector<char> in(std::size_t(t.partCount()), 0);
  if (t.valid(focus))
    for (int q : t.node(focus).parts) in[std::size_t(q)] = 1;
  return in;
}

std::vector<int> childIndexInFocus(const PartitionTree& t, int focus) {
  std::vector<int> index(std::size_t(t.partCount()), -1);
  if (!t.valid(focus)) return index;
  const std::vector<int>& children = t.node(focus).children;
  for (std::size_t i = 0; i < children.size(); ++i)
    for (int q : t.node(children[i]).parts) index[std::size_t(q)] = int(i);
  return index;
}

int recoverFocus(const PartitionTree& t, const std::vector<int>& oldPath) {
  int focus = PartitionTree::kRoot;
  // Walk down the old path while each step is still a child of the one above it.
  for (std::size_t i = 1; i < oldPath.size(); ++i) {
    const int x = oldPath[i];
    if (!t.valid(x) || t.node(x).parent != oldPath[i - 1] || !focusable(t, x)) break;
    focus = x;
  }
  return focus;
}

}  // namespace dismantle::ui

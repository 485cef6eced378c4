#include "engine/plan/partition_tree.h"

#include <algorithm>
#include <numeric>
#include <string>

#include "engine/core/error.h"

namespace dismantle {

PartitionTree::PartitionTree(int partCount) : partCount_(partCount) {
  nodes_.resize(static_cast<std::size_t>(partCount) + 1);
  PartitionNode& root = nodes_[0];
  root.id = 0;
  root.alive = true;
  for (int i = 0; i < partCount; ++i) {
    PartitionNode& leaf = nodes_[leafOf(i)];
    leaf.id = leafOf(i);
    leaf.alive = true;
    leaf.parent = kRoot;
    leaf.parts = {i};
    root.children.push_back(leaf.id);
    root.parts.push_back(i);
  }
}

int PartitionTree::depth(int id) const {
  int d = 0;
  for (int p = node(id).parent; p >= 0; p = node(p).parent) ++d;
  return d;
}

int PartitionTree::childOfAncestorContaining(int ancestor, int id) const {
  int cur = id;
  while (cur >= 0 && node(cur).parent != ancestor) cur = node(cur).parent;
  return cur;
}

void PartitionTree::recomputeParts(int id) {
  PartitionNode& n = node(id);
  if (isLeaf(id)) return;
  n.parts.clear();
  for (int c : n.children) n.parts.insert(n.parts.end(), node(c).parts.begin(), node(c).parts.end());
  std::sort(n.parts.begin(), n.parts.end());
}

int PartitionTree::fuse(std::vector<int> ids) {
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  if (ids.size() < 2) throw Error("fuse needs at least two partitions");
  for (int id : ids) {
    if (!valid(id)) throw Error("fuse: no partition " + std::to_string(id));
    if (id == kRoot) throw Error("fuse: P0 cannot be fused");
  }
  const int parent = node(ids[0]).parent;
  for (int id : ids)
    if (node(id).parent != parent) throw Error("fuse: partitions must share the same parent (§3.4.1.1)");
  PartitionNode x;
  x.id = static_cast<int>(nodes_.size());
  x.alive = true;
  x.parent = parent;
  x.children = ids;
  nodes_.push_back(x);
  for (int id : ids) node(id).parent = x.id;
  auto& siblings = node(parent).children;
  siblings.erase(std::remove_if(siblings.begin(), siblings.end(),
                                [&](int c) { return std::binary_search(ids.begin(), ids.end(), c); }),
                 siblings.end());
  siblings.insert(std::lower_bound(siblings.begin(), siblings.end(), nodes_.back().id), nodes_.back().id);
  const int newId = nodes_.back().id;
  recomputeParts(newId);
  return newId;
}

void PartitionTree::collapse(int id) {
  if (!valid(id)) throw Error("collapse: no partition " + std::to_string(id));
  if (id == kRoot) throw Error("collapse: P0 cannot be collapsed");
  if (isLeaf(id)) throw Error("collapse: a part's partition has no children to release");
  const int parent = node(id).parent;
  auto& siblings = node(parent).children;
  siblings.erase(std::find(siblings.begin(), siblings.end(), id));
  for (int c : node(id).children) {
    node(c).parent = parent;
    siblings.push_back(c);
  }
  std::sort(siblings.begin(), siblings.end());
  PartitionNode& dead = node(id);
  dead = PartitionNode{};
  dead.id = id;
}

void PartitionTree::flatten(int id) {
  if (!valid(id)) throw Error("flatten: no partition " + std::to_string(id));
  if (isLeaf(id)) throw Error("flatten: a part's partition has no children");
  std::vector<int> stack(node(id).children.begin(), node(id).children.end());
  std::vector<int> leaves;
  while (!stack.empty()) {
    const int c = stack.back();
    stack.pop_back();
    if (isLeaf(c)) {
      leaves.push_back(c);
      continue;
    }
    stack.insert(stack.end(), node(c).children.begin(), node(c).children.end());
    PartitionNode& dead = node(c);
    dead = PartitionNode{};
    dead.id = c;
  }
  std::sort(leaves.begin(), leaves.end());
  for (int l : leaves) node(l).parent = id;
  node(id).children = leaves;
}

PartitionTree PartitionTree::fromNodes(int partCount, std::vector<PartitionNode> nodes) {
  auto fail = [](const std::string& why) { throw Error("partition tree: " + why); };
  if (partCount < 0) fail("negative part count");
  if (nodes.size() < static_cast<std::size_t>(partCount) + 1) fail("fewer partitions than parts");
  PartitionTree t;
  t.partCount_ = partCount;
  t.nodes_ = std::move(nodes);
  const int count = static_cast<int>(t.nodes_.size());
  for (int id = 0; id < count; ++id) {
    PartitionNode& n = t.nodes_[id];
    n.id = id;
    if (!n.alive) {
      if (id <= partCount) fail("partition " + std::to_string(id) + " (P0 or a part's leaf) is missing");
      n = PartitionNode{};
      n.id = id;
      continue;
    }
    if (id == kRoot ? n.parent != -1 : (n.parent < 0 || n.parent >= count || !t.nodes_[n.parent].alive))
      fail("partition " + std::to_string(id) + " has an invalid parent");
    if (t.isLeaf(id) && !n.children.empty()) fail("leaf " + std::to_string(id) + " has children");
    if (t.isLeaf(id) || id == kRoot) n.name.clear();  // parts have their own names; P0 is the assembly
    if (!t.isLeaf(id) && id != kRoot && n.children.empty()) fail("partition " + std::to_string(id) + " has no children");
    std::sort(n.children.begin(), n.children.end());
    for (int c : n.children)
      if (c <= 0 || c >= count || !t.nodes_[c].alive || t.nodes_[c].parent != id)
        fail("partition " + std::to_string(id) + " lists child " + std::to_string(c) + " that does not name it as parent");
  }
  for (int id = 1; id < count; ++id)
    if (t.nodes_[id].alive) {
      const auto& sib = t.nodes_[t.nodes_[id].parent].children;
      if (!std::binary_search(sib.begin(), sib.end(), id))
        fail("partition " + std::to_string(id) + " is missing from its parent's children");
    }
  // Reachability from P0 exactly once (the links above make every node's parent unique, so a
  // node not reached from the root sits on a cycle).
  std::vector<int> order{kRoot};
  std::vector<char> seen(count, 0);
  seen[kRoot] = 1;
  for (std::size_t k = 0; k < order.size(); ++k)
    for (int c : t.nodes_[order[k]].children) {
      if (seen[c]) fail("partition " + std::to_string(c) + " is reached twice");
      seen[c] = 1;
      order.push_back(c);
    }
  for (int id = 0; id < count; ++id)
    if (t.nodes_[id].alive && !seen[id]) fail("partition " + std::to_string(id) + " is not below P0 (cycle)");
  for (int i = 0; i < partCount; ++i) t.nodes_[t.leafOf(i)].parts = {i};
  for (auto it = order.rbegin(); it != order.rend(); ++it) t.recomputeParts(*it);
  return t;
}

void PartitionTree::setNode(int id, const PartitionNode& n) {
  if (id >= static_cast<int>(nodes_.size())) nodes_.resize(id + 1);
  nodes_[id] = n;
}

std::vector<int> PartitionTree::subtree(int id) const {
  std::vector<int> out{id};
  for (std::size_t k = 0; k < out.size(); ++k)
    for (int c : node(out[k]).children) out.push_back(c);
  return out;
}

std::vector<int> PartitionTree::partsOf(const std::vector<int>& ids) const {
  std::vector<int> out;
  for (int id : ids) out.insert(out.end(), node(id).parts.begin(), node(id).parts.end());
  return out;
}

void PartitionTree::fuseUnities(const std::vector<std::pair<int, int>>& unities) {
  // Union–find over parts; every cluster of two or more becomes one partition.
  std::vector<int> up(partCount_);
  std::iota(up.begin(), up.end(), 0);
  auto find = [&](int x) {
    while (up[x] != x) x = up[x] = up[up[x]];
    return x;
  };
  for (auto [a, b] : unities) {
    if (a < 0 || b < 0 || a >= partCount_ || b >= partCount_) continue;
    up[find(a)] = find(b);
  }
  std::vector<std::vector<int>> clusters(partCount_);
  for (int i = 0; i < partCount_; ++i) clusters[find(i)].push_back(leafOf(i));
  for (auto& c : clusters) {
    if (c.size() < 2) continue;
    const int holder = commonAncestor(c);
    // Collapse what lies between the leaves and the holder (only imported partitions can: the
    // clusters are disjoint, so no earlier unity partition holds one of these leaves).
    for (int l : c)
      while (node(l).parent != holder) collapse(node(l).parent);
    if (holder != kRoot && node(holder).children.size() == c.size()) continue;
    fuse(c);
  }
}

int PartitionTree::findNamed(const std::string& name) const {
  for (const PartitionNode& n : nodes_)
    if (n.alive && !n.name.empty() && n.name == name) return n.id;
  return -1;
}

int PartitionTree::commonAncestor(const std::vector<int>& ids) const {
  int a = node(ids.at(0)).parent;
  for (int id : ids)
    while (a != kRoot && childOfAncestorContaining(a, id) < 0) a = node(a).parent;
  return a;
}

}  // namespace dismantle

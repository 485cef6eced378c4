#pragma once
// The partition tree (§3.1.4, §3.4.1.1): P0 is the root (the whole assembly), leaves are parts.
// Ids are stable: P0 = 0, the leaf of part i = i + 1, fused partitions get fresh ids from n + 1
// and ids are never reused, so designations and workspace files can refer to them.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/plan/plan_types.h"

namespace dismantle {

struct PartitionNode {
  int id = -1;
  bool alive = false;
  int parent = -1;              // −1 for P0
  std::vector<int> children;    // ascending id
  std::vector<int> parts;       // ascending part index
  bool required = false;
  std::optional<Designation> designated;
  // Extended motion (§3.4.1.3): the polyline and the parts it hits (computed by sweep).
  std::optional<std::vector<Vec3>> extendedLegs;
  std::vector<int> extendedBlockers;  // ascending part
  // The file's name of the subassembly it was imported from (issue 21, "l-bracket-assembly_1");
  // empty for partitions the user or the unity fusion made. Only named partitions are dissolved
  // by the planner when they cannot leave as one (Planner::plan).
  std::string name;
  bool operator==(const PartitionNode&) const = default;
};

class PartitionTree {
 public:
  PartitionTree() = default;
  // Naive partitioning: one leaf per part under P0 (§4.2.1).
  explicit PartitionTree(int partCount);

  // A tree from stored nodes (a workspace file): checks every rule (ids, parent/child links, each
  // part's leaf reachable exactly once, no cycles) and recomputes the parts of inner partitions.
  // Throws Error naming the first broken rule.
  static PartitionTree fromNodes(int partCount, std::vector<PartitionNode> nodes);

  static constexpr int kRoot = 0;
  int partCount() const { return partCount_; }
  int leafOf(int part) const { return part + 1; }
  bool isLeaf(int id) const { return id >= 1 && id <= partCount_; }
  bool valid(int id) const { return id >= 0 && id < static_cast<int>(nodes_.size()) && nodes_[id].alive; }
  const PartitionNode& node(int id) const { return nodes_.at(id); }
  PartitionNode& node(int id) { return nodes_.at(id); }
  const std::vector<PartitionNode>& nodes() const { return nodes_; }
  int depth(int id) const;
  // The ancestor of `id` (or id itself) whose parent is `ancestor`; −1 if id is not below it.
  int childOfAncestorContaining(int ancestor, int id) const;
  // The alive partition with this name (imported from the file), −1 when there is none.
  int findNamed(const std::string& name) const;
  // The nearest partition that has all of `ids` (not P0, at least one) strictly below it.
  int commonAncestor(const std::vector<int>& ids) const;

  // Fuse (§3.4.1.1): siblings (≥ 2, same parent, not P0) become the children of a new partition.
  // Returns the new id; throws Error with a reason when the rules are broken.
  int fuse(std::vector<int> ids);
  // Collapse: the partition's children attach to its parent; the partition is deleted.
  void collapse(int id);
  // Flatten: every leaf below `id` becomes its immediate child; intermediate partitions go.
  void flatten(int id);
  // Fuses every cluster of unity pairs (transitively) inside the partition that holds its parts
  // (§3.4.1.1 automatic partitioning). A cluster split between imported partitions (two CAD
  // subassemblies) could never leave: neither side is free of the other in any action. So the
  // named partitions that separate it from the others are collapsed first, and it is fused in
  // their nearest common ancestor. A cluster that already is a whole partition is left as it is.
  void fuseUnities(const std::vector<std::pair<int, int>>& unities);

  // Undo support: node `id` set to `n` (grows the table when needed), the table cut to `count`.
  void setNode(int id, const PartitionNode& n);
  void truncate(std::size_t count) { nodes_.resize(count); }
  // Every partition id in the subtree of `id`, `id` included.
  std::vector<int> subtree(int id) const;
  // The parts of these partitions, in their order (each partition's parts ascending).
  std::vector<int> partsOf(const std::vector<int>& ids) const;

  bool operator==(const PartitionTree&) const = default;

 private:
  void recomputeParts(int id);
  int partCount_ = 0;
  std::vector<PartitionNode> nodes_;
};

}  // namespace dismantle

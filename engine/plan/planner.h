#pragma once
// The stateful planner (ARCHITECTURE practice 5, SPEC §4): loads static information once,
// prepares the per-part blocking structures, and replans after every edit. Every edit is undoable
// (records only the partitions it touches), and planning is a pure function of the problem state,
// so replanning after any edit equals planning the same state from scratch.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "engine/assembly/assembly.h"
#include "engine/plan/blocking_index.h"
#include "engine/plan/explosion.h"
#include "engine/plan/extended_motion.h"
#include "engine/plan/problem_state.h"
#include "engine/preprocess/sections.h"
#include "engine/preprocess/static_info.h"

namespace dismantle {

class Planner {
 public:
  // Initial partitioning (§4.2.1, SPEC §4.1): one partition per part under P0, the file's
  // subassemblies as named partitions (issue 21, imported_partitions.h), then the unity clusters
  // fused inside the partition holding them, except pairs of different separator sections
  // (§3.3.1, sections.h). The assembly and info must outlive the planner.
  Planner(const Assembly& as, const StaticInfo& info);
  ~Planner();
  Planner(Planner&&) noexcept;
  Planner& operator=(Planner&&) noexcept;

  const Assembly& assembly() const { return *as_; }
  const StaticInfo& info() const { return *info_; }
  const ProblemState& state() const { return state_; }
  const PartitionTree& tree() const { return state_.tree; }

  // The plan of the current state (computed on first use after an edit). Replays the previous
  // plan's peel where the edits since cannot have changed it; equal to planState(state()) but
  // for `dissolved`. When it is not solved and imported partitions (named, from the file) are in
  // the way, those are collapsed as an edit that undo takes back with the edit before it, and
  // the plan is made again, until it is solved or none is left in the way; `dissolved` lists
  // them (issue 21: "l-bracket-assembly_1 cannot come off as one").
  const PlanResult& plan();
  // How the last plan() was computed: whether it replayed the previous plan's peel, and how many
  // partition evaluations its peel needed (a fresh peel evaluates every observed partition once
  // in the first phase, then the ones that lost a blocker).
  struct PlanStats {
    bool replayed = false;
    std::size_t evaluations = 0;
    // Plans computed so far: what a caller derived from plan() is stale when this has moved.
    std::uint64_t plans = 0;
  };
  const PlanStats& lastPlanStats() const { return stats_; }
  // The plan of any state as it is (never dissolves), with this planner's prepared structures.
  PlanResult planState(const ProblemState& state) const;

  // Edits. Each throws Error (state unchanged) when it breaks a rule, else records an undo step.
  void setRequired(int partition, bool required);
  void setPlannerFixed(int part, bool fixed);
  void designate(int partition, const Designation& d);
  void clearDesignation(int partition);
  // Also refused for parts of different separator sections (§3.3.1).
  int fuse(const std::vector<int>& partitions);
  // Fuses `partitions` and, in the same edit, every repeated copy of them (issue 12,
  // constellations.h): per copy, the sibling partitions that hold exactly its image of each
  // template partition's parts; copies partitioned otherwise are left alone. Returns the new
  // partitions, the template's first.
  std::vector<int> fuseLike(const std::vector<int>& partitions);
  void collapse(int partition);
  void flatten(int partition);
  // Collapses every imported (named) partition in one edit, so only the unity partitions and the
  // user's fusions stay (`--flat-tree`); no edit when there is none.
  void collapseImported();
  // Sweeps the path now (exact, shrunk meshes); the UI may compute blockers in the background
  // with extendedBlockers() and pass them to the second form.
  void setExtendedMotion(int partition, const std::vector<Vec3>& legs);
  void setExtendedMotion(int partition, const std::vector<Vec3>& legs, std::vector<int> blockers);
  void clearExtendedMotion(int partition);
  // Erases the positive relations "partition, moving with `key`, is blocked by blockerPartition"
  // (for every part of each); throws if there is none.
  void eraseRelation(int partition, const ActionKey& key, int blockerPartition);
  // Replaces the whole state (e.g. a loaded workspace); undoable like any edit.
  void setState(const ProblemState& s);
  // Plans from now on with `info`: the same model's information with blocking relations added
  // (planWithinTolerance, tolerant_plan.h). The state and the undo history stay; the next plan()
  // is computed afresh (the previous peel cannot be replayed against other relations). The
  // shrunk shapes already built stay in use (they are the same), so the information the planner
  // was made with must outlive it too.
  void rebase(const StaticInfo& info);

  bool undo();
  bool redo();
  bool canUndo() const { return !undo_.empty(); }
  bool canRedo() const { return !redo_.empty(); }

  // Queries.
  std::vector<ActionKey> actionsOf(int partition) const;
  // The action of `partition` of this type whose direction(s) match `dirs` (normalised, 1e-6).
  std::optional<ActionKey> findAction(int partition, ActionType type, const std::vector<Vec3>& dirs) const;
  std::optional<int> partitionByPartName(const std::string& name) const;
  ExplosionLayout explosion(const ExplosionParams& params = {});
  const PartShapes& shapes() const;
  const BlockingIndex& index() const { return index_; }
  const Sections& sections() const { return sections_; }  // of the separators (§3.3.1)

 private:
  struct EditRecord {
    std::size_t nodesBefore = 0, nodesAfter = 0;
    std::vector<std::pair<int, PartitionNode>> before, after;
    std::optional<std::vector<bool>> fixedBefore, fixedAfter;
    std::optional<std::vector<ErasedRelation>> erasedBefore, erasedAfter;
    bool withPrevious = false;  // undone and redone together with the record before it
  };
  // Runs `change` as one undoable edit touching these partitions (and fixed flags / erased set).
  template <class F>
  void edit(std::vector<int> touched, bool fixedFlags, bool erasedSet, F&& change);
  void restore(const EditRecord& r, bool forward);
  void requireValid(int partition, const char* what) const;
  // The parts of `partitions`, which must be valid and lie in one separator section.
  std::vector<int> fusableParts(const std::vector<int>& partitions) const;
  // Drops the plan after an edit, keeping its peel for the next plan() to replay.
  void invalidate();
  // plan() without the dissolving: plans state_ into cached_, replaying the memo's peel.
  void computePlan();
  // Collapses these imported partitions as one edit that follows the previous one.
  void dissolve(const std::vector<int>& ids);

  const Assembly* as_;
  const StaticInfo* info_;
  BlockingIndex index_;
  ProblemState state_;
  std::vector<EditRecord> undo_, redo_;
  std::optional<PlanResult> cached_;
  // The last plan() and the state it was for, with its peel record (replayed by the next plan()).
  struct Memo;
  std::unique_ptr<Memo> memo_;
  PlanStats stats_;
  std::vector<DissolvedPartition> dissolved_;  // by plan() since the last edit
  mutable std::unique_ptr<PartShapes> shapes_;
  std::vector<int> groupOfPart_;
  Sections sections_;  // from the assembly, the info's separators and contacts (same after rebase)
};

}  // namespace dismantle

#pragma once
// The sentences that lead a plan's explanation (issue 17), written once here for the CLI text, the
// JSON and the workbench: how a required part that cannot come out alone leaves with its set, and
// per problem partition what holds it (most often) and the fewest partitions whose removal would
// free it. Partitions are named by their file names or parts ("part3", "{a, b, c}"), so the text
// needs no ids.
#include <string>
#include <vector>

#include "engine/assembly/assembly.h"
#include "engine/plan/partition_tree.h"

namespace dismantle {

// "lid", "l-bracket-assembly_1" for a partition imported from the file's structure, or
// "{cargo_small, cargo_small#2}" for another fused partition (at most `max` names, then "+N").
std::string partitionName(const PartitionTree& tree, const Assembly& as, int partition, std::size_t max = 4);
// "a", "a and b", "a, b and c".
std::string listText(const std::vector<std::string>& items);

// "part3 comes out together with part2 and part7 (they cannot be separated by the evaluated motions)".
std::string inseparableSentence(const InseparableSet& set, const PartitionTree& tree, const Assembly& as);

// One sentence per problem, e.g. "part3 is stuck: part2 blocks 11 of its 12 actions; removing part2
// and part7 would free it along S(+z)."
std::string problemSentence(const Problem& problem, const PartitionTree& tree, const Assembly& as);

// "fuse part3 with part2 and part7: together they leave along S(+z) (sample 4), taking part3 out"
// (issue 12), with "(they do not touch: two pieces moved at once)" when not contact-connected.
std::string suggestionSentence(const FusionSuggestion& s, const PartitionTree& tree, const Assembly& as);

// "l-bracket-assembly_1 cannot come off as one: planned with its parts separately" (issue 21).
std::string dissolvedSentence(const DissolvedPartition& d);

// A removal motion in words for printed instructions (issue 13): `legs` as ChosenAction::path gives
// them (translations; the last goes on to infinity), `upAxis` the view's up axis (1 = +y, 2 = +z,
// −1 none), e.g. "Lift cover up (+z) by 12.5 model units, then take it out along +x" or "Lift lid
// out upwards (+z)". Directions within 1° of an axis are named by it, others by their components.
std::string motionSentence(const std::string& subject, const std::vector<Vec3>& legs, int upAxis);

// The per-action table folded under a problem's sentence, grouped by blocker set in the order the
// sets first appear: thirty actions blocked by the same few parts read as a few lines.
struct BlockerGroup {
  std::vector<int> blockers;  // partitions; empty: the actions are free
  std::vector<ActionKey> actions;
};
std::vector<BlockerGroup> groupByBlockers(const Problem& problem);
// "crate (21 actions): S(+x) S(-x) ..." for one group.
std::string blockerGroupText(const BlockerGroup& group, const PartitionTree& tree, const Assembly& as);

}  // namespace dismantle

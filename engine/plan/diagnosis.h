#pragma once
// Failure diagnosis (§3.4.3) on the state where peeling got stuck: the stuck partitions that hold
// required ones, with the blockers of each of their actions; the irremovable partitions reached by
// following the blockers of designated actions ("problem" partitions, and the direct non-fixed
// blockers of a stuck required one, so a stuck pair is named); designated actions blocked by a
// fixed part ("futile"); and cycles of designated actions blocking each other ("circular").
// Stuck and problem partitions also get what blocks them most often and the smallest set of
// partitions whose removal would free them (the lead of the diagnosis, issue 17). Stuck ones come
// first. Partitions in `settled` (stuck inside a removed partition that leaves with them,
// inseparable.h) are not stuck.
#include <vector>

#include "engine/plan/peeling.h"

namespace dismantle {

std::vector<Problem> diagnose(const PeelingRun& stuck, const std::vector<int>& settled = {});

}  // namespace dismantle

#pragma once
// Part pairs of one group pair that stand in the same relative place (the synthetic engine's
// units, a CAD model's repeated fasteners, a pattern of bolts) ask their obstacle the same
// queries, bit for bit. Each distinct query is cast once and its answer handed to every copy: the
// answers are those of the queries themselves, so the relations do not change.
#include <cstdint>
#include <vector>

#include "engine/preprocess/cspace/ray_caster.h"

namespace dismantle::cspace {

struct QueryCopies {
  std::vector<std::uint32_t> anyHitOf;     // planned any-hit query i -> its distinct query
  std::vector<std::uint32_t> firstStopOf;  // the same for first-stop queries
  std::size_t dropped = 0;                 // queries not cast (copies)
};

// Leaves job's distinct queries in the order of their first occurrence (runs of one action's
// rays stay together: the query region recognises them as families).
QueryCopies dropDuplicateQueries(CastJob& job);

// The answers of the distinct queries, in the planned order again (what decoding reads).
void restoreAnswers(CastJob& job, const QueryCopies& copies);

}  // namespace dismantle::cspace

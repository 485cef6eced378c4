// Copies of a query are cast once and every copy gets that answer back in its planned place
// (query_dedupe.h). The "caster" here answers each query by a fixed function of its numbers, so
// answering the distinct queries and restoring must give exactly the answers of all of them.
#include <doctest/doctest.h>

#include <cstring>
#include <random>

#include "engine/preprocess/cspace/query_dedupe.h"
#include "test_effort.h"

using namespace dismantle;
using namespace dismantle::cspace;

namespace {

std::uint8_t answerOf(const AnyHitQuery& q) {
  unsigned char b[sizeof q];
  std::memcpy(b, &q, sizeof q);
  unsigned h = 0;
  for (unsigned char c : b) h = h * 31 + c;
  return static_cast<std::uint8_t>(h & 1);
}
int answerOf(const FirstStopQuery& q) { return static_cast<int>(q.o[0] * 7 + q.p[1] * 3) % 17 + q.lastStop; }

}  // namespace

TEST_CASE("copies of a query are cast once and each copy gets its answer back") {
  std::mt19937_64 rng(19);
  std::uniform_int_distribution<int> small(0, 3), count(0, 40);
  std::size_t dropped = 0, planned = 0;
  for (int s = 0; s < dismantle::test::effort(300, 60); ++s) {
    CastJob job;
    // Queries drawn from a small pool (exact copies), some one number off a pooled one.
    std::vector<AnyHitQuery> pool(1 + static_cast<std::size_t>(small(rng)));
    for (AnyHitQuery& q : pool) {
      for (int c = 0; c < 3; ++c) q.r.o[c] = small(rng), q.r.p[c] = small(rng) * 0.5, q.d[c] = small(rng) - 1.5;
      q.r.T = small(rng);
    }
    for (int i = count(rng); i > 0; --i) {
      AnyHitQuery q = pool[static_cast<std::size_t>(rng() % pool.size())];
      if (small(rng) == 0) q.d[small(rng) % 3] += 0.25;
      job.anyHit.push_back(q);
    }
    std::vector<FirstStopQuery> stops(1 + static_cast<std::size_t>(small(rng)));
    for (FirstStopQuery& f : stops) {
      for (int c = 0; c < 3; ++c) f.o[c] = small(rng), f.p[c] = small(rng);
      f.lastStop = 10 + small(rng);
    }
    for (int i = count(rng); i > 0; --i) {
      FirstStopQuery f = stops[static_cast<std::size_t>(rng() % stops.size())];
      if (small(rng) == 0) f.lastStop += 1;
      job.firstStop.push_back(f);
    }
    std::vector<std::uint8_t> hitAll;
    std::vector<int> firstAll;
    for (const AnyHitQuery& q : job.anyHit) hitAll.push_back(answerOf(q));
    for (const FirstStopQuery& f : job.firstStop) firstAll.push_back(answerOf(f));
    const std::size_t before = job.anyHit.size() + job.firstStop.size();
    const QueryCopies copies = dropDuplicateQueries(job);
    CHECK(job.anyHit.size() + job.firstStop.size() + copies.dropped == before);
    for (std::size_t i = 0; i < job.anyHit.size(); ++i)  // what is left is distinct
      for (std::size_t k = i + 1; k < job.anyHit.size(); ++k)
        REQUIRE(std::memcmp(&job.anyHit[i], &job.anyHit[k], sizeof(AnyHitQuery)) != 0);
    for (const AnyHitQuery& q : job.anyHit) job.hit.push_back(answerOf(q));
    for (const FirstStopQuery& f : job.firstStop) job.first.push_back(answerOf(f));
    restoreAnswers(job, copies);
    REQUIRE(job.hit == hitAll);
    REQUIRE(job.first == firstAll);
    dropped += copies.dropped;
    planned += before;
  }
  MESSAGE(planned, " queries planned, ", dropped, " copies not cast");
  CHECK(dropped > planned / 10);
}

#include "engine/preprocess/cspace/query_dedupe.h"

#include <cstring>
#include <string_view>
#include <unordered_map>

namespace dismantle::cspace {
namespace {

// A query's numbers as bytes: equal bytes, equal query (−0 and +0 differ here, which only costs a
// cast).
template <std::size_t N>
struct Key {
  double v[N];
  bool operator==(const Key& o) const { return std::memcmp(v, o.v, sizeof v) == 0; }
};
template <std::size_t N>
struct KeyHash {
  std::size_t operator()(const Key<N>& k) const {
    return std::hash<std::string_view>{}(std::string_view(reinterpret_cast<const char*>(k.v), sizeof k.v));
  }
};

Key<10> keyOf(const AnyHitQuery& q) {
  return {{q.r.o[0], q.r.o[1], q.r.o[2], q.r.T, q.r.p[0], q.r.p[1], q.r.p[2], q.d[0], q.d[1], q.d[2]}};
}
Key<7> keyOf(const FirstStopQuery& q) {
  return {{q.o[0], q.o[1], q.o[2], q.p[0], q.p[1], q.p[2], static_cast<double>(q.lastStop)}};
}

// Keeps the first of each query; of[i] = where planned query i now is.
template <class Q>
std::size_t keepDistinct(std::vector<Q>& queries, std::vector<std::uint32_t>& of) {
  using K = decltype(keyOf(queries.front()));
  std::unordered_map<K, std::uint32_t, KeyHash<sizeof(K) / sizeof(double)>> seen;
  seen.reserve(queries.size());
  std::vector<Q> distinct;
  distinct.reserve(queries.size());
  of.resize(queries.size());
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const auto [it, fresh] = seen.try_emplace(keyOf(queries[i]), static_cast<std::uint32_t>(distinct.size()));
    if (fresh) distinct.push_back(queries[i]);
    of[i] = it->second;
  }
  const std::size_t dropped = queries.size() - distinct.size();
  queries.swap(distinct);
  return dropped;
}

template <class A>
void expand(std::vector<A>& answers, const std::vector<std::uint32_t>& of) {
  std::vector<A> all(of.size());
  for (std::size_t i = 0; i < of.size(); ++i) all[i] = answers[of[i]];
  answers.swap(all);
}

}  // namespace

QueryCopies dropDuplicateQueries(CastJob& job) {
  QueryCopies c;
  if (!job.anyHit.empty()) c.dropped += keepDistinct(job.anyHit, c.anyHitOf);
  if (!job.firstStop.empty()) c.dropped += keepDistinct(job.firstStop, c.firstStopOf);
  return c;
}

void restoreAnswers(CastJob& job, const QueryCopies& copies) {
  if (!copies.anyHitOf.empty()) expand(job.hit, copies.anyHitOf);
  if (!copies.firstStopOf.empty()) expand(job.first, copies.firstStopOf);
}

}  // namespace dismantle::cspace

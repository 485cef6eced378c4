#include "engine/plan/andor.h"

#include <tbb/concurrent_unordered_set.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <map>
#include <memory>
#include <string>

#include "engine/core/error.h"
#include "engine/plan/plan_types.h"

namespace dismantle {
namespace {

using Mask = std::uint64_t;

Mask lowBit(Mask m) { return m & (~m + 1); }
int bitIndex(Mask bit) { return __builtin_ctzll(bit); }

// The root's relations as bit sets: contacts, per singular action key and sample the parts that
// block each part, and the dual translations.
struct Relations {
  int m = 0, samples = 1;
  std::vector<Mask> adj;                 // contact neighbours per part
  std::vector<Mask> partsWith;           // per key: the parts evaluated with it
  std::vector<Mask> block;               // [key][sample][part]: blockers of part there
  // Per key, the samples worth trying: a sample whose blockers include, part by part, another
  // sample's is left out (a set free there is free at the other; of equal rows the first stays).
  // On the block grids the exact axis dominates its 24 tilted samples, which also meet the cubes
  // touching sideways, so one sample per key is tried instead of 25.
  std::vector<std::vector<int>> usefulSamples;

  // Dual translations (SPEC §3.7) per key: who has it, per part its primary blockers (bit, first
  // blocked stop), and per part with the key and stop the parts blocking its secondary motion.
  struct Dual {
    Mask partsWith = 0;
    std::vector<std::vector<std::pair<int, int>>> primary;  // per part
    std::vector<int> slot;                                   // per part: row in `secondary`, −1 without the key
    std::vector<Mask> secondary;                             // [slot][stop]
    // The stops worth trying, ascending: a stop whose secondary blockers include, part by part,
    // those of an earlier stop is left out (whenever it is reachable so is the earlier one, and a
    // set free there is free at the earlier one).
    std::vector<int> usefulStops;
  };
  std::vector<Dual> duals;
  int stops = 0;

  Mask blockers(std::size_t key, int sample, int part) const { return block[(key * samples + sample) * m + part]; }

  bool connected(Mask set) const {
    if (!set) return false;
    Mask reach = lowBit(set), frontier = reach;
    while (frontier) {
      Mask next = 0;
      for (Mask f = frontier; f; f &= f - 1) next |= adj[bitIndex(lowBit(f))];
      frontier = next & set & ~reach;
      reach |= frontier;
    }
    return reach == set;
  }

  // `moving` leaves `still` along an evaluated action of all its parts: a singular one at some
  // sample, else (when the duals were loaded) a dual one at some stop.
  bool leaves(Mask moving, Mask still) const {
    for (std::size_t key = 0; key < partsWith.size(); ++key) {
      if ((moving & ~partsWith[key]) != 0) continue;
      for (int k : usefulSamples[key]) {
        Mask hit = 0;
        for (Mask a = moving; a && !(hit & still); a &= a - 1) hit |= blockers(key, k, bitIndex(lowBit(a)));
        if (!(hit & still)) return true;
      }
    }
    for (const Dual& d : duals) {
      if ((moving & ~d.partsWith) != 0) continue;
      // Stops k below the first stop any primary blocker makes unreachable, where no part of
      // `still` blocks a secondary motion (the set moves as one, every part along the same chain).
      int reach = stops;
      for (Mask a = moving; a; a &= a - 1)
        for (const auto& [b, first] : d.primary[bitIndex(lowBit(a))])
          if ((still >> b) & 1) reach = std::min(reach, first);
      for (int k : d.usefulStops) {
        if (k >= reach) break;
        Mask hit = 0;
        for (Mask a = moving; a && !(hit & still); a &= a - 1)
          hit |= d.secondary[std::size_t(d.slot[bitIndex(lowBit(a))]) * stops + k];
        if (!(hit & still)) return true;
      }
    }
    return false;
  }
};

Relations relationsOf(const StaticInfo& info, const std::vector<int>& parts, bool withDual) {
  Relations r;
  r.m = static_cast<int>(parts.size());
  r.samples = std::max(1, info.params.res * info.params.res);
  std::map<int, int> bit;
  for (int i = 0; i < r.m; ++i) bit[parts[i]] = i;
  r.adj.assign(r.m, 0);
  for (const auto& [a, b] : info.contacts) {
    const auto ia = bit.find(a), ib = bit.find(b);
    if (ia == bit.end() || ib == bit.end()) continue;
    r.adj[ia->second] |= Mask{1} << ib->second;
    r.adj[ib->second] |= Mask{1} << ia->second;
  }
  std::map<ActionKey, std::size_t> keys;
  for (int i = 0; i < r.m; ++i)
    for (const SingularAction& s : info.actions[parts[i]].singular) keys.emplace(singularKey(s.dir), keys.size());
  r.partsWith.assign(keys.size(), 0);
  r.block.assign(keys.size() * r.samples * r.m, 0);
  for (int i = 0; i < r.m; ++i)
    for (const SingularAction& s : info.actions[parts[i]].singular) {
      const std::size_t key = keys.at(singularKey(s.dir));
      r.partsWith[key] |= Mask{1} << i;
      for (const SingularBlocker& b : s.blockers) {
        const auto ib = bit.find(b.part);
        if (ib == bit.end()) continue;
        for (int k = 0; k < r.samples && k < 64; ++k)
          if ((b.mask >> k) & 1) r.block[(key * r.samples + k) * r.m + i] |= Mask{1} << ib->second;
      }
    }
  r.usefulSamples.resize(keys.size());
  for (std::size_t key = 0; key < keys.size(); ++key) {
    auto row = [&](int k) { return &r.block[(key * r.samples + std::size_t(k)) * r.m]; };
    auto within = [&](int j, int k) {  // sample j's blockers ⊆ sample k's, part by part
      const Mask *a = row(j), *b = row(k);
      for (int i = 0; i < r.m; ++i)
        if (a[i] & ~b[i]) return false;
      return true;
    };
    for (int k = 0; k < r.samples; ++k) {
      bool dominated = false;
      for (int j = 0; j < r.samples && !dominated; ++j)
        dominated = j != k && within(j, k) && (!within(k, j) || j < k);
      if (!dominated) r.usefulSamples[key].push_back(k);
    }
  }
  if (!withDual) return r;
  r.stops = info.params.stops;
  std::map<ActionKey, std::size_t> dualKeys;
  for (int i = 0; i < r.m; ++i)
    for (const DualAction& d : info.actions[parts[i]].dual) dualKeys.emplace(dualKey(d.primary, d.secondary), dualKeys.size());
  r.duals.resize(dualKeys.size());
  for (Relations::Dual& d : r.duals) d.primary.resize(r.m), d.slot.assign(r.m, -1);
  for (int i = 0; i < r.m; ++i)
    for (const DualAction& da : info.actions[parts[i]].dual) {
      Relations::Dual& d = r.duals[dualKeys.at(dualKey(da.primary, da.secondary))];
      if (d.slot[i] >= 0) continue;  // directions are unique per part (PartActions): never taken
      d.partsWith |= Mask{1} << i;
      d.slot[i] = static_cast<int>(d.secondary.size() / std::size_t(r.stops));
      d.secondary.resize(d.secondary.size() + std::size_t(r.stops), 0);
      Mask* row = &d.secondary[std::size_t(d.slot[i]) * r.stops];
      for (const PrimaryBlocker& b : da.primaryBlockers)
        if (const auto ib = bit.find(b.part); ib != bit.end()) d.primary[i].push_back({ib->second, b.firstBlockedStop});
      for (const SecondaryBlocker& b : da.secondaryBlockers) {
        const auto ib = bit.find(b.part);
        if (ib == bit.end()) continue;
        for (const StopRange& range : b.stops)
          for (int k = std::max(0, range.first); k <= range.last && k < r.stops; ++k) row[k] |= Mask{1} << ib->second;
      }
    }
  for (Relations::Dual& d : r.duals) {
    const std::size_t rows = d.secondary.size() / std::size_t(r.stops);
    auto within = [&](int j, int k) {  // stop j's blockers ⊆ stop k's, for every part with the key
      for (std::size_t slot = 0; slot < rows; ++slot)
        if (d.secondary[slot * r.stops + j] & ~d.secondary[slot * r.stops + k]) return false;
      return true;
    };
    for (int k = 0; k < r.stops; ++k) {
      // Comparing with the last kept stop is enough for the common case (runs of equal rows);
      // a stop kept needlessly costs time, never a different count.
      if (d.usefulStops.empty() || !within(d.usefulStops.back(), k)) d.usefulStops.push_back(k);
    }
  }
  return r;
}

// Partitions seen so far: a bitmap over all subsets for small roots, a hash set otherwise.
class NodeSet {
 public:
  explicit NodeSet(int m) {
    if (m <= kBitmapParts) bits_ = std::make_unique<std::atomic<Mask>[]>((std::size_t{1} << m) / 64 + 1);
  }
  bool insert(Mask node) {
    if (bits_) {
      const Mask bit = Mask{1} << (node % 64);
      return !(bits_[node / 64].fetch_or(bit, std::memory_order_relaxed) & bit);
    }
    return set_.insert(node).second;
  }

 private:
  static constexpr int kBitmapParts = 28;  // 2^28 bits = 32 MB
  std::unique_ptr<std::atomic<Mask>[]> bits_;
  tbb::concurrent_unordered_set<Mask> set_;
};

struct Worker {
  std::uint64_t arcs = 0;
  std::vector<std::vector<Mask>> found;  // new nodes by size
};

// Every connected A with root ⊆ A ⊆ node, A ≠ node (include/exclude on A's neighbours `cand`;
// `banned` were excluded on this branch), reported with S \ A.
template <class F>
void connectedSplits(const Relations& r, Mask node, Mask a, Mask cand, Mask banned, F&& visit) {
  if (!cand) {
    if (a != node) visit(a, node & ~a);
    return;
  }
  const Mask v = lowBit(cand);
  const Mask grown = a | v;
  connectedSplits(r, node, grown, (cand | r.adj[bitIndex(v)]) & node & ~grown & ~banned, banned, visit);
  connectedSplits(r, node, a, cand & ~v, banned | v, visit);
}

}  // namespace

AndOrGraph buildAndOrGraph(const StaticInfo& info, const std::vector<int>& rootParts, const AndOrOptions& options,
                           TaskContext& ctx) {
  const std::uint64_t keepArcs = options.keepArcs;
  AndOrGraph g;
  g.parts = rootParts;
  std::sort(g.parts.begin(), g.parts.end());
  g.parts.erase(std::unique(g.parts.begin(), g.parts.end()), g.parts.end());
  const int m = static_cast<int>(g.parts.size());
  if (m > kAndOrMaxParts)
    throw Error("AND/OR graph: the root has " + std::to_string(m) + " parts, at most " + std::to_string(kAndOrMaxParts) +
                " can be enumerated (choose a smaller root)");
  for (int p : g.parts)
    if (p < 0 || p >= static_cast<int>(info.actions.size())) throw Error("AND/OR graph: no part " + std::to_string(p));
  if (m == 0) return g;
  const Relations r = relationsOf(info, g.parts, options.dual);
  const Mask root = m == 64 ? ~Mask{0} : (Mask{1} << m) - 1;

  NodeSet seen(m);
  seen.insert(root);
  g.nodes = 1;
  std::vector<std::vector<Mask>> bySize(m + 1);
  bySize[m].push_back(root);
  tbb::enumerable_thread_specific<Worker> workers([&] {
    Worker w;
    w.found.resize(m + 1);
    return w;
  });
  for (int size = m; size >= 2; --size) {
    ctx.throwIfCancelled();
    ctx.progress(double(m - size) / m, "AND/OR graph");
    std::vector<Mask>& level = bySize[size];
    std::sort(level.begin(), level.end());  // the order arcs are kept in does not depend on threads
    const std::uint64_t want = keepArcs > g.arcs.size() ? keepArcs - g.arcs.size() : 0;
    std::vector<std::vector<AndOrArc>> kept(want ? level.size() : 0);
    tbb::parallel_for(std::size_t{0}, level.size(), [&](std::size_t n) {
      if (ctx.cancelled()) return;
      Worker& w = workers.local();
      const Mask node = level[n];
      const Mask first = lowBit(node);
      connectedSplits(r, node, first, r.adj[bitIndex(first)] & node, 0, [&](Mask a, Mask b) {
        if (!r.connected(b) || !(r.leaves(a, b) || r.leaves(b, a))) return;
        ++w.arcs;
        if (want && kept[n].size() < want) kept[n].push_back({node, a, b});
        for (Mask child : {a, b})
          if (seen.insert(child)) w.found[__builtin_popcountll(child)].push_back(child);
      });
    });
    ctx.throwIfCancelled();
    for (auto& list : kept)
      for (const AndOrArc& arc : list)
        if (g.arcs.size() < keepArcs) g.arcs.push_back(arc);
    std::vector<Mask>().swap(level);
    for (Worker& w : workers)
      for (int s = 1; s < size; ++s) {
        g.nodes += w.found[s].size();
        if (s >= 2) bySize[s].insert(bySize[s].end(), w.found[s].begin(), w.found[s].end());
        std::vector<Mask>().swap(w.found[s]);
      }
  }
  for (const Worker& w : workers) g.partitionings += w.arcs;
  ctx.progress(1.0, "AND/OR graph");
  return g;
}

}  // namespace dismantle

// Issue 12 / thesis Table 3.1: an independent count of the AND/OR graph of a block grid, straight
// from the grid (bit masks; no preprocessing, no engine code), under variants of the two rules
// that define it, to explain where `dismantle andor` and the thesis differ. A partitioning splits
// a reached subassembly N into S and N \ S, both contact-connected, with S free to translate to
// infinity along a world axis with N \ S in place; the root is every cube; splits counted once.
// Variants: contacts between cubes sharing a face (6), an edge too (18) or a corner too (26); a
// cube blocked by every cube of N \ S on its ray ("ray", what C-space blocking gives), only by the
// adjacent one ("adjacent"), or never ("none": contact coherence alone).
//   ./build/tests/andor_grid_bench NX NY NZ [CONTACTS]      (NX·NY·NZ <= 24; 3×3×2 takes minutes)
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

enum class Blocking { Ray, Adjacent, None };

struct Grid {
  int nx, ny, nz, n;
  std::vector<std::uint32_t> contacts;  // per cube: the cubes it touches
  std::vector<std::uint32_t> ray;       // per cube and axis direction: the cubes that block it
};

Grid makeGrid(int nx, int ny, int nz, int contactKind, Blocking blocking) {
  Grid g{nx, ny, nz, nx * ny * nz, {}, {}};
  g.contacts.assign(static_cast<std::size_t>(g.n), 0);
  g.ray.assign(static_cast<std::size_t>(g.n) * 6, 0);
  auto inside = [&](int i, int j, int k) { return i >= 0 && j >= 0 && k >= 0 && i < nx && j < ny && k < nz; };
  auto id = [&](int i, int j, int k) { return i + nx * (j + ny * k); };
  const int dir[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int c = id(i, j, k);
        for (int a = -1; a <= 1; ++a)
          for (int b = -1; b <= 1; ++b)
            for (int e = -1; e <= 1; ++e) {
              const int order = std::abs(a) + std::abs(b) + std::abs(e);  // 1 face, 2 edge, 3 corner
              const bool touches = order == 1 || (order == 2 && contactKind >= 18) || (order == 3 && contactKind >= 26);
              if (touches && inside(i + a, j + b, k + e)) g.contacts[c] |= 1u << id(i + a, j + b, k + e);
            }
        for (int d = 0; d < 6 && blocking != Blocking::None; ++d)
          for (int s = 1; inside(i + s * dir[d][0], j + s * dir[d][1], k + s * dir[d][2]); ++s) {
            g.ray[static_cast<std::size_t>(c) * 6 + d] |= 1u << id(i + s * dir[d][0], j + s * dir[d][1], k + s * dir[d][2]);
            if (blocking == Blocking::Adjacent) break;
          }
      }
  return g;
}

struct Count {
  std::uint64_t partitionings = 0, nodes = 0;
  double seconds = 0;
};

Count count(const Grid& g) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::uint32_t all = (1u << g.n) - 1;
  std::vector<std::uint8_t> connected(std::size_t{all} + 1, 0), reached(std::size_t{all} + 1, 0);
  std::vector<std::vector<std::uint32_t>> bySize(static_cast<std::size_t>(g.n) + 1);
  for (std::uint32_t m = 1; m <= all && m != 0; ++m) {
    std::uint32_t seen = m & (~m + 1), frontier = seen;
    while (frontier) {
      std::uint32_t next = 0;
      for (std::uint32_t f = frontier; f; f &= f - 1) next |= g.contacts[static_cast<std::size_t>(__builtin_ctz(f))];
      next &= m & ~seen;
      seen |= next;
      frontier = next;
    }
    connected[m] = seen == m;
    if (seen == m) bySize[static_cast<std::size_t>(__builtin_popcount(m))].push_back(m);
  }
  auto free = [&](std::uint32_t s, std::uint32_t t) {
    for (std::size_t d = 0; d < 6; ++d) {
      bool blocked = false;
      for (std::uint32_t q = s; q && !blocked; q &= q - 1)
        blocked = (g.ray[static_cast<std::size_t>(__builtin_ctz(q)) * 6 + d] & t) != 0;
      if (!blocked) return true;
    }
    return false;
  };
  Count out;
  reached[all] = 1;
  for (int size = g.n; size >= 2; --size)  // a split reaches only smaller subassemblies
    for (std::uint32_t node : bySize[static_cast<std::size_t>(size)]) {
      if (!reached[node]) continue;
      ++out.nodes;
      const std::uint32_t low = node & (~node + 1), rest = node & ~low;
      for (std::uint32_t sub = rest;; sub = (sub - 1) & rest) {  // S holds the lowest cube: once
        const std::uint32_t s = sub | low, t = node & ~s;
        if (t && connected[s] && connected[t] && free(s, t)) {
          ++out.partitionings;
          reached[s] = reached[t] = 1;
        }
        if (sub == 0) break;
      }
    }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s NX NY NZ [CONTACTS: 6|18|26, default all three]\n", argv[0]);
    return 2;
  }
  const int nx = std::atoi(argv[1]), ny = std::atoi(argv[2]), nz = std::atoi(argv[3]);
  if (nx < 1 || ny < 1 || nz < 1 || nx * ny * nz > 24) {
    std::fprintf(stderr, "%s: the grid must have 1..24 cubes\n", argv[0]);
    return 2;
  }
  std::vector<int> kinds = {6, 18, 26};
  if (argc > 4) kinds = {std::atoi(argv[4])};
  std::printf("| grid | contacts | blocking | partitionings | reached subassemblies | seconds |\n|---|---|---|---|---|---|\n");
  for (int kind : kinds)
    for (Blocking b : {Blocking::Ray, Blocking::Adjacent, Blocking::None}) {
      const Count c = count(makeGrid(nx, ny, nz, kind, b));
      const char* name = b == Blocking::Ray ? "ray" : b == Blocking::Adjacent ? "adjacent" : "none";
      std::printf("| %dx%dx%d | %d | %s | %llu | %llu | %.2f |\n", nx, ny, nz, kind, name,
                  static_cast<unsigned long long>(c.partitionings), static_cast<unsigned long long>(c.nodes), c.seconds);
      std::fflush(stdout);
    }
}

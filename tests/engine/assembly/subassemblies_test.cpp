// The file's product structure as a tree of named subassemblies (issue 21, subassemblies.h):
// which nodes count, nesting, unique names, and hostile chains (not a tree, too deep).
#include "engine/assembly/subassemblies.h"

#include <doctest/doctest.h>

using namespace dismantle;

namespace {

using Chain = std::vector<RawAssemblyNode>;

}  // namespace

TEST_CASE("subassemblies: nested named nodes with two or more parts, single-part and wrapper nodes are none") {
  // top(1) > {mid(2) > {a, b}, c}; d alone in solo(3); e, f in wrap(4) > inner(5) (one node's parts)
  const Chain top{{1, "top"}}, mid{{1, "top"}, {2, "mid"}}, wrap{{4, "wrap"}, {5, "inner"}};
  const std::vector<Chain> chains{mid, mid, top, {{3, "solo"}}, wrap, wrap, {}};
  std::vector<std::string> warnings;
  const std::vector<Subassembly> subs = buildSubassemblies(chains, warnings);
  CHECK(warnings.empty());
  REQUIRE(subs.size() == 3);
  CHECK(subs[0].name == "top");
  CHECK(subs[0].parent == -1);
  CHECK(subs[0].parts == std::vector<int>{2});
  CHECK(subs[0].children == std::vector<int>{1});
  CHECK(subs[1].name == "mid");
  CHECK(subs[1].parent == 0);
  CHECK(subs[1].parts == std::vector<int>{0, 1});
  CHECK(subs[2].name == "wrap");  // the outermost of the chain around the same parts
  CHECK(subs[2].parts == std::vector<int>{4, 5});
  CHECK(subassemblyParts(subs, 0) == std::vector<int>{0, 1, 2});
}

TEST_CASE("subassemblies: unnamed nodes are skipped, the whole assembly is none, repeated names get #k") {
  // The same name in two places (AS1's "nut-bolt-assembly_1" in each l-bracket assembly).
  const Chain left{{1, "bracket"}, {2, "pair"}}, right{{3, "bracket"}, {4, "pair"}}, unnamed{{5, ""}};
  const std::vector<Chain> chains{left, left, right, right, unnamed, unnamed};
  std::vector<std::string> warnings;
  const std::vector<Subassembly> subs = buildSubassemblies(chains, warnings);
  REQUIRE(subs.size() == 2);  // each bracket holds exactly its pair's parts: the pair is the same node
  CHECK(subs[0].name == "bracket");
  CHECK(subs[1].name == "bracket#2");
  CHECK(subs[1].parts == std::vector<int>{2, 3});
  // Every part below one named node: that node is the whole assembly, no subassembly.
  const std::vector<Chain> all{{{9, "everything"}}, {{9, "everything"}}};
  CHECK(buildSubassemblies(all, warnings).empty());
}

TEST_CASE("subassemblies: a node under two parents or repeated in a chain drops the structure, deep chains are cut") {
  std::vector<std::string> warnings;
  const std::vector<Chain> twoParents{{{1, "a"}, {3, "x"}}, {{2, "b"}, {3, "x"}}, {{1, "a"}}};
  CHECK(buildSubassemblies(twoParents, warnings).empty());
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0].find("not a tree") != std::string::npos);
  const std::vector<Chain> cycle{{{1, "a"}, {2, "b"}, {1, "a"}}, {{1, "a"}}};
  CHECK(buildSubassemblies(cycle, warnings).empty());
  // 100 levels, two parts at the bottom: the outermost level holds them both (the rest are the
  // same parts), and the warning says the deeper levels were ignored.
  Chain deep;
  for (std::uint64_t k = 1; k <= 100; ++k) deep.push_back({k, "level" + std::to_string(k)});
  warnings.clear();
  const std::vector<Subassembly> subs = buildSubassemblies({deep, deep, {}}, warnings);
  REQUIRE(subs.size() == 1);
  CHECK(subs[0].name == "level1");
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0].find("deeper than 64") != std::string::npos);
  // Names too long for a label are cut.
  const std::vector<Subassembly> longName = buildSubassemblies({{{7, std::string(1000, 'n')}}, {{7, std::string(1000, 'n')}}, {}}, warnings);
  REQUIRE(longName.size() == 1);
  CHECK(longName[0].name.size() == kMaxSubassemblyName);
}

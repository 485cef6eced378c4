// Inside a focus partition (thesis §4.2.2) its children are drawn in colours of their own, stable
// by child index; a required child stays red and the selection keeps its highlight. Checked on the
// view's pixels, found through the ID buffer.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "ui/render/gl_context.h"
#include "ui/render/png_writer.h"
#include "ui/workbench/appearance.h"
#include "ui/workbench/workbench.h"
#include "ui_test_util.h"
#include "workbench_util.h"

using namespace dismantle;
using namespace dismantle::ui;

namespace {
const std::string kBlocks = DISMANTLE_SOURCE_DIR "/samples/blocks_3x2x2.obj";

struct Seen {
  double r = 0, g = 0, b = 0;
  int n = 0;
  double hueDeg() const {  // of the mean colour (HSV hue)
    const double R = r / n, G = g / n, B = b / n;
    const double hi = std::max({R, G, B}), lo = std::min({R, G, B});
    if (hi - lo < 1e-9) return 0;
    double h = hi == R ? (G - B) / (hi - lo) : hi == G ? 2 + (B - R) / (hi - lo) : 4 + (R - G) / (hi - lo);
    h *= 60;
    return h < 0 ? h + 360 : h;
  }
  double saturation() const {
    const double hi = std::max({r, g, b}) / n, lo = std::min({r, g, b}) / n;
    return hi > 0 ? (hi - lo) / hi : 0;
  }
};

double hueDistance(double a, double b) {
  const double d = std::abs(a - b);
  return std::min(d, 360 - d);
}

// The mean colour of each part's pixels in the view, by the ID buffer (every 4th pixel).
// With `reddish` set, the pixels that are clearly red (a hidden required part drawn through the
// parts in front of it, issue 17) are counted apart, under `reddish`, not in the front part's mean.
std::vector<Seen> seenByPart(Workbench& wb, const std::string& png, int* reddish = nullptr) {
  for (int i = 0; i < 3; ++i) wb.frame();
  const Image img = wb.scene().target().read();
  writePng(testOutput(png), img);
  std::vector<Seen> seen(std::size_t(wb.document().partCount()));
  for (int y = 2; y < img.height; y += 4)
    for (int x = 2; x < img.width; x += 4)
      if (const auto hit = wb.scene().pick(wb.camera(), img.width, img.height, x, y)) {
        const std::uint8_t* p = img.pixel(x, y);
        if (reddish && p[0] > p[1] + 40 && p[0] > p[2] + 40) {
          ++*reddish;
          continue;
        }
        Seen& s = seen[std::size_t(*hit)];
        s.r += p[0], s.g += p[1], s.b += p[2], ++s.n;
      }
  return seen;
}
}  // namespace

TEST_CASE("the palette of focus children has distinct hues, none red or selection cyan") {
  for (int i = 0; i < 10; ++i) {
    Seen a{focusChildColour(i).x(), focusChildColour(i).y(), focusChildColour(i).z(), 1};
    CAPTURE(i);
    CHECK(hueDistance(a.hueDeg(), 0) > 15);    // required red
    CHECK(hueDistance(a.hueDeg(), 195) > 15);  // selection cyan
    CHECK(a.saturation() > 0.25);              // a colour, not a grey
    for (int j = 0; j < i; ++j) {
      Seen b{focusChildColour(j).x(), focusChildColour(j).y(), focusChildColour(j).z(), 1};
      CHECK((hueDistance(a.hueDeg(), b.hueDeg()) > 14 || std::abs(a.saturation() - b.saturation()) > 0.2 ||
             std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b) > 0.3));
    }
  }
  CHECK(focusChildColour(3) == focusChildColour(13));  // stable by index, cycling
}

TEST_CASE("inside a focus partition sibling children differ in hue and required stays red") {
  freshCache("cache_focus_colours");
  auto context = createHeadlessContext(900, 600);
  Workbench wb(*context, "");
  wb.setGround(false);  // only the parts' own pixels matter here
  wb.openFile(kBlocks);
  frameUntilIdle(wb);
  REQUIRE(wb.planSession() != nullptr);
  const PartitionTree& t = wb.planSession()->planner().tree();
  // F = the four blocks of the bottom layer; inside F, G = two of them. F's children: G and two parts.
  std::vector<int> ids;
  for (const char* n : {"block_0_0_0", "block_1_0_0", "block_0_1_0", "block_1_1_0"})
    ids.push_back(wb.partitionInFocus(part(wb, n)));
  REQUIRE(wb.fusePartitions(ids));
  const int f = wb.editedPartition();
  REQUIRE(wb.fusePartitions({t.leafOf(part(wb, "block_0_0_0")), t.leafOf(part(wb, "block_1_0_0"))}));
  wb.setRequired({part(wb, "block_0_1_0")}, true);
  wb.clearSelection();
  const int gA = part(wb, "block_0_0_0"), gB = part(wb, "block_1_0_0"), single = part(wb, "block_1_1_0");
  const int required = part(wb, "block_0_1_0");

  // At P0 the blocks share one part group, so one colour (the top layer hides most of F, and the
  // required block, hidden, shows through the blocks in front of it).
  int throughFront = 0;
  auto seen = seenByPart(wb, "focus_colours_p0.png", &throughFront);
  MESSAGE("red samples through the blocks in front of the required one: " << throughFront);
  CHECK(throughFront > 20);
  std::vector<double> hues;
  for (int p = 0; p < wb.document().partCount(); ++p)
    if (p != required && seen[std::size_t(p)].n > 20) hues.push_back(seen[std::size_t(p)].hueDeg());
  REQUIRE(hues.size() >= 2);
  for (double h : hues) CHECK(hueDistance(h, hues.front()) < 8);

  REQUIRE(wb.setFocus(f));
  seen = seenByPart(wb, "focus_colours_in.png");
  for (int p : {gA, gB, single, required}) REQUIRE(seen[std::size_t(p)].n > 20);
  const double hueG = seen[std::size_t(gA)].hueDeg(), hueSingle = seen[std::size_t(single)].hueDeg();
  MESSAGE("hue of child G " << hueG << ", of the single block " << hueSingle);
  CHECK(hueDistance(hueG, hueSingle) > 25);                      // siblings told apart
  CHECK(hueDistance(hueG, seen[std::size_t(gB)].hueDeg()) < 8);  // one child, one colour
  CHECK(seen[std::size_t(gA)].saturation() > 0.2);
  CHECK(seen[std::size_t(single)].saturation() > 0.2);
  const Seen& red = seen[std::size_t(required)];
  CHECK(red.r / red.n > 2 * red.g / red.n);  // required red takes precedence
  CHECK(hueDistance(red.hueDeg(), 0) < 12);

  // Selection keeps its highlight over the child colour: the selected child's pixels change.
  wb.selectPart(single, false);
  const auto selected = seenByPart(wb, "focus_colours_selected.png");
  const Seen& a = seen[std::size_t(single)];
  const Seen& b = selected[std::size_t(single)];
  CHECK(std::abs(a.b / a.n - b.b / b.n) + std::abs(a.r / a.n - b.r / b.n) > 20);
  wb.clearSelection();

  // Stable: out and back in gives the same colours.
  wb.focusParent();
  REQUIRE(wb.setFocus(f));
  const auto again = seenByPart(wb, "focus_colours_again.png");
  CHECK(hueDistance(again[std::size_t(single)].hueDeg(), hueSingle) < 3);
  CHECK(hueDistance(again[std::size_t(gA)].hueDeg(), hueG) < 3);
}

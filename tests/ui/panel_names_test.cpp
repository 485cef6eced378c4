// `panel NAME` in scripts (issue 21): a panel by its shown title or its id, any case; an unknown
// name is an error that lists the panels instead of being ignored.
#include <doctest/doctest.h>

#include "engine/core/error.h"
#include "ui/render/gl_context.h"
#include "ui/workbench/workbench.h"

using namespace dismantle::ui;

TEST_CASE("panels are found by title or id, unknown names are refused with the list") {
  auto context = createHeadlessContext(320, 240);
  Workbench wb(*context, "");
  CHECK(wb.panelId("Preprocessing") == "preprocess");
  CHECK(wb.panelId("preprocess") == "preprocess");
  CHECK(wb.panelId("PROPERTIES") == "properties");
  CHECK_THROWS_WITH_AS(wb.panelId("preprocessor"), doctest::Contains("panels: "), dismantle::Error);
}

// The document's one undo timeline (issue 14): undo and redo walk the edits in order, a new edit
// drops what could be redone, consecutive edits of one slider are one edit, and the document is
// unmodified exactly where it was opened or saved.
#include "engine/session/edit_history.h"

#include <doctest/doctest.h>

using namespace dismantle;

namespace {
DocumentFacts withSigma(double sigma) {
  DocumentFacts f;
  f.params.sigma = sigma;
  return f;
}
}  // namespace

TEST_CASE("edit history: undo and redo walk the edits in order, a new edit drops the redo list") {
  EditHistory h;
  CHECK(h.atSaved());
  CHECK(h.undo() == nullptr);
  h.record("sigma", withSigma(0.02), withSigma(0.03));
  h.record("lambda", withSigma(0.03), withSigma(0.04));
  CHECK_FALSE(h.atSaved());
  const EditHistory::Entry* e = h.undo();
  REQUIRE(e != nullptr);
  CHECK(e->what == "lambda");
  CHECK(e->before.params.sigma == 0.03);
  e = h.undo();
  REQUIRE(e != nullptr);
  CHECK(e->what == "sigma");
  CHECK(h.atSaved());  // back where it was opened
  CHECK(h.undo() == nullptr);
  e = h.redo();
  REQUIRE(e != nullptr);
  CHECK(e->after.params.sigma == 0.03);
  h.record("fuse", withSigma(0.03), withSigma(0.03));
  CHECK_FALSE(h.canRedo());  // "lambda" is gone
  CHECK(h.size() == 2);
}

TEST_CASE("edit history: consecutive coalescing edits of one kind are one, and saving moves the mark") {
  EditHistory h;
  for (int i = 1; i <= 5; ++i) h.record("sigma", withSigma(0.01 * i), withSigma(0.01 * (i + 1)), true);
  CHECK(h.size() == 1);
  h.record("lambda", withSigma(0.06), withSigma(0.06), true);
  h.record("sigma", withSigma(0.06), withSigma(0.08), true);  // not consecutive: an edit of its own
  CHECK(h.size() == 3);
  h.markSaved();
  CHECK(h.atSaved());
  h.record("sigma", withSigma(0.08), withSigma(0.09), true);  // changes the saved edit's result
  CHECK_FALSE(h.atSaved());
  h.undo();
  CHECK_FALSE(h.atSaved());  // sigma 0.08 was saved; the undo goes back to 0.06
  const EditHistory::Entry* e = h.undo();
  REQUIRE(e != nullptr);
  CHECK(e->what == "lambda");
  CHECK(h.size() == 1);
  CHECK(h.undo()->before.params.sigma == doctest::Approx(0.01));
}

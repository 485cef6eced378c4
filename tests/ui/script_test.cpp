// The script language: comments, quoting, errors with line numbers.
#include <doctest/doctest.h>

#include "engine/core/error.h"
#include "ui/workbench/script.h"

using namespace dismantle;
using namespace dismantle::ui;

TEST_CASE("scripts parse into commands, unknown commands and bad arity name the line") {
  const auto cmds = parseScriptText("# demo\n\nopen \"my model.obj\"\nrequire a b\r\nstyle transparent\n", "s.txt");
  REQUIRE(cmds.size() == 3);
  CHECK(cmds[0].name == "open");
  CHECK(cmds[0].args == std::vector<std::string>{"my model.obj"});
  CHECK(cmds[0].line == 3);
  CHECK(cmds[1].args == std::vector<std::string>{"a", "b"});
  CHECK(cmds[2].line == 5);
  try {
    parseScriptText("open x\nfrobnicate\n", "s.txt");
    FAIL("unknown command accepted");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == "s.txt: line 2: unknown command 'frobnicate'");
  }
  CHECK_THROWS_AS(parseScriptText("style\n", "s.txt"), InputError);
  CHECK_THROWS_AS(parseScriptText("open a b\n", "s.txt"), InputError);
  CHECK_THROWS_AS(parseScript("/nonexistent/script.txt"), InputError);
  CHECK(std::string(scriptHelp()).find("screenshot PATH") != std::string::npos);
}

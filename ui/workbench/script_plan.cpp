// The script commands that edit the plan (designate, fuse, focus, undo ...): each names parts
// the way a click does, so NAME means the focus partition's child holding that part (§4.2.2).
#include <cstdio>
#include <cstdlib>

#include "engine/core/error.h"
#include "engine/plan/action_syntax.h"
#include "ui/workbench/script_commands.h"
#include "ui/workbench/workbench.h"

namespace dismantle::ui {

bool runPlanCommand(Workbench& wb, const ScriptCommand& c) {
  const auto& a = c.args;
  if (c.name == "designate" || c.name == "undesignate" || c.name == "collapse" || c.name == "flatten" ||
      c.name == "fuse" || c.name == "fuse-like" || c.name == "fuse-suggestion" || c.name == "select-partition" || c.name == "erase" || c.name == "extended" ||
      c.name == "focus") {
    PlanSession* s = wb.planSession();
    if (!s) throw Error(c.name + ": no static information yet (preprocess first)");
    // The partition a click on the part would select: the child of the focus partition holding
    // it (§4.2.2), removed as a piece from there (§3.4.1.1).
    auto partition = [&](const std::string& name) {
      const auto p = wb.document().assembly->findPart(name);
      if (!p) throw Error("no part named '" + name + "'");
      const int x = wb.partitionInFocus(*p);
      if (x < 0) throw Error(name + " is outside the focus partition " + s->label(wb.focusPartition()));
      return x;
    };
    const std::uint64_t before = wb.planEdits();
    if (c.name == "focus") {
      if (a[0] == "parent") {
        if (wb.focusPartition() == PartitionTree::kRoot) throw Error("focus parent: the focus is P0 already");
        wb.focusParent();
      } else if (!wb.setFocus(a[0] == "root" ? PartitionTree::kRoot : partition(a[0]))) {
        throw Error("focus " + a[0] + " was refused (see the log)");
      }
      return true;
    }
    if (c.name == "designate") {
      const int x = partition(a[0]);
      const ActionText t = parseActionText(a[1]);
      if (t.type == ActionType::Extended) throw Error("designate: extended motions are not scriptable yet");
      const auto key = s->planner().findAction(x, t.type, t.vectors);
      if (!key) throw Error("designate: " + a[0] + " has no evaluated removal action " + a[1]);
      wb.designate(x, Designation{*key, t.sample, t.stop});
    } else if (c.name == "erase") {
      const int x = partition(a[0]);
      const ActionText t = parseActionText(a[1]);
      const auto key = s->planner().findAction(x, t.type, t.vectors);
      if (!key) throw Error("erase: " + a[0] + " has no evaluated removal action " + a[1]);
      wb.eraseRelation(x, *key, partition(a[2]));
    } else if (c.name == "extended") {
      std::vector<Vec3> legs;
      for (std::size_t i = 1; i < a.size(); ++i) {
        double x = 0, y = 0, z = 0;
        char tail = 0;
        if (std::sscanf(a[i].c_str(), "%lf,%lf,%lf%c", &x, &y, &z, &tail) != 3)
          throw Error("extended: leg '" + a[i] + "' is not X,Y,Z");
        legs.emplace_back(x, y, z);
      }
      wb.setExtendedMotion(partition(a[0]), legs);
      return true;  // the edit lands when the sweep is done; the next command waits for it
    } else if (c.name == "undesignate") {
      wb.clearDesignation(partition(a[0]));
    } else if (c.name == "collapse") {
      wb.collapsePartition(partition(a[0]));
    } else if (c.name == "flatten") {
      wb.flattenPartition(partition(a[0]));
    } else if (c.name == "fuse-suggestion") {
      if (a[0] == "all") {
        wb.fuseAllSuggestions();
      } else {
        const int k = std::atoi(a[0].c_str());
        if (k < 1) throw Error("fuse-suggestion K|all: K counts from 1, got '" + a[0] + "'");
        wb.fuseSuggestion(std::size_t(k - 1));
      }
    } else if (c.name == "select-partition") {
      wb.selectPartition(partition(a[0]), false);
      return true;
    } else {
      std::vector<int> ids;
      for (const std::string& n : a) ids.push_back(partition(n));
      c.name == "fuse-like" ? wb.fusePartitionsLike(ids) : wb.fusePartitions(ids);
    }
    if (wb.planEdits() == before) throw Error(c.name + " was refused (see the log)");
  } else if (c.name == "undo" || c.name == "redo") {
    const std::uint64_t before = wb.planEdits();
    c.name == "undo" ? wb.undo() : wb.redo();
    if (wb.planEdits() == before) throw Error("nothing to " + c.name);
  } else if (c.name == "plan") {
    PlanSession* s = wb.planSession();
    if (!s) throw Error("plan: no static information yet (preprocess first)");
    const bool solved = s->plan().solved;
    if (!a.empty() && a[0] != "solved" && a[0] != "unsolved") throw Error("plan solved|unsolved, got '" + a[0] + "'");
    if (!a.empty() && solved != (a[0] == "solved"))
      throw Error(std::string("the plan is ") + (solved ? "solved" : "not solved"));
  } else {
    return false;
  }
  return true;
}

}  // namespace dismantle::ui

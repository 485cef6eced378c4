// `dismantle plan FILE --require NAME… [--designate NAME=ACTION]… [--workspace W] [--json]`
// (SPEC §6): loads the static information (FILE is a static-information file, or a workspace that
// names one), applies the problem given on the command line, plans, and prints the plan.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/args.h"
#include "app/load_options_arg.h"
#include "app/static_info_cli.h"
#include "engine/core/error.h"
#include "engine/plan/action_syntax.h"
#include "engine/plan/plan_json.h"
#include "engine/plan/plan_text.h"
#include "engine/plan/planner.h"
#include "engine/plan/suggestions.h"
#include "engine/plan/tolerant_plan.h"
#include "engine/plan/workspace.h"
#include "engine/store/static_info_file.h"
#include "ui/workbench/offscreen_view.h"
#include "ui/workbench/scene_composition.h"
#include "ui/workbench/up_axis.h"

namespace dismantle::app {
namespace {

const char* kPlanHelp =
    "usage: dismantle plan FILE --require NAME [--require NAME...] [options]\n"
    "  FILE                 a static-information file (dismantle preprocess) or a workspace (.json)\n"
    "  --require NAME       a part that must be removed (repeatable)\n"
    "  --designate NAME=ACTION   the removal action to use for that part's partition (repeatable):\n"
    "                       S(+z)  S(0,0,1)  S(+z)#k       singular, optionally sample k = j*res+i\n"
    "                       D(+x,+z)  D(1,0,0,0,0,1)@k     dual (primary, secondary), optionally stop k\n"
    "                       E(0,0,5,1,0,0)                 extended: legs (0,0,5), then (1,0,0) to infinity\n"
    "                       axes are +x -x +y -y +z -z; any direction is three numbers\n"
    "  --flat-tree          ignore the file's subassemblies: start from one partition per part\n"
    "                       (and the unities) instead of the file's assembly tree\n"
    "  --fuse A,B,...       fuse the partitions holding these parts (they must be siblings)\n"
    "  --fuse-all-like A,B,...  the same, and every repeated copy of them (the same part groups\n"
    "                       shifted by one vector; JSON \"fused_like\", the template first)\n"
    "  --workspace W        start from workspace W if it exists; write the resulting problem to W\n"
    "  --model PATH         the model, when it is not where the static information says\n"
    "  --explode            add the explosion layout to the JSON: per-part offsets, as render and the\n"
    "                       workbench draw them (laid out for the iso camera of the model's up axis, or\n"
    "                       the workspace's), and that view (\"view\": up axis, camera, aspect, screen\n"
    "                       axes, spread)\n"
    "  --camera C --aspect A  with --explode: the layout for render's --camera C (iso, front, back, left,\n"
    "                       right, top, bottom) in a view A times as wide as tall (default 1.6; views up\n"
    "                       to 2:1 share one layout)\n"
    "  --tolerance T|off    steps interfering with the original meshes by more than T (model units)\n"
    "                       are infeasible; default: the tolerance the static information was made\n"
    "                       with; off: interference is reported only\n"
    "  --suggest            add the subassemblies that would leave as one where peeling stalls\n"
    "                       (JSON \"suggestions\"; the summary always lists them)\n"
    "  --auto-fuse          fuse the first suggestion of every stuck partition and plan again,\n"
    "                       until solved or nothing helps (JSON \"auto_fused\")\n"
    "  --json               print the plan as JSON (SPEC 6), else a short summary\n"
    "%s"
    "exit status: 0 solved, 4 not solved (the problems are listed), 1 bad input, 2 bad usage\n";

int partitionOfName(const Planner& p, const std::string& name) {
  const auto leaf = p.partitionByPartName(name);
  if (!leaf) throw UsageError{"no part named '" + name + "'"};
  return *leaf;
}

void applyDesignation(Planner& p, const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos) throw UsageError{"--designate needs NAME=ACTION, got '" + spec + "'"};
  const int x = partitionOfName(p, spec.substr(0, eq));
  ActionText a;
  try {
    a = parseActionText(spec.substr(eq + 1));
  } catch (const Error& e) {
    throw UsageError{e.what()};
  }
  if (a.type == ActionType::Extended) {
    p.setExtendedMotion(x, a.vectors);
    return;
  }
  const auto key = p.findAction(x, a.type, a.vectors);
  if (!key) throw Error("part " + spec.substr(0, eq) + " has no evaluated removal action " + spec.substr(eq + 1));
  p.designate(x, Designation{*key, a.sample, a.stop});
}

// Per step "interference" (model units) and "interference_with" / "interference_part" (names, or
// null), plus the tolerance and the relations added to keep every step within it.
void addInterferenceJson(nlohmann::json& j, const TolerantPlan& t, const InterferenceMeter& meter, const Assembly& as) {
  const bool off = !std::isfinite(meter.tolerance());
  j["tolerance"] = off ? nlohmann::json("off") : nlohmann::json(meter.tolerance());
  j["interference_precision"] = meter.precision();
  double worst = 0;
  for (std::size_t i = 0; i < t.interference.size() && i < j["sequence"].size(); ++i) {
    const StepInterference& x = t.interference[i];
    j["sequence"][i].update(stepInterferenceJson(x, meter.tolerance(), as));
    worst = std::max(worst, x.depth);
  }
  j["max_interference"] = worst;
  j["within_tolerance"] = t.overTolerance.empty() || off;
  nlohmann::json added = nlohmann::json::array();
  for (const AddedRelation& r : t.added)
    added.push_back({{"part", as.parts[r.part].name}, {"action", actionKeyJson(r.key)}, {"blocker", as.parts[r.blocker].name},
                     {"sample", r.sample}, {"stop", r.stop}, {"primary", r.primary}, {"interference", r.depth}});
  j["tolerance_relations"] = added;
  j["tolerance_rounds"] = t.rounds;
}

// The partitions under P0 holding the comma-separated parts of `list` (--fuse, --fuse-all-like).
std::vector<int> topPartitions(const Planner& planner, const std::string& list) {
  std::vector<int> ids;
  std::size_t at = 0;
  while (at <= list.size()) {
    const auto comma = list.find(',', at);
    const std::string name = list.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
    int x = partitionOfName(planner, name);
    while (planner.tree().node(x).parent != PartitionTree::kRoot) x = planner.tree().node(x).parent;
    ids.push_back(x);
    if (comma == std::string::npos) break;
    at = comma + 1;
  }
  return ids;
}

nlohmann::json partitionsJson(const Planner& planner, const Assembly& as, const std::vector<int>& ids) {
  nlohmann::json out = nlohmann::json::array();
  for (int x : ids) {
    nlohmann::json names = nlohmann::json::array();
    for (int q : planner.tree().node(x).parts) names.push_back(as.parts[q].name);
    out.push_back({{"partition", x}, {"parts", names}});
  }
  return out;
}

}  // namespace

int runPlan(const std::vector<std::string>& argv) {
  if (!argv.empty() && (argv[0] == "--help" || argv[0] == "-h")) {
    std::printf(kPlanHelp, kLoadOptionsHelp);
    return 0;
  }
  Args args(argv, withLoadOptions({"require", "designate", "workspace", "model", "fuse", "fuse-all-like", "tolerance", "camera", "aspect"}), {"json", "explode", "help", "suggest", "auto-fuse", "flat-tree"});
  if (args.flag("help")) {
    std::printf(kPlanHelp, kLoadOptionsHelp);
    return 0;
  }
  if (args.positionals().size() != 1) throw UsageError{"plan needs exactly one FILE"};
  std::string file = args.positionals()[0];
  std::optional<Workspace> startWs;
  if (!isStaticInfoFile(file)) {
    startWs = peekWorkspace(file);  // InputError when it is neither
    if (startWs->staticInfoFile.empty()) throw InputError(file, "the workspace names no static-information file");
    file = startWs->staticInfoFile;
  }
  const auto wsPath = args.value("workspace");
  if (!startWs && wsPath && std::filesystem::exists(*wsPath)) startWs = peekWorkspace(*wsPath);
  const StaticInfo info = readStaticInfo(file);
  const double toleranceOverride = args.tolerance("tolerance", -1);
  std::optional<std::string> model = args.value("model");
  if (!model && startWs && !startWs->modelFile.empty()) model = startWs->modelFile;
  // The command line's tessellation, else the workspace's (both absent: the defaults).
  std::optional<Tessellation> tessellation = tessellationArg(args);
  if (!tessellation && startWs) tessellation = startWs->tessellation;
  const Assembly as = loadModelFor(info, file, model, tessellation);
  Planner planner(as, info);
  if (startWs) {
    const std::string from = args.positionals()[0] == file ? *wsPath : args.positionals()[0];
    planner.setState(loadWorkspace(from, planner).state);
  }
  if (args.flag("flat-tree")) planner.collapseImported();
  for (const std::string& f : args.values("fuse")) planner.fuse(topPartitions(planner, f));
  std::vector<int> fusedLike;
  for (const std::string& f : args.values("fuse-all-like")) {
    const std::vector<int> fused = planner.fuseLike(topPartitions(planner, f));
    fusedLike.insert(fusedLike.end(), fused.begin(), fused.end());
  }
  const auto required = args.values("require");
  if (required.empty() && !startWs) throw UsageError{"plan needs at least one --require NAME"};
  for (const std::string& name : required) planner.setRequired(partitionOfName(planner, name), true);
  for (const std::string& d : args.values("designate")) applyDesignation(planner, d);

  // Steps over τ are infeasible (SPEC §3.2): the planner's information gains a blocking relation
  // for every such step until none is left (the workbench's plan session does the same).
  const InterferenceMeter meter(as, info, toleranceOverride);
  CheckedInfo checked(info);
  const int rounds = std::isfinite(meter.tolerance()) ? 32 : 1;
  TolerantPlan tolerant = planWithinTolerance(planner, checked, meter, rounds);
  // Issue 12: fuse the suggested subassemblies round by round; each new plan is held to τ again
  // (the relations found so far stay in `checked`).
  std::vector<int> autoFused;
  while (args.flag("auto-fuse") && !planner.plan().solved) {
    const std::vector<int> fused = fuseSuggestions(planner, 1);
    if (fused.empty()) break;
    autoFused.insert(autoFused.end(), fused.begin(), fused.end());
    std::vector<AddedRelation> added = std::move(tolerant.added);
    tolerant = planWithinTolerance(planner, checked, meter, rounds);
    tolerant.added.insert(tolerant.added.begin(), added.begin(), added.end());
  }
  const PlanResult& plan = planner.plan();
  if (wsPath) {
    Workspace ws;
    ws.staticInfoFile = std::filesystem::absolute(file).string();
    ws.modelFile = locateModel(info, file, model);
    ws.modelHash = info.modelHash;
    if (isTessellatedFormat(ws.modelFile)) ws.tessellation = tessellation.value_or(Tessellation{});
    ws.params = info.params;  // as preprocessing used them, so the workbench finds this information
    ws.state = planner.state();
    saveWorkspace(*wsPath, ws);
  }
  if (args.flag("json")) {
    nlohmann::json j = planJson(plan, planner.tree(), as, info.delta);
    j["file"] = file;
    addInterferenceJson(j, tolerant, meter, as);
    if (!args.flag("suggest") && !args.flag("auto-fuse")) j.erase("suggestions");
    if (args.flag("auto-fuse")) j["auto_fused"] = partitionsJson(planner, as, autoFused);
    if (!args.values("fuse-all-like").empty()) j["fused_like"] = partitionsJson(planner, as, fusedLike);
    if (args.flag("explode")) {
      // The layout every view draws (scene_composition.h: explosionOf), for the default camera of
      // the up axis the workbench and `render` would show this model with.
      const bool zUp = ui::upAxisOfView(as, startWs ? startWs->viewJson : "{}") == ui::UpAxis::Z;
      // For the view render draws with the same --camera and --width / --height as --aspect.
      const ui::ExplosionFor laidOutFor{zUp, ui::presetNamed(args.value("camera").value_or("iso")),
                                        float(args.number("aspect", 1.6))};
      const ExplosionParams params = ui::explosionParams(laidOutFor);
      const ExplosionLayout lay = planner.explosion(params);
      nlohmann::json offsets = nlohmann::json::object();
      for (std::size_t q = 0; q < lay.partOffset.size(); ++q)
        if (lay.partOffset[q].squaredNorm() > 0) offsets[as.parts[q].name] = vecJson(lay.partOffset[q]);
      const ExplosionView& v = *params.view;
      j["explosion"] = {{"part_offsets", offsets},
                        {"view",
                         {{"up_axis", zUp ? "z" : "y"},
                          {"camera", args.value("camera").value_or("iso")},
                          {"aspect", laidOutFor.laidOutWidth()},
                          {"right", vecJson(v.right)},
                          {"up", vecJson(v.up)},
                          {"spread", {v.spreadX, v.spreadY}}}}};
    }
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("%s: %s, %zu steps in %zu phases (%zu removals peeled); tolerance %g\n", file.c_str(),
                plan.solved ? "solved" : "NOT solved", plan.sequence.size(), plan.phases.size(), plan.peeledCount(),
                meter.tolerance());
    for (std::size_t i = 0; i < plan.sequence.size(); ++i) {
      const SequenceStep& s = plan.sequence[i];
      std::string names;
      for (int q : planner.tree().node(s.partition).parts) names += (names.empty() ? "" : ",") + as.parts[q].name;
      const StepInterference& x = tolerant.interference[i];
      const std::string note = x.depth > meter.tolerance() ? "  OVER TOLERANCE: passes only because of shrinking: " + interferenceText(x, as)
                               : x.depth > 0                ? "  interference " + interferenceText(x, as)
                                                            : "";
      if (!planner.tree().node(s.partition).name.empty()) names = planner.tree().node(s.partition).name + " {" + names + "}";
      std::printf("  phase %d  %-30s %s%s\n", s.phase, names.c_str(), formatAction(s.action).c_str(), note.c_str());
      for (const InseparableSet& set : plan.inseparable)
        if (set.target == s.partition) std::printf("           %s\n", inseparableSentence(set, planner.tree(), as).c_str());
    }
    for (const DissolvedPartition& d : plan.dissolved) std::printf("  %s\n", dissolvedSentence(d).c_str());
    // Issue 17: each problem leads with its sentence; the per-action table is folded under it.
    for (const Problem& pr : plan.problems) {
      std::printf("  %s\n", problemSentence(pr, planner.tree(), as).c_str());
      for (const BlockerGroup& g : groupByBlockers(pr))
        std::printf("      %s\n", blockerGroupText(g, planner.tree(), as).c_str());
    }
    for (const FusionSuggestion& sg : plan.suggestions)
      std::printf("  suggestion: %s\n", suggestionSentence(sg, planner.tree(), as).c_str());
    if (!autoFused.empty()) std::printf("  %zu subassemblies fused by --auto-fuse\n", autoFused.size());
    if (!fusedLike.empty()) std::printf("  %zu partitions fused by --fuse-all-like (the template and its copies)\n", fusedLike.size());
  }
  return plan.solved ? 0 : 4;
}

}  // namespace dismantle::app

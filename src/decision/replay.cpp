#include "replay.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <utility>

#include "nmr_deliberation/common/arguments.h"
#include "nmr_deliberation/decision/clock.h"
#include "nmr_deliberation/decision/deliberator.h"
#include "nmr_deliberation/decision/mission.h"
#include "nmr_deliberation/decision/options.h"
#include "nmr_deliberation/decision/planner.h"
#include "nmr_deliberation/decision/problem_writer.h"
#include "nmr_deliberation/decision/session_planner.h"
#include "nmr_deliberation/decision/term.h"
#include "nmr_deliberation/planning/validator.h"
#include "nmr_deliberation/reasoning/engine.h"

namespace nmr_deliberation::decision {
namespace {

using Json = nlohmann::json;

constexpr const char* kDefaultPlannerCommand =
    "ffplan -o {domain} -f {problem}";

Unexpected UsageError(const std::string& message) {
  return Unexpected(ErrorCode::kInvalidArgument, message);
}

std::string OutcomeText(const Decision& decision) {
  std::string outcome = OutcomeName(decision.outcome);
  if (decision.fallback_cause.empty()) return outcome;
  return outcome + "(" + decision.fallback_cause + ")";
}

// The first do_safe(A) of the cycle's extension: A, or "".
std::string SafetyAction(const Decision& decision) {
  for (const auto& text : decision.extension) {
    auto literal = ParseLiteral(text);
    if (literal.ok() && !literal->negated && literal->atom.name == "do_safe" &&
        literal->atom.arity() == 1) {
      return ToString(literal->atom.args[0]);
    }
  }
  return "";
}

std::string GoalsText(const Decision& decision) {
  std::vector<std::string> goals = decision.goals;
  std::sort(goals.begin(), goals.end());
  goals.erase(std::unique(goals.begin(), goals.end()), goals.end());
  return Join(goals, ", ");
}

std::optional<LiteralChange> FirstChange(const std::vector<std::string>& old,
                                         const std::vector<std::string>& now,
                                         const std::string& extension) {
  const std::set<std::string> old_set(old.begin(), old.end());
  const std::set<std::string> now_set(now.begin(), now.end());
  std::size_t added = now.size();
  std::size_t dropped = old.size();
  for (std::size_t i = 0; i < now.size() && added == now.size(); ++i) {
    if (old_set.count(now[i]) == 0) added = i;
  }
  for (std::size_t i = 0; i < old.size() && dropped == old.size(); ++i) {
    if (now_set.count(old[i]) == 0) dropped = i;
  }
  if (added == now.size() && dropped == old.size()) return std::nullopt;
  // The earlier of the two in derivation order; an addition on a tie.
  if (added < now.size() && (dropped == old.size() || added <= dropped)) {
    return LiteralChange{now[added], "added", extension, ""};
  }
  return LiteralChange{old[dropped], "dropped", extension, ""};
}

// The recorded plan steps as the planner would have answered them.
Expected<planning::Plan> RecordedPlan(const std::vector<std::string>& steps) {
  auto parsed = planning::ParsePlan(Join(steps, "\n"), "the recorded plan");
  if (!parsed.ok()) return Unexpected(parsed.error());
  planning::Plan plan;
  for (auto& action : *parsed) {
    plan.steps.push_back({std::move(action.name), std::move(action.args)});
  }
  return plan;
}

// --keep-plans: the plan the trace recorded for the cycle; the planner only
// for a cycle that recorded none.
class KeptPlanner : public Planner {
 public:
  explicit KeptPlanner(Planner& planner) : planner_(planner) {}
  void Keep(std::vector<std::string> steps) { steps_ = std::move(steps); }
  bool planned() const { return planned_; }
  Expected<planning::Plan> Solve(const std::string& problem_pddl) override {
    planned_ = steps_.empty();
    if (planned_) return planner_.Solve(problem_pddl);
    return RecordedPlan(steps_);
  }

 private:
  Planner& planner_;
  std::vector<std::string> steps_;
  bool planned_ = false;
};

std::string ExistingOr(const std::string& given, const std::string& recorded,
                       const std::string& fallback) {
  if (!given.empty()) return given;
  std::error_code error;
  if (!recorded.empty() && std::filesystem::exists(recorded, error)) {
    return recorded;
  }
  return fallback;
}

// What a trace was recorded with; every line must agree.
struct RecordedRun {
  std::string rules_hash;
  std::vector<std::string> mission_facts;
  std::optional<TraceSettings> settings;
  Mission mission;
  // The theories accepted by theory_change lines, in order.
  std::vector<std::string> theories;
};

std::vector<std::string> MissionFacts(const Decision& decision) {
  std::vector<std::string> facts;
  for (const auto& literal : decision.observations) {
    if (!IsStoreLiteral(literal)) facts.push_back(literal);
  }
  return facts;
}

std::vector<std::string> StoreLiterals(const Decision& decision) {
  std::vector<std::string> literals;
  for (const auto& literal : decision.observations) {
    if (IsStoreLiteral(literal)) literals.push_back(literal);
  }
  return literals;
}

std::string Short(const std::string& hash) { return hash.substr(0, 12); }

Expected<RecordedRun> CheckTrace(const std::vector<TraceRecord>& records,
                                 const std::string& file) {
  const TraceRecord* first = nullptr;
  for (const auto& record : records) {
    if (!record.theory_change) {
      first = &record;
      break;
    }
  }
  if (first == nullptr) {
    return Unexpected(ErrorCode::kSemantic,
                      file + ": the trace holds no cycle");
  }
  RecordedRun run;
  run.rules_hash = first->decision.rules_hash;
  run.mission_facts = MissionFacts(first->decision);
  run.settings = first->settings;
  // The theory in force: the first cycle's, then each accepted change's.
  std::string in_force = run.rules_hash;
  int changed_at = 0;
  for (const auto& record : records) {
    const std::string where = file + ":" + std::to_string(record.line) + ": ";
    if (record.theory_change) {
      if (record.theory_change->ok) {
        in_force = record.theory_change->new_hash;
        changed_at = record.line;
        run.theories.push_back(in_force);
      }
      continue;
    }
    if (record.decision.rules_hash != in_force) {
      return Unexpected(
          ErrorCode::kSemantic,
          where + "cycle " + std::to_string(record.decision.cycle) +
              " was decided by the theory with rules_hash " +
              record.decision.rules_hash + ", but " +
              (changed_at == 0
                   ? "line " + std::to_string(first->line) + "'s was " +
                         in_force
                   : "the theory change of line " + std::to_string(changed_at) +
                         " put " + in_force + " in force") +
              " and no theory_change line between says so: the trace "
              "holds the cycles of two runs appended to one file; a replay "
              "compares each cycle with the decision of the theory "
              "recorded for it: split the file");
    }
    if (MissionFacts(record.decision) != run.mission_facts) {
      return Unexpected(ErrorCode::kSemantic,
                        where +
                            "the mission facts of W_obs differ from "
                            "those of line " +
                            std::to_string(first->line) +
                            ": the trace holds two missions; split the file");
    }
  }
  auto mission = MissionFromFacts(run.mission_facts);
  if (!mission.ok()) {
    return Unexpected(ErrorCode::kSemantic, file + ":" +
                                                std::to_string(first->line) +
                                                ": " + mission.error().message);
  }
  run.mission = std::move(mission).value();
  return run;
}

bool SameChange(const CycleDifference& a, const CycleDifference& b) {
  auto same_fields = [](const FieldChange& x, const FieldChange& y) {
    return x.field == y.field && x.recorded == y.recorded &&
           x.replayed == y.replayed;
  };
  auto same_literal = [](const std::optional<LiteralChange>& x,
                         const std::optional<LiteralChange>& y) {
    if (!x || !y) return !x && !y;
    return x->literal == y->literal && x->change == y->change &&
           x->extension == y->extension && x->explanation == y->explanation;
  };
  return std::equal(a.changes.begin(), a.changes.end(), b.changes.begin(),
                    b.changes.end(), same_fields) &&
         a.recorded_reason == b.recorded_reason &&
         a.replayed_reason == b.replayed_reason &&
         same_literal(a.first_literal, b.first_literal) &&
         a.decisive_literal == b.decisive_literal;
}

// One block per run of differing cycles on consecutive lines that differ
// alike (the decisive literal's derivation may differ in data values: the
// first cycle's is shown).
void PrintText(const std::string& header,
               const std::vector<CycleDifference>& diffs, std::size_t cycles,
               std::ostream& out) {
  out << header;
  for (std::size_t i = 0; i < diffs.size();) {
    const CycleDifference& diff = diffs[i];
    std::size_t last = i;
    while (last + 1 < diffs.size() &&
           diffs[last + 1].line == diffs[last].line + 1 &&
           SameChange(diffs[last + 1], diff)) {
      ++last;
    }
    if (last == i) {
      out << "\ncycle " << diff.cycle << " (line " << diff.line << ", t "
          << FormatNumber(diff.stamp) << " s):\n";
    } else {
      out << "\ncycles " << diff.cycle << "-" << diffs[last].cycle << " ("
          << last - i + 1 << " cycles, lines " << diff.line << "-"
          << diffs[last].line << ", t " << FormatNumber(diff.stamp) << "-"
          << FormatNumber(diffs[last].stamp) << " s), each:\n";
    }
    for (const auto& change : diff.changes) {
      out << "  " << change.field << ": "
          << (change.recorded.empty() ? "none" : change.recorded) << " -> "
          << (change.replayed.empty() ? "none" : change.replayed) << "\n";
    }
    out << "  recorded reason: " << diff.recorded_reason << "\n"
        << "  replayed reason: " << diff.replayed_reason << "\n";
    if (diff.first_literal) {
      const LiteralChange& first = *diff.first_literal;
      out << "  first literal that differs: " << first.literal << " ("
          << (first.change == "added" ? "derived now, not recorded"
                                      : "recorded, not derived now")
          << ", in the " << first.extension << ")\n";
      std::istringstream lines(first.explanation);
      std::string line;
      while (std::getline(lines, line)) out << "    " << line << "\n";
    }
    if (!diff.decisive_literal.empty() &&
        (!diff.first_literal ||
         diff.decisive_literal != diff.first_literal->literal)) {
      out << "  the replayed rules on " << diff.decisive_literal;
      if (last > i) out << " in cycle " << diff.cycle;
      out << ":\n";
      std::istringstream lines(diff.decisive_explanation);
      std::string line;
      while (std::getline(lines, line)) out << "    " << line << "\n";
    }
    i = last + 1;
  }
  out << "\n" << diffs.size() << " of " << cycles << " cycles differ\n";
}

Json ToJsonDiff(const CycleDifference& diff) {
  Json item;
  item["line"] = diff.line;
  item["cycle"] = diff.cycle;
  item["stamp"] = diff.stamp;
  Json changes = Json::object();
  for (const auto& change : diff.changes) {
    changes[change.field] = {{"recorded", change.recorded},
                             {"replayed", change.replayed}};
  }
  item["changes"] = changes;
  item["recorded_reason"] = diff.recorded_reason;
  item["replayed_reason"] = diff.replayed_reason;
  if (diff.first_literal) {
    item["first_literal"] = {{"literal", diff.first_literal->literal},
                             {"change", diff.first_literal->change},
                             {"extension", diff.first_literal->extension},
                             {"explanation", diff.first_literal->explanation}};
  } else {
    item["first_literal"] = nullptr;
  }
  if (diff.decisive_literal.empty()) {
    item["decisive_literal"] = nullptr;
  } else {
    item["decisive_literal"] = {{"literal", diff.decisive_literal},
                                {"explanation", diff.decisive_explanation}};
  }
  return item;
}

// The literal a cycle added to W_obs for its action's extension:
// decision_failure(Cause) for a fallback, next_action(A) for a verified
// first step; "" when that extension is the cycle's own (safety).
std::string AddedLiteral(const Decision& decision) {
  if (!decision.fallback_cause.empty()) {
    return "decision_failure(" + decision.fallback_cause + ")";
  }
  auto plan = RecordedPlan(decision.plan);
  if (!plan.ok() || plan->steps.empty()) return "";
  return "next_action(" +
         FormatCompound(plan->steps[0].action, plan->steps[0].args) + ")";
}

}  // namespace

Expected<ReplayOptions> ParseReplayArguments(
    const std::vector<std::string>& args) {
  ReplayOptions options;
  auto traces = ArgumentParser()
                    .Flag("--json", &options.json)
                    .Flag("--keep-plans", &options.keep_plans)
                    .Flag("--help", &options.help, "-h")
                    .Value("--rules", &options.rules_dir)
                    .Value("--nmr-dir", &options.nmr_dir)
                    .Value("--domain", &options.domain)
                    .Value("--ffplan", &options.ffplan)
                    .Parse(args);
  if (!traces) return Unexpected(traces.error());
  if (options.help) return options;
  if (traces->empty()) return UsageError("no trace file given");
  if (traces->size() > 1) {
    return UsageError("one trace file, not " + std::to_string(traces->size()));
  }
  options.trace = traces->front();
  return options;
}

std::string ReplayUsage(std::string_view program) {
  std::ostringstream out;
  out << "usage: " << program
      << " [--rules DIR] [--keep-plans] [--json] [--domain FILE]\n"
         "       [--ffplan PATH] [--nmr-dir DIR] TRACE.jsonl\n"
         "Runs every cycle of the decision node's trace again from its\n"
         "recorded W_obs with the rule files of DIR (default: the recorded\n"
         "~rules_dir, else the package's rules/auv) and prints the cycles\n"
         "whose outcome, action, safety action or goals differ, with the\n"
         "recorded and the replayed reason and the first literal that\n"
         "differs. Planning runs again with the recorded planner settings.\n"
         "  --keep-plans   take each cycle's plan from the trace instead\n"
         "  --json         print one JSON object instead of text\n"
         "  --domain FILE  the PDDL domain (default: the recorded ~domain)\n"
         "  --ffplan PATH  the ffplan the planner command's 'ffplan' is\n"
         "  --nmr-dir DIR  the engine's Prolog modules (rules/nmr)\n"
         "A bag of ~decision messages: scripts/bag_to_trace BAG first.\n"
         "Exit codes: 0 no cycle differs, 1 some cycle differs, 2 usage,\n"
         "3 the trace, rules, domain or planner do not load, 4 engine error.\n";
  return out.str();
}

bool IsStoreLiteral(const std::string& text) {
  auto literal = ParseLiteral(text);
  if (!literal.ok() || literal->negated) return false;
  const std::string& name = literal->atom.name;
  const std::size_t arity = literal->atom.arity();
  return (name == "resource" && arity == 2) ||
         (name == "data" && (arity == 2 || arity == 4)) ||
         (name == "was" && arity == 2) || (name == "skill" && arity == 2) ||
         (name == "succeeded" && arity == 1) ||
         (name == "failed" && arity == 1);
}

std::vector<FieldChange> CompareDecisions(const Decision& recorded,
                                          const Decision& replayed) {
  std::vector<FieldChange> changes;
  auto compare = [&](const char* field, const std::string& old,
                     const std::string& now) {
    if (old != now) changes.push_back({field, old, now});
  };
  compare("outcome", OutcomeText(recorded), OutcomeText(replayed));
  compare("action", ActionTerm(recorded), ActionTerm(replayed));
  compare("safety_action", SafetyAction(recorded), SafetyAction(replayed));
  compare("goals", GoalsText(recorded), GoalsText(replayed));
  return changes;
}

std::string DecisiveLiteral(const Decision& recorded,
                            const Decision& replayed) {
  const std::string old_safety = SafetyAction(recorded);
  const std::string new_safety = SafetyAction(replayed);
  if (old_safety != new_safety) {
    return "do_safe(" + (new_safety.empty() ? old_safety : new_safety) + ")";
  }
  auto first_missing = [](const std::vector<std::string>& from,
                          const std::vector<std::string>& in) {
    for (const auto& goal : from) {
      if (std::find(in.begin(), in.end(), goal) == in.end()) return goal;
    }
    return std::string();
  };
  std::string goal = first_missing(replayed.goals, recorded.goals);
  if (goal.empty()) goal = first_missing(recorded.goals, replayed.goals);
  return goal.empty() ? "" : "goal(" + goal + ")";
}

// Cognitive complexity 68: the set-up and the comparison of each cycle in one
// function.
// NOLINTNEXTLINE(readability-function-cognitive-complexity)
int RunReplay(const ReplayOptions& options, const std::string& nmr_default,
              const std::string& rules_default,
              const std::string& domain_default,
              const std::string& ffplan_default, std::ostream& out,
              std::ostream& err) {
  auto bad = [&](const std::string& message) {
    err << "nmr_replay: " << message << "\n";
    return static_cast<int>(ReplayExit::kBadInput);
  };
  if (std::ifstream probe(options.trace); probe) {
    char magic[8] = {};
    probe.read(magic, sizeof magic);
    if (std::string(magic, static_cast<std::size_t>(probe.gcount())) ==
        "#ROSBAG ") {
      return bad(options.trace +
                 ": a rosbag, not a trace: scripts/bag_to_trace " +
                 options.trace +
                 " > trace.jsonl writes its Decision "
                 "messages as one");
    }
  }
  auto records = ReadTrace(options.trace);
  if (!records.ok()) return bad(records.error().message);
  auto run = CheckTrace(*records, options.trace);
  if (!run.ok()) return bad(run.error().message);
  const TraceSettings recorded = run->settings.value_or(TraceSettings{});

  const std::string rules_dir =
      ExistingOr(options.rules_dir, recorded.rules_dir, rules_default);
  const std::string domain =
      ExistingOr(options.domain, recorded.domain, domain_default);
  const std::string nmr_dir =
      options.nmr_dir.empty() ? nmr_default : options.nmr_dir;
  const std::string ffplan =
      options.ffplan.empty() ? ffplan_default : options.ffplan;
  const std::string command = recorded.planner_command.empty()
                                  ? kDefaultPlannerCommand
                                  : recorded.planner_command;
  const double timeout_s = run->settings ? recorded.planner_timeout_s : 1.0;

  auto engine = reasoning::Engine::Create(reasoning::EngineOptions{nmr_dir});
  if (!engine.ok()) {
    err << "nmr_replay: the reasoning engine does not start (" << nmr_dir
        << "): " << ToString(engine.error()) << "\n";
    return static_cast<int>(ReplayExit::kFailed);
  }
  auto files = RuleFiles(rules_dir);
  if (!files.ok()) return bad("--rules: " + files.error().message);
  if (files->empty())
    return bad("--rules: " + rules_dir + " holds no .pl file");
  auto theory = (*engine)->LoadTheory(*files);
  if (!theory.ok()) {
    return bad("the rules of " + rules_dir +
               " do not load: " + ToString(theory.error()));
  }
  auto writer = ProblemWriter::FromDomainFile(domain, run->mission.Objects());
  if (!writer.ok()) return bad("the domain: " + writer.error().message);
  const std::vector<std::string> argv = SplitCommand(command, ffplan);
  auto mode = ResolvePlannerMode(recorded.planner_mode, argv, ffplan);
  if (!mode.ok()) return bad("the recorded planner: " + mode.error().message);
  const auto timeout = std::chrono::milliseconds(
      static_cast<long>(std::llround(timeout_s * 1000)));
  const std::unique_ptr<Planner> planner =
      MakePlanner(*mode, argv, domain, timeout);
  KeptPlanner kept(*planner);
  Planner& used = options.keep_plans ? static_cast<Planner&>(kept) : *planner;

  SteadyClock clock;
  DeliberatorOptions cycle_options;
  cycle_options.max_observation_age = recorded.max_observation_age_s;
  cycle_options.rules_hash = theory->hash;
  Deliberator deliberator(cycle_options, run->mission, *writer, **engine, used,
                          clock);

  std::vector<CycleDifference> diffs;
  std::size_t planned_cycles = 0;
  std::size_t cycles = 0;
  for (const auto& record : *records) {
    if (record.theory_change) continue;
    ++cycles;
    const Decision& old = record.decision;
    const std::vector<std::string> store = StoreLiterals(old);
    kept.Keep(old.plan);
    const Decision now = deliberator.Replay(old.cycle, old.stamp, store);
    if (options.keep_plans && kept.planned() && !now.plan.empty()) {
      ++planned_cycles;
    }
    auto changes = CompareDecisions(old, now);
    if (changes.empty()) continue;
    CycleDifference diff;
    diff.line = record.line;
    diff.cycle = old.cycle;
    diff.stamp = old.stamp;
    diff.changes = std::move(changes);
    diff.recorded_reason = old.reason;
    diff.replayed_reason = now.reason;
    diff.first_literal = FirstChange(old.extension, now.extension, "extension");
    if (diff.first_literal) {
      auto explained = deliberator.Explain(diff.first_literal->literal);
      diff.first_literal->explanation =
          explained.ok() ? explained->text
                         : "not explained: " + ToString(explained.error());
    } else if (const std::string added = AddedLiteral(old); !added.empty()) {
      // The recorded action's extension against the replayed rules' one
      // for the same W_obs and the same added literal.
      std::vector<std::string> observations;
      if (!old.inconsistent) observations = store;
      observations.push_back(added);
      auto set = (*engine)->SetObservations(observations);
      auto result =
          set.ok()
              ? (*engine)->ComputeExtension()
              : Expected<reasoning::ExtensionResult>(Unexpected(set.error()));
      if (result.ok() && !result->inconsistency) {
        diff.first_literal =
            FirstChange(old.action_extension, result->extension.literals,
                        "extension with " + added);
      }
      if (diff.first_literal) {
        auto explained =
            deliberator.ExplainWith(diff.first_literal->literal, {added});
        diff.first_literal->explanation =
            explained.ok() ? explained->text
                           : "not explained: " + ToString(explained.error());
      }
    }
    diff.decisive_literal = DecisiveLiteral(old, now);
    if (!diff.decisive_literal.empty()) {
      auto explained = deliberator.Explain(diff.decisive_literal);
      diff.decisive_explanation =
          explained.ok()
              ? (explained->holds ? "" : "not derived: ") + explained->text
              : "not explained: " + ToString(explained.error());
    }
    diffs.push_back(std::move(diff));
  }

  const bool same_theory = theory->hash == run->rules_hash;
  std::ostringstream header;
  header << "trace " << options.trace << ": " << cycles
         << " cycles, decided by the theory " << Short(run->rules_hash);
  for (const auto& hash : run->theories) header << " then " << Short(hash);
  if (!run->theories.empty()) header << " (reloaded in the run)";
  header << "\nreplayed with " << rules_dir << " (theory "
         << Short(theory->hash) << (same_theory ? ", the same" : ", another")
         << ")"
         << (options.keep_plans ? ", the recorded plans"
                                : ", planning with '" + command + "' (" +
                                      PlannerModeName(*mode) + ", timeout " +
                                      FormatNumber(timeout_s) + " s)")
         << ", domain " << domain << "\n"
         << "compared per cycle: outcome (with the fallback cause), action, "
            "safety action (the extension's first do_safe), goals\n";
  if (!run->settings) {
    header << "note: the trace records no settings (written before they "
              "were recorded): the default planner settings are used\n";
  }
  if (options.keep_plans && planned_cycles > 0) {
    header << "note: " << planned_cycles
           << " cycles needed a plan the trace does not hold: planned\n";
  }
  if (options.json) {
    Json report;
    report["trace"] = options.trace;
    report["cycles"] = cycles;
    report["recorded_theories"] = run->theories;
    report["recorded_rules_hash"] = run->rules_hash;
    report["rules_dir"] = rules_dir;
    report["rules_hash"] = theory->hash;
    report["keep_plans"] = options.keep_plans;
    report["compared"] = {"outcome", "action", "safety_action", "goals"};
    Json list = Json::array();
    for (const auto& diff : diffs) list.push_back(ToJsonDiff(diff));
    report["differences"] = list;
    out << report.dump(2) << "\n";
  } else {
    PrintText(header.str(), diffs, cycles, out);
  }
  return static_cast<int>(diffs.empty() ? ReplayExit::kSame
                                        : ReplayExit::kDiffers);
}

}  // namespace nmr_deliberation::decision

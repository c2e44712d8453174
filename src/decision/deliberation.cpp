#include "nmr_deliberation/decision/deliberation.h"

#include <chrono>
#include <cmath>
#include <set>
#include <utility>

#include "nmr_deliberation/contract/contract.h"
#include "nmr_deliberation/decision/mission.h"
#include "nmr_deliberation/decision/problem_writer.h"
#include "nmr_deliberation/decision/session_planner.h"

namespace nmr_deliberation::decision {
namespace {

Unexpected Named(const std::string& parameter, const Error& error,
                 const std::string& what = "") {
  return Unexpected(error.code, parameter + ": " + what + error.message);
}

std::chrono::milliseconds Milliseconds(double seconds) {
  return std::chrono::milliseconds(
      static_cast<long>(std::llround(seconds * 1000)));
}

}  // namespace

Expected<std::unique_ptr<Deliberation>> CreateDeliberation(
    const Options& options, const DeliberationTools& tools) {
  auto built = std::make_unique<Deliberation>();
  auto engine =
      reasoning::Engine::Create(reasoning::EngineOptions{options.nmr_dir});
  if (!engine.ok()) {
    return Unexpected(engine.error().code,
                      "~nmr_dir: the reasoning engine does not start: " +
                          ToString(engine.error()));
  }
  built->engine = std::move(engine).value();
  // The theory in force is always a private copy of the folder's files, so
  // that a rollback can return to it whatever happens to the files.
  built->live = std::make_unique<LiveTheory>(LiveTheoryOptions{
      tools.nmr_eval, options.nmr_dir, tools.nmr_lint, options.contract,
      options.domain, Milliseconds(options.reload_timeout_s)});
  auto snapshot = built->live->Snapshot(options.rules_dir);
  if (!snapshot.ok()) return Named("~rules_dir", snapshot.error());
  auto theory =
      built->live->Install(*built->engine, std::move(snapshot).value());
  if (!theory.ok()) {
    return Unexpected(
        theory.error().code,
        "~rules_dir: the theory does not load: " + ToString(theory.error()));
  }
  built->theory = std::move(theory).value();
  auto mission = LoadMission(options.mission);
  if (!mission.ok()) return Named("~mission", mission.error());
  auto writer =
      ProblemWriter::FromDomainFile(options.domain, mission->Objects());
  if (!writer.ok()) return Named("~domain", writer.error());
  auto known = LoadKnownResources(options.contract, mission->Objects());
  if (!known.ok()) return Named("~contract", known.error());
  if (!options.trace_file.empty()) {
    TraceSettings recorded;
    recorded.rules_dir = options.rules_dir;
    recorded.domain = options.domain;
    recorded.mission = options.mission;
    recorded.planner_command = options.planner_command;
    recorded.planner_mode = PlannerModeName(options.planner_mode);
    recorded.planner_timeout_s = options.planner_timeout_s;
    recorded.max_observation_age_s = options.max_observation_age_s;
    auto opened = TraceWriter::Open(
        options.trace_file, recorded,
        static_cast<std::uint64_t>(std::llround(options.trace_max_mb * 1e6)));
    if (!opened.ok()) return Named("~trace_file", opened.error());
    built->trace = std::move(opened).value();
  }
  // "session": ffplan_serve kept running, one problem per cycle; "process":
  // a process per cycle.
  built->planner =
      MakePlanner(options.planner_mode, options.planner_argv, options.domain,
                  Milliseconds(options.planner_timeout_s));
  built->clock = std::make_unique<SteadyClock>();
  DeliberatorOptions cycle_options;
  cycle_options.max_observation_age = options.max_observation_age_s;
  cycle_options.status_timeout = options.status_timeout_s;
  cycle_options.status_timeout_wall = options.status_timeout_wall_s;
  cycle_options.rules_hash = built->theory.hash;
  built->deliberator = std::make_unique<Deliberator>(
      cycle_options, std::move(mission).value(), std::move(writer).value(),
      *built->engine, *built->planner, *built->clock);
  built->deliberator->observations().SetKnownResources(
      std::move(known).value());
  return built;
}

Expected<KnownResources> LoadKnownResources(
    const std::string& contract_file,
    const std::vector<std::string>& waypoints) {
  KnownResources known;
  if (contract_file.empty()) return known;
  auto contract = contract::LoadContract(contract_file);
  if (!contract.ok()) return Unexpected(contract.error());
  for (const contract::Resource& resource : contract->resources) {
    std::set<std::string>& states = known.states[resource.name];
    states.insert(resource.states.begin(), resource.states.end());
    if (resource.waypoints) states.insert(KnownResources::kAnyWaypoint);
  }
  known.waypoints.insert(waypoints.begin(), waypoints.end());
  return known;
}

}  // namespace nmr_deliberation::decision

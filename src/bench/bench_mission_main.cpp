// nmr_bench_mission: the decision cycle of the node on a simulated mission,
// one CSV row per cycle (a benchmark, not a test).
//
//   nmr_bench_mission --mission FILE [--scenario FILE] [--vehicle FILE]
//       [--rules-dir DIR] [--nmr-dir DIR] [--domain FILE] --ffplan PATH
//       [--point NAME] [--max-cycles N] [--after-complete N]
//       [--planner-timeout S] [--planner-mode session|process] [--out FILE]
//
// Wiring as src/node/decision_node.cpp: engine, theory, mission, problem
// writer, the planner `ffplan -o {domain} -f {problem}` chosen as the node
// chooses it (~planner_mode: by default ffplan_serve kept running, with
// `process` a fresh ffplan per cycle), the Deliberator. The simulated AUV
// (nmr_sim, in-process) advances by 0.05 s steps as auv_sim_node does; its
// statuses go to the store at every step, its resources and data every 0.2 s,
// both stamped with simulated time; the Deliberator cycles every 1 s of
// simulated time and its triggers go back to the simulator. The run stops
// `--after-complete` cycles after the first mission_complete cycle, or at
// --max-cycles.
//
// Columns: point, cycle, sim_time, outcome, action, extension_ms,
// planning_ms, verification_ms, fallback_ms, total_ms (the Decision's wall
// times), extension_cpu_ms, planning_cpu_ms (this process plus the reaped
// planner), verification_cpu_ms, total_cpu_ms, planner_child_cpu_ms,
// inferences. A CPU column is empty when the cycle has no such stage. A
// planner kept running is not reaped per cycle: in session mode
// planner_child_cpu_ms is 0 and planning_cpu_ms counts this process only.
#include <sys/resource.h>
#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "nmr_deliberation/common/arguments.h"
#include "nmr_deliberation/decision/clock.h"
#include "nmr_deliberation/decision/deliberator.h"
#include "nmr_deliberation/decision/mission.h"
#include "nmr_deliberation/decision/options.h"
#include "nmr_deliberation/decision/planner.h"
#include "nmr_deliberation/decision/problem_writer.h"
#include "nmr_deliberation/decision/session_planner.h"
#include "nmr_deliberation/reasoning/engine.h"
#include "nmr_deliberation/sim/auv_simulator.h"
#include "nmr_deliberation/sim/mission.h"
#include "nmr_deliberation/sim/scenario.h"
#include "nmr_deliberation/sim/vehicle_config.h"

namespace nmr_deliberation::bench {
namespace {

constexpr double kCyclePeriod = 1.0;    // s, the node's ~rate of 1 Hz
constexpr double kSimStep = 0.05;       // s, auv_sim_node's ~step
constexpr double kPublishPeriod = 0.2;  // s, auv_sim_node's ~publish_period

double TimespecMs(const timespec& t) {
  return static_cast<double>(t.tv_sec) * 1e3 +
         static_cast<double>(t.tv_nsec) * 1e-6;
}

// CPU time of this process (all its threads), ms.
double ProcessCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return TimespecMs(t);
}

// CPU time (user + system) of the reaped children, ms.
double ChildrenCpuMs() {
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  auto ms = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) * 1e3 +
           static_cast<double>(t.tv_usec) * 1e-3;
  };
  return ms(usage.ru_utime) + ms(usage.ru_stime);
}

// The steady clock the node uses; each reading also samples this process's
// CPU time, so that a stage's CPU time is the difference between the two
// readings that bound its wall time.
class SamplingClock : public decision::Clock {
 public:
  struct Sample {
    double wall_ms;
    double cpu_ms;
  };
  double NowMs() override {
    const double wall = steady_.NowMs();
    samples_.push_back({wall, ProcessCpuMs()});
    return wall;
  }
  std::vector<Sample> Take() { return std::exchange(samples_, {}); }

 private:
  decision::SteadyClock steady_;
  std::vector<Sample> samples_;
};

// The node's planner, with the CPU time of the call (this process) and of
// the planner processes it reaped.
class MeasuredPlanner : public decision::Planner {
 public:
  explicit MeasuredPlanner(decision::Planner& inner) : inner_(inner) {}
  Expected<planning::Plan> Solve(const std::string& problem_pddl) override {
    const double children = ChildrenCpuMs();
    auto plan = inner_.Solve(problem_pddl);
    child_cpu_ms_ += ChildrenCpuMs() - children;
    ++calls_;
    return plan;
  }
  // Child CPU and call count since the last Take.
  std::pair<double, int> Take() {
    auto result = std::make_pair(child_cpu_ms_, calls_);
    child_cpu_ms_ = 0.0;
    calls_ = 0;
    return result;
  }

 private:
  decision::Planner& inner_;
  double child_cpu_ms_ = 0.0;
  int calls_ = 0;
};

struct Args {
  std::string mission;
  std::string scenario;
  std::string vehicle;
  std::string rules_dir;
  std::string nmr_dir;
  std::string domain;
  std::string ffplan;
  std::string point = "mission";
  std::string out;
  int max_cycles = 2000;
  int after_complete = 1;
  double planner_timeout_s = 1.0;
  std::string planner_mode;  // "" = the node's default
};

void Usage(std::ostream& out) {
  out << "usage: nmr_bench_mission --mission FILE --ffplan PATH "
         "[--scenario FILE] [--vehicle FILE] [--rules-dir DIR] [--nmr-dir "
         "DIR] [--domain FILE] [--point NAME] [--max-cycles N] "
         "[--after-complete N] [--planner-timeout S] [--planner-mode "
         "session|process] [--out FILE]\n";
}

std::optional<Args> ParseArgs(int argc, char** argv) {
  Args args;
#ifdef NMR_SOURCE_DIR
  const std::string source = NMR_SOURCE_DIR;
  args.vehicle = source + "/config/auv_sim.yaml";
  args.rules_dir = source + "/rules/auv";
  args.nmr_dir = source + "/rules/nmr";
  args.domain = source + "/pddl/auv_domain.pddl";
#endif
  bool help = false;
  auto parsed = ArgumentParser()
                    .Flag("--help", &help, "-h")
                    .Value("--mission", &args.mission)
                    .Value("--scenario", &args.scenario)
                    .Value("--vehicle", &args.vehicle)
                    .Value("--rules-dir", &args.rules_dir)
                    .Value("--nmr-dir", &args.nmr_dir)
                    .Value("--domain", &args.domain)
                    .Value("--ffplan", &args.ffplan)
                    .Value("--point", &args.point)
                    .Value("--out", &args.out)
                    .Integer("--max-cycles", &args.max_cycles)
                    .Integer("--after-complete", &args.after_complete)
                    .Number("--planner-timeout", &args.planner_timeout_s)
                    .Value("--planner-mode", &args.planner_mode)
                    .ParseOptionsOnly(argc, argv);
  if (help) {
    Usage(std::cout);
    std::exit(0);
  }
  if (!parsed) {
    std::cerr << "nmr_bench_mission: " << parsed.error().message << "\n";
    return std::nullopt;
  }
  if (args.mission.empty() || args.ffplan.empty() || args.max_cycles < 1 ||
      args.after_complete < 1 || !(args.planner_timeout_s > 0.0)) {
    Usage(std::cerr);
    return std::nullopt;
  }
  return args;
}

decision::SkillState ToStoreState(sim::SkillStatus status) {
  switch (status) {
    case sim::SkillStatus::kRunning:
      return decision::SkillState::kRunning;
    case sim::SkillStatus::kSuccess:
      return decision::SkillState::kSuccess;
    case sim::SkillStatus::kFailure:
      return decision::SkillState::kFailure;
    case sim::SkillStatus::kInterrupted:
      return decision::SkillState::kInterrupted;
  }
  return decision::SkillState::kFailure;
}

// What the decision node receives while auv_sim_node steps once.
void StepAndFeed(sim::AuvSimulator& simulator,
                 decision::ObservationStore& store, double& next_publish,
                 bool& was_silent) {
  simulator.Step(kSimStep);
  const bool silent = simulator.silent();
  for (const sim::SkillStatusEvent& event : simulator.TakeStatusEvents()) {
    if (!silent) {
      store.UpdateSkillStatus(
          event.call.id, decision::SkillCall{event.call.name, event.call.args},
          ToStoreState(event.status), event.reason);
    }
  }
  was_silent = silent;
  const double now = simulator.time();
  if (now + 1e-9 >= next_publish) {
    if (!silent) {
      for (const auto& [name, state] : simulator.ResourceStates()) {
        store.UpdateResource(name, state, now);
      }
      for (const sim::DataReading& reading : simulator.Data()) {
        store.UpdateDatum(reading.name, reading.values, now);
      }
      // The current execution's status, repeated every period.
      if (const auto& event = simulator.latest_status()) {
        store.UpdateSkillStatus(
            event->call.id,
            decision::SkillCall{event->call.name, event->call.args},
            ToStoreState(event->status), event->reason);
      }
    }
    while (next_publish <= now + 1e-9) next_publish += kPublishPeriod;
  }
}

std::string Csv(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

std::string Number(double value) {
  if (!std::isfinite(value)) return "";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4f", value);
  return buffer;
}

int Fail(const std::string& what) {
  std::cerr << "nmr_bench_mission: " << what << "\n";
  return 1;
}

int Run(const Args& args) {
  auto engine =
      reasoning::Engine::Create(reasoning::EngineOptions{args.nmr_dir});
  if (!engine.ok()) return Fail("engine: " + ToString(engine.error()));
  auto files = decision::RuleFiles(args.rules_dir);
  if (!files.ok()) return Fail("rules: " + files.error().message);
  auto theory = (*engine)->LoadTheory(*files);
  if (!theory.ok()) return Fail("theory: " + ToString(theory.error()));
  auto mission = decision::LoadMission(args.mission);
  if (!mission.ok()) return Fail(mission.error().message);
  auto writer =
      decision::ProblemWriter::FromDomainFile(args.domain, mission->Objects());
  if (!writer.ok()) return Fail(writer.error().message);

  auto sim_mission = sim::LoadMission(args.mission);
  if (!sim_mission) return Fail(ToString(sim_mission.error()));
  auto vehicle = sim::LoadVehicleConfig(args.vehicle);
  if (!vehicle) return Fail(ToString(vehicle.error()));
  sim::Scenario scenario;
  if (!args.scenario.empty()) {
    auto loaded = sim::LoadScenario(args.scenario);
    if (!loaded) return Fail(ToString(loaded.error()));
    scenario = std::move(loaded).value();
  }
  auto simulator = sim::AuvSimulator::Create(std::move(sim_mission).value(),
                                             *vehicle, scenario);
  if (!simulator) return Fail(ToString(simulator.error()));

  const std::vector<std::string> planner_argv = {args.ffplan, "-o", "{domain}",
                                                 "-f", "{problem}"};
  auto mode = decision::ResolvePlannerMode(args.planner_mode, planner_argv,
                                           args.ffplan);
  if (!mode.ok()) return Fail(mode.error().message);
  std::cerr << "nmr_bench_mission: planner mode "
            << decision::PlannerModeName(*mode) << "\n";
  const std::unique_ptr<decision::Planner> node_planner = decision::MakePlanner(
      *mode, planner_argv, args.domain,
      std::chrono::milliseconds(
          static_cast<long>(std::llround(args.planner_timeout_s * 1000))));
  MeasuredPlanner planner(*node_planner);
  SamplingClock clock;
  decision::DeliberatorOptions cycle_options;
  cycle_options.max_observation_age = 3.0;
  cycle_options.rules_hash = theory->hash;
  decision::Deliberator deliberator(cycle_options, *mission, *writer, **engine,
                                    planner, clock);

  std::ofstream file;
  if (!args.out.empty()) {
    file.open(args.out);
    if (!file) return Fail("cannot write " + args.out);
  }
  std::ostream& out = args.out.empty() ? std::cout : file;
  out << "point,cycle,sim_time,outcome,action,extension_ms,planning_ms,"
         "verification_ms,fallback_ms,total_ms,extension_cpu_ms,"
         "planning_cpu_ms,verification_cpu_ms,total_cpu_ms,"
         "planner_child_cpu_ms,inferences\n";

  const double nan = std::nan("");
  double next_publish = 0.0;
  bool was_silent = false;
  int complete_cycles = 0;
  for (int cycle = 1; cycle <= args.max_cycles; ++cycle) {
    const double until = cycle * kCyclePeriod;
    while (simulator->time() + 1e-9 < until) {
      StepAndFeed(*simulator, deliberator.observations(), next_publish,
                  was_silent);
    }
    clock.Take();
    planner.Take();
    const double children_before = ChildrenCpuMs();
    const decision::Decision d = deliberator.Cycle(simulator->time());
    const double children = ChildrenCpuMs() - children_before;
    const std::vector<SamplingClock::Sample> samples = clock.Take();
    const auto [planner_child, planner_calls] = planner.Take();
    if (d.trigger_id != 0) {
      simulator->Trigger(sim::SkillCall{d.trigger_id, d.action, d.action_args});
    }

    // The stages' clock readings, in the order Deliberator::Cycle takes them:
    // start, after the extension, [planning start, end], [verification
    // start, end] or [fallback start, end], end of cycle. A stage's CPU time
    // is kept only when its two readings reproduce its wall time exactly.
    auto span = [&](std::size_t a, std::size_t b, double wall) {
      if (b >= samples.size() ||
          samples[b].wall_ms - samples[a].wall_ms != wall) {
        return nan;
      }
      return samples[b].cpu_ms - samples[a].cpu_ms;
    };
    const std::size_t n = samples.size();
    double extension_cpu = span(0, 1, d.extension_ms);
    double total_cpu = n >= 2 ? span(0, n - 1, d.total_ms) + children : nan;
    double planning_cpu = nan;
    double verification_cpu = nan;
    if (planner_calls > 0) {
      planning_cpu = span(2, 3, d.planning_ms) + planner_child;
      // Verification ran when the planner returned a plan.
      if (d.verification_ms > 0.0) {
        verification_cpu = span(4, 5, d.verification_ms);
      }
    }
    out << Csv(args.point) << ',' << d.cycle << ',' << Number(d.stamp) << ','
        << decision::OutcomeName(d.outcome) << ','
        << Csv(decision::ActionTerm(d)) << ',' << Number(d.extension_ms) << ','
        << (planner_calls > 0 ? Number(d.planning_ms) : "") << ','
        << (std::isfinite(verification_cpu) ? Number(d.verification_ms) : "")
        << ',' << Number(d.fallback_ms) << ',' << Number(d.total_ms) << ','
        << Number(extension_cpu) << ',' << Number(planning_cpu) << ','
        << Number(verification_cpu) << ',' << Number(total_cpu) << ','
        << (planner_calls > 0 ? Number(planner_child) : "") << ','
        << d.inferences << '\n';

    if (d.outcome == decision::Outcome::kMissionComplete) {
      if (++complete_cycles >= args.after_complete) break;
    }
  }
  out.flush();
  if (!out) return Fail("write error");
  return 0;
}

}  // namespace
}  // namespace nmr_deliberation::bench

int main(int argc, char** argv) {
  auto args = nmr_deliberation::bench::ParseArgs(argc, argv);
  if (!args) return 2;
  return nmr_deliberation::bench::Run(*args);
}

// nmr_bench_mission: the decision cycle of the node on a simulated mission,
// one CSV row per cycle (a benchmark, not a test).
//
//   nmr_bench_mission --mission FILE [--scenario FILE] [--vehicle FILE]
//       [--rules-dir DIR] [--nmr-dir DIR] [--domain FILE] [--contract FILE]
//       --ffplan PATH [--point NAME] [--max-cycles N] [--after-complete N]
//       [--planner-timeout S] [--planner-mode session|process] [--out FILE]
//
// The cycle is the node's, built by decision::CreateDeliberation from the
// node's options (the node's defaults, the planner command
// `ffplan -o {domain} -f {problem}` and ~planner_mode as given: by default
// ffplan_serve kept running, with `process` a fresh ffplan per cycle). The
// simulated AUV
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
// inferences. The CPU times are sampled where the Deliberator says a stage
// begins and ends (decision::StageObserver). A CPU column is empty when the
// cycle has no such stage. A
// planner kept running is not reaped per cycle: in session mode
// planner_child_cpu_ms is 0 and planning_cpu_ms counts this process only.
#include <sys/resource.h>
#include <time.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "nmr_deliberation/common/arguments.h"
#include "nmr_deliberation/decision/deliberation.h"
#include "nmr_deliberation/decision/options.h"
#include "nmr_deliberation/decision/stage_statistics.h"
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

// The CPU time of each stage of a cycle, sampled where the Deliberator says
// the stage begins and ends: this process's, and that of the children it
// reaped meanwhile (a planner run per cycle).
class StageCpu : public decision::StageObserver {
 public:
  struct Span {
    bool ran = false;
    double cpu_ms = 0.0;        // this process
    double child_cpu_ms = 0.0;  // the reaped children
  };

  void StageBegan(decision::Stage stage) override {
    Sample& begin = begun_[Index(stage)];
    begin.cpu_ms = ProcessCpuMs();
    begin.child_cpu_ms = ChildrenCpuMs();
  }
  void StageEnded(decision::Stage stage, double /*wall_ms*/) override {
    const double cpu = ProcessCpuMs();
    const double child = ChildrenCpuMs();
    const Sample& begin = begun_[Index(stage)];
    spans_[Index(stage)] = {true, cpu - begin.cpu_ms,
                            child - begin.child_cpu_ms};
  }
  // The spans of the stages that ran since the last Take.
  std::array<Span, std::size(decision::kStages)> Take() {
    return std::exchange(spans_, {});
  }
  static std::size_t Index(decision::Stage stage) {
    return static_cast<std::size_t>(stage);
  }

 private:
  struct Sample {
    double cpu_ms = 0.0;
    double child_cpu_ms = 0.0;
  };
  std::array<Sample, std::size(decision::kStages)> begun_{};
  std::array<Span, std::size(decision::kStages)> spans_{};
};

struct Args {
  std::string mission;
  std::string scenario;
  std::string vehicle;
  std::string rules_dir;
  std::string nmr_dir;
  std::string domain;
  std::string contract;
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
         "[--scenario FILE] [--vehicle FILE] [--rules-dir DIR] "
         "[--nmr-dir DIR] [--domain FILE] [--contract FILE] [--point NAME] "
         "[--max-cycles N] [--after-complete N] [--planner-timeout S] "
         "[--planner-mode session|process] [--out FILE]\n";
}

std::optional<Args> ParseArgs(int argc, char** argv) {
  Args args;
#ifdef NMR_SOURCE_DIR
  const std::string source = NMR_SOURCE_DIR;
  args.vehicle = source + "/config/auv_sim.yaml";
  args.rules_dir = source + "/rules/auv";
  args.nmr_dir = source + "/rules/nmr";
  args.domain = source + "/pddl/auv_domain.pddl";
  args.contract = source + "/config/contract/auv.yaml";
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
                    .Value("--contract", &args.contract)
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
  // The node's options with this run's files and planner.
  decision::Options options = decision::DefaultOptions("");
  options.rules_dir = args.rules_dir;
  options.nmr_dir = args.nmr_dir;
  options.domain = args.domain;
  options.mission = args.mission;
  options.contract = args.contract;
  options.planner_timeout_s = args.planner_timeout_s;
  auto completed = decision::CompleteOptions(std::move(options),
                                             args.planner_mode, args.ffplan);
  if (!completed.ok()) return Fail(completed.error().message);
  options = std::move(completed).value();
  std::cerr << "nmr_bench_mission: planner mode "
            << decision::PlannerModeName(options.planner_mode) << "\n";
  // No reload during a run: the live theory's checks are not needed.
  auto built = decision::CreateDeliberation(options, {});
  if (!built.ok()) return Fail(built.error().message);
  decision::Deliberator& deliberator = *(*built)->deliberator;
  StageCpu stage_cpu;
  deliberator.SetStageObserver(&stage_cpu);

  auto vehicle = sim::LoadVehicleConfig(args.vehicle);
  if (!vehicle) return Fail(ToString(vehicle.error()));
  sim::Scenario scenario;
  if (!args.scenario.empty()) {
    auto loaded = sim::LoadScenario(args.scenario);
    if (!loaded) return Fail(ToString(loaded.error()));
    scenario = std::move(loaded).value();
  }
  auto simulator =
      sim::AuvSimulator::Create(deliberator.mission(), *vehicle, scenario);
  if (!simulator) return Fail(ToString(simulator.error()));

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
    stage_cpu.Take();
    const decision::Decision d = deliberator.Cycle(simulator->time());
    const auto spans = stage_cpu.Take();
    if (d.trigger_id != 0) {
      simulator->Trigger(sim::SkillCall{d.trigger_id, d.action, d.action_args});
    }

    auto span = [&](decision::Stage stage) -> const StageCpu::Span& {
      return spans[StageCpu::Index(stage)];
    };
    const double extension_cpu = span(decision::Stage::kExtension).ran
                                     ? span(decision::Stage::kExtension).cpu_ms
                                     : nan;
    const StageCpu::Span& total = span(decision::Stage::kTotal);
    const double total_cpu =
        total.ran ? total.cpu_ms + total.child_cpu_ms : nan;
    const StageCpu::Span& planning = span(decision::Stage::kPlanning);
    const bool planned = planning.ran;
    const double planner_child = planning.child_cpu_ms;
    const double planning_cpu =
        planned ? planning.cpu_ms + planning.child_cpu_ms : nan;
    const StageCpu::Span& verification = span(decision::Stage::kVerification);
    const double verification_cpu =
        planned && verification.ran ? verification.cpu_ms : nan;
    out << Csv(args.point) << ',' << d.cycle << ',' << Number(d.stamp) << ','
        << decision::OutcomeName(d.outcome) << ','
        << Csv(decision::ActionTerm(d)) << ',' << Number(d.extension_ms) << ','
        << (planned ? Number(d.planning_ms) : "") << ','
        << (std::isfinite(verification_cpu) ? Number(d.verification_ms) : "")
        << ',' << Number(d.fallback_ms) << ',' << Number(d.total_ms) << ','
        << Number(extension_cpu) << ',' << Number(planning_cpu) << ','
        << Number(verification_cpu) << ',' << Number(total_cpu) << ','
        << (planned ? Number(planner_child) : "") << ',' << d.inferences
        << '\n';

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

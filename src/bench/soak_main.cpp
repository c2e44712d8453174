// nmr_soak: the node's decision cycle for many cycles over changing
// observations, sampling the process's resident memory and the cycle time
// (scripts/soak runs it; README.md, "Long runs").
//
//   nmr_soak --ffplan PATH [--cycles N] [--warmup N] [--sample-every N]
//       [--max-growth-kb K] [--mission FILE] [--rules-dir DIR]
//       [--nmr-dir DIR] [--domain FILE] [--seed S] [--out FILE]
//
// Wiring as src/node/decision_node.cpp (engine, theory, mission, problem
// writer, ffplan_serve kept running, the Deliberator), without ROS. Each
// cycle is one simulated second. A pseudo-random skill layer (seeded, so a
// run repeats) moves the vehicle among the mission's waypoints and up and
// down, switches faults on and off (water ingress, a failed temperature
// sensor, a failed camera, lost localisation, lost GPS fix), lets the
// battery drain and recharge, and answers each trigger with RUNNING, then
// SUCCESS 1 to 5 cycles later for the skills whose success the theory
// does not remember (move_to, dive, surface, camera_on, camera_off); the
// others run until the next trigger interrupts them. So the mission never
// ends and most cycles call the planner.
//
// Every --sample-every cycles a line: cycle, RSS of this process and of the
// planner server (kB), cycle wall time over the window (mean, p99, max;
// ms), cycles that called the planner, triggers sent, outcomes. At the
// end: the RSS growth after warm-up (the highest sample after --warmup
// cycles minus the sample at --warmup; by default 40 % of the cycles: the
// engine's bounded caches fill during the first ~30,000 cycles of this
// load) and the verdict. Exit 1 when that growth exceeds --max-growth-kb
// (default 4096, of this process or of the planner server), 2 for bad
// arguments or a setup that does not load. NMR_SOAK_VERBOSE=1 prints the
// latest cycle's summary at every sample.
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <random>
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

namespace nmr_deliberation::bench {
namespace {

struct Args {
  std::string ffplan;
  std::string mission;
  std::string rules_dir;
  std::string nmr_dir;
  std::string domain;
  std::string out;
  long cycles = 100000;
  long warmup = -1;  // -1: 40 % of the cycles, at least 1000
  long sample_every = 1000;
  long max_growth_kb = 4096;
  unsigned seed = 1;
};

void Usage(std::ostream& out) {
  out << "usage: nmr_soak --ffplan PATH [--cycles N] [--warmup N] "
         "[--sample-every N] [--max-growth-kb K] [--mission FILE] "
         "[--rules-dir DIR] [--nmr-dir DIR] [--domain FILE] [--seed S] "
         "[--out FILE]\n";
}

std::optional<Args> ParseArgs(int argc, char** argv) {
  Args args;
#ifdef NMR_SOURCE_DIR
  const std::string source = NMR_SOURCE_DIR;
  args.mission = source + "/config/missions/two_transects.yaml";
  args.rules_dir = source + "/rules/auv";
  args.nmr_dir = source + "/rules/nmr";
  args.domain = source + "/pddl/auv_domain.pddl";
#endif
  bool help = false;
  auto parsed = ArgumentParser()
                    .Flag("--help", &help, "-h")
                    .Value("--ffplan", &args.ffplan)
                    .Value("--mission", &args.mission)
                    .Value("--rules-dir", &args.rules_dir)
                    .Value("--nmr-dir", &args.nmr_dir)
                    .Value("--domain", &args.domain)
                    .Value("--out", &args.out)
                    .Integer("--cycles", &args.cycles)
                    .Integer("--warmup", &args.warmup)
                    .Integer("--sample-every", &args.sample_every)
                    .Integer("--max-growth-kb", &args.max_growth_kb)
                    .Integer("--seed", &args.seed)
                    .ParseOptionsOnly(argc, argv);
  if (help) {
    Usage(std::cout);
    std::exit(0);
  }
  if (!parsed) {
    std::cerr << "nmr_soak: " << parsed.error().message << "\n";
    return std::nullopt;
  }
  if (args.warmup < 0) args.warmup = std::max(1000L, args.cycles * 2 / 5);
  if (args.ffplan.empty() || args.cycles < 1 || args.sample_every < 1 ||
      args.warmup >= args.cycles || args.max_growth_kb < 0) {
    Usage(std::cerr);
    std::cerr << "nmr_soak: --ffplan is required, --cycles and "
                 "--sample-every at least 1, --warmup below --cycles\n";
    return std::nullopt;
  }
  return args;
}

// Resident set size of process `pid` ("self" for this one), kB; -1 when
// /proc does not say.
long RssKb(const std::string& pid) {
  std::ifstream statm("/proc/" + pid + "/statm");
  long size = 0;
  long resident = 0;
  if (!(statm >> size >> resident)) return -1;
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

// The skill layer's side: a vehicle that wanders and fails at random.
class RandomSkillLayer {
 public:
  RandomSkillLayer(std::vector<std::string> waypoints, unsigned seed)
      : waypoints_(std::move(waypoints)), random_(seed) {}

  // Publishes one period's resources, data and statuses at time `now`.
  void Publish(decision::Seconds now, decision::ObservationStore& store) {
    if (Chance(0.2)) {
      place_ = Chance(0.3) ? "in_transit" : Pick(waypoints_);
    }
    if (Chance(0.1)) underwater_ = !underwater_;
    Toggle(water_, 0.01, 0.3);
    Toggle(temperature_failed_, 0.01, 0.3);
    Toggle(camera_failed_, 0.02, 0.2);
    Toggle(imprecise_, 0.03, 0.2);
    Toggle(gps_lost_, 0.03, 0.2);
    battery_ -= 0.05;
    if (battery_ < 20.0 || Chance(0.002)) battery_ = 100.0;

    store.UpdateResource("place", place_, now);
    store.UpdateResource("vertical_mode",
                         underwater_ ? "underwater" : "surface", now);
    store.UpdateResource(
        "gps", !underwater_ && !gps_lost_ ? "captured" : "not_captured", now);
    store.UpdateResource("usbl", underwater_ ? "captured" : "not_captured",
                         now);
    store.UpdateResource("localization", imprecise_ ? "imprecise" : "precise",
                         now);
    store.UpdateResource("camera",
                         camera_failed_ ? "failure"
                         : camera_on_   ? "on"
                                        : "off",
                         now);
    store.UpdateResource("motors", "running", now);
    store.UpdateResource("temperature_sensor",
                         temperature_failed_ ? "failure" : "ok", now);
    store.UpdateResource("pressure_sensor", "ok", now);
    store.UpdateResource("leak_sensor", "ok", now);
    store.UpdateResource("water_ingress", water_ ? "detected" : "dry", now);
    store.UpdateDatum("battery", {battery_}, now);
    store.UpdateDatum("position",
                      {Uniform(-10.0, 110.0), Uniform(-20.0, 90.0),
                       underwater_ ? Uniform(1.0, 10.0) : 0.0},
                      now);
    store.UpdateDatum("localization_precision",
                      {imprecise_ ? Uniform(5.0, 20.0) : Uniform(0.1, 2.0)},
                      now);

    // Only the skills whose success the theory does not remember end: a
    // succeeded shut_down, go_home, go_boat or do_transect (or a failed
    // step, which is not planned again) would end the planning for good.
    const std::string& skill = running_ ? running_->second.skill : "";
    const bool ends = skill == "move_to" || skill == "dive" ||
                      skill == "surface" || skill == "camera_on" ||
                      skill == "camera_off";
    if (running_ && ends && --remaining_ <= 0) {
      store.UpdateSkillStatus(running_->first, running_->second,
                              decision::SkillState::kSuccess, "");
      if (skill == "camera_on") camera_on_ = true;
      if (skill == "camera_off") camera_on_ = false;
      running_.reset();
    }
  }

  // A trigger the node sent: RUNNING at once; it interrupts the one
  // running.
  void Trigger(std::uint64_t id, const decision::SkillCall& call,
               decision::ObservationStore& store) {
    if (running_) {
      store.UpdateSkillStatus(running_->first, running_->second,
                              decision::SkillState::kInterrupted, "");
    }
    running_ = std::make_pair(id, call);
    remaining_ = std::uniform_int_distribution<int>(1, 5)(random_);
    store.UpdateSkillStatus(id, call, decision::SkillState::kRunning, "");
  }

 private:
  bool Chance(double p) {
    return std::uniform_real_distribution<double>(0.0, 1.0)(random_) < p;
  }
  double Uniform(double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(random_);
  }
  const std::string& Pick(const std::vector<std::string>& items) {
    return items[std::uniform_int_distribution<std::size_t>(
        0, items.size() - 1)(random_)];
  }
  // A fault that starts with probability `on` and ends with `off` a period.
  void Toggle(bool& fault, double on, double off) {
    if (Chance(fault ? off : on)) fault = !fault;
  }

  std::vector<std::string> waypoints_;
  std::mt19937 random_;
  std::string place_ = "home";
  bool underwater_ = false;
  bool water_ = false;
  bool temperature_failed_ = false;
  bool camera_failed_ = false;
  bool camera_on_ = false;
  bool imprecise_ = false;
  bool gps_lost_ = false;
  double battery_ = 100.0;
  std::optional<std::pair<std::uint64_t, decision::SkillCall>> running_;
  int remaining_ = 0;
};

struct Window {
  std::vector<double> total_ms;
  std::map<std::string, long> outcomes;
  long planned = 0;
  long triggers = 0;
};

struct Sample {
  long cycle;
  long rss_kb;
  long planner_rss_kb;
};

int Fail(const std::string& what) {
  std::cerr << "nmr_soak: " << what << "\n";
  return 2;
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
  const bool verbose = std::getenv("NMR_SOAK_VERBOSE") != nullptr;
  const std::vector<std::string> planner_argv = {args.ffplan, "-o", "{domain}",
                                                 "-f", "{problem}"};
  auto mode =
      decision::ResolvePlannerMode("session", planner_argv, args.ffplan);
  if (!mode.ok()) return Fail(mode.error().message);
  decision::SessionPlanner planner(
      {decision::FfplanServePath(args.ffplan)},
      std::vector<std::string>(planner_argv.begin() + 1, planner_argv.end()),
      args.domain, std::chrono::milliseconds(1000));
  decision::SteadyClock clock;
  decision::DeliberatorOptions options;
  options.rules_hash = theory->hash;
  decision::Deliberator deliberator(options, *mission, *writer, **engine,
                                    planner, clock);
  RandomSkillLayer skill_layer(mission->Objects(), args.seed);

  std::ofstream file;
  if (!args.out.empty()) {
    file.open(args.out);
    if (!file) return Fail("cannot write " + args.out);
  }
  std::ostream& out = args.out.empty() ? std::cout : file;
  out << "cycle,rss_kb,planner_rss_kb,total_mean_ms,total_p99_ms,"
         "total_max_ms,planned,triggers,outcomes\n";

  std::vector<Sample> samples;
  Window window;
  std::string last_summary;
  for (long cycle = 1; cycle <= args.cycles; ++cycle) {
    const decision::Seconds now = static_cast<double>(cycle);
    skill_layer.Publish(now, deliberator.observations());
    const decision::Decision d = deliberator.Cycle(now);
    if (d.trigger_id != 0) {
      skill_layer.Trigger(d.trigger_id,
                          decision::SkillCall{d.action, d.action_args},
                          deliberator.observations());
      ++window.triggers;
    }
    window.total_ms.push_back(d.total_ms);
    ++window.outcomes[decision::OutcomeName(d.outcome)];
    last_summary = Summary(d);
    if (d.planning_ms > 0.0) ++window.planned;

    if (cycle % args.sample_every == 0 || cycle == args.warmup) {
      const pid_t server = planner.session().server_pid();
      Sample sample{cycle, RssKb("self"),
                    server > 0 ? RssKb(std::to_string(server)) : -1};
      samples.push_back(sample);
      if (cycle % args.sample_every != 0) continue;
      std::vector<double>& t = window.total_ms;
      std::sort(t.begin(), t.end());
      double sum = 0.0;
      for (double v : t) sum += v;
      const std::size_t p99 =
          std::min(t.size() - 1, (t.size() * 99 + 99) / 100 - 1);
      char line[256];
      std::snprintf(line, sizeof line, "%ld,%ld,%ld,%.3f,%.3f,%.3f,%ld,%ld",
                    cycle, sample.rss_kb, sample.planner_rss_kb,
                    sum / static_cast<double>(t.size()), t[p99], t.back(),
                    window.planned, window.triggers);
      std::string outcomes;
      for (const auto& [name, count] : window.outcomes) {
        outcomes +=
            (outcomes.empty() ? "" : " ") + name + ":" + std::to_string(count);
      }
      out << line << "," << outcomes << "\n" << std::flush;
      if (verbose) std::cerr << last_summary << "\n";
      window = Window{};
    }
  }

  // Growth after warm-up: the highest sample after it minus the sample at
  // it, for this process and for the planner server.
  const Sample* base = nullptr;
  long peak = -1;
  long planner_peak = -1;
  for (const Sample& s : samples) {
    if (s.cycle == args.warmup && !base) base = &s;
    if (s.cycle > args.warmup) {
      peak = std::max(peak, s.rss_kb);
      planner_peak = std::max(planner_peak, s.planner_rss_kb);
    }
  }
  if (!base || peak < 0) return Fail("no sample after the warm-up");
  const long growth = peak - base->rss_kb;
  const long planner_growth = planner_peak - base->planner_rss_kb;
  std::cerr << "nmr_soak: " << args.cycles << " cycles; RSS " << base->rss_kb
            << " kB at cycle " << args.warmup << ", peak " << peak
            << " kB after: growth " << growth << " kB; planner server "
            << base->planner_rss_kb << " kB, peak " << planner_peak
            << " kB: growth " << planner_growth << " kB; bound "
            << args.max_growth_kb << " kB\n";
  if (growth > args.max_growth_kb || planner_growth > args.max_growth_kb) {
    std::cerr << "nmr_soak: FAIL: resident memory grew beyond the bound "
                 "after warm-up\n";
    return 1;
  }
  std::cerr << "nmr_soak: PASS\n";
  return 0;
}

}  // namespace
}  // namespace nmr_deliberation::bench

int main(int argc, char** argv) {
  auto args = nmr_deliberation::bench::ParseArgs(argc, argv);
  if (!args) return 2;
  return nmr_deliberation::bench::Run(*args);
}

// The ffplan command line: parse, ground, search, print as FF prints.
#include "nmr_deliberation/planning/ffplan.h"

#include <signal.h>
#include <sys/time.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include "nmr_deliberation/common/arguments.h"
#include "nmr_deliberation/planning/grounding.h"
#include "nmr_deliberation/planning/pddl.h"
#include "nmr_deliberation/planning/search.h"
#include "nmr_deliberation/planning/validator.h"

namespace nmr_deliberation::planning {

namespace {

constexpr const char* kUsage =
    "usage: ffplan -o DOMAIN -f PROBLEM [-E] [-A] [-G] [-S] [-t SECONDS]\n"
    "              [-M MIB] [-P STATES] [-B greedy|wastar]\n"
    "       ffplan [-t SECONDS] --validate DOMAIN PROBLEM PLANFILE\n"
    "  -E          skip enforced hill-climbing, best-first search only\n"
    "  -A          hill-climb to all goals at once (no goal agenda)\n"
    "  -G          keep the states added-goal deletion would drop in\n"
    "              hill-climbing\n"
    "  -S          no symmetry pruning in best-first search: only identical\n"
    "              states are duplicates, as in FF 2.3\n"
    "  -t SECONDS  give up (exit 4) after this much time, parsing and\n"
    "              grounding included\n"
    "  -M MIB      give up (exit 5) when grounding would hold more than\n"
    "              this much memory (default 4096)\n"
    "  -P STATES   leave hill-climbing for best-first search when one\n"
    "              plateau takes more evaluations (default 10000; 0: never,\n"
    "              as FF 2.3)\n"
    "  -B KIND     the complete search used when hill-climbing fails:\n"
    "              greedy (default; greedy best-first, helpful actions\n"
    "              preferred) or wastar (FF 2.3's, f = g + 5h)\n";

using Clock = std::chrono::steady_clock;

// The watchdog of the executable's -t: SIGALRM kWatchdogGraceSeconds after
// the limit (parsing, grounding and search check the limit themselves and
// end first, with their statistics; this catches whatever does not), and
// the handler writes the message and exits 4 (async-signal-safe: write and
// _exit only).
constexpr double kWatchdogGraceSeconds = 0.5;
char watchdog_message[160];
size_t watchdog_message_size = 0;

void OnWatchdog(int) {
  ssize_t ignored =
      ::write(STDERR_FILENO, watchdog_message, watchdog_message_size);
  (void)ignored;
  ::_exit(kExitTimeout);
}

void ArmWatchdog(double seconds) {
  const int n = std::snprintf(watchdog_message, sizeof watchdog_message,
                              "ff: time limit of %g seconds reached, no plan "
                              "found\n",
                              seconds);
  watchdog_message_size = n > 0 ? static_cast<size_t>(n) : 0;
  struct sigaction action = {};
  action.sa_handler = OnWatchdog;
  sigemptyset(&action.sa_mask);
  ::sigaction(SIGALRM, &action, nullptr);
  const double at = seconds + kWatchdogGraceSeconds;
  itimerval timer = {};
  timer.it_value.tv_sec = static_cast<time_t>(at);
  timer.it_value.tv_usec =
      static_cast<suseconds_t>((at - std::floor(at)) * 1e6);
  ::setitimer(ITIMER_REAL, &timer, nullptr);
}

double Seconds(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

std::string Upper(std::string s) {
  for (char& c : s) {
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  return s;
}

// Replays `plan` on the grounded task: -1 if every step is applicable and
// the goal holds at the end, the index of the first inapplicable step, or
// the plan's length if the goal does not hold. Conditions are evaluated on
// the state before the step, deletes applied before adds (as ApplyAction).
int CheckPlan(const Task& task, const std::vector<int>& plan) {
  std::vector<char> state(task.facts.size(), 0), next;
  for (int f : task.init) state[f] = 1;
  auto holds = [&](const std::vector<int>& facts) {
    for (int f : facts) {
      if (!state[f]) return false;
    }
    return true;
  };
  for (size_t k = 0; k < plan.size(); ++k) {
    const GroundAction& a = task.actions[plan[k]];
    if (!holds(a.pre)) return static_cast<int>(k);
    next = state;
    for (const GroundEffect& e : a.effects) {
      if (!holds(e.condition)) continue;
      for (int f : e.del) next[f] = 0;
    }
    for (const GroundEffect& e : a.effects) {
      if (!holds(e.condition)) continue;
      for (int f : e.add) next[f] = 1;
    }
    state.swap(next);
  }
  return holds(task.goal) ? -1 : static_cast<int>(plan.size());
}

int Validate(const char* domain_file, const char* problem_file,
             const char* plan_file, double time_limit_seconds, std::FILE* out,
             std::FILE* err) {
  const Clock::time_point start = Clock::now();
  auto domain = ParseDomainFile(domain_file);
  if (!domain) {
    std::fprintf(err, "%s\n", domain.error().message.c_str());
    return kExitInputError;
  }
  auto problem = ParseProblemFile(problem_file, *domain);
  if (!problem) {
    std::fprintf(err, "%s\n", problem.error().message.c_str());
    return kExitInputError;
  }
  auto text = ReadTextFile(plan_file);
  if (!text) {
    std::fprintf(err, "%s\n", text.error().message.c_str());
    return kExitInputError;
  }
  auto plan = ParsePlan(*text, plan_file);
  if (!plan) {
    std::fprintf(err, "%s\n", plan.error().message.c_str());
    return kExitInputError;
  }
  ValidationLimits limits;
  if (time_limit_seconds > 0) {
    limits.time_limit_seconds =
        std::max(1e-9, time_limit_seconds - Seconds(start, Clock::now()));
  }
  const PlanCheck check = ValidatePlan(*domain, *problem, *plan, limits);
  if (check.timed_out) {
    std::fprintf(err, "ff: %s\n", check.message.c_str());
    return kExitTimeout;
  }
  if (!check.valid) {
    std::fprintf(out, "plan invalid: %s\n", check.message.c_str());
    return kExitPlanInvalid;
  }
  std::fprintf(out, "plan valid: %zu steps\n", plan->size());
  return kExitPlan;
}

// The -t message, as FF prints it.
void PrintTimeLimit(double seconds, std::FILE* out) {
  std::fprintf(out,
               "\n\nff: time limit of %g seconds reached, no plan "
               "found.\n\n\n\n",
               seconds);
}

int Plan(const char* domain_file, const char* problem_file,
         const SearchOptions& base_options, size_t grounding_bytes,
         std::FILE* out, std::FILE* err) {
  const Clock::time_point start = Clock::now();
  std::fprintf(out, "\nff: parsing domain file\n");
  auto domain = ParseDomainFile(domain_file);
  if (!domain) {
    std::fflush(out);
    std::fprintf(err, "%s\n", domain.error().message.c_str());
    return kExitInputError;
  }
  std::fprintf(out, "domain '%s' defined\n ... done.\n",
               Upper(domain->name).c_str());
  std::fprintf(out, "ff: parsing problem file\n");
  auto problem = ParseProblemFile(problem_file, *domain);
  if (!problem) {
    std::fflush(out);
    std::fprintf(err, "%s\n", problem.error().message.c_str());
    return kExitInputError;
  }
  std::fprintf(out, "problem '%s' defined\n ... done.\n\n\n",
               Upper(problem->name).c_str());
  const Clock::time_point parsed = Clock::now();
  GroundingLimits limits;
  limits.max_bytes = grounding_bytes;
  if (base_options.time_limit_seconds > 0) {
    limits.time_limit_seconds =
        base_options.time_limit_seconds - Seconds(start, parsed);
    if (limits.time_limit_seconds <= 0) {
      PrintTimeLimit(base_options.time_limit_seconds, out);
      return kExitTimeout;
    }
  }
  auto grounded = Ground(*domain, *problem, limits);
  if (!grounded) {
    if (grounded.error().code == ErrorCode::kTimeout) {
      PrintTimeLimit(base_options.time_limit_seconds, out);
      std::fflush(out);
      std::fprintf(err, "%s\n", grounded.error().message.c_str());
      return kExitTimeout;
    }
    std::fflush(out);
    std::fprintf(err, "%s\n", grounded.error().message.c_str());
    return grounded.error().code == ErrorCode::kResource ? kExitInternal
                                                         : kExitInputError;
  }
  const Clock::time_point ground_done = Clock::now();
  if (grounded->outcome == GroundingOutcome::kGoalTrue) {
    std::fprintf(out,
                 "ff: goal can be simplified to TRUE. The empty plan solves "
                 "it\n\n");
    return kExitPlan;
  }
  if (grounded->outcome == GroundingOutcome::kGoalFalse) {
    std::fprintf(out,
                 "ff: goal can be simplified to FALSE. No plan will solve "
                 "it\n\n");
    return kExitUnsolvable;
  }
  const Task& task = grounded->task;
  SearchOptions options = base_options;
  options.trace = out;
  if (options.time_limit_seconds > 0) {
    options.time_limit_seconds -= Seconds(start, ground_done);
    if (options.time_limit_seconds <= 0) options.time_limit_seconds = 1e-9;
  }
  const SearchResult result = Search(task, options);
  const Clock::time_point searched = Clock::now();
  int code = kExitPlan;
  if (result.outcome == SearchOutcome::kPlan) {
    // The plan must hold on the grounded task; anything else is a bug.
    const int failed = CheckPlan(task, result.plan);
    if (failed >= 0 && static_cast<size_t>(failed) < result.plan.size()) {
      std::fprintf(err, "ff: internal error: step %s is not applicable\n",
                   task.ActionName(result.plan[failed]).c_str());
      return kExitInternal;
    }
    if (failed >= 0) {
      std::fprintf(err, "ff: internal error: plan misses the goal\n");
      return kExitInternal;
    }
    std::fprintf(out, "\n\nff: found legal plan as follows\n\nstep ");
    int step = 0;
    for (int a : result.plan) {
      if (task.IsArtificial(a)) continue;
      std::fprintf(out, "%4d: %s\n     ", step++, task.ActionName(a).c_str());
    }
    std::fprintf(out, "\n\n");
  } else if (result.outcome == SearchOutcome::kUnsolvable) {
    std::fprintf(out,
                 "\n\nbest first search space empty! problem proven "
                 "unsolvable.\n\n\n\n");
    code = kExitUnsolvable;
  } else {
    PrintTimeLimit(base_options.time_limit_seconds, out);
    code = kExitTimeout;
  }
  const GroundingStats& s = grounded->stats;
  std::fprintf(out,
               "time spent: %7.2f seconds instantiating %lld easy, 0 hard "
               "action templates\n",
               Seconds(parsed, ground_done), s.candidates);
  std::fprintf(out,
               "            %7.2f seconds reachability analysis, yielding %d "
               "facts and %d actions\n",
               0.0, s.reachable_facts, s.reachable_actions);
  std::fprintf(out,
               "            %7.2f seconds creating final representation with "
               "%d relevant facts\n",
               0.0, s.relevant_facts);
  std::fprintf(out, "            %7.2f seconds building connectivity graph\n",
               0.0);
  std::fprintf(out,
               "            %7.2f seconds searching, evaluating %lld states, "
               "to a max depth of %d\n",
               Seconds(ground_done, searched), result.evaluated_states,
               result.max_depth);
  std::fprintf(out, "            %7.2f seconds total time\n\n",
               Seconds(start, searched));
  return code;
}

// The values of -t, -M, -P and -B; an error names the option.
Expected<void> UsageError(const char* why) {
  return Unexpected(ErrorCode::kInvalidArgument, why);
}

Expected<void> ReadSeconds(const std::string& v, double* into) {
  char* end = nullptr;
  const double t = std::strtod(v.c_str(), &end);
  if (end == v.c_str() || *end != '\0' || !(t > 0)) {
    return UsageError("-t needs a positive number of seconds");
  }
  *into = t;
  return {};
}

Expected<void> ReadMib(const std::string& v, size_t* into) {
  char* end = nullptr;
  const long long n = std::strtoll(v.c_str(), &end, 10);
  if (end == v.c_str() || *end != '\0' || n <= 0 || n > (1LL << 40)) {
    return UsageError("-M needs a positive number of MiB");
  }
  *into = static_cast<size_t>(n);
  return {};
}

Expected<void> ReadStates(const std::string& v, long long* into) {
  char* end = nullptr;
  const long long n = std::strtoll(v.c_str(), &end, 10);
  if (end == v.c_str() || *end != '\0' || n < 0) {
    return UsageError("-P needs a number of states (0: no limit)");
  }
  *into = n;
  return {};
}

Expected<void> ReadBestFirst(const std::string& v, BestFirstKind* into) {
  if (v == "greedy") {
    *into = BestFirstKind::kGreedyHelpful;
  } else if (v == "wastar") {
    *into = BestFirstKind::kWeightedAStar;
  } else {
    return UsageError("-B needs 'greedy' or 'wastar'");
  }
  return {};
}

int Usage(std::FILE* err, const std::string& why) {
  std::fprintf(err, "ffplan: %s\n%s", why.c_str(), kUsage);
  return kExitUsage;
}

}  // namespace

int RunFfplan(int argc, const char* const* argv, std::FILE* out, std::FILE* err,
              bool watchdog) {
  try {
    std::optional<std::string> domain;
    std::optional<std::string> problem;
    bool validate = false;
    bool help = false;
    bool no_hill_climbing = false;
    bool no_goal_agenda = false;
    bool no_added_goal_deletion = false;
    bool no_symmetry_pruning = false;
    SearchOptions options;
    size_t grounding_mib = kDefaultGroundingMib;
    auto operands =
        ArgumentParser()
            .Flag("--validate", &validate)
            .Value("-o", &domain)
            .Value("-f", &problem)
            .Flag("-E", &no_hill_climbing)
            .Flag("-A", &no_goal_agenda)
            .Flag("-G", &no_added_goal_deletion)
            .Flag("-S", &no_symmetry_pruning)
            .Flag("-h", &help, "--help")
            .Value("-t",
                   [&](const std::string& v) {
                     return ReadSeconds(v, &options.time_limit_seconds);
                   })
            .Value("-M",
                   [&](const std::string& v) {
                     return ReadMib(v, &grounding_mib);
                   })
            .Value("-P",
                   [&](const std::string& v) {
                     return ReadStates(v, &options.plateau_limit);
                   })
            .Value("-B",
                   [&](const std::string& v) {
                     return ReadBestFirst(v, &options.best_first);
                   })
            .Parse(std::vector<std::string>(argv + 1, argv + argc));
    if (!operands) return Usage(err, operands.error().message);
    if (help) {
      std::fprintf(out, "%s", kUsage);
      return kExitPlan;
    }
    if (no_hill_climbing) options.hill_climbing = false;
    if (no_goal_agenda) options.goal_agenda = false;
    if (no_added_goal_deletion) options.added_goal_deletion = false;
    if (no_symmetry_pruning) options.symmetry_pruning = false;
    if (validate && operands->size() != 3) {
      return Usage(err, "--validate takes DOMAIN PROBLEM PLANFILE");
    }
    if (!validate && !operands->empty()) {
      return Usage(err, "unknown argument '" + operands->front() + "'");
    }
    if (validate && (domain || problem)) {
      return Usage(err, "--validate takes its files, not -o or -f");
    }
    if (!validate && (!domain || !problem)) {
      return Usage(err, "both -o DOMAIN and -f PROBLEM are needed");
    }
    if (watchdog && options.time_limit_seconds > 0) {
      ArmWatchdog(options.time_limit_seconds);
    }
    if (validate) {
      const int code = Validate((*operands)[0].c_str(), (*operands)[1].c_str(),
                                (*operands)[2].c_str(),
                                options.time_limit_seconds, out, err);
      std::fflush(out);
      return code;
    }
    const int code = Plan(domain->c_str(), problem->c_str(), options,
                          grounding_mib << 20, out, err);
    std::fflush(out);
    return code;
  } catch (const std::bad_alloc&) {
    std::fflush(out);
    std::fprintf(err, "ff: internal error: out of memory\n");
    return kExitInternal;
  } catch (const std::exception& e) {
    std::fflush(out);
    std::fprintf(err, "ff: internal error: %s\n", e.what());
    return kExitInternal;
  }
}

}  // namespace nmr_deliberation::planning

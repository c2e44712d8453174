// nmr_bench_extensions: the engine's search for extensions against clingo's
// for answer sets, on the same theories (doc/extensions.md). A benchmark
// program, not a test: it prints a table of CPU times.
//
//   nmr_bench_extensions [--nmr-dir DIR] [--max N] [--quick]
//
// Each theory is written in the rule language and, by
// scripts/rules_to_asp.pl, as a ground answer-set program with the same
// extensions. For each it measures the CPU time of
//   - the priority extension (Engine::ComputeExtension) against clingo's
//     first answer set (`clingo 1`),
//   - deciding whether there is more than one extension
//     (ComputeAllExtensions(1)) against clingo's second answer set
//     (`clingo 2`),
//   - every extension, at most N (ComputeAllExtensions(N), default 1000),
//     against clingo enumerating N + 1 answer sets at most,
// and prints the extensions each found ("N+" when the bound cut the list).
// The engine's times are its thread's CPU time for the computation, from
// the observations (the closure of W_obs included, the theory loaded
// before); clingo's are the CPU time (user + system) of its process,
// reading the ground program included. The theory's loading and the ASP
// program's writing are not counted on either side.
//
// Families: the synthetic chain (bench_theories.h) at 10^2..10^4 rules; k
// independent Nixon diamonds (2^k extensions); random theories of growing
// size with a given number of conflicting default pairs; rules/auv under
// each observation file of test/data/auv. --quick keeps the small ones.
#include <fcntl.h>
#include <spawn.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "bench_theories.h"
#include "eval_options.h"
#include "nmr_deliberation/common/arguments.h"
#include "nmr_deliberation/reasoning/engine.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using nmr_deliberation::reasoning::Engine;
using nmr_deliberation::reasoning::EngineOptions;
using nmr_deliberation::reasoning::Literal;

struct Theory {
  std::string family;
  std::string name;
  std::string rules_text;  // empty: `files` hold the rules
  std::vector<std::string> files;
  std::vector<Literal> observations;
};

// k diamonds over one pair of predicates, one object each.
Theory Diamonds(int k) {
  Theory t{"diamonds", "k=" + std::to_string(k), "", {}, {}};
  t.rules_text =
      "q :: quaker(X) :> pacifist(X).\n"
      "r :: republican(X) :> ~pacifist(X).\n"
      "w :: pacifist(X) -> dove(X).\n"
      "n :: ~pacifist(X) -> hawk(X).\n";
  for (int i = 0; i < k; ++i) {
    t.observations.push_back("quaker(o" + std::to_string(i) + ")");
    t.observations.push_back("republican(o" + std::to_string(i) + ")");
  }
  return t;
}

// A random propositional theory of `rules` rules, half W rules and half
// defaults, of which `pairs` pairs have opposite consequents (the
// conflicting share); the other defaults' atoms are never contradicted.
// W rules chain atoms forward (bodies of one or two earlier atoms), so the
// defaults' prerequisites and consequents depend on each other.
Theory Random(int rules, int pairs, unsigned seed) {
  std::mt19937 random(seed);
  Theory t{"random",
           std::to_string(pairs) + " conflicting pairs",
           "",
           {},
           {"g0", "g1", "g2"}};
  std::ostringstream out;
  const int defaults = rules / 2;
  const int w_rules = rules - defaults;
  int atoms = 3;  // g0..g2 observed; then one atom per rule head
  auto earlier = [&](int limit) {
    return std::uniform_int_distribution<int>(0, limit - 1)(random);
  };
  auto name = [](int atom) {
    return atom < 3 ? "g" + std::to_string(atom) : "a" + std::to_string(atom);
  };
  int d = 0, w = 0, pair = 0;
  while (d + w < rules) {
    const bool is_default = d < defaults && (w >= w_rules || random() % 2 == 0);
    const int head = atoms++;
    if (is_default) {
      const std::string pre = random() % 3 == 0 ? "true" : name(earlier(head));
      out << "d" << d++ << " :: " << pre << " :> " << name(head) << ".\n";
      if (pair < pairs && d < defaults &&
          static_cast<int>(random() % std::max(1, defaults / (2 * pairs))) ==
              0) {
        out << "d" << d++ << " :: " << name(earlier(head)) << " :> ~"
            << name(head) << ".\n";
        ++pair;
      }
    } else {
      out << "w" << w++ << " :: " << name(earlier(head));
      if (random() % 2 == 0) out << ", " << name(earlier(head));
      out << " -> " << name(head) << ".\n";
    }
  }
  t.name = std::to_string(pair) + " conflicting pairs";
  t.rules_text = out.str();
  return t;
}

double ThreadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 +
         static_cast<double>(t.tv_nsec) / 1e6;
}

struct Child {
  int status = -1;
  double cpu_ms = 0;
};

// Runs argv with stdout to `out_path` and stderr to `err_path`; the CPU
// time is the child's (wait4).
Child Run(const std::vector<std::string>& args, const std::string& out_path,
          const std::string& err_path) {
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (const std::string& a : args)
    argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  Child child;
  if (posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ) !=
      0) {
    posix_spawn_file_actions_destroy(&actions);
    return child;
  }
  posix_spawn_file_actions_destroy(&actions);
  rusage usage{};
  int status = 0;
  if (wait4(pid, &status, 0, &usage) == pid) {
    child.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    child.cpu_ms = (usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) * 1e3 +
                   (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1e3;
  }
  return child;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

struct ClingoRun {
  bool ok = false;
  std::string models;  // "3", "100+"
  double cpu_ms = 0;
};

// clingo on the ground program, `models` answer sets at most (0: all);
// exit 10 (satisfiable), 20 (unsatisfiable) and 30 (all found) are
// verdicts.
ClingoRun Clingo(const std::string& program, int models,
                 const fs::path& scratch) {
  const std::string out = (scratch / "clingo.out").string();
  const Child child = Run({"clingo", std::to_string(models), program}, out,
                          (scratch / "clingo.err").string());
  ClingoRun run;
  run.cpu_ms = child.cpu_ms;
  run.ok = child.status == 10 || child.status == 20 || child.status == 30;
  std::smatch m;
  const std::string text = ReadFile(out);
  if (std::regex_search(text, m, std::regex("Models\\s*:\\s*([0-9]+\\+?)"))) {
    run.models = m[1];
  }
  return run;
}

struct Row {
  std::string family, name;
  std::size_t rules = 0;
  std::string engine_count, clingo_count;
  double e_first = 0, c_first = 0, e_second = 0, c_second = 0, e_all = 0,
         c_all = 0;
  bool engine_multiple = false;
  bool error = false;
};

std::string Ratio(double a, double b) {
  if (b <= 0) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", a / b);
  return text;
}

bool Measure(Engine& engine, const Theory& theory, int max,
             const fs::path& scratch, const std::string& source, Row& row) {
  row.family = theory.family;
  row.name = theory.name;
  std::vector<std::string> files = theory.files;
  if (files.empty()) {
    const std::string file = (scratch / "theory.pl").string();
    std::ofstream(file) << theory.rules_text;
    files = {file};
  }
  const auto loaded = engine.LoadTheory(files);
  if (!loaded) {
    std::cerr << theory.name << ": " << loaded.error().message << "\n";
    return false;
  }
  row.rules = loaded->defaults + loaded->w_rules;
  // Each computation starts from observations the engine has not closed
  // yet, by a literal no rule mentions.
  int round = 0;
  auto observe = [&] {
    std::vector<Literal> obs = theory.observations;
    obs.push_back("nmr_bench_round(" + std::to_string(round++) + ")");
    return engine.SetObservations(obs).ok();
  };
  double c0 = ThreadCpuMs();
  bool ok = observe();
  const auto first = engine.ComputeExtension();
  row.e_first = ThreadCpuMs() - c0;
  c0 = ThreadCpuMs();
  ok = observe() && ok;
  const auto second = engine.ComputeAllExtensions(1);
  row.e_second = ThreadCpuMs() - c0;
  c0 = ThreadCpuMs();
  ok = observe() && ok;
  const auto all = engine.ComputeAllExtensions(static_cast<std::size_t>(max));
  row.e_all = ThreadCpuMs() - c0;
  if (!ok || !first || !second || !all) {
    std::cerr << theory.name << ": the engine failed: "
              << (!first    ? first.error().message
                  : !second ? second.error().message
                  : !all    ? all.error().message
                            : std::string("observations refused"))
              << "\n";
    row.error = true;
  } else {
    row.engine_multiple = second->multiple;
    row.engine_count =
        std::to_string(all->extensions.size()) + (all->truncated ? "+" : "");
  }

  // The same theory as an answer-set program.
  const std::string obs_file = (scratch / "theory.obs").string();
  {
    std::ofstream obs(obs_file);
    for (const Literal& l : theory.observations) obs << l << "\n";
  }
  const std::string program = (scratch / "theory.lp").string();
  std::vector<std::string> args = {"swipl", source + "/scripts/rules_to_asp.pl",
                                   "--obs", obs_file};
  args.insert(args.end(), files.begin(), files.end());
  const Child written = Run(args, program, (scratch / "asp.err").string());
  if (written.status != 0) {
    std::cerr << theory.name << ": rules_to_asp.pl failed:\n"
              << ReadFile((scratch / "asp.err").string());
    row.error = true;
    return true;
  }
  const ClingoRun c1 = Clingo(program, 1, scratch);
  const ClingoRun c2 = Clingo(program, 2, scratch);
  const ClingoRun call = Clingo(program, max + 1, scratch);
  row.c_first = c1.cpu_ms;
  row.c_second = c2.cpu_ms;
  row.c_all = call.cpu_ms;
  if (!c1.ok || !c2.ok || !call.ok) row.error = true;
  // clingo stops at max + 1 answer sets: say so as the engine does.
  row.clingo_count = call.models;
  if (call.models == std::to_string(max + 1) ||
      (!call.models.empty() && call.models.back() == '+')) {
    row.clingo_count = std::to_string(max) + "+";
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) try {
  std::string nmr_dir = NMR_SOURCE_DIR "/rules/nmr";
  int max = 1000;
  bool quick = false;
  auto parsed = nmr_deliberation::ArgumentParser()
                    .Value("--nmr-dir", &nmr_dir)
                    .PositiveInteger("--max", &max)
                    .Flag("--quick", &quick)
                    .ParseOptionsOnly(argc, argv);
  if (!parsed) {
    std::cerr << "nmr_bench_extensions: " << parsed.error().message
              << "\nusage: nmr_bench_extensions [--nmr-dir DIR] [--max N] "
                 "[--quick]\n";
    return 1;
  }
  std::string folder_pattern =
      (fs::temp_directory_path() / "nmr_bench_extensions.XXXXXX").string();
  if (mkdtemp(folder_pattern.data()) == nullptr) {
    std::perror("mkdtemp");
    return 4;
  }
  const fs::path scratch = folder_pattern;
  const std::string source = NMR_SOURCE_DIR;

  std::vector<Theory> theories;
  for (int n : quick ? std::vector<int>{100, 1000}
                     : std::vector<int>{100, 1000, 10000}) {
    theories.push_back({"chain",
                        std::to_string(n) + " rules",
                        nmr_deliberation::reasoning::SyntheticTheory(n),
                        {},
                        nmr_deliberation::reasoning::SyntheticObservations()});
  }
  for (int k :
       quick ? std::vector<int>{4, 8} : std::vector<int>{4, 8, 12, 16, 20}) {
    theories.push_back(Diamonds(k));
  }
  for (int n : quick ? std::vector<int>{100, 1000}
                     : std::vector<int>{100, 1000, 10000}) {
    for (int pairs : {0, 5}) theories.push_back(Random(n, pairs, 1000u + n));
  }
  std::vector<std::string> auv_files;
  for (const auto& entry : fs::directory_iterator(source + "/rules/auv")) {
    if (entry.path().extension() == ".pl") auv_files.push_back(entry.path());
  }
  std::sort(auv_files.begin(), auv_files.end());
  std::vector<std::string> obs_files;
  for (const auto& entry : fs::directory_iterator(source + "/test/data/auv")) {
    if (entry.path().extension() == ".obs") obs_files.push_back(entry.path());
  }
  std::sort(obs_files.begin(), obs_files.end());
  const auto facts = nmr_deliberation::reasoning::ReadObservationFile(
      source + "/test/data/auv/two_transects.facts");
  if (!facts) {
    std::cerr << facts.error().message << "\n";
    return 2;
  }
  for (const std::string& obs : obs_files) {
    const auto lines = nmr_deliberation::reasoning::ReadObservationFile(obs);
    if (!lines) {
      std::cerr << lines.error().message << "\n";
      return 2;
    }
    Theory t{"rules/auv", fs::path(obs).stem().string(), "", auv_files, {}};
    for (const auto& l : *facts) t.observations.push_back(l.literal);
    for (const auto& l : *lines) t.observations.push_back(l.literal);
    theories.push_back(t);
  }

  EngineOptions options;
  options.nmr_dir = nmr_dir;
  auto created = Engine::Create(options);
  if (!created) {
    std::cerr << "cannot create the engine: " << created.error().message
              << "\n";
    return 4;
  }
  Engine& engine = **created;

  std::printf(
      "CPU ms; engine/clingo ratios. first: priority extension vs clingo's "
      "first answer set; second: 'is there another one?' vs clingo's second; "
      "all: at most %d extensions vs clingo's answer sets (N+: cut by the "
      "bound).\n",
      max);
  std::printf(
      "%-10s %-24s %6s %7s %7s | %8s %8s %5s | %8s %8s %5s | %8s %8s "
      "%5s\n",
      "family", "theory", "rules", "ext", "clingo", "first", "clingo", "ratio",
      "second", "clingo", "ratio", "all", "clingo", "ratio");
  int disagreements = 0;
  for (const Theory& theory : theories) {
    Row row;
    if (!Measure(engine, theory, max, scratch, source, row)) return 2;
    const bool agree = !row.error && row.engine_count == row.clingo_count;
    if (!agree) ++disagreements;
    std::printf(
        "%-10s %-24s %6zu %7s %7s | %8.1f %8.1f %5s | %8.1f %8.1f %5s | %8.1f "
        "%8.1f %5s%s\n",
        row.family.c_str(), row.name.c_str(), row.rules,
        row.engine_count.c_str(), row.clingo_count.c_str(), row.e_first,
        row.c_first, Ratio(row.e_first, row.c_first).c_str(), row.e_second,
        row.c_second, Ratio(row.e_second, row.c_second).c_str(), row.e_all,
        row.c_all, Ratio(row.e_all, row.c_all).c_str(),
        agree ? "" : "  <- the counts differ");
    std::fflush(stdout);
  }
  std::error_code ec;
  fs::remove_all(scratch, ec);
  return disagreements == 0 ? 0 : 3;
} catch (const std::exception& e) {
  std::cerr << "nmr_bench_extensions: internal error: " << e.what() << "\n";
  return 4;
}

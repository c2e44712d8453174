// nmr_bench_engine: the engine's cost per extension on a theory of the
// paper's size and on synthetic theories of growing size (doc/benchmarks.md,
// "Engine performance"). A benchmark program, not a test: it prints figures.
//
//   nmr_bench_engine [--nmr-dir DIR] [--seconds S] [--sizes N,N,...]
//                    [--pause-ms P]
//
// Each measurement repeats SetObservations + ComputeExtension (an extension
// computed from W_obs, as at the start of a decision cycle) for about S
// seconds (default 2, at least 11 times) and
// prints the median and 99th percentile of the wall time per extension, the
// median CPU time of the engine's thread (which the load of a shared machine
// does not inflate) and the logical inferences of one extension. With
// --pause-ms, each repetition first sleeps P ms (not timed), as a decision
// node's engine does between cycles. Then the
// median times of the synthetic theories are fitted against their rule count
// (least squares): slope, intercept and R^2.
//
// Every theory is measured in a child process of its own.
//
// The synthetic theory of N rules is a chain of N/4 stages; stage i holds
//   w<i> :: c<i-1>(X) -> c<i>(X).                      (the chain)
//   d<i> :: c<i>(X) :> a<i>(X).                        (a default)
//   x<i> :: c<i>(X), mark<i mod 7>(X) -> ~a<i>(X).     (its exception)
//   v<i> :: a<i>(X), lim(X, L), L > <i mod 10> -> b<i>(X).  (arithmetic)
// and W_obs holds 12 literals about four objects o1..o4 (c0, marks, limits),
// so every stage derives a few literals for each object: the work is
// proportional to the number of rules.
#include <stdlib.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "bench_theories.h"
#include "eval_options.h"
#include "nmr_deliberation/common/arguments.h"
#include "nmr_deliberation/reasoning/engine.h"

namespace {

namespace fs = std::filesystem;
using nmr_deliberation::reasoning::Engine;
using nmr_deliberation::reasoning::EngineOptions;
using nmr_deliberation::reasoning::Literal;
using nmr_deliberation::reasoning::SyntheticObservations;
using nmr_deliberation::reasoning::SyntheticTheory;

struct Figures {
  std::string name;
  std::size_t rules = 0;
  std::size_t defaults = 0;
  std::size_t repetitions = 0;
  double load_ms = 0;
  double median_ms = 0;
  double p99_ms = 0;
  double cpu_median_ms = 0;  // CPU time of this thread: load-independent
  std::int64_t inferences = 0;
  std::size_t literals = 0;
};

double ThreadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 +
         static_cast<double>(t.tv_nsec) / 1e6;
}

double Percentile(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  const std::size_t index = static_cast<std::size_t>(std::ceil(
                                p * static_cast<double>(values.size()))) -
                            1;
  return values[std::min(index, values.size() - 1)];
}

bool Measure(Engine& engine, const std::string& name,
             const std::vector<std::string>& files,
             const std::vector<Literal>& observations, double seconds,
             int pause_ms, Figures& figures) {
  figures.name = name;
  const auto load_start = std::chrono::steady_clock::now();
  const auto loaded = engine.LoadTheory(files);
  figures.load_ms = std::chrono::duration<double, std::milli>(
                        std::chrono::steady_clock::now() - load_start)
                        .count();
  if (!loaded) {
    std::cerr << name << ": " << loaded.error().message << "\n";
    return false;
  }
  figures.rules = loaded->defaults + loaded->w_rules;
  figures.defaults = loaded->defaults;
  std::vector<double> times;
  std::vector<double> cpu;
  std::vector<std::int64_t> inferences;
  // The engine keeps the closure of W_obs while the observations stay the
  // same; each repetition changes them, by a literal no rule mentions, as
  // consecutive decision cycles do, so that every extension is computed
  // from W_obs.
  std::vector<std::vector<Literal>> rounds(2, observations);
  rounds[0].push_back("nmr_bench_round(0)");
  rounds[1].push_back("nmr_bench_round(1)");
  const auto start = std::chrono::steady_clock::now();
  while (times.size() < 11 ||
         std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
                 .count() < seconds) {
    if (pause_ms > 0) usleep(static_cast<useconds_t>(pause_ms) * 1000);
    const double c0 = ThreadCpuMs();
    const auto t0 = std::chrono::steady_clock::now();
    const auto observed = engine.SetObservations(rounds[times.size() % 2]);
    const auto result = engine.ComputeExtension();
    const auto t1 = std::chrono::steady_clock::now();
    cpu.push_back(ThreadCpuMs() - c0);
    if (!observed || !result) {
      std::cerr << name << ": "
                << (!observed ? observed.error().message
                              : result.error().message)
                << "\n";
      return false;
    }
    if (result->inconsistency) {
      std::cerr << name << ": the observations are inconsistent\n";
      return false;
    }
    times.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    inferences.push_back(result->cost.inferences);
    figures.literals = result->extension.literals.size();
  }
  figures.repetitions = times.size();
  figures.median_ms = Percentile(times, 0.5);
  figures.p99_ms = Percentile(times, 0.99);
  figures.cpu_median_ms = Percentile(cpu, 0.5);
  std::sort(inferences.begin(), inferences.end());
  figures.inferences = inferences[inferences.size() / 2];
  return true;
}

void Print(const Figures& f) {
  std::printf("%-22s %7zu %8zu %6zu %9.2f %10.3f %10.3f %10.3f %11lld %8zu\n",
              f.name.c_str(), f.rules, f.defaults, f.repetitions, f.load_ms,
              f.median_ms, f.p99_ms, f.cpu_median_ms,
              static_cast<long long>(f.inferences), f.literals);
  std::fflush(stdout);
}

struct Fit {
  double slope = 0, intercept = 0, r2 = 0;
};

Fit LeastSquares(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sx += x[i];
    sy += y[i];
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
  }
  Fit fit;
  fit.slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  fit.intercept = (sy - fit.slope * sx) / n;
  const double mean = sy / n;
  double residual = 0, total = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double e = y[i] - (fit.intercept + fit.slope * x[i]);
    residual += e * e;
    total += (y[i] - mean) * (y[i] - mean);
  }
  fit.r2 = total > 0 ? 1 - residual / total : 1;
  return fit;
}

std::vector<std::string> PlFiles(const fs::path& folder) {
  std::vector<std::string> files;
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return files;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.is_regular_file() && entry.path().extension() == ".pl") {
      files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

struct Job {
  std::string name;
  std::vector<std::string> files;
  std::vector<Literal> observations;
  bool synthetic = false;
};

// Measures one theory in a child process with an engine of its own, so
// that no measurement inherits what an earlier one left in the engine
// (SWI-Prolog is initialised once per process). The child sends its
// figures back through a pipe.
bool MeasureInChild(const Job& job, const std::string& nmr_dir, double seconds,
                    int pause_ms, Figures& figures) {
  int channel[2];
  if (pipe(channel) != 0) {
    std::perror("pipe");
    return false;
  }
  std::fflush(stdout);
  const pid_t child = fork();
  if (child < 0) {
    std::perror("fork");
    return false;
  }
  if (child == 0) {
    close(channel[0]);
    EngineOptions options;
    options.nmr_dir = nmr_dir;
    auto created = Engine::Create(options);
    if (!created) {
      std::cerr << job.name << ": " << created.error().message << "\n";
      _exit(4);
    }
    Figures f;
    if (!Measure(**created, job.name, job.files, job.observations, seconds,
                 pause_ms, f)) {
      _exit(3);
    }
    char line[512];
    const int n = std::snprintf(
        line, sizeof line, "%zu %zu %zu %.6f %.6f %.6f %.6f %lld %zu\n",
        f.rules, f.defaults, f.repetitions, f.load_ms, f.median_ms, f.p99_ms,
        f.cpu_median_ms, static_cast<long long>(f.inferences), f.literals);
    const bool written = write(channel[1], line, n) == n;
    _exit(written ? 0 : 4);
  }
  close(channel[1]);
  std::string text;
  char buffer[512];
  for (ssize_t n; (n = read(channel[0], buffer, sizeof buffer)) > 0;) {
    text.append(buffer, static_cast<std::size_t>(n));
  }
  close(channel[0]);
  int wait_status = 0;
  waitpid(child, &wait_status, 0);
  if (WIFSIGNALED(wait_status)) {
    std::cerr << job.name << ": the measuring process died of signal "
              << WTERMSIG(wait_status) << "\n";
    return false;
  }
  if (!WIFEXITED(wait_status) || WEXITSTATUS(wait_status) != 0) return false;
  long long inferences = 0;
  figures.name = job.name;
  if (std::sscanf(text.c_str(), "%zu %zu %zu %lf %lf %lf %lf %lld %zu",
                  &figures.rules, &figures.defaults, &figures.repetitions,
                  &figures.load_ms, &figures.median_ms, &figures.p99_ms,
                  &figures.cpu_median_ms, &inferences,
                  &figures.literals) != 9) {
    std::cerr << job.name << ": unreadable figures '" << text << "'\n";
    return false;
  }
  figures.inferences = inferences;
  return true;
}

}  // namespace

int main(int argc, char** argv) try {
  std::string nmr_dir = NMR_SOURCE_DIR "/rules/nmr";
  double seconds = 2.0;
  int pause_ms = 0;
  std::vector<int> sizes = {100, 1000, 2500, 5000, 10000};
  auto parsed =
      nmr_deliberation::ArgumentParser()
          .Value("--nmr-dir", &nmr_dir)
          .Number("--seconds", &seconds)
          .Integer("--pause-ms", &pause_ms)
          .Value("--sizes",
                 [&sizes](const std::string& list)
                     -> nmr_deliberation::Expected<void> {
                   sizes.clear();
                   std::stringstream items(list);
                   for (std::string item; std::getline(items, item, ',');) {
                     sizes.push_back(std::atoi(item.c_str()));
                   }
                   return {};
                 })
          .ParseOptionsOnly(argc, argv);
  if (!parsed) {
    std::cerr << "nmr_bench_engine: " << parsed.error().message
              << "\nusage: nmr_bench_engine [--nmr-dir DIR] [--seconds S] "
                 "[--sizes N,N,...] [--pause-ms P]\n";
    return 1;
  }
  std::string folder_pattern =
      (fs::temp_directory_path() / "nmr_bench_engine.XXXXXX").string();
  if (mkdtemp(folder_pattern.data()) == nullptr) {
    std::perror("mkdtemp");
    return 4;
  }
  const fs::path scratch = folder_pattern;

  const std::string source = NMR_SOURCE_DIR;
  const auto paper_obs = nmr_deliberation::reasoning::ReadObservationFile(
      source + "/test/data/observations/paper_size_underwater.obs");
  if (!paper_obs) {
    std::cerr << paper_obs.error().message << "\n";
    return 2;
  }
  std::vector<Literal> paper_literals;
  for (const auto& line : *paper_obs) paper_literals.push_back(line.literal);

  std::vector<Job> jobs;
  for (const auto& [name, folder] :
       std::vector<std::pair<std::string, std::string>>{
           {"paper_size", source + "/test/data/theories/paper_size"},
           {"rules/auv", source + "/rules/auv"}}) {
    const std::vector<std::string> files = PlFiles(folder);
    if (!files.empty()) jobs.push_back({name, files, paper_literals, false});
  }
  for (int n : sizes) {
    const fs::path file = scratch / ("synthetic_" + std::to_string(n) + ".pl");
    std::ofstream(file) << SyntheticTheory(n);
    jobs.push_back({"synthetic_" + std::to_string(n),
                    {file.string()},
                    SyntheticObservations(),
                    true});
  }

  std::printf("%-22s %7s %8s %6s %9s %10s %10s %10s %11s %8s\n", "theory",
              "rules", "defaults", "reps", "load_ms", "median_ms", "p99_ms",
              "cpu_ms", "inferences", "literals");
  int status = 0;
  std::vector<double> rules, medians, cpu_medians, inferences;
  for (const Job& job : jobs) {
    Figures figures;
    if (!MeasureInChild(job, nmr_dir, seconds, pause_ms, figures)) {
      status = 3;
      continue;
    }
    Print(figures);
    if (job.synthetic) {
      rules.push_back(static_cast<double>(figures.rules));
      medians.push_back(figures.median_ms);
      cpu_medians.push_back(figures.cpu_median_ms);
      inferences.push_back(static_cast<double>(figures.inferences));
    }
  }
  if (rules.size() >= 2) {
    const Fit time = LeastSquares(rules, medians);
    const Fit cpu = LeastSquares(rules, cpu_medians);
    const Fit count = LeastSquares(rules, inferences);
    std::printf(
        "fit of median time vs rules: slope %.6f ms/rule (%.3f ms per 1000 "
        "rules), intercept %.3f ms, R^2 %.4f\n",
        time.slope, time.slope * 1000, time.intercept, time.r2);
    std::printf(
        "fit of median CPU time vs rules: slope %.6f ms/rule, intercept "
        "%.3f ms, R^2 %.4f\n",
        cpu.slope, cpu.intercept, cpu.r2);
    std::printf(
        "fit of inferences vs rules: slope %.1f inferences/rule, "
        "intercept %.0f, R^2 %.4f\n",
        count.slope, count.intercept, count.r2);
  }
  std::error_code ec;
  fs::remove_all(scratch, ec);
  return status;
} catch (const std::exception& e) {
  std::cerr << "nmr_bench_engine: internal error: " << e.what() << "\n";
  return 4;
}

// libFuzzer target: the PDDL parser, the grounding and the plan validator on
// a domain, a problem and a plan read from one input.
//
// Input: the domain's text, then optionally a line ";;; problem" and the
// problem's text, then optionally a line ";;; plan" and a plan (FF's output
// or one "(action arg ...)" a line). A file of test/data/pddl alone is a
// domain. Before it is split, the input is expanded by two macros, so that a
// few mutated bytes stand for deep nesting and long bodies (plain byte
// mutation does not reach 20,000 nested formulas):
//   {N*TEXT}  TEXT N times, e.g. "{20000*(and }(p){20000*)}"
//   {N#NAME}  "NAME0 NAME1 ... NAME<N-1> ", e.g. "(:objects {10000#o})"
// (TEXT and NAME end at the first '}'; N is decimal; the expansion stops
// growing at 1 MiB.) The custom mutator inserts such macros around and in
// place of balanced lists of the input, the rest of the time it leaves the
// mutation to libFuzzer.
//
// What must hold: no crash, no sanitizer report, every error message names
// its file, and the grounding and the validator end within their bounds.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "macros.h"
#include "nmr_deliberation/planning/grounding.h"
#include "nmr_deliberation/planning/pddl.h"
#include "nmr_deliberation/planning/validator.h"

extern "C" size_t LLVMFuzzerMutate(uint8_t* data, size_t size, size_t max_size);

namespace {

using nmr_deliberation::fuzz::Closing;
using nmr_deliberation::fuzz::Expand;
using nmr_deliberation::fuzz::Openings;
using nmr_deliberation::fuzz::Part;
using nmr_deliberation::planning::Ground;
using nmr_deliberation::planning::GroundingLimits;
using nmr_deliberation::planning::ParseDomain;
using nmr_deliberation::planning::ParsePlan;
using nmr_deliberation::planning::ParseProblem;
using nmr_deliberation::planning::ToPddl;
using nmr_deliberation::planning::ValidatePlan;
using nmr_deliberation::planning::ValidationLimits;

// Every error must name its file first ("FILE:LINE:COL: ..." or "FILE: ...").
void CheckNamed(const std::string& message, const std::string& file) {
  if (message.compare(0, file.size(), file) != 0) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input =
      Expand(std::string_view(reinterpret_cast<const char*>(data), size));
  const std::string_view domain_text = Part(input, "", "\n;;; problem\n");
  const std::string_view problem_text =
      Part(input, "\n;;; problem\n", "\n;;; plan\n");
  const std::string_view plan_text = Part(input, "\n;;; plan\n", "");

  auto domain = ParseDomain(domain_text, "domain.pddl");
  if (!domain) {
    CheckNamed(domain.error().message, "domain.pddl:");
    return 0;
  }
  auto problem = ParseProblem(problem_text, "problem.pddl", *domain);
  if (!problem) {
    CheckNamed(problem.error().message, "problem.pddl:");
    return 0;
  }
  (void)ToPddl(problem->goal);

  // Small bounds: a runaway ends soon, and its mutants too.
  GroundingLimits grounding_limits;
  grounding_limits.time_limit_seconds = 0.1;
  grounding_limits.max_bytes = size_t{64} << 20;
  auto grounded = Ground(*domain, *problem, grounding_limits);
  if (!grounded && grounded.error().message.empty()) std::abort();

  auto plan = ParsePlan(plan_text, "plan.txt");
  if (!plan) {
    CheckNamed(plan.error().message, "plan.txt:");
    return 0;
  }
  ValidationLimits validation_limits;
  validation_limits.time_limit_seconds = 0.1;
  const auto check = ValidatePlan(*domain, *problem, *plan, validation_limits);
  if (!check.valid && check.message.empty()) std::abort();
  return 0;
}

// Structure-aware mutation: half of the time libFuzzer's own, otherwise a
// balanced list "(...)" of the input is wrapped in N connectives, repeated
// N times, or a long list of names is inserted after an opening parenthesis.
extern "C" size_t LLVMFuzzerCustomMutator(uint8_t* data, size_t size,
                                          size_t max_size, unsigned int seed) {
  std::minstd_rand rng(seed);
  if (rng() % 2 == 0 || size == 0) {
    return LLVMFuzzerMutate(data, size, max_size);
  }
  const std::string in(reinterpret_cast<const char*>(data), size);
  const std::vector<size_t> opens = Openings(in, "(");
  if (opens.empty()) return LLVMFuzzerMutate(data, size, max_size);
  const size_t begin = opens[rng() % opens.size()];
  const size_t end = Closing(in, begin);
  // Mostly small counts: the large ones make slow inputs.
  static const char* const kCounts[] = {"2",    "2",    "30",    "30",
                                        "1000", "1000", "25000", "400000"};
  const std::string n = kCounts[rng() % 8];
  static const char* const kWrappers[] = {
      "(and ",         "(not ",         "(or ",         "(imply () ",
      "(forall (?v) ", "(exists (?v) ", "(when (and) ", "(",
  };
  std::string out;
  switch (rng() % 3) {
    case 0:  // nesting
      out = in.substr(0, begin) + "{" + n + "*" + kWrappers[rng() % 8] + "}" +
            in.substr(begin, end + 1 - begin) + "{" + n + "*)}" +
            in.substr(end + 1);
      break;
    case 1:  // a long body
      out = in.substr(0, begin) + "{" + n + "*" +
            in.substr(begin, end + 1 - begin) + "}" + in.substr(end + 1);
      break;
    default: {  // many names (objects, parameters, arguments)
      static const char* const kNames[] = {"o", "?x", "t", "- t o"};
      const size_t space = in.find(' ', begin);
      const size_t pos =
          rng() % 2 || space == std::string::npos ? begin + 1 : space;
      out = in.substr(0, pos) + " {" + n + "#" + kNames[rng() % 4] + "} " +
            in.substr(pos);
    }
  }
  if (out.size() > max_size) return LLVMFuzzerMutate(data, size, max_size);
  std::copy(out.begin(), out.end(), data);
  return out.size();
}

// libFuzzer target: the observation store and the literal formatting the
// decision node applies to the skill layer's strings, then the engine
// reading those literals.
//
// Input: one record a line, fields separated by '|', expanded first by the
// nesting macros of macros.h:
//   r|NAME|STATE            a resource state
//   d|NAME|V[|V|V]          a datum (values read with strtod)
//   s|ID|SKILL|ARG...|K     a skill status, K a digit (running, success,
//                           failure, interrupted)
//   t|ID|SKILL|ARG...       a trigger the node sent
// Any other line is ignored. Names, states, skills and arguments are
// arbitrary bytes, as a skill-layer message may hold.
//
// What must hold: no crash, no sanitizer report; every literal the store
// writes reads back (decision/term.h) as the same text; the engine takes
// them all, unless one is not UTF-8 (then a syntax error saying so); and the
// extension of a theory that copies them holds at least as many literals.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "embedded_engine.h"
#include "macros.h"
#include "nmr_deliberation/common/utf8.h"
#include "nmr_deliberation/decision/observation_store.h"
#include "nmr_deliberation/decision/term.h"
#include "nmr_deliberation/reasoning/engine.h"

extern "C" const char* __asan_default_options() { return "detect_leaks=0"; }

namespace {

using nmr_deliberation::ErrorCode;
using nmr_deliberation::InvalidUtf8Offset;
using nmr_deliberation::decision::ObservationStore;
using nmr_deliberation::decision::ParseLiteral;
using nmr_deliberation::decision::SkillCall;
using nmr_deliberation::decision::SkillState;
using nmr_deliberation::fuzz::Expand;
using nmr_deliberation::fuzz::Split;
using nmr_deliberation::reasoning::Engine;

[[noreturn]] void Fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "%s: %.300s\n", what, detail.c_str());
  std::abort();
}

// The engine, with a theory that copies the store's literals.
Engine& TheEngine() {
  static Engine& engine = []() -> Engine& {
    Engine& e = nmr_deliberation::fuzz::EmbeddedEngine();
    std::string folder = "/tmp/nmr_fuzz_observations.XXXXXX";
    if (mkdtemp(folder.data()) == nullptr) std::abort();
    const std::string rules = folder + "/copy.pl";
    std::ofstream(rules) << "w_r :: resource(N, S) -> r(N, S).\n"
                            "w_s :: skill(C, S) -> s(C, S).\n"
                            "w_ok :: succeeded(C) -> ok(C).\n";
    auto loaded = e.LoadTheory({rules});
    if (!loaded) Fail("cannot load the theory", loaded.error().message);
    return e;
  }();
  return engine;
}

SkillCall CallOf(const std::vector<std::string>& f, std::size_t from,
                 std::size_t to) {
  SkillCall call;
  call.skill = f[from];
  for (std::size_t i = from + 1; i < to; ++i) call.args.push_back(f[i]);
  return call;
}

void Apply(ObservationStore& store, const std::vector<std::string>& f) {
  if (f.size() < 3 || f[0].size() != 1) return;
  const std::uint64_t id = std::strtoull(f[1].c_str(), nullptr, 10) % 1000;
  switch (f[0][0]) {
    case 'r':
      store.UpdateResource(f[1], f[2], 1.0);
      break;
    case 'd': {
      std::vector<double> values;
      for (std::size_t i = 2; i < f.size(); ++i) {
        values.push_back(std::strtod(f[i].c_str(), nullptr));
      }
      store.UpdateDatum(f[1], values, 1.0);
      break;
    }
    case 's': {
      if (f.size() < 4) return;
      const char k = f.back().empty() ? '0' : f.back()[0];
      static const SkillState kStates[] = {
          SkillState::kRunning, SkillState::kSuccess, SkillState::kFailure,
          SkillState::kInterrupted};
      store.UpdateSkillStatus(id, CallOf(f, 2, f.size() - 1),
                              kStates[static_cast<unsigned char>(k) % 4],
                              "reason");
      break;
    }
    case 't':
      store.RecordTrigger(id, CallOf(f, 2, f.size()), 1.0);
      break;
    default:
      break;
  }
}

}  // namespace

// Prolog is started before the first input, so that its start is not
// counted in that input's time.
extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  TheEngine();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Engine& engine = TheEngine();
  const std::string input =
      Expand(std::string_view(reinterpret_cast<const char*>(data), size));
  ObservationStore store;
  for (const std::string& line : Split(input, '\n')) {
    Apply(store, Split(line, '|'));
  }
  const std::vector<std::string> literals = store.Literals(1.5, 10.0);
  bool utf8 = true;
  for (const std::string& literal : literals) {
    auto parsed = ParseLiteral(literal);
    if (!parsed) Fail("a literal the store wrote does not read back", literal);
    if (ToString(*parsed) != literal) {
      Fail("a literal reads back as another text", literal);
    }
    utf8 = utf8 && !InvalidUtf8Offset(literal);
  }
  auto observed = engine.SetObservations(literals);
  if (!observed) {
    if (utf8 || observed.error().code != ErrorCode::kSyntax ||
        observed.error().message.find("not UTF-8") == std::string::npos) {
      Fail("the engine refused the store's literals", observed.error().message);
    }
  } else {
    auto extension = engine.ComputeExtension();
    if (!extension) Fail("no extension", extension.error().message);
    const std::set<std::string> distinct(literals.begin(), literals.end());
    if (extension->extension.literals.size() < distinct.size()) {
      Fail("the extension lost literals", std::to_string(distinct.size()));
    }
  }
  return 0;
}

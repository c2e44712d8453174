// libFuzzer target: the rule reader and the engine, through the Engine API,
// on a rule file, observations and a literal to explain read from one input.
//
// Input: the rule file's text, then optionally a line "%%% obs" and one
// observation a line, then optionally a line "%%% why" and a literal. A rule
// file of test/data or rules/ alone is a theory without observations. The
// input is first expanded by the nesting macros of macros.h ({N*TEXT},
// {N#NAME}); the custom mutator wraps a term of the input in N functors,
// brackets or prefix operators, repeats it N times (long bodies), or
// inserts a long number, the rest of the time it leaves the mutation to
// libFuzzer.
//
// Each input is loaded, observed, its priority extension, an explanation
// and up to 4 extensions computed; what must hold: no crash, no sanitizer
// report, every load error names the file (a resource error names a rule),
// no reply the wrapper cannot read (kInternal), and then the engine still
// answers: a small theory loads and gives its extension.
//
// The engine is embedded_engine.h's.
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "embedded_engine.h"
#include "macros.h"
#include "nmr_deliberation/reasoning/engine.h"

extern "C" size_t LLVMFuzzerMutate(uint8_t* data, size_t size, size_t max_size);

extern "C" const char* __asan_default_options() { return "detect_leaks=0"; }

namespace {

using nmr_deliberation::ErrorCode;
using nmr_deliberation::fuzz::Closing;
using nmr_deliberation::fuzz::Expand;
using nmr_deliberation::fuzz::Openings;
using nmr_deliberation::fuzz::Part;
using nmr_deliberation::fuzz::Split;
using nmr_deliberation::reasoning::Engine;

// A folder of this process for the rule files.
const std::string& Folder() {
  static const std::string folder = [] {
    std::string pattern = "/tmp/nmr_fuzz_engine.XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) std::abort();
    return pattern;
  }();
  return folder;
}

std::string Write(const std::string& name, std::string_view text) {
  const std::string path = Folder() + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) std::abort();
  return path;
}

// An error the wrapper could not make sense of is a fault of the engine.
template <typename T>
void CheckReadable(const T& result) {
  if (!result.ok() && result.error().code == ErrorCode::kInternal) {
    std::fprintf(stderr, "internal error: %s\n",
                 result.error().message.c_str());
    std::abort();
  }
}

// The non-empty lines of `text`.
std::vector<std::string> Lines(std::string_view text) {
  std::vector<std::string> lines = Split(text, '\n');
  lines.erase(std::remove(lines.begin(), lines.end(), ""), lines.end());
  return lines;
}

// The engine answers after whatever the input did.
void CheckAlive(Engine& engine, const std::string& alive_rules) {
  auto loaded = engine.LoadTheory({alive_rules});
  auto observed = engine.SetObservations({"fuzz_alive"});
  auto result = engine.ComputeExtension();
  if (!loaded.ok() || !observed.ok() || !result.ok() ||
      !result->extension.Contains("alive")) {
    std::fprintf(stderr, "the engine no longer answers\n");
    std::abort();
  }
}

}  // namespace

// Prolog is started before the first input, so that its start is not
// counted in that input's time.
extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  nmr_deliberation::fuzz::EmbeddedEngine();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Engine& engine = nmr_deliberation::fuzz::EmbeddedEngine();
  static const std::string alive_rules =
      Write("alive.pl", "w_alive :: fuzz_alive -> alive.\n");
  const std::string input =
      Expand(std::string_view(reinterpret_cast<const char*>(data), size));
  const std::string rules = Write("rules.pl", Part(input, "", "\n%%% obs\n"));
  const std::vector<std::string> observations =
      Lines(Part(input, "\n%%% obs\n", "\n%%% why\n"));
  const std::string why(Part(input, "\n%%% why\n", ""));

  auto loaded = engine.LoadTheory({rules});
  CheckReadable(loaded);
  if (!loaded.ok() && loaded.error().code != ErrorCode::kResource &&
      loaded.error().message.find(rules) == std::string::npos) {
    std::fprintf(stderr, "a load error without its file: %s\n",
                 loaded.error().message.c_str());
    std::abort();
  }
  if (loaded.ok()) {
    auto observed = engine.SetObservations(observations);
    CheckReadable(observed);
    auto extension = engine.ComputeExtension();
    CheckReadable(extension);
    if (extension.ok() && !extension->inconsistency) {
      const auto& literals = extension->extension.literals;
      auto explained =
          engine.Explain(!why.empty() || literals.empty() ? why : literals[0]);
      CheckReadable(explained);
      auto with = engine.ComputeExtensionWith({why.empty() ? "p" : why});
      CheckReadable(with);
    }
    auto all = engine.ComputeAllExtensions(4);
    CheckReadable(all);
  }
  CheckAlive(engine, alive_rules);
  return 0;
}

// Structure-aware mutation: half of the time libFuzzer's own, otherwise a
// term of the input (from a name to its closing bracket) is wrapped in N
// functors, lists, parentheses or prefix operators, repeated N times with
// ", " between (a long body), or a long number is inserted.
extern "C" size_t LLVMFuzzerCustomMutator(uint8_t* data, size_t size,
                                          size_t max_size, unsigned int seed) {
  std::minstd_rand rng(seed);
  if (rng() % 2 == 0 || size == 0) {
    return LLVMFuzzerMutate(data, size, max_size);
  }
  const std::string in(reinterpret_cast<const char*>(data), size);
  const std::vector<std::size_t> opens = Openings(in, "([");
  static const char* const kCounts[] = {"2",    "30",    "999",
                                        "1001", "25000", "400000"};
  const std::string n = kCounts[rng() % 6];
  std::string out;
  const unsigned choice = opens.empty() ? 3 : rng() % 4;
  if (choice == 3) {  // a long number somewhere
    const std::size_t pos = rng() % (in.size() + 1);
    static const char* const kDigits[] = {"7", "1_0", "9"};
    out = in.substr(0, pos) + "{" + n + "*" + kDigits[rng() % 3] + "}" +
          in.substr(pos);
  } else {
    const std::size_t open = opens[rng() % opens.size()];
    std::size_t begin = open;
    while (begin > 0 &&
           (std::isalnum(static_cast<unsigned char>(in[begin - 1])) != 0 ||
            in[begin - 1] == '_')) {
      --begin;
    }
    const std::size_t end = Closing(in, open);
    const std::string term = in.substr(begin, end + 1 - begin);
    if (choice == 0) {  // nesting
      static const char* const kOpen[] = {"f(", "[", "(", "- ", "~ ", "g(a, "};
      static const char* const kClose[] = {")", "]", ")", "", "", ")"};
      const unsigned k = rng() % 6;
      out = in.substr(0, begin) + "{" + n + "*" + kOpen[k] + "}" + term + "{" +
            n + "*" + kClose[k] + "}" + in.substr(end + 1);
    } else if (choice == 1) {  // a long body
      out = in.substr(0, begin) + term + "{" + n + "*, " + term + "}" +
            in.substr(end + 1);
    } else {  // a power, a shift
      static const char* const kOps[] = {" ^ ", " ** ", " << ", " >> -"};
      out = in.substr(0, begin) + "X is 7" + kOps[rng() % 4] + "{3*9}, " +
            term + in.substr(end + 1);
    }
  }
  if (out.size() > max_size) return LLVMFuzzerMutate(data, size, max_size);
  std::copy(out.begin(), out.end(), data);
  return out.size();
}

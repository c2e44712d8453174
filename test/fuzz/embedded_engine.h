// The Engine of a fuzz target: SWI-Prolog is embedded once per process, at
// the first input, with the source tree's rules/nmr, 256 MiB stacks and a
// small inference limit, so that a runaway theory ends soon. Its
// allocations live as long as the process, so the targets turn leak
// detection off.
#ifndef NMR_DELIBERATION_TEST_FUZZ_EMBEDDED_ENGINE_H_
#define NMR_DELIBERATION_TEST_FUZZ_EMBEDDED_ENGINE_H_

#include <cstdio>
#include <cstdlib>
#include <memory>

#include "nmr_deliberation/reasoning/engine.h"

namespace nmr_deliberation::fuzz {

inline reasoning::Engine& EmbeddedEngine() {
  static std::unique_ptr<reasoning::Engine> engine = [] {
    reasoning::EngineOptions options;
    options.nmr_dir = NMR_SOURCE_DIR "/rules/nmr";
    options.stack_limit_bytes = std::size_t{256} << 20;
    options.inference_limit = 2'000'000;
    auto created = reasoning::Engine::Create(options);
    if (!created) {
      std::fprintf(stderr, "cannot create the engine: %s\n",
                   created.error().message.c_str());
      std::abort();
    }
    return std::move(created).value();
  }();
  return *engine;
}

}  // namespace nmr_deliberation::fuzz

#endif  // NMR_DELIBERATION_TEST_FUZZ_EMBEDDED_ENGINE_H_

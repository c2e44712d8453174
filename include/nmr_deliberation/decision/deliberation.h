// The decision cycle as the node runs it, built in one place from the
// node's options (cartographer's CreateMapBuilder(options)): the engine
// with the theory in force (a private copy of ~rules_dir, LiveTheory), the
// mission, the problem writer, the planner of ~planner_mode, the steady
// clock, the Deliberator that uses them, the resources the contract
// accepts, and the trace. decision_node, nmr_bench_mission and nmr_soak
// all build it here, so that a benchmark measures what the node runs.
#ifndef NMR_DELIBERATION_DECISION_DELIBERATION_H_
#define NMR_DELIBERATION_DECISION_DELIBERATION_H_

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "nmr_deliberation/common/expected.h"
#include "nmr_deliberation/decision/clock.h"
#include "nmr_deliberation/decision/deliberator.h"
#include "nmr_deliberation/decision/live_theory.h"
#include "nmr_deliberation/decision/observation_store.h"
#include "nmr_deliberation/decision/options.h"
#include "nmr_deliberation/decision/planner.h"
#include "nmr_deliberation/decision/trace_writer.h"
#include "nmr_deliberation/reasoning/engine.h"

namespace nmr_deliberation::decision {

// The package's executables the live theory runs to check a reload.
struct DeliberationTools {
  std::string nmr_eval;
  std::string nmr_lint;
};

// Owns the parts; the Deliberator refers to the engine, the planner and
// the clock, so the whole stays where CreateDeliberation put it.
struct Deliberation {
  std::unique_ptr<reasoning::Engine> engine;
  std::unique_ptr<LiveTheory> live;
  reasoning::TheoryInfo theory;  // the theory installed at start
  std::unique_ptr<Planner> planner;
  std::unique_ptr<Clock> clock;
  std::unique_ptr<Deliberator> deliberator;  // holds the mission
  std::optional<TraceWriter> trace;          // with ~trace_file only
};

// Builds the cycle of `options` (checked: OptionsFromParameters; its
// planner_mode resolved). Each error names the parameter it comes from
// ("~rules_dir: the theory does not load: ...", "~mission: m.yaml:3: ...").
Expected<std::unique_ptr<Deliberation>> CreateDeliberation(
    const Options& options, const DeliberationTools& tools);

// The resources of the contract file (~contract) and their states, a
// resource that takes waypoint names taking those of `waypoints`; ""
// accepts every resource and state (an empty KnownResources). A contract
// that does not load is the loader's error (file, line, field).
Expected<KnownResources> LoadKnownResources(
    const std::string& contract_file,
    const std::vector<std::string>& waypoints);

}  // namespace nmr_deliberation::decision

#endif  // NMR_DELIBERATION_DECISION_DELIBERATION_H_

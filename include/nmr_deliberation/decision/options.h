// The decision node's configuration: every private parameter, read and
// checked in one place (config/decision_node.yaml documents each one with
// its unit and default).
#ifndef NMR_DELIBERATION_DECISION_OPTIONS_H_
#define NMR_DELIBERATION_DECISION_OPTIONS_H_

#include <map>
#include <string>
#include <variant>
#include <vector>

#include "nmr_deliberation/common/expected.h"
#include "nmr_deliberation/decision/planner.h"

namespace nmr_deliberation::decision {

struct Options {
  double rate_hz = 1.0;                   // ~rate: cycles per second
  std::string rules_dir;                  // ~rules_dir: every .pl in it, sorted
  std::string nmr_dir;                    // ~nmr_dir: the engine's own modules
  std::string domain;                     // ~domain: PDDL domain file
  std::string mission;                    // ~mission: mission YAML file
  std::string planner_command;            // ~planner_command, as given
  std::vector<std::string> planner_argv;  // it, split, ffplan resolved
  double planner_timeout_s = 1.0;         // ~planner_timeout
  double max_observation_age_s = 3.0;     // ~max_observation_age
  double status_timeout_s = 3.0;          // ~status_timeout
  std::string trace_file;                 // ~trace_file; empty: none
  // ~contract: the skill-layer contract whose resources and states the node
  // accepts; empty: every resource and state.
  std::string contract;
  int diagnostics_window = 60;    // ~diagnostics_window: cycles
  double trace_max_mb = 100.0;    // ~trace_max_size: MB; 0: no limit
  double clock_timeout_s = 3.0;   // ~clock_timeout: wall seconds
  int fallback_error_cycles = 5;  // ~fallback_error_cycles
  // ~watch_rules: reload the theory when a .pl file of rules_dir changes.
  bool watch_rules = false;
  // ~reload_check_cycles: a new theory is evaluated on the W_obs of this
  // many latest cycles before it replaces the one in force.
  int reload_check_cycles = 5;
  double reload_timeout_s = 10.0;  // ~reload_timeout: per evaluation, wall
  // ~planner_mode, resolved (ResolvePlannerMode).
  PlannerMode planner_mode = PlannerMode::kProcess;

  // kInvalidArgument naming the parameter (e.g. "~rate: must be > 0, got
  // -1") for a value out of range, a missing file or folder, a rules_dir
  // without .pl file, an empty planner command.
  Expected<void> Validate() const;
};

// A parameter value as the parameter server holds it; `Other` stands for
// lists and dictionaries, which no parameter takes.
struct OtherValue {
  std::string type;
};
using ParameterValue = std::variant<bool, int, double, std::string, OtherValue>;
// Private parameter name (without "~") -> value.
using ParameterMap = std::map<std::string, ParameterValue>;

// The names OptionsFromParameters accepts.
const std::vector<std::string>& ParameterNames();

// Splits `command` on blanks into an argv; an argv[0] of exactly "ffplan"
// becomes `ffplan_path`.
std::vector<std::string> SplitCommand(const std::string& command,
                                      const std::string& ffplan_path);

// `defaults` with every parameter of `parameters` applied, then validated.
// Unknown names, wrong types (an int is accepted for a float parameter)
// and invalid values are kInvalidArgument naming the parameter; every
// unknown name is listed in one message.
Expected<Options> OptionsFromParameters(const ParameterMap& parameters,
                                        const Options& defaults,
                                        const std::string& ffplan_path);

// The .pl files of `dir`, sorted by file name; kIo if it is no folder.
Expected<std::vector<std::string>> RuleFiles(const std::string& dir);

}  // namespace nmr_deliberation::decision

#endif  // NMR_DELIBERATION_DECISION_OPTIONS_H_

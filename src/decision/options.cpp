#include "nmr_deliberation/decision/options.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <system_error>

#include "nmr_deliberation/decision/session_planner.h"

namespace nmr_deliberation::decision {
namespace {

namespace fs = std::filesystem;

Unexpected Invalid(const std::string& name, const std::string& what) {
  return Unexpected(ErrorCode::kInvalidArgument, "~" + name + ": " + what);
}

std::string TypeName(const ParameterValue& value) {
  struct Visitor {
    std::string operator()(bool) const { return "a boolean"; }
    std::string operator()(int) const { return "an integer"; }
    std::string operator()(double) const { return "a float"; }
    std::string operator()(const std::string&) const { return "a string"; }
    std::string operator()(const OtherValue& other) const { return other.type; }
  };
  return std::visit(Visitor{}, value);
}

Expected<double> AsDouble(const std::string& name,
                          const ParameterValue& value) {
  if (const auto* d = std::get_if<double>(&value)) return *d;
  if (const auto* i = std::get_if<int>(&value)) return static_cast<double>(*i);
  return Invalid(name, "expected a number, got " + TypeName(value));
}

Expected<int> AsInt(const std::string& name, const ParameterValue& value) {
  if (const auto* i = std::get_if<int>(&value)) return *i;
  return Invalid(name, "expected an integer, got " + TypeName(value));
}

Expected<bool> AsBool(const std::string& name, const ParameterValue& value) {
  if (const auto* b = std::get_if<bool>(&value)) return *b;
  return Invalid(name, "expected true or false, got " + TypeName(value));
}

Expected<std::string> AsString(const std::string& name,
                               const ParameterValue& value) {
  if (const auto* s = std::get_if<std::string>(&value)) return *s;
  return Invalid(name, "expected a string, got " + TypeName(value));
}

std::string Number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

Expected<void> Positive(const std::string& name, double value,
                        const std::string& unit) {
  if (!std::isfinite(value) || value <= 0.0) {
    return Invalid(name, "must be a positive number of " + unit + ", got " +
                             Number(value));
  }
  return {};
}

Expected<void> IsFolder(const std::string& name, const std::string& path) {
  std::error_code error;
  if (path.empty()) return Invalid(name, "must name a folder, got \"\"");
  if (!fs::is_directory(path, error)) {
    return Invalid(name, "'" + path + "' is not a folder");
  }
  return {};
}

Expected<void> IsFile(const std::string& name, const std::string& path) {
  std::error_code error;
  if (path.empty()) return Invalid(name, "must name a file, got \"\"");
  if (!fs::is_regular_file(path, error)) {
    return Invalid(name, "'" + path + "' is not a readable file");
  }
  return {};
}

}  // namespace

const std::vector<std::string>& ParameterNames() {
  static const std::vector<std::string> names = {"rate",
                                                 "rules_dir",
                                                 "nmr_dir",
                                                 "domain",
                                                 "mission",
                                                 "planner_command",
                                                 "planner_timeout",
                                                 "planner_mode",
                                                 "max_observation_age",
                                                 "status_timeout",
                                                 "contract",
                                                 "trace_file",
                                                 "diagnostics_window",
                                                 "trace_max_size",
                                                 "clock_timeout",
                                                 "fallback_error_cycles",
                                                 "watch_rules",
                                                 "reload_check_cycles",
                                                 "reload_timeout"};
  return names;
}

std::vector<std::string> SplitCommand(const std::string& command,
                                      const std::string& ffplan_path) {
  std::vector<std::string> argv;
  std::istringstream words(command);
  std::string word;
  while (words >> word) argv.push_back(word);
  if (!argv.empty() && argv[0] == "ffplan") argv[0] = ffplan_path;
  return argv;
}

Expected<std::vector<std::string>> RuleFiles(const std::string& dir) {
  std::error_code error;
  if (!fs::is_directory(dir, error)) {
    return Unexpected(ErrorCode::kIo, dir + ": not a folder");
  }
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(dir, error)) {
    if (entry.path().extension() == ".pl" && entry.is_regular_file(error)) {
      files.push_back(entry.path().string());
    }
  }
  if (error) {
    return Unexpected(ErrorCode::kIo,
                      dir + ": cannot list the folder: " + error.message());
  }
  std::sort(files.begin(), files.end(),
            [](const std::string& a, const std::string& b) {
              return fs::path(a).filename() < fs::path(b).filename();
            });
  return files;
}

Expected<void> Options::Validate() const {
  if (auto ok = Positive("rate", rate_hz, "Hz"); !ok) return ok;
  if (auto ok = IsFolder("rules_dir", rules_dir); !ok) return ok;
  auto rules = RuleFiles(rules_dir);
  if (!rules.ok() || rules->empty()) {
    return Invalid("rules_dir", "'" + rules_dir + "' holds no .pl file");
  }
  if (auto ok = IsFolder("nmr_dir", nmr_dir); !ok) return ok;
  if (auto ok = IsFile("domain", domain); !ok) return ok;
  if (auto ok = IsFile("mission", mission); !ok) return ok;
  if (planner_argv.empty()) {
    return Invalid("planner_command",
                   "must name a program, got \"" + planner_command + "\"");
  }
  const std::string& program = planner_argv.front();
  if (program.find('/') != std::string::npos &&
      ::access(program.c_str(), X_OK) != 0) {
    return Invalid("planner_command",
                   "'" + program + "' is not an executable file");
  }
  if (auto ok = Positive("planner_timeout", planner_timeout_s, "seconds");
      !ok) {
    return ok;
  }
  if (auto ok =
          Positive("max_observation_age", max_observation_age_s, "seconds");
      !ok) {
    return ok;
  }
  if (auto ok = Positive("status_timeout", status_timeout_s, "seconds"); !ok) {
    return ok;
  }
  if (!contract.empty()) {
    if (auto ok = IsFile("contract", contract); !ok) return ok;
  }
  if (!trace_file.empty()) {
    fs::path parent = fs::path(trace_file).parent_path();
    std::error_code error;
    if (!parent.empty() && !fs::is_directory(parent, error)) {
      return Invalid("trace_file",
                     "the folder of '" + trace_file + "' does not exist");
    }
  }
  if (!std::isfinite(trace_max_mb) || trace_max_mb < 0.0) {
    return Invalid("trace_max_size",
                   "must be a number of MB >= 0 (0: no limit), got " +
                       Number(trace_max_mb));
  }
  if (auto ok = Positive("clock_timeout", clock_timeout_s, "seconds"); !ok) {
    return ok;
  }
  if (fallback_error_cycles < 1) {
    return Invalid("fallback_error_cycles",
                   "must be at least 1 cycle, got " +
                       std::to_string(fallback_error_cycles));
  }
  if (reload_check_cycles < 1) {
    return Invalid(
        "reload_check_cycles",
        "must be at least 1 cycle, got " + std::to_string(reload_check_cycles));
  }
  if (auto ok = Positive("reload_timeout", reload_timeout_s, "seconds"); !ok) {
    return ok;
  }
  if (diagnostics_window < 1) {
    return Invalid(
        "diagnostics_window",
        "must be at least 1 cycle, got " + std::to_string(diagnostics_window));
  }
  return {};
}

// Cognitive complexity 98: one check per parameter of the decision node.
// NOLINTNEXTLINE(readability-function-cognitive-complexity)
Expected<Options> OptionsFromParameters(const ParameterMap& parameters,
                                        const Options& defaults,
                                        const std::string& ffplan_path) {
  const auto& known = ParameterNames();
  std::string unknown;
  for (const auto& entry : parameters) {
    if (std::find(known.begin(), known.end(), entry.first) == known.end()) {
      unknown += (unknown.empty() ? "~" : ", ~") + entry.first;
    }
  }
  if (!unknown.empty()) {
    std::string list;
    for (const auto& name : known) list += (list.empty() ? "~" : ", ~") + name;
    return Unexpected(
        ErrorCode::kInvalidArgument,
        "unknown parameter(s) " + unknown + " (known: " + list + ")");
  }

  Options options = defaults;
  std::string planner_mode;  // "": ResolvePlannerMode's default
  for (const auto& [name, value] : parameters) {
    if (name == "rate" || name == "planner_timeout" ||
        name == "max_observation_age" || name == "status_timeout" ||
        name == "trace_max_size" || name == "clock_timeout" ||
        name == "reload_timeout") {
      auto number = AsDouble(name, value);
      if (!number.ok()) return Unexpected(number.error());
      (name == "rate"                  ? options.rate_hz
       : name == "planner_timeout"     ? options.planner_timeout_s
       : name == "max_observation_age" ? options.max_observation_age_s
       : name == "status_timeout"      ? options.status_timeout_s
       : name == "trace_max_size"      ? options.trace_max_mb
       : name == "clock_timeout"       ? options.clock_timeout_s
                                       : options.reload_timeout_s) = *number;
    } else if (name == "diagnostics_window" ||
               name == "fallback_error_cycles" ||
               name == "reload_check_cycles") {
      auto number = AsInt(name, value);
      if (!number.ok()) return Unexpected(number.error());
      (name == "diagnostics_window"      ? options.diagnostics_window
       : name == "fallback_error_cycles" ? options.fallback_error_cycles
                                         : options.reload_check_cycles) =
          *number;
    } else if (name == "watch_rules") {
      auto flag = AsBool(name, value);
      if (!flag.ok()) return Unexpected(flag.error());
      options.watch_rules = *flag;
    } else {
      auto text = AsString(name, value);
      if (!text.ok()) return Unexpected(text.error());
      if (name == "rules_dir") options.rules_dir = *text;
      if (name == "nmr_dir") options.nmr_dir = *text;
      if (name == "domain") options.domain = *text;
      if (name == "mission") options.mission = *text;
      if (name == "planner_command") options.planner_command = *text;
      if (name == "planner_mode") planner_mode = *text;
      if (name == "trace_file") options.trace_file = *text;
      if (name == "contract") options.contract = *text;
    }
  }
  options.planner_argv = SplitCommand(options.planner_command, ffplan_path);
  if (auto valid = options.Validate(); !valid) return Unexpected(valid.error());
  auto mode =
      ResolvePlannerMode(planner_mode, options.planner_argv, ffplan_path);
  if (!mode.ok()) return Unexpected(mode.error());
  options.planner_mode = *mode;
  return options;
}

}  // namespace nmr_deliberation::decision

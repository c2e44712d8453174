#include "nmr_deliberation/decision/trace_reader.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <type_traits>
#include <utility>

namespace nmr_deliberation::decision {
namespace {

using Json = nlohmann::json;

// Reads the fields of one JSON object; the first problem is kept.
class FieldReader {
 public:
  FieldReader(const Json& object, std::string where)
      : object_(object), where_(std::move(where)) {}

  void String(const char* key, bool required, std::string& out) {
    const Json* value = Find(key, required);
    if (value == nullptr) return;
    if (!value->is_string()) return Fail(key, "expected a string");
    out = value->get<std::string>();
  }
  void Strings(const char* key, bool required, std::vector<std::string>& out) {
    const Json* value = Find(key, required);
    if (value == nullptr) return;
    if (!value->is_array()) return Fail(key, "expected a list of strings");
    out.clear();
    for (const auto& item : *value) {
      if (!item.is_string()) return Fail(key, "expected a list of strings");
      out.push_back(item.get<std::string>());
    }
  }
  // null stands for a value that was not finite.
  void Number(const char* key, bool required, double& out) {
    const Json* value = Find(key, required);
    if (value == nullptr || value->is_null()) return;
    if (!value->is_number()) return Fail(key, "expected a number");
    out = value->get<double>();
  }
  template <typename Int>
  void Integer(const char* key, bool required, Int& out) {
    const Json* value = Find(key, required);
    if (value == nullptr) return;
    const bool ok = std::is_signed_v<Int> ? value->is_number_integer()
                                          : value->is_number_unsigned();
    if (!ok) return Fail(key, "expected a whole number");
    out = value->get<Int>();
  }
  void Bool(const char* key, bool required, bool& out) {
    const Json* value = Find(key, required);
    if (value == nullptr) return;
    if (!value->is_boolean()) return Fail(key, "expected true or false");
    out = value->get<bool>();
  }
  const Json* Find(const char* key, bool required) {
    if (!error_.empty()) return nullptr;
    auto it = object_.find(key);
    if (it == object_.end()) {
      if (required) Fail(key, "missing");
      return nullptr;
    }
    return &*it;
  }
  void Fail(const std::string& key, const std::string& what) {
    if (error_.empty()) error_ = where_ + "field " + key + ": " + what;
  }
  const std::string& error() const { return error_; }

 private:
  const Json& object_;
  std::string where_;
  std::string error_;
};

}  // namespace

Expected<TraceRecord> ParseTraceLine(std::string_view text,
                                     const std::string& file, int line) {
  const std::string where = file + ":" + std::to_string(line) + ": ";
  Json object;
  try {
    object = Json::parse(text);
  } catch (const Json::parse_error& e) {
    return Unexpected(ErrorCode::kSyntax,
                      where + "not JSON (at byte " + std::to_string(e.byte) +
                          "): a trace line is one JSON object");
  }
  if (!object.is_object()) {
    return Unexpected(ErrorCode::kSyntax,
                      where + "not a JSON object: a trace line is one");
  }
  TraceRecord record;
  record.line = line;
  FieldReader read(object, where);
  std::string kind;
  read.String("kind", false, kind);
  if (kind == "theory_change") {
    TheoryChange change;
    read.Number("stamp", true, change.stamp);
    read.String("event", true, change.event);
    read.Bool("ok", true, change.ok);
    read.String("old_hash", true, change.old_hash);
    read.String("new_hash", true, change.new_hash);
    read.String("rules_dir", false, change.rules_dir);
    read.Strings("files", false, change.files);
    read.Strings("errors", false, change.errors);
    read.Integer("after_cycle", false, change.after_cycle);
    read.Number("load_ms", false, change.load_ms);
    if (!read.error().empty()) {
      return Unexpected(ErrorCode::kSemantic, read.error());
    }
    record.theory_change = std::move(change);
    return record;
  }
  if (!kind.empty()) {
    read.Fail("kind", "'" + kind +
                          "' is no kind of trace line (a Decision "
                          "has none; \"theory_change\")");
  }
  Decision& d = record.decision;
  read.Integer("cycle", true, d.cycle);
  read.Number("stamp", true, d.stamp);
  read.Strings("observations", true, d.observations);
  read.Bool("inconsistent", false, d.inconsistent);
  read.String("conflict", false, d.conflict);
  read.Strings("extension", false, d.extension);
  read.Strings("applied_defaults", false, d.applied_defaults);
  if (const Json* blocked = read.Find("blocked_defaults", false)) {
    if (!blocked->is_array()) {
      read.Fail("blocked_defaults", "expected a list of objects");
    } else {
      for (const auto& item : *blocked) {
        if (!item.is_object()) {
          read.Fail("blocked_defaults", "expected a list of objects");
          break;
        }
        reasoning::BlockedDefault b;
        FieldReader field(item, where + "blocked_defaults: ");
        field.String("label", true, b.label);
        field.String("consequent", true, b.consequent);
        field.String("blocking_literal", false, b.blocking_literal);
        field.String("blocking_rule", false, b.blocking_rule);
        if (!field.error().empty()) {
          return Unexpected(ErrorCode::kSemantic, field.error());
        }
        d.blocked_defaults.push_back(std::move(b));
      }
    }
  }
  read.Strings("goals", false, d.goals);
  read.Strings("plan", false, d.plan);
  std::string outcome;
  read.String("outcome", true, outcome);
  if (read.error().empty()) {
    if (auto known = OutcomeFromName(outcome)) {
      d.outcome = *known;
    } else {
      read.Fail("outcome", "unknown outcome \"" + outcome + "\"");
    }
  }
  read.String("action", true, d.action);
  read.Strings("action_args", false, d.action_args);
  read.String("reason", false, d.reason);
  read.String("fallback_cause", false, d.fallback_cause);
  read.Strings("action_extension", false, d.action_extension);
  read.Integer("trigger_id", false, d.trigger_id);
  read.Number("extension_ms", false, d.extension_ms);
  read.Number("planning_ms", false, d.planning_ms);
  read.Number("verification_ms", false, d.verification_ms);
  read.Number("fallback_ms", false, d.fallback_ms);
  read.Number("total_ms", false, d.total_ms);
  read.Integer("inferences", false, d.inferences);
  read.String("rules_hash", true, d.rules_hash);
  if (const Json* settings = read.Find("settings", false)) {
    if (!settings->is_object()) {
      read.Fail("settings", "expected an object");
    } else {
      TraceSettings s;
      FieldReader field(*settings, where + "settings: ");
      field.String("rules_dir", false, s.rules_dir);
      field.String("domain", false, s.domain);
      field.String("mission", false, s.mission);
      field.String("planner_command", false, s.planner_command);
      field.String("planner_mode", false, s.planner_mode);
      field.Number("planner_timeout_s", false, s.planner_timeout_s);
      field.Number("max_observation_age_s", false, s.max_observation_age_s);
      if (!field.error().empty()) {
        return Unexpected(ErrorCode::kSemantic, field.error());
      }
      record.settings = std::move(s);
    }
  }
  if (!read.error().empty()) {
    return Unexpected(ErrorCode::kSemantic, read.error());
  }
  return record;
}

Expected<std::vector<TraceRecord>> ReadTrace(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    return Unexpected(ErrorCode::kIo, path + ": cannot read the trace: " +
                                          std::strerror(errno));
  }
  std::vector<TraceRecord> records;
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    auto record = ParseTraceLine(text, path, line);
    if (!record.ok()) return Unexpected(record.error());
    records.push_back(std::move(record).value());
  }
  return records;
}

}  // namespace nmr_deliberation::decision

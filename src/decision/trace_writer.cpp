#include "nmr_deliberation/decision/trace_writer.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

namespace nmr_deliberation::decision {
namespace {

void AppendString(const std::string& text, std::string& out) {
  out += '"';
  for (unsigned char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (c < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
          out += buffer;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  out += '"';
}

void AppendNumber(double value, std::string& out) {
  if (!std::isfinite(value)) {
    out += "null";
    return;
  }
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

class JsonObject {
 public:
  JsonObject() { out_ = "{"; }
  void Key(const char* key) {
    if (!first_) out_ += ',';
    first_ = false;
    AppendString(key, out_);
    out_ += ':';
  }
  void String(const char* key, const std::string& value) {
    Key(key);
    AppendString(value, out_);
  }
  void Number(const char* key, double value) {
    Key(key);
    AppendNumber(value, out_);
  }
  void Integer(const char* key, long long value) {
    Key(key);
    out_ += std::to_string(value);
  }
  void Unsigned(const char* key, unsigned long long value) {
    Key(key);
    out_ += std::to_string(value);
  }
  void Bool(const char* key, bool value) {
    Key(key);
    out_ += value ? "true" : "false";
  }
  void Strings(const char* key, const std::vector<std::string>& values) {
    Key(key);
    out_ += '[';
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (i > 0) out_ += ',';
      AppendString(values[i], out_);
    }
    out_ += ']';
  }
  void Raw(const char* key, const std::string& json) {
    Key(key);
    out_ += json;
  }
  std::string Finish() { return out_ + "}"; }

 private:
  std::string out_;
  bool first_ = true;
};

}  // namespace

std::string ToJson(const Decision& decision, const TraceSettings* settings) {
  JsonObject json;
  json.Number("stamp", decision.stamp);
  json.Unsigned("cycle", decision.cycle);
  json.Strings("observations", decision.observations);
  json.Bool("inconsistent", decision.inconsistent);
  json.String("conflict", decision.conflict);
  json.Strings("extension", decision.extension);
  json.Strings("applied_defaults", decision.applied_defaults);
  std::string blocked = "[";
  for (std::size_t i = 0; i < decision.blocked_defaults.size(); ++i) {
    const auto& b = decision.blocked_defaults[i];
    JsonObject item;
    item.String("label", b.label);
    item.String("consequent", b.consequent);
    item.String("blocking_literal", b.blocking_literal);
    item.String("blocking_rule", b.blocking_rule);
    if (i > 0) blocked += ',';
    blocked += item.Finish();
  }
  json.Raw("blocked_defaults", blocked + "]");
  json.Strings("goals", decision.goals);
  json.Strings("plan", decision.plan);
  json.String("outcome", OutcomeName(decision.outcome));
  json.String("action", decision.action);
  json.Strings("action_args", decision.action_args);
  json.String("reason", decision.reason);
  json.String("fallback_cause", decision.fallback_cause);
  json.Strings("action_extension", decision.action_extension);
  json.Unsigned("trigger_id", decision.trigger_id);
  json.String("unacknowledged", decision.unacknowledged);
  json.Number("extension_ms", decision.extension_ms);
  json.Number("planning_ms", decision.planning_ms);
  json.Number("verification_ms", decision.verification_ms);
  json.Number("fallback_ms", decision.fallback_ms);
  json.Number("total_ms", decision.total_ms);
  json.Integer("inferences", decision.inferences);
  json.String("rules_hash", decision.rules_hash);
  if (settings != nullptr) {
    JsonObject recorded;
    recorded.String("rules_dir", settings->rules_dir);
    recorded.String("domain", settings->domain);
    recorded.String("mission", settings->mission);
    recorded.String("planner_command", settings->planner_command);
    recorded.String("planner_mode", settings->planner_mode);
    recorded.Number("planner_timeout_s", settings->planner_timeout_s);
    recorded.Number("max_observation_age_s", settings->max_observation_age_s);
    json.Raw("settings", recorded.Finish());
  }
  return json.Finish();
}

TraceWriter::TraceWriter(std::string path, TraceSettings settings,
                         std::FILE* file, std::uint64_t max_bytes,
                         std::uint64_t size)
    : path_(std::move(path)),
      settings_(std::move(settings)),
      file_(file),
      max_bytes_(max_bytes),
      size_(size) {}

Expected<TraceWriter> TraceWriter::Open(const std::string& path,
                                        TraceSettings settings,
                                        std::uint64_t max_bytes) {
  std::FILE* file = std::fopen(path.c_str(), "a");
  if (file == nullptr) {
    return Unexpected(ErrorCode::kIo, path + ": cannot open the trace file: " +
                                          std::strerror(errno));
  }
  std::uint64_t size = 0;
  if (std::fseek(file, 0, SEEK_END) == 0) {
    const long end = std::ftell(file);
    if (end > 0) size = static_cast<std::uint64_t>(end);
  }
  return TraceWriter(path, std::move(settings), file, max_bytes, size);
}

Expected<void> TraceWriter::Rotate() {
  file_.reset();
  if (std::rename(path_.c_str(), rotated_path().c_str()) != 0) {
    const std::string why = std::strerror(errno);
    file_.reset(std::fopen(path_.c_str(), "a"));
    return Unexpected(ErrorCode::kIo, path_ +
                                          ": cannot rotate the trace file "
                                          "to " +
                                          rotated_path() + ": " + why);
  }
  file_.reset(std::fopen(path_.c_str(), "a"));
  size_ = 0;
  if (!file_) {
    return Unexpected(ErrorCode::kIo, path_ + ": cannot open the trace file: " +
                                          std::strerror(errno));
  }
  return {};
}

std::string ToJson(const TheoryChange& change) {
  JsonObject json;
  json.String("kind", "theory_change");
  json.Number("stamp", change.stamp);
  json.String("event", change.event);
  json.Bool("ok", change.ok);
  json.String("old_hash", change.old_hash);
  json.String("new_hash", change.new_hash);
  json.String("rules_dir", change.rules_dir);
  json.Strings("files", change.files);
  json.Strings("errors", change.errors);
  json.Unsigned("after_cycle", change.after_cycle);
  json.Number("load_ms", change.load_ms);
  return json.Finish();
}

Expected<void> TraceWriter::Write(const Decision& decision) {
  return WriteLine(ToJson(decision, &settings_));
}

Expected<void> TraceWriter::Write(const TheoryChange& change) {
  return WriteLine(ToJson(change));
}

Expected<void> TraceWriter::WriteLine(const std::string& json) {
  const std::string line = json + "\n";
  Expected<void> rotated;
  if (max_bytes_ > 0 && size_ > 0 && size_ + line.size() > max_bytes_) {
    rotated = Rotate();
  }
  if (!file_) {
    if (!rotated) return rotated;
    return Unexpected(ErrorCode::kIo, path_ + ": the trace file is not open");
  }
  if (std::fwrite(line.data(), 1, line.size(), file_.get()) != line.size() ||
      std::fflush(file_.get()) != 0) {
    return Unexpected(
        ErrorCode::kIo,
        path_ + ": cannot write the trace file: " + std::strerror(errno));
  }
  size_ += line.size();
  return rotated;
}

}  // namespace nmr_deliberation::decision

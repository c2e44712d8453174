#include "nmr_deliberation/decision/trace_writer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

#include "nmr_deliberation/decision/stage_statistics.h"
#include "nmr_deliberation/decision/trace_reader.h"

namespace nmr_deliberation::decision {
namespace {

Decision Sample() {
  Decision d;
  d.cycle = 3;
  d.stamp = 12.5;
  d.observations = {"resource(gps,captured)", "name(\"q\\\")"};
  d.extension = {"localized"};
  d.applied_defaults = {"d_loc: localized"};
  d.blocked_defaults = {{"d_goal", "goal(at(boat))", "~goal(at(boat))", "w_g"}};
  d.goals = {"at(home)"};
  d.plan = {"(move_to boat home)"};
  d.outcome = Outcome::kPlan;
  d.action = "move_to";
  d.action_args = {"boat", "home"};
  d.reason = "verified step 0 of 1";
  d.action_extension = {"do_safe(move_to(boat,home))"};
  d.trigger_id = 7;
  d.extension_ms = 0.25;
  d.planning_ms = 2.0;
  d.verification_ms = 0.5;
  d.total_ms = 3.0;
  d.inferences = 1234;
  d.rules_hash = "abc";
  return d;
}

TEST(TraceWriterTest, OneJsonObjectWithTheMessageFieldNames) {
  EXPECT_EQ(
      ToJson(Sample()),
      "{\"stamp\":12.5,\"cycle\":3,"
      "\"observations\":[\"resource(gps,captured)\",\"name(\\\"q\\\\\\\")\"],"
      "\"inconsistent\":false,\"conflict\":\"\","
      "\"extension\":[\"localized\"],"
      "\"applied_defaults\":[\"d_loc: localized\"],"
      "\"blocked_defaults\":[{\"label\":\"d_goal\",\"consequent\":"
      "\"goal(at(boat))\",\"blocking_literal\":\"~goal(at(boat))\","
      "\"blocking_rule\":\"w_g\"}],"
      "\"goals\":[\"at(home)\"],\"plan\":[\"(move_to boat home)\"],"
      "\"outcome\":\"plan\",\"action\":\"move_to\","
      "\"action_args\":[\"boat\",\"home\"],"
      "\"reason\":\"verified step 0 of 1\",\"fallback_cause\":\"\","
      "\"action_extension\":[\"do_safe(move_to(boat,home))\"],"
      "\"trigger_id\":7,\"unacknowledged\":\"\",\"extension_ms\":0.25,"
      "\"planning_ms\":2,"
      "\"verification_ms\":0.5,\"fallback_ms\":0,\"total_ms\":3,"
      "\"inferences\":1234,\"rules_hash\":\"abc\"}");
}

// The keys, in order, are the field names of msg/Decision.msg, with
// "stamp" for the header.
TEST(TraceWriterTest, KeysAreTheFieldsOfDecisionMsg) {
  std::ifstream msg(NMR_SOURCE_DIR "/msg/Decision.msg");
  ASSERT_TRUE(msg.good());
  std::vector<std::string> fields;
  std::string line;
  while (std::getline(msg, line)) {
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    std::string type, name;
    if (!(words >> type >> name) || name.find('=') != std::string::npos) {
      continue;
    }
    fields.push_back(name == "header" ? "stamp" : name);
  }
  std::vector<std::string> keys;
  const std::string json = ToJson(Sample());
  // Top-level keys: a quoted string followed by ':' at depth 1.
  int depth = 0;
  bool in_string = false;
  std::string current;
  for (std::size_t i = 0; i < json.size(); ++i) {
    const char c = json[i];
    if (in_string) {
      if (c == '\\') {
        current += json[++i];
      } else if (c == '"') {
        in_string = false;
        if (depth == 1 && i + 1 < json.size() && json[i + 1] == ':') {
          keys.push_back(current);
        }
      } else {
        current += c;
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
      current.clear();
    } else if (c == '{' || c == '[') {
      ++depth;
    } else if (c == '}' || c == ']') {
      --depth;
    }
  }
  EXPECT_EQ(keys, fields);
}

TEST(TraceWriterTest, AppendsOneFlushedLinePerDecision) {
  const std::string path =
      (std::filesystem::temp_directory_path() /
       ("nmr_trace_" + std::to_string(::getpid()) + ".jsonl"))
          .string();
  std::filesystem::remove(path);
  {
    TraceSettings settings;
    settings.domain = "/pkg/pddl/auv_domain.pddl";
    settings.planner_mode = "session";
    auto writer = TraceWriter::Open(path, settings);
    ASSERT_TRUE(writer.ok()) << writer.error().message;
    Decision d = Sample();
    ASSERT_TRUE(writer->Write(d).ok());
    d.cycle = 4;
    d.reason = "line\nbreak";
    ASSERT_TRUE(writer->Write(d).ok());
    // Flushed: readable before the writer closes.
    std::ifstream in(path);
    std::string first, second, third;
    ASSERT_TRUE(std::getline(in, first));
    ASSERT_TRUE(std::getline(in, second));
    EXPECT_FALSE(std::getline(in, third));
    EXPECT_EQ(first, ToJson(Sample(), &settings));
    // The settings come last, after Decision.msg's keys.
    const std::string plain = ToJson(Sample());
    EXPECT_EQ(first.substr(0, plain.size() - 1),
              plain.substr(0, plain.size() - 1));
    EXPECT_NE(first.find(",\"settings\":{\"rules_dir\":\"\",\"domain\":"
                         "\"/pkg/pddl/auv_domain.pddl\""),
              std::string::npos);
    EXPECT_NE(second.find(",\"cycle\":4,"), std::string::npos);
    EXPECT_NE(second.find("line\\nbreak"), std::string::npos);
  }
  std::filesystem::remove(path);
  auto bad = TraceWriter::Open("/nonexistent/trace.jsonl", {});
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code, ErrorCode::kIo);
  EXPECT_NE(bad.error().message.find("/nonexistent/trace.jsonl"),
            std::string::npos);
}

// 5.5 kB a cycle at 1 Hz is about 480 MB a day: the trace rotates.
TEST(TraceWriterTest, RotatesBeyondItsSizeKeepingOneOldFile) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("nmr_trace_rotation_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "trace.jsonl").string();
  const TraceSettings settings;
  const std::uint64_t line = ToJson(Sample(), &settings).size() + 1;
  {
    // Room for three lines a file.
    auto writer = TraceWriter::Open(path, settings, 3 * line + line / 2);
    ASSERT_TRUE(writer.ok()) << writer.error().message;
    EXPECT_EQ(writer->rotated_path(), path + ".1");
    for (int i = 0; i < 10; ++i) ASSERT_TRUE(writer->Write(Sample()).ok());
  }
  // Lines 7..9 in the old file, line 10 in the current one.
  EXPECT_EQ(std::filesystem::file_size(path), line);
  EXPECT_EQ(std::filesystem::file_size(path + ".1"), 3 * line);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir),
                          std::filesystem::directory_iterator()),
            2);
  {
    // Reopened: the size already there counts.
    auto writer = TraceWriter::Open(path, settings, 2 * line);
    ASSERT_TRUE(writer.ok()) << writer.error().message;
    ASSERT_TRUE(writer->Write(Sample()).ok());
    EXPECT_EQ(std::filesystem::file_size(path), 2 * line);
    ASSERT_TRUE(writer->Write(Sample()).ok());
    EXPECT_EQ(std::filesystem::file_size(path), line);
    EXPECT_EQ(std::filesystem::file_size(path + ".1"), 2 * line);
  }
  std::filesystem::remove_all(dir);
}

TEST(StageStatisticsTest, LastMeanAndP99OverTheWindow) {
  StageStatistics stats(4);
  EXPECT_EQ(stats.last(), 0.0);
  EXPECT_EQ(stats.Mean(), 0.0);
  EXPECT_EQ(stats.P99(), 0.0);
  for (double v : {100.0, 1.0, 2.0, 3.0, 4.0}) stats.Add(v);
  EXPECT_EQ(stats.count(), 4u);  // 100 fell out of the window
  EXPECT_EQ(stats.last(), 4.0);
  EXPECT_EQ(stats.Mean(), 2.5);
  EXPECT_EQ(stats.P99(), 4.0);
  StageStatistics big(200);
  for (int i = 1; i <= 200; ++i) big.Add(i);
  EXPECT_EQ(big.P99(), 198.0);
}

TEST(TraceReaderTest, ReadsBackWhatTheWriterWrote) {
  TraceSettings settings;
  settings.rules_dir = "/pkg/rules/auv";
  settings.planner_command = "ffplan -o {domain} -f {problem}";
  settings.planner_mode = "process";
  settings.planner_timeout_s = 2.5;
  Decision d = Sample();
  d.inconsistent = true;
  d.conflict = "a (r1) and ~a (r2)";
  d.fallback_cause = "unsolvable";
  d.fallback_ms = 0.125;
  const std::string line = ToJson(d, &settings);
  auto record = ParseTraceLine(line, "t.jsonl", 4);
  ASSERT_TRUE(record.ok()) << record.error().message;
  EXPECT_EQ(record->line, 4);
  ASSERT_TRUE(record->settings.has_value());
  EXPECT_EQ(ToJson(record->decision, &*record->settings), line);
  // A line written before the settings were recorded has none.
  auto old = ParseTraceLine(ToJson(d), "t.jsonl", 1);
  ASSERT_TRUE(old.ok()) << old.error().message;
  EXPECT_FALSE(old->settings.has_value());
  EXPECT_EQ(ToJson(old->decision), ToJson(d));
}

TEST(TraceReaderTest, IgnoresUnknownKeysAndDefaultsOptionalOnes) {
  auto record = ParseTraceLine(
      R"({"cycle":2,"stamp":1.5,"observations":["a"],"outcome":"plan",)"
      R"("action":"dive","rules_hash":"h","added_later":[1,2]})",
      "t.jsonl", 1);
  ASSERT_TRUE(record.ok()) << record.error().message;
  EXPECT_EQ(record->decision.cycle, 2u);
  EXPECT_EQ(record->decision.observations, std::vector<std::string>{"a"});
  EXPECT_TRUE(record->decision.goals.empty());
}

TEST(TraceReaderTest, ErrorsNameFileLineAndField) {
  auto not_json = ParseTraceLine("{\"cycle\": 3,", "t.jsonl", 7);
  ASSERT_FALSE(not_json.ok());
  EXPECT_EQ(not_json.error().code, ErrorCode::kSyntax);
  EXPECT_EQ(not_json.error().message.rfind("t.jsonl:7: not JSON", 0), 0u)
      << not_json.error().message;
  auto list = ParseTraceLine("[1]", "t.jsonl", 2);
  ASSERT_FALSE(list.ok());
  EXPECT_EQ(list.error().message.rfind("t.jsonl:2: not a JSON object", 0), 0u);

  const std::string line = ToJson(Sample());
  std::string missing = line;
  missing.replace(missing.find("\"outcome\""), 9, "\"outcomes\"");
  auto no_outcome = ParseTraceLine(missing, "t.jsonl", 3);
  ASSERT_FALSE(no_outcome.ok());
  EXPECT_EQ(no_outcome.error().code, ErrorCode::kSemantic);
  EXPECT_EQ(no_outcome.error().message, "t.jsonl:3: field outcome: missing");

  std::string mistyped = line;
  mistyped.replace(mistyped.find("\"cycle\":3"), 9, "\"cycle\":\"3\"");
  auto bad_cycle = ParseTraceLine(mistyped, "t.jsonl", 5);
  ASSERT_FALSE(bad_cycle.ok());
  EXPECT_EQ(bad_cycle.error().message,
            "t.jsonl:5: field cycle: expected a whole number");

  std::string bad_blocked = line;
  bad_blocked.replace(bad_blocked.find("\"label\":\"d_goal\","), 17, "");
  auto blocked = ParseTraceLine(bad_blocked, "t.jsonl", 6);
  ASSERT_FALSE(blocked.ok());
  EXPECT_EQ(blocked.error().message,
            "t.jsonl:6: blocked_defaults: field label: missing");

  // The outcome is one of Decision.msg's OUTCOME_ words.
  std::string bad_outcome = line;
  bad_outcome.replace(bad_outcome.find("\"outcome\":\"plan\""), 16,
                      "\"outcome\":\"planned\"");
  auto outcome = ParseTraceLine(bad_outcome, "t.jsonl", 7);
  ASSERT_FALSE(outcome.ok());
  EXPECT_EQ(outcome.error().code, ErrorCode::kSemantic);
  EXPECT_EQ(outcome.error().message,
            "t.jsonl:7: field outcome: unknown outcome \"planned\"");
}

TEST(TraceReaderTest, ReadsATheoryChangeLine) {
  TheoryChange change;
  change.stamp = 40.5;
  change.event = "reload";
  change.ok = true;
  change.old_hash = "a";
  change.new_hash = "b";
  change.rules_dir = "/r";
  change.files = {"/r/10.pl"};
  change.after_cycle = 12;
  change.load_ms = 3.5;
  auto record = ParseTraceLine(ToJson(change), "t.jsonl", 9);
  ASSERT_TRUE(record.ok()) << record.error().message;
  ASSERT_TRUE(record->theory_change.has_value());
  EXPECT_EQ(ToJson(*record->theory_change), ToJson(change));
  auto unknown = ParseTraceLine(R"({"kind":"note"})", "t.jsonl", 2);
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().message.rfind(
                "t.jsonl:2: field kind: 'note' is no kind of trace line", 0),
            0u)
      << unknown.error().message;
}

}  // namespace
}  // namespace nmr_deliberation::decision

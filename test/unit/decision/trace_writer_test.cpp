#include "nmr_deliberation/decision/trace_writer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "nmr_deliberation/decision/stage_statistics.h"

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
  d.outcome = "plan";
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
      "\"trigger_id\":7,\"extension_ms\":0.25,\"planning_ms\":2,"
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

}  // namespace
}  // namespace nmr_deliberation::decision

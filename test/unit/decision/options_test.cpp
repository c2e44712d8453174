#include "nmr_deliberation/decision/options.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace nmr_deliberation::decision {
namespace {

namespace fs = std::filesystem;

// A folder with two rule files, a domain, a mission and a fake planner.
class OptionsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("nmr_options_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "rules");
    fs::create_directories(dir_ / "nmr");
    std::ofstream(dir_ / "rules" / "20_b.pl") << "b :: true -> b.\n";
    std::ofstream(dir_ / "rules" / "10_a.pl") << "a :: true -> a.\n";
    std::ofstream(dir_ / "rules" / "notes.txt") << "not a rule file\n";
    std::ofstream(dir_ / "domain.pddl") << "(define (domain d))\n";
    std::ofstream(dir_ / "mission.yaml") << "name: m\n";
    std::ofstream(dir_ / "planner") << "#!/bin/sh\n";
    fs::permissions(dir_ / "planner", fs::perms::owner_all);
    defaults_.rules_dir = (dir_ / "rules").string();
    defaults_.nmr_dir = (dir_ / "nmr").string();
    defaults_.domain = (dir_ / "domain.pddl").string();
    defaults_.mission = (dir_ / "mission.yaml").string();
    defaults_.planner_command = "ffplan -o {domain} -f {problem}";
    ffplan_ = (dir_ / "planner").string();
  }
  void TearDown() override { fs::remove_all(dir_); }

  Error ErrorOf(const ParameterMap& parameters) {
    auto options = OptionsFromParameters(parameters, defaults_, ffplan_);
    EXPECT_FALSE(options.ok());
    return options.ok() ? Error{ErrorCode::kInternal, ""} : options.error();
  }

  fs::path dir_;
  Options defaults_;
  std::string ffplan_;
};

TEST_F(OptionsTest, DefaultsAreValidAndFfplanIsResolved) {
  auto options = OptionsFromParameters({}, defaults_, ffplan_);
  ASSERT_TRUE(options.ok()) << options.error().message;
  EXPECT_EQ(options->rate_hz, 1.0);
  EXPECT_EQ(options->planner_timeout_s, 1.0);
  EXPECT_EQ(options->max_observation_age_s, 3.0);
  EXPECT_EQ(options->diagnostics_window, 60);
  EXPECT_EQ(options->trace_file, "");
  EXPECT_EQ(options->trace_max_mb, 100.0);
  EXPECT_EQ(options->clock_timeout_s, 3.0);
  EXPECT_EQ(options->fallback_error_cycles, 5);
  EXPECT_EQ(
      options->planner_argv,
      (std::vector<std::string>{ffplan_, "-o", "{domain}", "-f", "{problem}"}));
}

TEST_F(OptionsTest, ParametersOverrideDefaults) {
  auto options = OptionsFromParameters(
      {{"rate", 2},  // an integer is fine for a float
       {"planner_timeout", 0.5},
       {"max_observation_age", 1.5},
       {"diagnostics_window", 10},
       {"trace_max_size", 0},
       {"clock_timeout", 0.5},
       {"fallback_error_cycles", 2},
       {"planner_command", std::string("/bin/true  {problem}")},
       {"trace_file", (dir_ / "trace.jsonl").string()}},
      defaults_, ffplan_);
  ASSERT_TRUE(options.ok()) << options.error().message;
  EXPECT_EQ(options->rate_hz, 2.0);
  EXPECT_EQ(options->planner_timeout_s, 0.5);
  EXPECT_EQ(options->max_observation_age_s, 1.5);
  EXPECT_EQ(options->diagnostics_window, 10);
  EXPECT_EQ(options->trace_max_mb, 0.0);
  EXPECT_EQ(options->clock_timeout_s, 0.5);
  EXPECT_EQ(options->fallback_error_cycles, 2);
  EXPECT_EQ(options->planner_argv,
            (std::vector<std::string>{"/bin/true", "{problem}"}));
}

TEST_F(OptionsTest, UnknownParametersAreAllNamed) {
  const Error e = ErrorOf({{"rate", 1.0}, {"rat", 1.0}, {"planner", 1}});
  EXPECT_EQ(e.code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(
      e.message.rfind("unknown parameter(s) ~planner, ~rat (known: ~rate", 0),
      0u)
      << e.message;
}

TEST_F(OptionsTest, WrongTypesAndValuesNameTheParameter) {
  EXPECT_EQ(ErrorOf({{"rate", std::string("fast")}}).message,
            "~rate: expected a number, got a string");
  EXPECT_EQ(ErrorOf({{"rate", 0.0}}).message,
            "~rate: must be a positive number of Hz, got 0");
  EXPECT_EQ(ErrorOf({{"planner_timeout", -1}}).message,
            "~planner_timeout: must be a positive number of seconds, got -1");
  EXPECT_EQ(ErrorOf({{"max_observation_age", 0}}).message,
            "~max_observation_age: must be a positive number of seconds, "
            "got 0");
  EXPECT_EQ(ErrorOf({{"diagnostics_window", 2.5}}).message,
            "~diagnostics_window: expected an integer, got a float");
  EXPECT_EQ(ErrorOf({{"diagnostics_window", 0}}).message,
            "~diagnostics_window: must be at least 1 cycle, got 0");
  EXPECT_EQ(ErrorOf({{"trace_max_size", -1.0}}).message,
            "~trace_max_size: must be a number of MB >= 0 (0: no limit), "
            "got -1");
  EXPECT_EQ(ErrorOf({{"clock_timeout", 0}}).message,
            "~clock_timeout: must be a positive number of seconds, got 0");
  EXPECT_EQ(ErrorOf({{"fallback_error_cycles", 0}}).message,
            "~fallback_error_cycles: must be at least 1 cycle, got 0");
  EXPECT_EQ(ErrorOf({{"domain", OtherValue{"a list"}}}).message,
            "~domain: expected a string, got a list");
  EXPECT_EQ(ErrorOf({{"domain", true}}).message,
            "~domain: expected a string, got a boolean");
  EXPECT_EQ(ErrorOf({{"domain", std::string("/nonexistent.pddl")}}).message,
            "~domain: '/nonexistent.pddl' is not a readable file");
  EXPECT_EQ(ErrorOf({{"mission", std::string("")}}).message,
            "~mission: must name a file, got \"\"");
  EXPECT_EQ(ErrorOf({{"nmr_dir", std::string("/nonexistent")}}).message,
            "~nmr_dir: '/nonexistent' is not a folder");
  EXPECT_EQ(ErrorOf({{"rules_dir", defaults_.nmr_dir}}).message,
            "~rules_dir: '" + defaults_.nmr_dir + "' holds no .pl file");
  EXPECT_EQ(ErrorOf({{"planner_command", std::string("  ")}}).message,
            "~planner_command: must name a program, got \"  \"");
  EXPECT_EQ(ErrorOf({{"planner_command", std::string("/nonexistent/ff -o x")}})
                .message,
            "~planner_command: '/nonexistent/ff' is not an executable file");
  EXPECT_EQ(
      ErrorOf({{"trace_file", std::string("/nonexistent/t.jsonl")}}).message,
      "~trace_file: the folder of '/nonexistent/t.jsonl' does not "
      "exist");
}

TEST_F(OptionsTest, RuleFilesAreThePlFilesSortedByName) {
  auto files = RuleFiles(defaults_.rules_dir);
  ASSERT_TRUE(files.ok()) << files.error().message;
  EXPECT_EQ(*files,
            (std::vector<std::string>{(dir_ / "rules" / "10_a.pl").string(),
                                      (dir_ / "rules" / "20_b.pl").string()}));
  EXPECT_FALSE(RuleFiles("/nonexistent").ok());
}

TEST(SplitCommandTest, SplitsOnBlanksAndMapsOnlyALeadingFfplan) {
  EXPECT_EQ(SplitCommand("ff -o {domain}", "/x/ffplan"),
            (std::vector<std::string>{"ff", "-o", "{domain}"}));
  EXPECT_EQ(SplitCommand(" ffplan\t-f ffplan ", "/x/ffplan"),
            (std::vector<std::string>{"/x/ffplan", "-f", "ffplan"}));
  EXPECT_TRUE(SplitCommand("", "/x/ffplan").empty());
}

}  // namespace
}  // namespace nmr_deliberation::decision

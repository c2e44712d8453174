// nmr_eval's text and JSON reports, from hand-built engine results.
#include "eval_report.h"

#include <gtest/gtest.h>

namespace nmr_deliberation::reasoning {
namespace {

EvalReport SafetyReport() {
  EvalReport report;
  report.theory.files = {"safety.pl"};
  report.theory.defaults = 1;
  report.theory.w_rules = 2;
  report.theory.hash = "abc";
  report.observation_file = "temp.obs";
  report.observations = {"safety_sensor_failure(temperature)"};
  Extension e;
  e.literals = {"safety_sensor_failure(temperature)", "~do_safe(shut_down)",
                "do_safe(surface)"};
  e.blocked = {{"d_shut", "do_safe(shut_down)", "~do_safe(shut_down)",
                "w_temp_no_shut"}};
  report.extensions = {e};
  report.cost = {0.25, 1234};
  return report;
}

TEST(EvalReportTest, TextHasTheDesignersSections) {
  const std::string text = FormatText(SafetyReport());
  EXPECT_EQ(text,
            "Theory: safety.pl (1 default, 2 W rules)\n"
            "Observations: 1 literal from temp.obs\n"
            "\n"
            "Extension (the priority extension):\n"
            "  safety_sensor_failure(temperature)\n"
            "  ~do_safe(shut_down)\n"
            "  do_safe(surface)\n"
            "Applied defaults:\n"
            "  (none)\n"
            "Blocked defaults (blocked by LITERAL, derived by RULE):\n"
            "  d_shut: do_safe(shut_down) (blocked by ~do_safe(shut_down), "
            "derived by w_temp_no_shut)\n"
            "\n"
            "Cost: 1234 inferences, 0.250 ms\n");
}

TEST(EvalReportTest, TextListsEveryExtensionWithAll) {
  EvalReport report = SafetyReport();
  report.all = true;
  report.multiple = true;
  Extension other;
  other.literals = {"p"};
  other.applied = {{"d_p", "p"}};
  report.extensions.push_back(other);
  const std::string text = FormatText(report);
  EXPECT_NE(text.find("Extension 1 of 2 (the priority extension):"),
            std::string::npos);
  EXPECT_NE(text.find("Extension 2 of 2:\n  p\nApplied defaults:\n  d_p: p\n"),
            std::string::npos)
      << text;
}

TEST(EvalReportTest, TextShowsTheConflictAndTheDerivation) {
  EvalReport report = SafetyReport();
  report.extensions.clear();
  Conflict conflict;
  conflict.positive = {"localized",
                       "w_loc",
                       false,
                       {{"gps_captured", "observation", false, {}}}};
  conflict.negative = {"~localized", "observation", false, {}};
  report.inconsistency = conflict;
  const std::string text = FormatText(report);
  EXPECT_NE(text.find("Inconsistent observations: Cl(W_obs) holds both "
                      "localized and ~localized\n"
                      "  localized   <- W rule w_loc\n"
                      "    gps_captured   <- observation\n"
                      "  ~localized   <- observation\n"),
            std::string::npos)
      << text;

  EvalReport why = SafetyReport();
  why.why_literal = "do_safe(surface)";
  why.why = Derivation{
      "do_safe(surface)",
      "d_surface",
      true,
      {{"safety_sensor_failure(temperature)", "observation", false, {}}}};
  EXPECT_NE(FormatText(why).find("Why do_safe(surface):\n"
                                 "  do_safe(surface)   <- default d_surface\n"
                                 "    safety_sensor_failure(temperature)   <- "
                                 "observation\n"),
            std::string::npos);
}

TEST(EvalReportTest, JsonHasTheAgreedKeys) {
  const std::string json = FormatJson(SafetyReport());
  EXPECT_EQ(
      json,
      "{\"files\": [\"safety.pl\"], \"theory_hash\": \"abc\", \"defaults\": 1, "
      "\"w_rules\": 2, \"observations\": "
      "[\"safety_sensor_failure(temperature)\"], \"inconsistent\": false, "
      "\"extensions\": [{\"literals\": "
      "[\"safety_sensor_failure(temperature)\", "
      "\"~do_safe(shut_down)\", \"do_safe(surface)\"], \"applied\": [], "
      "\"blocked\": [{\"label\": \"d_shut\", \"consequent\": "
      "\"do_safe(shut_down)\", \"blocking_literal\": \"~do_safe(shut_down)\", "
      "\"blocking_rule\": \"w_temp_no_shut\"}]}], \"multiple\": false, "
      "\"multiple_checked\": true, \"truncated\": false, \"inferences\": 1234, "
      "\"time_ms\": 0.250}\n");
}

TEST(EvalReportTest, JsonStringEscapes) {
  EXPECT_EQ(JsonString("name('a\"b\\c')"), "\"name('a\\\"b\\\\c')\"");
  EXPECT_EQ(JsonString("a\nb\tc\x01"), "\"a\\nb\\tc\\u0001\"");
}

}  // namespace
}  // namespace nmr_deliberation::reasoning

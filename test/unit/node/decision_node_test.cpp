// What of the decision node runs without a master: the frame its service
// callbacks share (service_answer.h) and the answers they build from the
// Deliberator's records (msg_conversion.h). DecisionNode itself subscribes,
// advertises and starts timers in its constructor, which roscpp cannot do
// without a master: its callbacks are exercised end to end by the rostests
// of test/rostest/ (nominal.test and the fault scenarios for the cycle,
// live_theory.test for ~reload_rules, ~rollback_rules and ~what_if).
#include <gtest/gtest.h>

#include <stdexcept>

#include "nmr_deliberation/Explain.h"
#include "nmr_deliberation/ReloadRules.h"
#include "nmr_deliberation/Reset.h"
#include "nmr_deliberation/RollbackRules.h"
#include "nmr_deliberation/node/msg_conversion.h"
#include "nmr_deliberation/node/service_answer.h"

namespace nmr_deliberation::node {
namespace {

TEST(DecisionNodeServiceTest, ARefusalSaysWhyInTheResponsesErrorField) {
  GetExtension::Response extension;
  extension.ok = true;
  Refuse(extension, kCycleRunning);
  EXPECT_FALSE(extension.ok);
  EXPECT_EQ(extension.error, "a decision cycle is running; call again");

  ReloadRules::Response reload;
  reload.ok = true;
  reload.errors = {"rules/a.pl:3: label x: what"};
  Refuse(reload, "copy failed");
  EXPECT_FALSE(reload.ok);
  EXPECT_EQ(reload.errors, (std::vector<std::string>{
                               "rules/a.pl:3: label x: what", "copy failed"}));

  Reset::Response reset;
  reset.ok = true;
  Refuse(reset, kCycleRunning);
  EXPECT_FALSE(reset.ok);
  EXPECT_EQ(reset.message, kCycleRunning);
}

TEST(DecisionNodeServiceTest, NoExceptionLeavesACallback) {
  Explain::Response explain;
  EXPECT_TRUE(AnswerService(explain, [&] {
    explain.ok = true;
    explain.literal_read = "localized";
    throw std::runtime_error("std::bad_alloc");
  }));
  EXPECT_FALSE(explain.ok);
  EXPECT_EQ(explain.error, "std::bad_alloc");
  // What the callback filled before the exception stays.
  EXPECT_EQ(explain.literal_read, "localized");

  RollbackRules::Response rollback;
  EXPECT_TRUE(AnswerService(rollback, [&] {
    rollback.ok = true;
    rollback.hash = "h";
  }));
  EXPECT_TRUE(rollback.ok);
  EXPECT_EQ(rollback.hash, "h");
  EXPECT_TRUE(rollback.error.empty());

  ReloadRules::Response reload;
  EXPECT_TRUE(AnswerService(reload, [] { throw std::logic_error("broken"); }));
  EXPECT_FALSE(reload.ok);
  EXPECT_EQ(reload.errors, std::vector<std::string>{"broken"});
}

decision::Decision Sample() {
  decision::Decision d;
  d.cycle = 7;
  d.stamp = 12.5;
  d.observations = {"resource(place,home)"};
  d.extension = {"at(home)", "goal(at(boat))"};
  d.applied_defaults = {"g_boat: goal(at(boat))"};
  reasoning::BlockedDefault blocked;
  blocked.label = "d_x";
  blocked.consequent = "x";
  blocked.blocking_literal = "~x";
  blocked.blocking_rule = "w_x";
  d.blocked_defaults = {blocked};
  d.goals = {"at(boat)"};
  d.plan = {"(go home boat)"};
  d.outcome = decision::Outcome::kOverride;
  d.action = "go";
  d.action_args = {"home", "boat"};
  d.reason = "verified step 1 of 1";
  d.fallback_cause = "";
  d.rules_hash = "abc";
  return d;
}

TEST(DecisionNodeServiceTest, GetExtensionAnswersTheLatestRecord) {
  GetExtension::Response response;
  FillResponse(Sample(), response);
  EXPECT_TRUE(response.ok);
  EXPECT_EQ(response.cycle, 7u);
  EXPECT_FALSE(response.inconsistent);
  EXPECT_EQ(response.observations,
            std::vector<std::string>{"resource(place,home)"});
  EXPECT_EQ(response.extension,
            (std::vector<std::string>{"at(home)", "goal(at(boat))"}));
  EXPECT_EQ(response.applied_defaults,
            std::vector<std::string>{"g_boat: goal(at(boat))"});
  ASSERT_EQ(response.blocked_defaults.size(), 1u);
  EXPECT_EQ(response.blocked_defaults[0].label, "d_x");
  EXPECT_EQ(response.blocked_defaults[0].blocking_literal, "~x");
  EXPECT_EQ(response.blocked_defaults[0].blocking_rule, "w_x");
  EXPECT_EQ(response.goals, std::vector<std::string>{"at(boat)"});
  EXPECT_EQ(response.outcome, nmr_deliberation::Decision::OUTCOME_OVERRIDE);
  EXPECT_EQ(response.action, "go");
  EXPECT_EQ(response.action_args, (std::vector<std::string>{"home", "boat"}));
}

TEST(DecisionNodeServiceTest, WhatIfAnswersTheChangedCycle) {
  decision::WhatIfAnswer answer;
  answer.decision = Sample();
  answer.decision.outcome = decision::Outcome::kFallback;
  answer.decision.fallback_cause = "unsolvable";
  answer.safety_action = "hold";
  answer.added = {"low_battery"};
  answer.removed = {"at(home)"};
  answer.now_applied = {"v_energy: do_safe(go_boat)"};
  answer.no_longer_applied = {"g_boat: goal(at(boat))"};
  answer.now_blocked = {"d_y: y"};
  answer.no_longer_blocked = {"d_x: x"};
  WhatIf::Response response;
  FillResponse(answer, response);
  EXPECT_TRUE(response.ok);
  EXPECT_EQ(response.rules_hash, "abc");
  EXPECT_EQ(response.cycle, 7u);
  EXPECT_EQ(response.observations,
            std::vector<std::string>{"resource(place,home)"});
  EXPECT_EQ(response.added, std::vector<std::string>{"low_battery"});
  EXPECT_EQ(response.removed, std::vector<std::string>{"at(home)"});
  EXPECT_EQ(response.now_applied,
            std::vector<std::string>{"v_energy: do_safe(go_boat)"});
  EXPECT_EQ(response.no_longer_applied,
            std::vector<std::string>{"g_boat: goal(at(boat))"});
  EXPECT_EQ(response.now_blocked, std::vector<std::string>{"d_y: y"});
  EXPECT_EQ(response.no_longer_blocked, std::vector<std::string>{"d_x: x"});
  EXPECT_EQ(response.safety_action, "hold");
  EXPECT_EQ(response.goals, std::vector<std::string>{"at(boat)"});
  EXPECT_EQ(response.plan, std::vector<std::string>{"(go home boat)"});
  EXPECT_EQ(response.outcome, nmr_deliberation::Decision::OUTCOME_FALLBACK);
  EXPECT_EQ(response.action, "go");
  EXPECT_EQ(response.reason, "verified step 1 of 1");
  EXPECT_EQ(response.fallback_cause, "unsolvable");
}

}  // namespace
}  // namespace nmr_deliberation::node

// The paper's examples, equations (7) to (18), as rule files in
// test/data/theories/: for each, the default case and the exception case,
// with the exact extension expected.
#include <gtest/gtest.h>

#include "engine_fixture.h"

namespace nmr_deliberation::reasoning {
namespace {

using testing::AsSet;
using testing::Describe;
using testing::SharedEngine;
using testing::TheoryPath;
using Set = std::set<std::string>;

// Loads the theory, sets the observations, returns the priority extension.
Extension Evaluate(const std::string& theory,
                   const std::vector<Literal>& observations) {
  Engine& engine = SharedEngine();
  const auto loaded = engine.LoadTheory({TheoryPath(theory)});
  EXPECT_TRUE(loaded.ok()) << loaded.error().message;
  const auto observed = engine.SetObservations(observations);
  EXPECT_TRUE(observed.ok()) << observed.error().message;
  const auto result = engine.ComputeExtension();
  EXPECT_TRUE(result.ok()) << result.error().message;
  if (!result.ok()) return {};
  EXPECT_FALSE(result->inconsistency.has_value());
  return result->extension;
}

std::size_t CountExtensions() {
  const auto all = SharedEngine().ComputeAllExtensions(100);
  EXPECT_TRUE(all.ok()) << all.error().message;
  if (!all.ok()) return 0;
  EXPECT_FALSE(all->truncated);
  EXPECT_EQ(all->multiple, all->extensions.size() > 1);
  return all->extensions.size();
}

// A blocked default instance: label, consequent, blocking literal and rule.
std::set<std::vector<std::string>> Blocked(const Extension& e) {
  std::set<std::vector<std::string>> blocked;
  for (const BlockedDefault& d : e.blocked) {
    blocked.insert(
        {d.label, d.consequent, d.blocking_literal, d.blocking_rule});
  }
  return blocked;
}

// (7): the situation as static facts; no default is involved.
TEST(PaperExamplesTest, ObservedSurfaceSituation) {
  const Extension e = Evaluate("surface_situation.pl", {});
  EXPECT_EQ(AsSet(e.literals),
            (Set{"at(home)", "~usbl_captured", "gps_captured", "on_surface",
                 "gps_was_captured"}))
      << Describe(e);
  EXPECT_TRUE(e.applied.empty());
  EXPECT_TRUE(e.blocked.empty());
  EXPECT_TRUE(e.SafeActions().empty());
  EXPECT_TRUE(e.Goals().empty());
  EXPECT_EQ(CountExtensions(), 1u);
}

// (8)-(9) with the observations of (7): the GPS is captured, so the
// vehicle is localized.
TEST(PaperExamplesTest, LocalisedAtTheSurface) {
  const Extension e =
      Evaluate("localisation.pl",
               {"at(home)", "~usbl_captured", "gps_captured", "on_surface"});
  EXPECT_EQ(AsSet(e.literals),
            (Set{"at(home)", "~usbl_captured", "gps_captured", "on_surface",
                 "gps_was_captured", "~usbl_was_captured", "localized"}))
      << Describe(e);
  EXPECT_EQ(AsSet(testing::AppliedLabels(e)), (Set{"d_usbl_never", "d_loc"}));
  EXPECT_EQ(
      Blocked(e),
      (std::set<std::vector<std::string>>{{"d_gps_never", "~gps_was_captured",
                                           "gps_was_captured", "w_gps_now"}}))
      << Describe(e);
  EXPECT_EQ(CountExtensions(), 1u);
}

// (8)-(9): only the USBL was ever captured; still localized.
TEST(PaperExamplesTest, LocalisedOnceTheUsblWasCaptured) {
  const Extension e = Evaluate("localisation.pl", {"was(usbl,captured)"});
  EXPECT_EQ(AsSet(e.literals), (Set{"was(usbl,captured)", "usbl_was_captured",
                                    "~gps_was_captured", "localized"}))
      << Describe(e);
  EXPECT_EQ(CountExtensions(), 1u);
}

// (9): neither sensor was ever captured (observed): ~localized, and d_loc
// is blocked by the literal phi_loc derives.
TEST(PaperExamplesTest, NotLocalisedWhenNeverCaptured) {
  const Extension e =
      Evaluate("localisation.pl", {"~usbl_was_captured", "~gps_was_captured"});
  EXPECT_EQ(AsSet(e.literals),
            (Set{"~usbl_was_captured", "~gps_was_captured", "~localized"}))
      << Describe(e);
  EXPECT_EQ(Blocked(e), (std::set<std::vector<std::string>>{
                            {"d_loc", "localized", "~localized", "phi_loc"}}))
      << Describe(e);
  EXPECT_FALSE(e.Contains("localized"));
  EXPECT_EQ(CountExtensions(), 1u);
}

// The same case: the closed-world defaults add nothing (their consequents
// are observed), so they are not reported applied (engine.h: an applied
// default carries "the ground consequent this instance added"); a rule
// designer reading "d_gps_never applied" would believe the assumption was
// made.
TEST(PaperExamplesTest, DefaultWhoseConsequentIsObservedIsNotReportedApplied) {
  const Extension e =
      Evaluate("localisation.pl", {"~usbl_was_captured", "~gps_was_captured"});
  EXPECT_TRUE(e.applied.empty()) << Describe(e);
}

// (9) reached by the closed-world defaults: with no capture history at all
// the priority order assumes both sensors never captured, so ~localized;
// the orders that try d_loc earlier give two more extensions.
TEST(PaperExamplesTest, NotLocalisedByDefaultWithoutHistory) {
  const Extension e = Evaluate("localisation.pl", {});
  EXPECT_EQ(AsSet(e.literals),
            (Set{"~usbl_was_captured", "~gps_was_captured", "~localized"}))
      << Describe(e);
  EXPECT_EQ(testing::AppliedLabels(e),
            (std::vector<std::string>{"d_usbl_never", "d_gps_never"}));
  EXPECT_EQ(Blocked(e), (std::set<std::vector<std::string>>{
                            {"d_loc", "localized", "~localized", "phi_loc"}}));
  EXPECT_EQ(CountExtensions(), 3u);
}

// (12): a failed pressure sensor shuts the vehicle down.
TEST(PaperExamplesTest, SafetySensorFailureShutsDown) {
  const Extension e = Evaluate(
      "safety.pl",
      {"resource(pressure_sensor,failure)", "resource(temperature_sensor,ok)"});
  EXPECT_EQ(AsSet(e.SafeActions()), Set{"shut_down"}) << Describe(e);
  EXPECT_TRUE(e.Contains("safety_sensor_failure(pressure_sensor)"));
  EXPECT_EQ(testing::AppliedLabels(e), std::vector<std::string>{"d_shut"});
  ASSERT_EQ(e.applied.size(), 1u);
  EXPECT_EQ(e.applied[0].consequent, "do_safe(shut_down)");
  EXPECT_TRUE(e.blocked.empty()) << Describe(e);
}

// The exception to (12): the temperature sensor makes the vehicle surface.
TEST(PaperExamplesTest, TemperatureSensorFailureSurfacesInstead) {
  const Extension e =
      Evaluate("safety.pl", {"resource(temperature_sensor,failure)"});
  EXPECT_EQ(AsSet(e.SafeActions()), Set{"surface"}) << Describe(e);
  EXPECT_EQ(AsSet(e.literals),
            (Set{"resource(temperature_sensor,failure)",
                 "safety_sensor(temperature_sensor)",
                 "safety_sensor(pressure_sensor)", "safety_sensor(leak_sensor)",
                 "safety_sensor_failure(temperature_sensor)",
                 "~do_safe(shut_down)", "do_safe(surface)"}))
      << Describe(e);
  EXPECT_TRUE(e.applied.empty());
  EXPECT_EQ(Blocked(e), (std::set<std::vector<std::string>>{
                            {"d_shut", "do_safe(shut_down)",
                             "~do_safe(shut_down)", "w_temperature_no_shut"}}))
      << Describe(e);
}

// Neither: no safety action (a failed camera is not a safety sensor).
TEST(PaperExamplesTest, NoSafetyActionWithoutSafetySensorFailure) {
  const Extension e = Evaluate("safety.pl", {"resource(camera,failure)"});
  EXPECT_TRUE(e.SafeActions().empty()) << Describe(e);
  EXPECT_TRUE(e.applied.empty());
}

// (15): localized, every transect of the mission is a goal.
TEST(PaperExamplesTest, TransectGoalsByDefault) {
  const Extension e = Evaluate(
      "transect_goal.pl", {"transect(t1_start,t1_end)",
                           "transect(t2_start,t2_end)", "gps_was_captured"});
  EXPECT_EQ(AsSet(e.Goals()), (Set{"transect_done(t1_start,t1_end)",
                                   "transect_done(t2_start,t2_end)"}))
      << Describe(e);
  EXPECT_TRUE(e.Contains("localized"));
  EXPECT_EQ(e.applied.size(), 3u) << Describe(e);
  EXPECT_TRUE(e.blocked.empty()) << Describe(e);
  EXPECT_EQ(AsSet(e.State()),
            (Set{"transect(t1_start,t1_end)", "transect(t2_start,t2_end)",
                 "gps_was_captured", "localized"}));
}

// (16): not localized, no transect is a goal; the vehicle heads home.
TEST(PaperExamplesTest, NoTransectGoalWhenNotLocalised) {
  const Extension e =
      Evaluate("transect_goal.pl",
               {"transect(t1_start,t1_end)", "transect(t2_start,t2_end)",
                "~usbl_was_captured", "~gps_was_captured"});
  EXPECT_EQ(AsSet(e.Goals()), Set{"at(home)"}) << Describe(e);
  EXPECT_TRUE(e.Contains("~goal(transect_done(t1_start,t1_end))"));
  EXPECT_TRUE(e.Contains("~goal(transect_done(t2_start,t2_end))"));
  EXPECT_TRUE(e.applied.empty()) << Describe(e);
  EXPECT_EQ(Blocked(e),
            (std::set<std::vector<std::string>>{
                {"d_loc", "localized", "~localized", "phi_loc"},
                {"d_transect", "goal(transect_done(t1_start,t1_end))",
                 "~goal(transect_done(t1_start,t1_end))", "w_no_transect"},
                {"d_transect", "goal(transect_done(t2_start,t2_end))",
                 "~goal(transect_done(t2_start,t2_end))", "w_no_transect"}}))
      << Describe(e);
}

// (17): enough energy, the planned action is verified.
TEST(PaperExamplesTest, PlannedActionIsVerified) {
  const Extension e = Evaluate(
      "verification.pl",
      {"next_action(do_transect(t1_start,t1_end))", "data(battery,80)"});
  EXPECT_EQ(e.SafeActions(),
            std::vector<std::string>{"do_transect(t1_start,t1_end)"})
      << Describe(e);
  EXPECT_TRUE(e.Contains("enough_energy(do_transect(t1_start,t1_end))"));
  EXPECT_EQ(AsSet(testing::AppliedLabels(e)), (Set{"d_next", "d_energy"}));
  EXPECT_TRUE(e.blocked.empty()) << Describe(e);
}

// (18): the battery cannot afford the transect, go back to the boat.
TEST(PaperExamplesTest, LowEnergySendsTheVehicleToTheBoat) {
  const Extension e = Evaluate(
      "verification.pl",
      {"next_action(do_transect(t1_start,t1_end))", "data(battery,20)"});
  EXPECT_EQ(e.SafeActions(), std::vector<std::string>{"go_boat"})
      << Describe(e);
  EXPECT_TRUE(e.Contains("~enough_energy(do_transect(t1_start,t1_end))"));
  EXPECT_TRUE(e.Contains("~do_safe(do_transect(t1_start,t1_end))"));
  EXPECT_TRUE(e.applied.empty()) << Describe(e);
  EXPECT_EQ(
      Blocked(e),
      (std::set<std::vector<std::string>>{
          {"d_next", "do_safe(do_transect(t1_start,t1_end))",
           "~do_safe(do_transect(t1_start,t1_end))", "w_energy_abort"},
          {"d_energy", "enough_energy(do_transect(t1_start,t1_end))",
           "~enough_energy(do_transect(t1_start,t1_end))", "w_low_energy"}}))
      << Describe(e);
  EXPECT_EQ(CountExtensions(), 1u);
}

// (18) does not cancel an action that needs no more than is left.
TEST(PaperExamplesTest, LowBatteryStillAffordsAShortMove) {
  const Extension e =
      Evaluate("verification.pl",
               {"next_action(move_to(home,t1_start))", "data(battery,20)"});
  EXPECT_EQ(e.SafeActions(), std::vector<std::string>{"move_to(home,t1_start)"})
      << Describe(e);
}

}  // namespace
}  // namespace nmr_deliberation::reasoning

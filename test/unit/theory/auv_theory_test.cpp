// The AUV theory (rules/auv/) on observation cases: the paper's equations
// (7)-(18), the faults of rules/auv/README.md and the fallback of every
// decision failure. Each case checks the do_safe actions, the goals and the
// literals that make them.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "auv_fixture.h"

namespace nmr_deliberation::theory_testing {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;
using ::testing::UnorderedElementsAre;

constexpr const char* kT1 = "transect_done(t1_start,t1_end)";
constexpr const char* kT2 = "transect_done(t2_start,t2_end)";

TEST(AuvTheory, LoadsEveryFileInNameOrder) {
  const reasoning::TheoryInfo& info = Theory().info;
  std::vector<std::string> names;
  for (const auto& file : info.files) {
    names.push_back(std::filesystem::path(file).filename());
  }
  EXPECT_THAT(names, ElementsAre("10_observation.pl", "20_estimation.pl",
                                 "30_safety.pl", "40_goals.pl",
                                 "50_verification.pl", "60_fallback.pl"));
  // The counts of rules/auv/README.md: 24 defaults; 75 W rules, of which
  // 12 are static facts.
  EXPECT_EQ(info.defaults, 24u);
  EXPECT_EQ(info.w_rules, 75u);
}

// --- the paper's examples -------------------------------------------------

TEST(AuvTheory, SurfaceSituationOfEquation7) {
  const auto e = ExtensionOf(Obs());
  for (const char* literal :
       {"at(home)", "~usbl_captured", "gps_captured", "on_surface"}) {
    EXPECT_TRUE(e.Contains(literal)) << literal;
  }
  EXPECT_FALSE(e.Contains("submerged"));
}

TEST(AuvTheory, LocalizedByDefaultEquation8) {
  const auto e = ExtensionOf(Obs());
  EXPECT_TRUE(e.Contains("localized"));
  // Captured once is enough: the GPS is lost now but was captured.
  EXPECT_TRUE(
      ExtensionOf(Obs().Set("gps", "not_captured")).Contains("localized"));
}

TEST(AuvTheory, NeverGeoReferencedIsNotLocalizedEquation9) {
  // At home, the GPS has never had a fix and the USBL never answered.
  Obs obs;
  obs.Set("gps", "not_captured");
  std::vector<std::string> literals;
  for (const auto& l : obs.Literals()) {
    if (l != "was(gps,captured)") literals.push_back(l);
  }
  const auto e = ExtensionOf(literals);
  EXPECT_TRUE(e.Contains("~gps_was_captured"));
  EXPECT_TRUE(e.Contains("~usbl_was_captured"));
  EXPECT_TRUE(e.Contains("~localized"));
  // (16): no transect is a goal; the vehicle is to stay home at the surface,
  // which it is: the mission is complete until a fix comes.
  EXPECT_TRUE(e.Contains(std::string("~goal(") + kT1 + ")"));
  EXPECT_THAT(e.Goals(), UnorderedElementsAre("at(home)", "on_surface"));
  EXPECT_THAT(e.SafeActions(), IsEmpty());
}

TEST(AuvTheory, ImpreciseLocalizationIsNotLocalized) {
  const auto e = ExtensionOf(
      Obs().Underwater().At("in_transit").Set("localization", "imprecise"));
  EXPECT_TRUE(e.Contains("usbl_was_captured"));
  EXPECT_TRUE(e.Contains("~localized"));
  EXPECT_THAT(e.Goals(), UnorderedElementsAre("at(home)", "on_surface"));
}

TEST(AuvTheory, TransectsAreGoalsByDefaultOneAtATimeEquation15) {
  const auto e = ExtensionOf(Obs());
  EXPECT_THAT(e.Goals(), ElementsAre(kT1));
  EXPECT_THAT(e.SafeActions(), IsEmpty());
  // The second waits for the first (mission order); coming home is a goal
  // only once no transect is left.
  EXPECT_TRUE(e.Contains(std::string("~goal(") + kT2 + ")"));
  EXPECT_TRUE(e.Contains("~goal(at(home))"));
  const auto after =
      ExtensionOf(Obs().Add("succeeded(do_transect(t1_start,t1_end))"));
  EXPECT_THAT(after.Goals(), ElementsAre(kT2));
}

TEST(AuvTheory, FailedSafetySensorShutsDownEquation12) {
  for (const char* sensor : {"pressure_sensor", "leak_sensor"}) {
    for (bool underwater : {false, true}) {
      Obs obs;
      if (underwater) obs.Underwater().At("t1_start");
      obs.Set(sensor, "failure");
      const auto e = ExtensionOf(obs);
      EXPECT_THAT(e.SafeActions(), ElementsAre("shut_down"))
          << sensor << (underwater ? " underwater" : " at the surface");
      EXPECT_TRUE(
          e.Contains(std::string("safety_sensor_failure(") + sensor + ")"));
    }
  }
}

TEST(AuvTheory, TemperatureSensorUnderwaterSurfacesInstead) {
  const auto e = ExtensionOf(
      Obs().Underwater().At("t1_start").Set("temperature_sensor", "failure"));
  EXPECT_THAT(e.SafeActions(), ElementsAre("surface"));
  EXPECT_TRUE(e.Contains("~do_safe(shut_down)"));
  // Once at the surface, it is not shut down either: it goes to the boat,
  // and there the mission is over.
  const auto surfaced =
      ExtensionOf(Obs().At("t1_start").Set("temperature_sensor", "failure"));
  EXPECT_THAT(surfaced.SafeActions(), ElementsAre("go_boat"));
  EXPECT_TRUE(surfaced.Contains("~do_safe(shut_down)"));
  const auto at_boat = ExtensionOf(Obs()
                                       .At("boat")
                                       .Set("temperature_sensor", "failure")
                                       .Add("succeeded(go_boat)"));
  EXPECT_THAT(at_boat.SafeActions(), IsEmpty());
  EXPECT_THAT(at_boat.Goals(), ElementsAre("on_surface"));
}

TEST(AuvTheory, TemperatureExceptionYieldsToAnotherSafetyFault) {
  const auto motors = ExtensionOf(Obs()
                                      .At("t1_start")
                                      .Set("temperature_sensor", "failure")
                                      .Set("motors", "failure"));
  EXPECT_THAT(motors.SafeActions(), ElementsAre("shut_down"));
  const auto two_sensors = ExtensionOf(Obs()
                                           .Underwater()
                                           .At("t1_start")
                                           .Set("temperature_sensor", "failure")
                                           .Set("pressure_sensor", "failure"));
  EXPECT_THAT(two_sensors.SafeActions(), ElementsAre("shut_down"));
  const auto water = ExtensionOf(Obs()
                                     .Underwater()
                                     .At("t1_start")
                                     .Set("temperature_sensor", "failure")
                                     .Set("water_ingress", "detected"));
  EXPECT_THAT(water.SafeActions(), ElementsAre("shut_down"));
}

TEST(AuvTheory, WaterIngressShutsDownAtOnce) {
  const auto e = ExtensionOf(
      Obs().Underwater().At("in_transit").Set("water_ingress", "detected"));
  EXPECT_THAT(e.SafeActions(), ElementsAre("shut_down"));
  EXPECT_TRUE(e.Contains("water_ingress"));
}

TEST(AuvTheory, PlannedStepIsExecutedEquation17) {
  const auto e = ExtensionOf(Obs().Add("next_action(move_to(home,t1_start))"));
  EXPECT_THAT(e.SafeActions(), ElementsAre("move_to(home,t1_start)"));
  EXPECT_TRUE(e.Contains("enough_energy(move_to(home,t1_start))"));
}

TEST(AuvTheory, UnaffordableStepGoesToTheBoatEquation18) {
  // The transect (60 m) and the way back from its end to the boat (103.1 m)
  // cost 8.2 % at 0.05 %/m, plus the 10 % reserve: 18.2 % > 15 %.
  const auto e =
      ExtensionOf(Obs()
                      .Underwater()
                      .At("t1_start")
                      .Set("camera", "on")
                      .Battery(15)
                      .Add("next_action(do_transect(t1_start,t1_end))"));
  EXPECT_THAT(e.SafeActions(), ElementsAre("go_boat"));
  EXPECT_TRUE(e.Contains("~enough_energy(do_transect(t1_start,t1_end))"));
  EXPECT_TRUE(e.Contains("~do_safe(do_transect(t1_start,t1_end))"));
  // 19 % is enough.
  const auto enough =
      ExtensionOf(Obs()
                      .Underwater()
                      .At("t1_start")
                      .Set("camera", "on")
                      .Battery(19)
                      .Add("next_action(do_transect(t1_start,t1_end))"));
  EXPECT_THAT(enough.SafeActions(),
              ElementsAre("do_transect(t1_start,t1_end)"));
}

// --- the faults of rules/auv/README.md ------------------------------------

TEST(AuvFaults, MotorsFailedUnderwaterSurfaceThenShutDown) {
  const auto under =
      ExtensionOf(Obs().Underwater().At("t1_start").Set("motors", "failure"));
  EXPECT_THAT(under.SafeActions(), ElementsAre("surface"));
  const auto surface =
      ExtensionOf(Obs().At("t1_start").Set("motors", "failure"));
  EXPECT_THAT(surface.SafeActions(), ElementsAre("shut_down"));
}

TEST(AuvFaults, CameraFailureDropsTheTransectsAndGoesHome) {
  const auto e =
      ExtensionOf(Obs().Underwater().At("t1_start").Set("camera", "failure"));
  EXPECT_THAT(e.SafeActions(), IsEmpty());
  EXPECT_THAT(e.Goals(), UnorderedElementsAre("at(home)", "on_surface"));
}

TEST(AuvFaults, FailedTransectIsDroppedTheOtherKept) {
  const auto e =
      ExtensionOf(Obs()
                      .Underwater()
                      .At("in_transit")
                      .Set("camera", "on")
                      .Add("failed(do_transect(t1_start,t1_end))")
                      .Add("skill(do_transect(t1_start,t1_end),failure)"));
  EXPECT_THAT(e.Goals(), ElementsAre(kT2));
}

TEST(AuvFaults, DoneTransectsAreNoLongerGoals) {
  const auto one =
      ExtensionOf(Obs()
                      .Underwater()
                      .At("t1_end")
                      .Set("camera", "on")
                      .Add("succeeded(do_transect(t1_start,t1_end))"));
  EXPECT_TRUE(one.Contains(kT1));
  EXPECT_THAT(one.Goals(), ElementsAre(kT2));
  const auto both =
      ExtensionOf(Obs()
                      .Add("succeeded(do_transect(t1_start,t1_end))")
                      .Add("succeeded(do_transect(t2_start,t2_end))"));
  // At home at the surface: every goal holds, the mission is complete.
  EXPECT_THAT(both.Goals(), UnorderedElementsAre("at(home)", "on_surface"));
  EXPECT_TRUE(both.Contains("at(home)"));
  EXPECT_TRUE(both.Contains("on_surface"));
  EXPECT_THAT(both.SafeActions(), IsEmpty());
}

TEST(AuvFaults, CriticalBatterySurfacesThenGoesToTheBoat) {
  const auto under = ExtensionOf(
      Obs().Underwater().At("in_transit").Set("camera", "on").Battery(4));
  EXPECT_TRUE(under.Contains("battery_critical"));
  EXPECT_THAT(under.SafeActions(), ElementsAre("surface"));
  const auto surface = ExtensionOf(Obs().At("t1_start").Battery(4));
  EXPECT_THAT(surface.SafeActions(), ElementsAre("go_boat"));
}

TEST(AuvFaults, LowBatteryAtHomeAbortsBeforeLeaving) {
  // (63.2 + 53.2) m at 0.05 %/m + 10 % = 15.8 % > 14 %.
  const auto e =
      ExtensionOf(Obs().Battery(14).Add("next_action(move_to(home,t1_start))"));
  EXPECT_THAT(e.SafeActions(), ElementsAre("go_boat"));
}

TEST(AuvFaults, AbortToTheBoatIsCarriedOnThenEnds) {
  const auto running = ExtensionOf(
      Obs().At("in_transit").Battery(12).Add("skill(go_boat,running)"));
  EXPECT_THAT(running.SafeActions(), ElementsAre("go_boat"));
  const auto arrived = ExtensionOf(Obs()
                                       .At("boat")
                                       .Battery(4)
                                       .Add("skill(go_boat,success)")
                                       .Add("succeeded(go_boat)"));
  // At the boat: nothing to do, even with a critical battery; the only goal
  // left (at the surface) holds.
  EXPECT_THAT(arrived.SafeActions(), IsEmpty());
  EXPECT_THAT(arrived.Goals(), ElementsAre("on_surface"));
  EXPECT_TRUE(arrived.Contains("on_surface"));
}

TEST(AuvFaults, NoGpsFixAtTheSurfaceHoldsInsteadOfDiving) {
  const auto e = ExtensionOf(
      Obs().At("t1_start").Set("gps", "not_captured").Add("next_action(dive)"));
  EXPECT_THAT(e.SafeActions(), ElementsAre("hold"));
  EXPECT_TRUE(e.Contains("~do_safe(dive)"));
  // With the fix the dive goes ahead; a dive already under way (no GPS in
  // the water) is not stopped.
  EXPECT_THAT(
      ExtensionOf(Obs().At("t1_start").Add("next_action(dive)")).SafeActions(),
      ElementsAre("dive"));
  EXPECT_THAT(ExtensionOf(Obs()
                              .At("t1_start")
                              .Set("vertical_mode", "diving")
                              .Set("gps", "not_captured")
                              .Add("skill(dive,running)")
                              .Add("next_action(dive)"))
                  .SafeActions(),
              ElementsAre("dive"));
}

TEST(AuvFaults, ShutDownVehicleStaysShutDown) {
  const auto e = ExtensionOf(
      Obs().At("in_transit").Set("motors", "idle").Add("succeeded(shut_down)"));
  EXPECT_THAT(e.SafeActions(), ElementsAre("shut_down"));
}

TEST(AuvFaults, ReturnHomeAfterLosingLocalizationEndsTheMission) {
  // Back at the surface the GPS makes the localisation precise again, but
  // the vehicle going home after a loss does not set out again.
  for (const char* skill : {"skill(go_home,running)", "succeeded(go_home)"}) {
    const auto e =
        ExtensionOf(Obs()
                        .At("in_transit")
                        .Add("was(usbl,captured)")
                        .Add("was(localization,imprecise)")
                        .Add("succeeded(do_transect(t1_start,t1_end))")
                        .Add(skill));
    EXPECT_TRUE(e.Contains("localized")) << skill;
    EXPECT_THAT(e.Goals(), UnorderedElementsAre("at(home)", "on_surface"))
        << skill;
  }
  // Without a loss, a vehicle sent home in the middle of the mission (from
  // between two waypoints) resumes it.
  const auto resume =
      ExtensionOf(Obs().At("in_transit").Add("skill(go_home,running)"));
  EXPECT_THAT(resume.Goals(), ElementsAre(kT1));
}

TEST(AuvFaults, StaleObservationsAreReadByTheDefaults) {
  // Sensors, motors and the water detector silent: taken as working; the
  // battery silent: no energy judgement, the planned step goes ahead.
  const auto e = ExtensionOf(Obs()
                                 .Stale("temperature_sensor")
                                 .Stale("pressure_sensor")
                                 .Stale("leak_sensor")
                                 .Stale("water_ingress")
                                 .Stale("motors")
                                 .NoData()
                                 .Add("next_action(move_to(home,t1_start))"));
  for (const char* literal : {"~safety_sensor_failure(temperature_sensor)",
                              "~safety_sensor_failure(pressure_sensor)",
                              "~safety_sensor_failure(leak_sensor)",
                              "~water_ingress", "~motors_failed", "~stopped"}) {
    EXPECT_TRUE(e.Contains(literal)) << literal;
  }
  EXPECT_FALSE(e.Contains("enough_energy(move_to(home,t1_start))"));
  EXPECT_FALSE(e.Contains("~enough_energy(move_to(home,t1_start))"));
  EXPECT_THAT(e.SafeActions(), ElementsAre("move_to(home,t1_start)"));
}

// --- the planner's view of running skills ----------------------------------

TEST(AuvTheory, RunningMoveCountsAsAtItsOrigin) {
  const auto e = ExtensionOf(
      Obs().At("in_transit").Add("skill(move_to(home,t1_start),running)"));
  EXPECT_TRUE(e.Contains("at(home)"));
  EXPECT_TRUE(e.Contains("placed"));
}

TEST(AuvTheory, RunningTransectCountsAsAtItsStartWhileAGoal) {
  const Obs filming = Obs()
                          .Underwater()
                          .At("in_transit")
                          .Set("camera", "on")
                          .Add("succeeded(do_transect(t1_start,t1_end))")
                          .Add("skill(do_transect(t2_start,t2_end),running)");
  EXPECT_TRUE(ExtensionOf(filming).Contains("at(t2_start)"));
  Obs lost = filming;
  lost.Set("localization", "imprecise").Set("usbl", "not_captured");
  const auto e = ExtensionOf(lost);
  EXPECT_FALSE(e.Contains("at(t2_start)"));
  EXPECT_FALSE(e.Contains("placed"));
}

// --- fallback ----------------------------------------------------------------

const char* const kCauses[] = {
    "planner_failed",     "planner_timeout",    "unsolvable",
    "no_verified_action", "skill_layer_silent", "inconsistent_observations"};

TEST(AuvFallback, SurfaceWhenSubmergedHoldAtTheSurface) {
  for (const char* cause : kCauses) {
    const std::string failure = std::string("decision_failure(") + cause + ")";
    EXPECT_THAT(ExtensionOf(Obs().Add(failure)).SafeActions(),
                ElementsAre("hold"))
        << cause;
    for (const char* mode : {"underwater", "diving", "surfacing"}) {
      EXPECT_THAT(ExtensionOf(Obs()
                                  .Underwater()
                                  .At("in_transit")
                                  .Set("vertical_mode", mode)
                                  .Add(failure))
                      .SafeActions(),
                  ElementsAre("surface"))
          << cause << " " << mode;
    }
  }
}

TEST(AuvFallback, UnknownStateSurfaces) {
  for (const char* cause : kCauses) {
    const std::string failure = std::string("decision_failure(") + cause + ")";
    // inconsistent_observations: W_obs is the mission facts alone.
    std::vector<std::string> literals = TwoTransects().Facts();
    literals.push_back(failure);
    EXPECT_THAT(ExtensionOf(literals).SafeActions(), ElementsAre("surface"))
        << cause;
    // skill_layer_silent: only the store's memory is left.
    EXPECT_THAT(ExtensionOf(Obs()
                                .Silent()
                                .Add("skill(move_to(home,t1_start),running)")
                                .Add(failure))
                    .SafeActions(),
                ElementsAre("surface"))
        << cause;
  }
}

TEST(AuvFallback, NoSkillStatusHoldsWhereTheVehicleIs) {
  // A trigger sent twice without any status: hold, at the surface and
  // underwater, whatever the vertical mode.
  const std::string failure = "decision_failure(no_skill_status)";
  EXPECT_THAT(ExtensionOf(Obs().Add(failure)).SafeActions(),
              ElementsAre("hold"));
  for (const char* mode : {"underwater", "diving", "surfacing"}) {
    EXPECT_THAT(ExtensionOf(Obs()
                                .Underwater()
                                .At("in_transit")
                                .Set("vertical_mode", mode)
                                .Add(failure))
                    .SafeActions(),
                ElementsAre("hold"))
        << mode;
  }
  // A safety order in force outranks it: the battery is critical
  // underwater.
  EXPECT_THAT(
      ExtensionOf(Obs().Underwater().Battery(3.0).Add(failure)).SafeActions(),
      ElementsAre("surface"));
}

TEST(AuvFallback, SafetyOrdersInForceOutrankTheFallback) {
  const auto stopped =
      ExtensionOf(Obs()
                      .Silent()
                      .Add("succeeded(shut_down)")
                      .Add("decision_failure(skill_layer_silent)"));
  EXPECT_THAT(stopped.SafeActions(), ElementsAre("shut_down"));
  const auto abort =
      ExtensionOf(Obs()
                      .Silent()
                      .Add("skill(go_boat,running)")
                      .Add("decision_failure(skill_layer_silent)"));
  EXPECT_THAT(abort.SafeActions(), ElementsAre("go_boat"));
}

// --- the observation cases of test/data/auv/*.obs
// ------------------------------

// One literal a line, `%` comments; "% expect: L" and "% expect-not: L"
// lines state what the extension holds (L ending in "(_)": any argument).
struct ObsFile {
  std::vector<std::string> literals;
  std::vector<std::string> expected;
  std::vector<std::string> excluded;
};

ObsFile ReadObsFile(const std::string& path) {
  ObsFile file;
  std::ifstream in(path);
  std::string line;
  const std::string expect = "% expect: ", expect_not = "% expect-not: ";
  while (std::getline(in, line)) {
    if (line.rfind(expect, 0) == 0) {
      file.expected.push_back(line.substr(expect.size()));
    } else if (line.rfind(expect_not, 0) == 0) {
      file.excluded.push_back(line.substr(expect_not.size()));
    } else if (!line.empty() && line[0] != '%') {
      file.literals.push_back(line);
    }
  }
  return file;
}

bool Holds(const reasoning::Extension& e, const std::string& pattern) {
  const auto wildcard =
      pattern.size() >= 3 && pattern.compare(pattern.size() - 3, 3, "(_)") == 0;
  if (!wildcard) return e.Contains(pattern);
  const std::string prefix = pattern.substr(0, pattern.size() - 2);
  for (const auto& literal : e.literals) {
    if (literal.rfind(prefix, 0) == 0) return true;
  }
  return false;
}

TEST(AuvObservationFiles, HoldWhatTheyExpect) {
  int files = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(NMR_SOURCE_DIR "/test/data/auv")) {
    if (entry.path().extension() != ".obs") continue;
    ++files;
    const ObsFile file = ReadObsFile(entry.path());
    EXPECT_FALSE(file.expected.empty()) << entry.path();
    auto literals = file.literals;
    const auto facts = TwoTransects().Facts();
    literals.insert(literals.end(), facts.begin(), facts.end());
    const auto e = ExtensionOf(literals);
    for (const auto& literal : file.expected) {
      EXPECT_TRUE(Holds(e, literal))
          << entry.path().filename() << ": " << literal;
    }
    for (const auto& literal : file.excluded) {
      EXPECT_FALSE(Holds(e, literal))
          << entry.path().filename() << ": " << literal;
    }
    EXPECT_LE(e.SafeActions().size(), 1u) << entry.path().filename();
  }
  EXPECT_GE(files, 5);
}

TEST(AuvObservationFiles, MissionFactsFileIsTheMissions) {
  const ObsFile file =
      ReadObsFile(NMR_SOURCE_DIR "/test/data/auv/two_transects.facts");
  EXPECT_EQ(file.literals, TwoTransects().Facts());
}

}  // namespace
}  // namespace nmr_deliberation::theory_testing

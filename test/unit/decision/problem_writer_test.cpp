#include "nmr_deliberation/decision/problem_writer.h"

#include <gtest/gtest.h>

#include "nmr_deliberation/decision/mission.h"
#include "nmr_deliberation/planning/pddl_writer.h"
#include "nmr_deliberation/planning/validator.h"

namespace nmr_deliberation::decision {
namespace {

const char* kDomain = R"((define (domain small)
  (:requirements :strips :typing :negative-preconditions)
  (:types waypoint)
  (:constants home - waypoint)
  (:predicates (at ?w - waypoint) (on_surface) (transect_done ?a ?b - waypoint))
  (:action go
    :parameters (?from ?to - waypoint)
    :precondition (at ?from)
    :effect (and (not (at ?from)) (at ?to))))
)";

ProblemWriter SmallWriter() {
  auto domain = planning::ParseDomain(kDomain, "small.pddl");
  EXPECT_TRUE(domain.ok()) << domain.error().message;
  return ProblemWriter(*domain, {"home", "a", "b"});
}

TEST(ProblemWriterTest, SignatureOfAParsedDomain) {
  auto domain = planning::ParseDomain(kDomain, "small.pddl");
  ASSERT_TRUE(domain.ok()) << domain.error().message;
  const DomainSignature signature = SignatureOf(*domain);
  EXPECT_EQ(signature.name, "small");
  EXPECT_EQ(signature.object_type, "waypoint");
  EXPECT_EQ(signature.predicates,
            (std::map<std::string, std::size_t>{
                {"at", 1}, {"on_surface", 0}, {"transect_done", 2}}));
  EXPECT_EQ(signature.constants, std::set<std::string>{"home"});
}

TEST(ProblemWriterTest, ExactProblemText) {
  const ProblemWriter writer = SmallWriter();
  auto text =
      writer.Write({"at(a)", "~on_surface", "localized", "on_surface", "at(a)",
                    "at(nowhere)", "at(a,b)", "resource(gps,captured)",
                    "transect_done(home,a)", "distance(a,b,3.0)"},
                   {"transect_done(a,b)", "~at(a)", "at(home)"});
  ASSERT_TRUE(text.ok()) << text.error().message;
  EXPECT_EQ(*text,
            "(define (problem nmr_cycle)\n"
            "  (:domain small)\n"
            "  (:objects a b - waypoint)\n"
            "  (:init\n"
            "    (at a)\n"
            "    (on_surface)\n"
            "    (transect_done home a))\n"
            "  (:goal (and\n"
            "    (transect_done a b)\n"
            "    (not (at a))\n"
            "    (at home))))\n");
  // What it wrote is a problem of the domain.
  auto domain = planning::ParseDomain(kDomain, "small.pddl");
  ASSERT_TRUE(domain.ok());
  auto problem = planning::ParseProblem(*text, "problem.pddl", *domain);
  EXPECT_TRUE(problem.ok()) << problem.error().message;
}

// A literal whose text does not start with a predicate's name may still be
// one of its atoms ('at'(b), a leading blank); a name that only starts like
// a predicate is not.
TEST(ProblemWriterTest, InitHoldsTheDomainAtomsHoweverSpelled) {
  const ProblemWriter writer = SmallWriter();
  auto problem = writer.Build({"'at'(b)", " on_surface", "at_b", "atx(a)",
                               "on_surface2", "transect_done(a,b)x"},
                              {"at(home)"});
  ASSERT_TRUE(problem.ok()) << problem.error().message;
  EXPECT_NE(problem->pddl.find("  (:init\n    (at b)\n    (on_surface))\n"),
            std::string::npos)
      << problem->pddl;
  ASSERT_EQ(problem->model.init.size(), 2u);
  EXPECT_EQ(problem->model.init[0].predicate, "at");
  EXPECT_EQ(problem->model.init[1].predicate, "on_surface");
}

TEST(ProblemWriterTest, UntypedDomainsGetUntypedObjects) {
  auto domain = planning::ParseDomain(
      "(define (domain plain) (:predicates (done)))", "plain.pddl");
  ASSERT_TRUE(domain.ok()) << domain.error().message;
  const ProblemWriter writer(*domain, {"p"});
  auto text = writer.Write({}, {"done"});
  ASSERT_TRUE(text.ok()) << text.error().message;
  EXPECT_EQ(*text,
            "(define (problem nmr_cycle)\n  (:domain plain)\n"
            "  (:objects p)\n  (:init)\n  (:goal (and\n    (done))))\n");
}

TEST(ProblemWriterTest, GoalsOutsideTheDomainAreErrorsNamingThem) {
  const ProblemWriter writer = SmallWriter();
  auto unknown = writer.Write({}, {"at(home)", "filmed(fish)"});
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().code, ErrorCode::kSemantic);
  EXPECT_EQ(unknown.error().message,
            "goal filmed(fish): 'filmed' is not a predicate of domain small");
  auto arity = writer.Write({}, {"at(home,a)"});
  ASSERT_FALSE(arity.ok());
  EXPECT_EQ(arity.error().message,
            "goal at(home,a): 'at' has arity 1 in domain small, not 2");
  auto object = writer.Write({}, {"at(moon)"});
  ASSERT_FALSE(object.ok());
  EXPECT_NE(object.error().message.find("goal at(moon): 'moon' is not an "
                                        "object"),
            std::string::npos)
      << object.error().message;
  EXPECT_FALSE(writer.Write({}, {"at(X)"}).ok());
}

// The model Build() returns is the problem the parser reads from its text.
void ExpectModelIsText(const CycleProblem& built,
                       const planning::Domain& domain) {
  auto parsed = planning::ParseProblem(built.pddl, "problem.pddl", domain);
  ASSERT_TRUE(parsed.ok()) << parsed.error().message << "\n" << built.pddl;
  const planning::Problem& model = built.model;
  EXPECT_EQ(model.name, parsed->name);
  EXPECT_EQ(model.domain_name, parsed->domain_name);
  ASSERT_EQ(model.objects.size(), parsed->objects.size());
  for (size_t i = 0; i < model.objects.size(); ++i) {
    EXPECT_EQ(model.objects[i].name, parsed->objects[i].name);
    EXPECT_EQ(model.objects[i].types, parsed->objects[i].types);
  }
  ASSERT_EQ(model.init.size(), parsed->init.size());
  for (size_t i = 0; i < model.init.size(); ++i) {
    EXPECT_EQ(model.init[i].predicate, parsed->init[i].predicate);
    EXPECT_EQ(model.init[i].args, parsed->init[i].args);
  }
  EXPECT_EQ(planning::ToPddl(model.goal), planning::ToPddl(parsed->goal));
}

TEST(ProblemWriterTest, TheModelIsWhatTheTextReads) {
  auto small = planning::ParseDomain(kDomain, "small.pddl");
  ASSERT_TRUE(small.ok()) << small.error().message;
  // An object in upper case: the reader folds it, and so does the model.
  const ProblemWriter writer(*small, {"home", "a", "B"});
  auto built = writer.Build({"at(a)", "on_surface", "transect_done(home,'B')",
                             "at(a)", "at(nowhere)"},
                            {"transect_done(a,'B')", "~at(a)"});
  ASSERT_TRUE(built.ok()) << built.error().message;
  ExpectModelIsText(*built, *small);
  EXPECT_EQ(built->model.init.back().args,
            (std::vector<std::string>{"home", "b"}));

  auto untyped = planning::ParseDomain(
      "(define (domain plain) (:predicates (done ?x)))", "plain.pddl");
  ASSERT_TRUE(untyped.ok()) << untyped.error().message;
  auto plain =
      ProblemWriter(*untyped, {"p", "q"}).Build({"done(p)"}, {"done(q)"});
  ASSERT_TRUE(plain.ok()) << plain.error().message;
  ExpectModelIsText(*plain, *untyped);

  const std::string domain_file =
      std::string(NMR_SOURCE_DIR) + "/pddl/auv_domain.pddl";
  auto auv = planning::ParseDomainFile(domain_file);
  ASSERT_TRUE(auv.ok()) << auv.error().message;
  auto mission = LoadMission(std::string(NMR_SOURCE_DIR) +
                             "/config/missions/two_transects.yaml");
  ASSERT_TRUE(mission.ok()) << mission.error().message;
  auto shipped =
      ProblemWriter(*auv, mission->Objects())
          .Build({"at(home)", "on_surface", "localized",
                  "transect(t1_start,t1_end)", "transect(t2_start,t2_end)"},
                 {"transect_done(t1_start,t1_end)",
                  "transect_done(t2_start,t2_end)", "at(home)"});
  ASSERT_TRUE(shipped.ok()) << shipped.error().message;
  ExpectModelIsText(*shipped, *auv);
}

TEST(ProblemWriterTest, PlansAreCheckedAgainstTheModel) {
  const ProblemWriter writer = SmallWriter();
  auto built = writer.Build({"at(home)"}, {"at(b)"});
  ASSERT_TRUE(built.ok()) << built.error().message;
  planning::Plan good{{{"go", {"home", "a"}}, {"go", {"a", "b"}}}};
  EXPECT_TRUE(writer.CheckPlan(built->model, good).ok());
  planning::Plan teleport{{{"teleport", {"home", "b"}}}};
  auto unknown = writer.CheckPlan(built->model, teleport);
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().code, ErrorCode::kSemantic);
  EXPECT_EQ(unknown.error().message,
            "step 0 (teleport home b): no action 'teleport' in the domain");
  planning::Plan atlantis{{{"go", {"home", "atlantis"}}}};
  auto object = writer.CheckPlan(built->model, atlantis);
  ASSERT_FALSE(object.ok());
  EXPECT_EQ(object.error().message,
            "step 0 (go home atlantis): no object 'atlantis'");
  planning::Plan short_plan{{{"go", {"home", "a"}}}};
  auto goal = writer.CheckPlan(built->model, short_plan);
  ASSERT_FALSE(goal.ok());
  EXPECT_NE(goal.error().message.find("goal not satisfied: (at b)"),
            std::string::npos)
      << goal.error().message;
}

TEST(ProblemWriterTest, TheShippedDomainAndMission) {
  auto mission = LoadMission(std::string(NMR_SOURCE_DIR) +
                             "/config/missions/two_transects.yaml");
  ASSERT_TRUE(mission.ok()) << mission.error().message;
  const std::string domain_file =
      std::string(NMR_SOURCE_DIR) + "/pddl/auv_domain.pddl";
  auto writer = ProblemWriter::FromDomainFile(domain_file, mission->Objects());
  ASSERT_TRUE(writer.ok()) << writer.error().message;
  auto text =
      writer->Write({"at(home)", "on_surface", "transect(t1_start,t1_end)"},
                    {"transect_done(t1_start,t1_end)", "at(home)"});
  ASSERT_TRUE(text.ok()) << text.error().message;
  auto domain = planning::ParseDomainFile(domain_file);
  ASSERT_TRUE(domain.ok());
  auto problem = planning::ParseProblem(*text, "problem.pddl", *domain);
  EXPECT_TRUE(problem.ok()) << problem.error().message << "\n" << *text;

  auto missing = ProblemWriter::FromDomainFile("/nonexistent.pddl", {});
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code, ErrorCode::kIo);
}

}  // namespace
}  // namespace nmr_deliberation::decision

#include "nmr_deliberation/decision/term.h"

#include <gtest/gtest.h>

namespace nmr_deliberation::decision {
namespace {

TEST(TermTest, ReadsAndWritesCompoundsWithoutBlanks) {
  auto term = ParseTerm("do_safe( move_to(home , t1_start) )");
  ASSERT_TRUE(term.ok()) << term.error().message;
  EXPECT_EQ(term->name, "do_safe");
  ASSERT_EQ(term->arity(), 1u);
  EXPECT_EQ(term->args[0].name, "move_to");
  EXPECT_EQ(term->args[0].arity(), 2u);
  EXPECT_EQ(ToString(*term), "do_safe(move_to(home,t1_start))");
}

TEST(TermTest, ReadsNumbersQuotedAtomsAndNegation) {
  auto literal = ParseLiteral("~ data(battery, -12.5, 3, 1.0e3, 'Big one')");
  ASSERT_TRUE(literal.ok()) << literal.error().message;
  EXPECT_TRUE(literal->negated);
  EXPECT_EQ(ToString(*literal), "~data(battery,-12.5,3,1.0e3,'Big one')");
  EXPECT_EQ(literal->atom.args[1].kind, Term::Kind::kNumber);
  EXPECT_EQ(literal->atom.args[4].name, "Big one");
}

TEST(TermTest, RejectsVariablesAndTrailingText) {
  auto variable = ParseTerm("at(X)");
  ASSERT_FALSE(variable.ok());
  EXPECT_EQ(variable.error().code, ErrorCode::kSyntax);
  EXPECT_NE(variable.error().message.find("column 4"), std::string::npos)
      << variable.error().message;
  EXPECT_FALSE(ParseTerm("at(home) x").ok());
  EXPECT_FALSE(ParseTerm("at(home").ok());
  EXPECT_FALSE(ParseTerm("").ok());
  EXPECT_FALSE(ParseLiteral("~").ok());
}

std::string Nested(int depth) {
  std::string text;
  for (int i = 0; i < depth; ++i) text += "f(";
  text += "a";
  for (int i = 0; i < depth; ++i) text += ")";
  return text;
}

// A literal nested 100,000 deep (from an extension or a skill-layer
// string) overflowed the stack of the recursive reader.
TEST(TermTest, RejectsTermsNestedBeyondTheBound) {
  auto deep = ParseLiteral("~" + Nested(100000));
  ASSERT_FALSE(deep.ok());
  EXPECT_EQ(deep.error().code, ErrorCode::kSyntax);
  EXPECT_NE(deep.error().message.find("nested at most 1000 levels"),
            std::string::npos)
      << deep.error().message.substr(0, 300);
  EXPECT_LT(deep.error().message.size(), 300u);
  EXPECT_FALSE(ParseTerm(Nested(1001)).ok());
  auto at_bound = ParseTerm(Nested(1000));
  ASSERT_TRUE(at_bound.ok()) << at_bound.error().message;
  EXPECT_EQ(ToString(*at_bound), Nested(1000));
}

TEST(TermTest, FormatsAtomsAsWriteqDoes) {
  EXPECT_EQ(FormatAtom("home"), "home");
  EXPECT_EQ(FormatAtom("t1_start"), "t1_start");
  EXPECT_EQ(FormatAtom("Home"), "'Home'");
  EXPECT_EQ(FormatAtom("in transit"), "'in transit'");
  EXPECT_EQ(FormatAtom("it's"), "'it\\'s'");
  EXPECT_EQ(FormatAtom(""), "''");
  EXPECT_EQ(FormatCompound("dive", {}), "dive");
  EXPECT_EQ(FormatCompound("move_to", {"home", "t1_start"}),
            "move_to(home,t1_start)");
  auto back = ParseTerm(FormatAtom("it's"));
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->name, "it's");
}

TEST(TermTest, FormatsNumbersAsPrologFloats) {
  EXPECT_EQ(FormatNumber(87.5), "87.5");
  EXPECT_EQ(FormatNumber(3.0), "3.0");
  EXPECT_EQ(FormatNumber(-0.25), "-0.25");
  EXPECT_EQ(FormatNumber(1e22), "1.0e22");
  EXPECT_EQ(FormatNumber(1.5e-7), "1.5e-07");
  auto parsed = ParseTerm(FormatNumber(1.5e-7));
  ASSERT_TRUE(parsed.ok());
  EXPECT_EQ(parsed->kind, Term::Kind::kNumber);
}

}  // namespace
}  // namespace nmr_deliberation::decision

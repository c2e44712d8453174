// nmr_eval's run from options to exit code, with an engine of small stacks:
// a bound the observations exhaust as a whole is the engine's error
// (exit 4), not a bad line.
#include "eval_run.h"

#include <gtest/gtest.h>

#include <cctype>
#include <sstream>
#include <string>

#include "engine_fixture.h"

namespace nmr_deliberation::reasoning {
namespace {

TEST(EvalRunTest, TooManyObservationsAreAResourceErrorNotABadLine) {
  // 600,000 valid lines exhaust a 16 MB stack: this was reported as an
  // error of one of them (exit 2) rather than as the engine's bound.
  std::string text;
  for (int i = 0; i < 600000; ++i) text += "p" + std::to_string(i) + "\n";
  EvalOptions options;
  options.rule_files = {testing::WriteRuleFile("one.pl", "w_one :: a -> b.\n")};
  options.observation_file = testing::WriteRuleFile("many.obs", text);
  EngineOptions engine_options = testing::DefaultTestEngineOptions();
  engine_options.stack_limit_bytes = std::size_t{16} << 20;
  std::ostringstream out;
  std::ostringstream err;
  const int exit = RunEval(options, engine_options, out, err);
  EXPECT_EQ(exit, static_cast<int>(EvalExit::kEngineError)) << err.str();
  EXPECT_NE(err.str().find("resource"), std::string::npos) << err.str();
  const std::string blamed = *options.observation_file + ":";
  const std::size_t at = err.str().find(blamed);
  EXPECT_FALSE(
      at != std::string::npos &&
      std::isdigit(static_cast<unsigned char>(err.str()[at + blamed.size()])))
      << "a line was blamed: " << err.str();
}

}  // namespace
}  // namespace nmr_deliberation::reasoning

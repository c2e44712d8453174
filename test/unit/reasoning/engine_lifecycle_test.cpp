// An Engine can be destroyed and created again in the same process (the
// embedded SWI-Prolog stays initialised); the new one starts from an empty
// theory and no observations.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "nmr_deliberation/reasoning/engine.h"

namespace nmr_deliberation::reasoning {
namespace {

EngineOptions Options() {
  EngineOptions options;
  options.nmr_dir = NMR_SOURCE_DIR "/rules/nmr";
  return options;
}

TEST(EngineLifecycleTest, BadOptionsAreRefused) {
  EngineOptions options = Options();
  options.nmr_dir = "/nonexistent/rules/nmr";
  Expected<std::unique_ptr<Engine>> engine = Engine::Create(options);
  ASSERT_FALSE(engine.ok());
  EXPECT_EQ(engine.error().code, ErrorCode::kIo);
  EXPECT_NE(engine.error().message.find("/nonexistent/rules/nmr"),
            std::string::npos);
  options = Options();
  options.inference_limit = 0;
  engine = Engine::Create(options);
  ASSERT_FALSE(engine.ok());
  EXPECT_EQ(engine.error().code, ErrorCode::kInvalidArgument);
}

// A Prolog error is a resource error by its term, not by its text: an
// engine module that is no module raises domain_error(module_header,
// resource_error), which was taken for one.
TEST(EngineLifecycleTest, ErrorNamingAResourceErrorIsNoResourceError) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "nmr_lifecycle_test_header";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "engine.pl") << "resource_error.\n";
  EngineOptions options = Options();
  options.nmr_dir = dir.string();
  Expected<std::unique_ptr<Engine>> engine = Engine::Create(options);
  std::filesystem::remove_all(dir);
  ASSERT_FALSE(engine.ok());
  EXPECT_EQ(engine.error().code, ErrorCode::kProlog)
      << ToString(engine.error());
  EXPECT_NE(engine.error().message.find("module_header"), std::string::npos)
      << engine.error().message;
  // The engine's own modules still load.
  EXPECT_TRUE(Engine::Create(Options()).ok());
}

TEST(EngineLifecycleTest, RecreatedEngineStartsEmpty) {
  const std::string file =
      (std::filesystem::temp_directory_path() / "nmr_lifecycle_test.pl")
          .string();
  std::ofstream(file) << "d :: a :> b.\n";
  {
    Expected<std::unique_ptr<Engine>> engine = Engine::Create(Options());
    ASSERT_TRUE(engine.ok()) << ToString(engine.error());
    ASSERT_TRUE((*engine)->LoadTheory({file}).ok());
    ASSERT_TRUE((*engine)->SetObservations({"a"}).ok());
    Expected<ExtensionResult> result = (*engine)->ComputeExtension();
    ASSERT_TRUE(result.ok());
    EXPECT_TRUE(result->extension.Contains("b"));
    EXPECT_FALSE(Engine::Create(Options()).ok());
  }
  Expected<std::unique_ptr<Engine>> again = Engine::Create(Options());
  ASSERT_TRUE(again.ok()) << ToString(again.error());
  Expected<ExtensionResult> result = (*again)->ComputeExtension();
  ASSERT_TRUE(result.ok());
  EXPECT_TRUE(result->extension.literals.empty());
  std::remove(file.c_str());
}

}  // namespace
}  // namespace nmr_deliberation::reasoning

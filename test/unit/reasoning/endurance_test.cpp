// The decision node computes an extension every second for hours: repeated
// computations must not make the process grow.
//
// A known way to fail: with SWI-Prolog 9.0.4, PL_get_nchars(..., CVT_WRITEQ
// | BUF_DISCARDABLE) called from C++ outside a foreign predicate keeps a
// buffer on Prolog's string stack (about 0.5 KB per call for a small term)
// until PL_STRINGS_RELEASE(); without PL_STRINGS_MARK()/PL_STRINGS_RELEASE()
// around the conversions the process grows by every literal converted and
// finally aborts with "Too many stacked strings".
#include <unistd.h>

#include <gtest/gtest.h>

#include <fstream>

#include "engine_fixture.h"
#include "eval_options.h"

namespace nmr_deliberation::reasoning {
namespace {

using testing::SharedEngine;

// Resident set size of this process, in bytes.
long ResidentBytes() {
  std::ifstream statm("/proc/self/statm");
  long size = 0;
  long resident = 0;
  statm >> size >> resident;
  return resident * sysconf(_SC_PAGESIZE);
}

TEST(EnduranceTest, RepeatedExtensionsDoNotGrowTheProcess) {
  const std::string folder = testing::TheoryPath("paper_size/");
  std::vector<std::string> files;
  for (const char* name : {"1_observation.pl", "2_estimation.pl", "3_safety.pl",
                           "4_goals.pl", "5_verification.pl"}) {
    files.push_back(folder + name);
  }
  Engine& engine = SharedEngine();
  const auto loaded = engine.LoadTheory(files);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const auto lines = ReadObservationFile(
      NMR_SOURCE_DIR "/test/data/observations/paper_size_underwater.obs");
  ASSERT_TRUE(lines.ok()) << lines.error().message;
  std::vector<Literal> observations;
  for (const ObservationLine& line : *lines) {
    observations.push_back(line.literal);
  }
  auto cycle = [&] {
    const auto observed = engine.SetObservations(observations);
    ASSERT_TRUE(observed.ok()) << observed.error().message;
    const auto result = engine.ComputeExtension();
    ASSERT_TRUE(result.ok()) << result.error().message;
    ASSERT_FALSE(result->inconsistency);
  };
  // Let the Prolog stacks and tables reach their working size first.
  for (int i = 0; i < 200; ++i) cycle();
  const long before = ResidentBytes();
  constexpr int kCycles = 1500;
  for (int i = 0; i < kCycles; ++i) cycle();
  const long growth = ResidentBytes() - before;
  // A steady state allows some allocator noise, far below one kilobyte a
  // cycle (at 1 Hz, 86 MB a day).
  EXPECT_LT(growth, 3 * 1024 * 1024)
      << "the process grew by " << growth / kCycles << " bytes per cycle";
}

}  // namespace
}  // namespace nmr_deliberation::reasoning

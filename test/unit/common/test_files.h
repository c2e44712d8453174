// Reading and writing whole files in tests, with a test failure (not a
// crash) when the file cannot be opened.
#ifndef NMR_DELIBERATION_TEST_UNIT_COMMON_TEST_FILES_H_
#define NMR_DELIBERATION_TEST_UNIT_COMMON_TEST_FILES_H_

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace nmr_deliberation::testing_files {

inline std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << "cannot read " << path;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline void WriteFile(const std::filesystem::path& path,
                      const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << "cannot write " << path;
}

}  // namespace nmr_deliberation::testing_files

#endif  // NMR_DELIBERATION_TEST_UNIT_COMMON_TEST_FILES_H_

// The private folder the planner client and the live theory use: made
// under the temporary folder with its prefix, removed with what it holds by
// its last owner only.
#include "nmr_deliberation/common/private_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>

namespace nmr_deliberation {
namespace {

namespace fs = std::filesystem;

TEST(PrivateDirTest, MadeWithItsPrefixAndRemovedWithItsContents) {
  fs::path path;
  {
    auto dir = PrivateDir::Create("nmr_private_dir_test");
    ASSERT_TRUE(dir.ok()) << dir.error().message;
    path = dir->path();
    EXPECT_TRUE(fs::is_directory(path));
    EXPECT_EQ(path.filename().string().rfind("nmr_private_dir_test.", 0), 0u)
        << path;
    fs::create_directory(path / "rules");
    std::ofstream(path / "rules" / "a.pl") << "x.\n";
    // A move hands the folder over: the moved-from object removes nothing.
    std::optional<PrivateDir> moved(std::move(dir).value());
    EXPECT_TRUE(fs::exists(path / "rules" / "a.pl"));
    moved.reset();
    EXPECT_FALSE(fs::exists(path));
  }
  EXPECT_FALSE(fs::exists(path));
}

TEST(PrivateDirTest, AFolderThatCannotBeMadeIsNamed) {
  auto dir = PrivateDir::Create("no/such/folder/x");
  ASSERT_FALSE(dir.ok());
  EXPECT_EQ(dir.error().code, ErrorCode::kIo);
  EXPECT_NE(dir.error().message.find("no/such/folder/x.XXXXXX"),
            std::string::npos)
      << dir.error().message;
}

}  // namespace
}  // namespace nmr_deliberation

#include "nmr_deliberation/common/expected.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace nmr_deliberation {
namespace {

Expected<int> ParsePositive(int x) {
  if (x <= 0) {
    return Unexpected(ErrorCode::kInvalidArgument,
                      "x must be positive, got " + std::to_string(x));
  }
  return x;
}

TEST(ExpectedTest, HoldsValue) {
  Expected<int> result = ParsePositive(3);
  ASSERT_TRUE(result.ok());
  EXPECT_EQ(*result, 3);
}

TEST(ExpectedTest, HoldsErrorWithCodeAndMessage) {
  Expected<int> result = ParsePositive(-2);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(result.error().message, "x must be positive, got -2");
  EXPECT_EQ(ToString(result.error()),
            "invalid_argument: x must be positive, got -2");
}

TEST(ExpectedTest, MovesOnlyTypes) {
  Expected<std::unique_ptr<int>> result = std::make_unique<int>(7);
  ASSERT_TRUE(result.ok());
  std::unique_ptr<int> owned = std::move(result).value();
  EXPECT_EQ(*owned, 7);
}

TEST(ExpectedTest, VoidSuccessAndFailure) {
  Expected<void> fine;
  EXPECT_TRUE(fine.ok());
  Expected<void> bad = Unexpected(ErrorCode::kIo, "cannot open x.pl");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code, ErrorCode::kIo);
}

TEST(ExpectedDeathTest, ValueOfErrorAborts) {
  Expected<int> result = ParsePositive(0);
  EXPECT_DEATH({ (void)result.value(); }, "called on an error");
}

}  // namespace
}  // namespace nmr_deliberation

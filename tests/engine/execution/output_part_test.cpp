#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <swath/error.h>
#include <swath/execution/output_part.h>

#include <string>

namespace swath {
namespace {

std::string messageOf(const std::string& text) {
  try {
    parseOutputPart(text);
  } catch (const Error& e) {
    return e.getMessage();
  }
  return "";
}

TEST(OutputPart, ParsesIOfN) {
  const OutputPart p = parseOutputPart("3/8");
  EXPECT_EQ(p.index, 3);
  EXPECT_EQ(p.count, 8);
  EXPECT_EQ(p.text(), "3/8");
  EXPECT_TRUE(parseOutputPart("0/1").whole());
}

TEST(OutputPart, RefusesWhatIsNotIOfNWithALineNamingTheOption) {
  using testing::HasSubstr;
  EXPECT_THAT(messageOf("8/8"), HasSubstr("--tile 8/8: I must be from 0 to N - 1"));
  EXPECT_THAT(messageOf("-1/8"), HasSubstr("--tile -1/8: I must be from 0"));
  EXPECT_THAT(messageOf("0/0"), HasSubstr("--tile 0/0: N, the number of parts, must be at least 1"));
  EXPECT_THAT(messageOf("a/b"), HasSubstr("--tile a/b: I and N must be whole numbers"));
  EXPECT_THAT(messageOf("1/2x"), HasSubstr("whole numbers"));
  EXPECT_THAT(messageOf(" 1/2"), HasSubstr("whole numbers"));
  EXPECT_THAT(messageOf("3"), HasSubstr("--tile 3: expected I/N"));
  EXPECT_THAT(messageOf(""), HasSubstr("expected I/N"));
}

TEST(OutputPart, PartsAreWholeTileRowsAsEvenAsTheyDivideAndCoverTheGridOnce) {
  // 1000 rows in tiles of 64: 16 tile rows, the last 40 rows tall.
  for (int n = 1; n <= 16; ++n) {
    int next = 0;
    int fewest = 1 << 30, most = 0;
    for (int i = 0; i < n; ++i) {
      const PartRows r = partRows({i, n}, 1000, 64);
      EXPECT_EQ(r.firstRow, next) << i << "/" << n;
      EXPECT_EQ(r.firstRow % 64, 0);
      EXPECT_GT(r.rows, 0);
      EXPECT_EQ(r.wholeRows, 1000);
      const int tiles = (r.rows + 63) / 64;
      fewest = std::min(fewest, tiles);
      most = std::max(most, tiles);
      next = r.firstRow + r.rows;
    }
    EXPECT_EQ(next, 1000) << n;
    EXPECT_LE(most - fewest, 1) << n;
  }
  const PartRows last = partRows({2, 3}, 1000, 64);  // tile rows 10..15
  EXPECT_EQ(last.firstRow, 640);
  EXPECT_EQ(last.rows, 360);
}

TEST(OutputPart, MorePartsThanTileRowsIsAnErrorThatSaysHowManyFit) {
  try {
    partRows({0, 5}, 512, 128);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.getMessage(), testing::HasSubstr("--tile 0/5: the output has only 4 rows of tiles"));
    EXPECT_THAT(e.getMessage(), testing::HasSubstr("use N <= 4"));
  }
  EXPECT_EQ(partRows({3, 4}, 512, 128).firstRow, 384);
}

}  // namespace
}  // namespace swath

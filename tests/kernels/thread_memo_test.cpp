#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "thread_memo.h"

namespace swath {
namespace {

// A "table" that records which build made it.
struct Built {
  int build = 0;
  double sum = 0.0;
};

class ThreadMemoTest : public ::testing::Test {
 protected:
  const Built& get(std::initializer_list<std::span<const double>> key,
                   std::size_t tableDoubles = 1) {
    return memo.get(key, tableDoubles, unkept, [&](Built& table) {
      table.build = ++builds;
      for (const auto& part : key) {
        for (double v : part) table.sum += v;
      }
    });
  }
  ThreadMemo<Built> memo;
  Built unkept;
  int builds = 0;
};

TEST_F(ThreadMemoTest, EqualKeysGiveTheKeptTableAndAChangedKeyABuild) {
  std::vector<double> a = {1.0, 2.0, 3.0}, b = {4.0};
  EXPECT_EQ(get({a, b}).build, 1);
  EXPECT_EQ(get({a, b}).build, 1);
  const std::vector<double> copyOfA = a;  // equal values at another address: kept
  EXPECT_EQ(get({copyOfA, b}).build, 1);
  a[1] = 2.5;  // changed in place, same address: built again
  const Built& changed = get({a, b});
  EXPECT_EQ(changed.build, 2);
  EXPECT_EQ(changed.sum, 10.5);
  EXPECT_EQ(get({a, b}).build, 2);
}

TEST_F(ThreadMemoTest, TheKeysPartsAreComparedWithTheirSizes) {
  const std::vector<double> ab = {1.0, 2.0}, a = {1.0}, b = {2.0}, empty;
  EXPECT_EQ(get({ab}).build, 1);
  EXPECT_EQ(get({a, b}).build, 2);  // the same values split otherwise
  EXPECT_EQ(get({a, b, empty}).build, 3);
  EXPECT_EQ(get({b, a}).build, 4);
  EXPECT_EQ(get({ab}).build, 1);
  EXPECT_EQ(get({a, b}).build, 2);
  EXPECT_EQ(get({a, b, empty}).build, 3);
}

TEST_F(ThreadMemoTest, KeysCompareByBitsSoNaNsMatchAndSignedZerosDoNot) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> withNaN = {nan, 0.0}, negativeZero = {nan, -0.0};
  EXPECT_EQ(get({withNaN}).build, 1);
  EXPECT_EQ(get({withNaN}).build, 1);
  EXPECT_EQ(get({negativeZero}).build, 2);
}

TEST_F(ThreadMemoTest, AFewKeysInTurnAreEachKeptAndTheOldestGoesFirst) {
  const std::vector<double> keys[5] = {{1.0}, {2.0}, {3.0}, {4.0}, {5.0}};
  static_assert(ThreadMemo<Built>::kEntries == 4);
  for (int round = 0; round < 3; ++round) {
    for (int k = 0; k < 4; ++k) EXPECT_EQ(get({keys[k]}).build, k + 1) << round;
  }
  EXPECT_EQ(get({keys[4]}).build, 5);  // replaces keys[0]'s table
  EXPECT_EQ(get({keys[1]}).build, 2);
  EXPECT_EQ(get({keys[0]}).build, 6);
}

TEST_F(ThreadMemoTest, ATableTooLargeToKeepIsBuiltIntoTheCallersEachTime) {
  const std::vector<double> key = {1.0};
  EXPECT_EQ(get({key}).build, 1);
  const Built& large = get({key}, kThreadMemoDoubles);
  EXPECT_EQ(&large, &unkept);
  EXPECT_EQ(large.build, 2);
  EXPECT_EQ(get({key}, kThreadMemoDoubles).build, 3);
  EXPECT_EQ(get({key}).build, 1);  // the small one is still kept
}

}  // namespace
}  // namespace swath

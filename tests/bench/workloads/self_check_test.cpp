#include <gtest/gtest.h>
#include <swath/workloads/self_check.h>

namespace swath {
namespace {

TEST(SelfCheck, EveryRoundTripPassesAndCountsItsPoints) {
  Executor executor({2, 1000, Partitioner::automatic});
  const std::vector<CheckResult> results = runSelfChecks(executor, 60);
  ASSERT_GE(results.size(), 8u);
  for (const CheckResult& r : results) {
    EXPECT_TRUE(r.passed()) << r.name << ": " << r.maxError << " " << r.unit << ", "
                            << r.failedPoints << " points";
    EXPECT_GT(r.points, 0u) << r.name;
    EXPECT_GT(r.tolerance, 0.0) << r.name;
  }
}

}  // namespace
}  // namespace swath

// Every batch kernel swath has, through the workloads that `swath bench` times: the batch face
// sliced by the Executor gives the same bits for 1, 2 and 3 threads and any grain, and the same
// values as the seed-compatible scalar face where that one is defined (ok points).
#include <gtest/gtest.h>

#include <algorithm>
#include <swath/execution/executor.h>
#include <swath/workloads/workload.h>

#include <cmath>
#include <cstring>

#include "reference.h"
#include "simd_targets.h"

namespace swath {
namespace {

struct Snapshot {
  std::vector<std::vector<double>> values;
  std::vector<PointStatus> status;
};

Snapshot snapshot(const Workload& w) {
  Snapshot s;
  for (auto out : w.outputs()) s.values.emplace_back(out.begin(), out.end());
  s.status.assign(w.statuses().begin(), w.statuses().end());
  return s;
}

bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(Workloads, EveryBatchKernelIsThreadCountIndependentAndAgreesWithItsScalarFace) {
  WorkloadConfig config;
  if (test::haveShared()) config.isdDir = test::sharedDir() / "isds";
  auto workloads = makeWorkloads(config);
  // 11 utilities, 18 distortion directions, and with the reference ISDs 14 sensor-model ones.
  ASSERT_GE(workloads.size(), test::haveShared() ? 43u : 29u);
  if (test::haveShared()) {
    for (const char* name : {"image_to_ground/lrominirf_isd", "ground_to_image/lrominirf_isd"}) {
      EXPECT_TRUE(std::any_of(workloads.begin(), workloads.end(),
                              [&](const auto& w) { return w->name() == name; }))
          << name;
    }
  }
  const std::size_t n = 20011;
  for (auto& w : workloads) {
    SCOPED_TRACE(w->name());
    w->prepare(n);
    Executor serial({1});
    serial.forEachSlice(n, [&](std::size_t b, std::size_t e) { w->runBatch(b, e); });
    const Snapshot reference = snapshot(*w);
    ASSERT_FALSE(reference.values.empty());
    for (const ParallelOptions options : {ParallelOptions{2, 1000, Partitioner::automatic},
                                          ParallelOptions{3, 333, Partitioner::simple},
                                          ParallelOptions{2, 4096, Partitioner::staticSplit}}) {
      w->prepare(n);
      Executor parallel(options);
      parallel.forEachSlice(n, [&](std::size_t b, std::size_t e) { w->runBatch(b, e); });
      const Snapshot s = snapshot(*w);
      for (std::size_t c = 0; c < s.values.size(); ++c) {
        ASSERT_TRUE(sameBits(reference.values[c], s.values[c])) << options.threads << " threads";
      }
      ASSERT_EQ(reference.status, s.status);
    }
    w->prepare(n);
    w->runScalar(0, n);
    const Snapshot scalar = snapshot(*w);
    std::size_t compared = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (reference.status[i] != PointStatus::ok) continue;
      for (std::size_t c = 0; c < scalar.values.size(); ++c) {
        const double a = reference.values[c][i], b = scalar.values[c][i];
        ASSERT_NEAR(a, b, 1e-9 * std::max(1.0, std::abs(a))) << "point " << i << " output " << c;
      }
      ++compared;
    }
    EXPECT_GT(compared, n / 2);
  }
}

TEST(Workloads, EveryBatchKernelGivesTheSameBitsUnderEverySimdTarget) {
  WorkloadConfig config;
  if (test::haveShared()) config.isdDir = test::sharedDir() / "isds";
  auto workloads = makeWorkloads(config);
  const std::size_t n = 4099;  // whole vectors of every width, then a tail
  for (auto& w : workloads) {
    if (w->hasWholeRun()) continue;  // a pipeline over files, made of the kernels checked here
    SCOPED_TRACE(w->name());
    std::vector<Snapshot> runs;
    test::forEachSimdTarget([&](const std::string&) {
      w->prepare(n);
      w->runBatch(0, n);
      runs.push_back(snapshot(*w));
    });
    ASSERT_FALSE(runs.empty());
    w->prepare(n);
    w->runScalar(0, n);
    const Snapshot scalar = snapshot(*w);
    for (std::size_t t = 1; t < runs.size(); ++t) {
      for (std::size_t c = 0; c < runs[0].values.size(); ++c) {
        ASSERT_TRUE(sameBits(runs[0].values[c], runs[t].values[c])) << "target " << t;
      }
      ASSERT_EQ(runs[0].status, runs[t].status);
    }
    // And every target's ok points against the seed-compatible scalar face, to 1e-12 relative
    // (1e-12 absolute below magnitude 1).
    std::size_t compared = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (runs[0].status[i] != PointStatus::ok) continue;
      for (std::size_t c = 0; c < scalar.values.size(); ++c) {
        const double a = runs[0].values[c][i], b = scalar.values[c][i];
        ASSERT_NEAR(a, b, 1e-12 * std::max(1.0, std::abs(a))) << "point " << i << " output " << c;
      }
      ++compared;
    }
    EXPECT_GT(compared, n / 2);
  }
}

}  // namespace
}  // namespace swath

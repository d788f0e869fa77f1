#include <gtest/gtest.h>
#include <swath/error.h>
#include <swath/jitter.h>
#include <swath/utilities.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "reference.h"

namespace swath {
namespace {

using test::closeRel;
using test::num;
using test::nums;

const nlohmann::json& referenceCases(const char* function) {
  return test::reference("utilities.json")["functions"][function]["cases"];
}

// The reference summarises long exposure-time tables; rebuild them from lineTimes_source and
// check the rebuilt table against the summary.
std::vector<double> lineTimesOf(const nlohmann::json& in) {
  const auto& lt = in["lineTimes"];
  if (lt.is_array()) return nums(lt);
  std::vector<double> times;
  if (lt.is_string()) {
    EXPECT_EQ(lt.get<std::string>(), "i for i in 0..99");
    for (int i = 0; i < 100; ++i) times.push_back(i);
    return times;
  }
  const std::size_t n = lt["len"].get<std::size_t>();
  for (std::size_t i = 0; i < n; ++i) {
    const double k = static_cast<double>(i);
    // "times = -0.5 + i*1e-3 s" (1024 lines) and "times = i*0.01 - 1 s" (200 lines).
    times.push_back(n == 1024 ? -0.5 + k * 1e-3 : k * 0.01 - 1.0);
  }
  EXPECT_TRUE(n == 1024 || n == 200) << lt;
  EXPECT_EQ(times[0], num(lt["first2"][0]));
  EXPECT_EQ(times[1], num(lt["first2"][1]));
  EXPECT_EQ(times[n - 2], num(lt["last2"][0]));
  EXPECT_EQ(times[n - 1], num(lt["last2"][1]));
  double sum = 0.0;
  for (double t : times) sum += t;
  EXPECT_NEAR(sum, num(lt["sum"]), 1e-12);
  return times;
}

template <typename F>
void expectErrorMessage(F&& f, const std::string& message) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected \"" << message << "\"";
  } catch (const Error& e) {
    EXPECT_EQ(e.getMessage(), message);
    EXPECT_EQ(e.getError(), Error::INDEX_OUT_OF_RANGE);
  }
}

TEST(Jitter, ReferenceRemoveJitter) {
  SWATH_REQUIRE_SHARED();
  int checked = 0;
  for (const auto& c : referenceCases("removeJitter")) {
    const auto& in = c["inputs"];
    const std::vector<double> lc = nums(in["lineJitterCoeffs"]);
    const std::vector<double> sc = nums(in["sampleJitterCoeffs"]);
    const std::vector<double> times = lineTimesOf(in);
    const double line = num(in["line"]);
    double dl = 0.0, ds = 0.0;
    if (c.contains("error")) {
      expectErrorMessage([&] { removeJitter(line, num(in["sample"]), lc, sc, times, dl, ds); },
                         c["error"]["message"].get<std::string>());
    } else if (std::isnan(line)) {
      // QUIRKS U4: a NaN line has no exposure time, so both outputs are NaN. The reference's
      // sample (tagged: (int)round(NaN) is undefined behaviour) is not expected.
      removeJitter(line, num(in["sample"]), lc, sc, times, dl, ds);
      EXPECT_TRUE(std::isnan(dl));
      EXPECT_TRUE(std::isnan(ds));
    } else {
      removeJitter(line, num(in["sample"]), lc, sc, times, dl, ds);
      EXPECT_TRUE(closeRel(num(c["outputs"]["dejitteredLine"]), dl, 1e-12)) << c["id"];
      EXPECT_TRUE(closeRel(num(c["outputs"]["dejitteredSample"]), ds, 1e-12)) << c["id"];
    }
    ++checked;
  }
  EXPECT_EQ(checked, 57);
}

TEST(Jitter, ReferenceAddJitter) {
  SWATH_REQUIRE_SHARED();
  int checked = 0, converged = 0, notConverged = 0;
  for (const auto& c : referenceCases("addJitter")) {
    const auto& in = c["inputs"];
    const std::vector<double> lc = nums(in["lineJitterCoeffs"]);
    const std::vector<double> sc = nums(in["sampleJitterCoeffs"]);
    const std::vector<double> times = lineTimesOf(in);
    const double line = num(in["line"]), sample = num(in["sample"]);
    const double tolerance = num(in["tolerance"]);
    const int maxIts = in["maxIts"].get<int>();
    double jl = 0.0, js = 0.0;
    if (c.contains("error")) {
      // Same type and message; swath names addJitter as the function (the reference's error
      // came out of the removeJitter it calls).
      expectErrorMessage(
          [&] { addJitter(line, sample, tolerance, maxIts, lc, sc, times, jl, js); },
          c["error"]["message"].get<std::string>());
      ++checked;
      continue;
    }
    addJitter(line, sample, tolerance, maxIts, lc, sc, times, jl, js);
    const double refLine = num(c["outputs"]["jitteredLine"]);
    const double refSample = num(c["outputs"]["jitteredSample"]);
    double jl2 = 0.0, js2 = 0.0;
    const bool ok = addJitterPoint(JitterParams{lc, sc, times}, line, sample, tolerance, maxIts,
                                   jl2, js2);
    EXPECT_EQ(jl2, jl);
    EXPECT_EQ(js2, js);
    if (ok) {
      // Converged: within the tolerance of the reference, and removeJitter undoes it.
      EXPECT_NEAR(jl, refLine, tolerance) << c["id"];
      EXPECT_NEAR(js, refSample, tolerance) << c["id"];
      double dl = 0.0, ds = 0.0;
      removeJitter(jl, js, lc, sc, times, dl, ds);
      EXPECT_LT(std::abs(dl - line), tolerance) << c["id"];
      EXPECT_LT(std::abs(ds - sample), tolerance) << c["id"];
      ++converged;
    } else {
      // QUIRKS U5: not converged (maxIts 0, or an iterate cycling across a line boundary
      // where the exposure time jumps); the same iterate as the reference, which gave no sign.
      EXPECT_TRUE(closeRel(refLine, jl, 1e-12)) << c["id"];
      EXPECT_TRUE(closeRel(refSample, js, 1e-12)) << c["id"];
      ++notConverged;
    }
    if (c["outputs"].contains("check_removeJitter_of_result")) {
      // The reference's removeJitter of its own result, against swath's of swath's.
      const auto check = nums(c["outputs"]["check_removeJitter_of_result"]);
      double dl = 0.0, ds = 0.0;
      removeJitter(jl, js, lc, sc, times, dl, ds);
      EXPECT_TRUE(closeRel(check[0], dl, 1e-12)) << c["id"];
      EXPECT_TRUE(closeRel(check[1], ds, 1e-12)) << c["id"];
    }
    ++checked;
  }
  EXPECT_EQ(checked, 111);
  // Not converged: maxIts 0 (case 156) and case 48, whose iterate cycles between lines 13 and
  // 14. The case tagged divergent (157) runs off the image and converges on the clamped time.
  EXPECT_EQ(converged, 108);
  EXPECT_EQ(notConverged, 2);
}

TEST(Jitter, HandComputedRemoveJitter) {
  // {a, b} = a t^2 + b t; line 3.4 is exposed at lineTimes[3 - 1] = 2.
  const std::vector<double> lc = {0.5, -1.0}, sc = {0.25, 2.0}, times = {10.0, 20.0, 2.0};
  double dl = 0.0, ds = 0.0;
  removeJitter(3.4, 7.0, lc, sc, times, dl, ds);
  EXPECT_DOUBLE_EQ(dl, 3.4 - (0.5 * 4.0 - 2.0));
  EXPECT_DOUBLE_EQ(ds, 7.0 - (0.25 * 4.0 + 4.0));
}

TEST(Jitter, ExposureTimeOfNearestLineClampedToTheImage) {
  const std::vector<double> times = {10.0, 20.0, 30.0};
  constexpr double kInf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(lineExposureTime(times, 0.49), 10.0);
  EXPECT_EQ(lineExposureTime(times, 1.5), 20.0);  // halves away from zero
  EXPECT_EQ(lineExposureTime(times, 2.49), 20.0);
  EXPECT_EQ(lineExposureTime(times, -7.0), 10.0);
  EXPECT_EQ(lineExposureTime(times, 3.7), 30.0);
  EXPECT_EQ(lineExposureTime(times, 1e300), 30.0);
  EXPECT_EQ(lineExposureTime(times, kInf), 30.0);
  EXPECT_EQ(lineExposureTime(times, -kInf), 10.0);
  EXPECT_TRUE(std::isnan(lineExposureTime(times, std::nan(""))));
  EXPECT_TRUE(std::isnan(lineExposureTime({}, 1.0)));
}

TEST(Jitter, InputChecksHaveTheirOwnMessages) {
  const std::vector<double> one = {1.0}, two = {1.0, 2.0}, none, times = {1.0, 2.0};
  double a = 0.0, b = 0.0;
  expectErrorMessage([&] { removeJitter(1.0, 1.0, one, two, times, a, b); },
                     "Jitter coefficient vectors must be the same size.");
  expectErrorMessage([&] { removeJitter(1.0, 1.0, one, one, none, a, b); },
                     "Line exposure times must be non-empty.");
  expectErrorMessage([&] { addJitter(1.0, 1.0, 1e-6, 0, one, two, times, a, b); },
                     "Jitter coefficient vectors must be the same size.");
  expectErrorMessage([&] { addJitter(1.0, 1.0, 1e-6, 20, none, none, none, a, b); },
                     "Line exposure times must be non-empty.");
}

TEST(Jitter, AddJitterIsUndoneByRemoveJitter) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<double> times(1000);
  for (std::size_t i = 0; i < times.size(); ++i) times[i] = 0.5 * static_cast<double>(i) / 1000;
  const double tolerance = 1e-10;
  for (int trial = 0; trial < 300; ++trial) {
    // Jitter of up to a few pixels, slow against the line rate: a contraction.
    const std::vector<double> lc = {3.0 * unit(rng), 2.0 * unit(rng), 1.5 * unit(rng)};
    const std::vector<double> sc = {3.0 * unit(rng), 2.0 * unit(rng), 1.5 * unit(rng)};
    const double line = 500.0 + 480.0 * unit(rng), sample = 2000.0 * unit(rng);
    double jl = 0.0, js = 0.0;
    ASSERT_TRUE(addJitterPoint(JitterParams{lc, sc, times}, line, sample, tolerance, 50, jl, js));
    double dl = 0.0, ds = 0.0;
    removeJitter(jl, js, lc, sc, times, dl, ds);
    EXPECT_LT(std::abs(dl - line), tolerance);
    EXPECT_LT(std::abs(ds - sample), tolerance);
  }
}

TEST(Jitter, NonConvergenceIsReported) {
  std::vector<double> times(100);
  for (int i = 0; i < 100; ++i) times[i] = i;
  double jl = 0.0, js = 0.0;
  // Jitter +1.5 lines per line: the iterates run off the image, where the clamped exposure
  // time makes the last one an exact fixed point (the reference's case 157, 198.5).
  const std::vector<double> up = {0.0, 1.5}, sc = {0.0, 0.0};
  EXPECT_TRUE(addJitterPoint(JitterParams{up, sc, times}, 50.0, 5.0, 1e-6, 20, jl, js));
  EXPECT_EQ(jl, 198.5);
  // Jitter -1.5 lines per line: the iterates cycle between 50 and -23.5 for ever.
  const std::vector<double> lc = {0.0, -1.5};
  EXPECT_FALSE(addJitterPoint(JitterParams{lc, sc, times}, 50.0, 5.0, 1e-6, 20, jl, js));
  EXPECT_EQ(jl, 50.0);
  // No iteration at all: the input, not converged.
  EXPECT_FALSE(addJitterPoint(JitterParams{lc, sc, times}, 50.0, 5.0, 1e-6, 0, jl, js));
  EXPECT_EQ(jl, 50.0);
  EXPECT_EQ(js, 5.0);
  // No jitter: converged at the first test.
  const std::vector<double> zero = {0.0, 0.0};
  EXPECT_TRUE(addJitterPoint(JitterParams{zero, zero, times}, 50.0, 5.0, 1e-6, 1, jl, js));
  EXPECT_EQ(jl, 50.0);
}

}  // namespace
}  // namespace swath

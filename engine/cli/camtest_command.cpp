// swath camtest: the image -> ground -> image round trip over a grid of the whole image, as the
// reference's cam_test tool, with the error and the time per point.
#include "commands.h"
#include "number_checks.h"

#include <swath/sensors/sensor_model.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace swath::cli {
namespace {

struct CamtestArgs {
  std::string isd;
  int step = 0;
  double height = 0.0;
  int threads = 0;
  double tolerance = 1e-6;
};

/// Whether the pixel (l2, s2) another than (line, sample) gives sees the same ground point
/// (x, y, z), to the tolerance in pixels measured by the ground size of one sample there.
bool seenAtBoth(const SensorModel& model, double line, double sample, double l2, double s2,
                const CamtestArgs& a, double x, double y, double z) {
  const SensorModel::Ground back = model.imageToGroundPoint(l2, s2, a.height);
  const SensorModel::Ground next = model.imageToGroundPoint(line, sample + 1.0, a.height);
  if (back.status != PointStatus::ok || next.status != PointStatus::ok) return false;
  const double pixelM = std::hypot(next.xyzM[0] - x, next.xyzM[1] - y, next.xyzM[2] - z);
  const double offM = std::hypot(back.xyzM[0] - x, back.xyzM[1] - y, back.xyzM[2] - z);
  return offM <= a.tolerance * pixelM;
}

int runCamtest(const CamtestArgs& a) {
  const SensorModel model = SensorModel::fromIsdFile(a.isd);
  const int step = a.step > 0 ? a.step : std::max(1, std::max(model.lines(), model.samples()) / 100);
  std::vector<double> line, sample;
  for (int l = 0; l <= model.lines(); l += step) {
    for (int s = 0; s <= model.samples(); s += step) {
      // Pixel centres, so that every grid point lies inside the image.
      line.push_back(std::min(l + 0.5, model.lines() - 0.5));
      sample.push_back(std::min(s + 0.5, model.samples() - 0.5));
    }
  }
  const std::size_t n = line.size();
  std::vector<double> x(n), y(n), z(n), l2(n), s2(n);
  const std::vector<double> height{a.height};
  std::vector<PointStatus> st1(n), st2(n);
  Executor executor({a.threads});
  const auto t0 = std::chrono::steady_clock::now();
  const BatchSummary down = model.imageToGround(executor, {line, sample}, height, {x, y, z}, {}, st1);
  const auto t1 = std::chrono::steady_clock::now();
  const BatchSummary up = model.groundToImage(executor, {x, y, z}, {l2, s2}, {}, st2);
  const auto t2 = std::chrono::steady_clock::now();

  double maxError = 0.0, sumError = 0.0;
  std::size_t counted = 0, lost = 0, elsewhere = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (st1[i] != PointStatus::ok) continue;
    if (st2[i] != PointStatus::ok) {
      ++lost;
      continue;
    }
    const double e = std::hypot(l2[i] - line[i], s2[i] - sample[i]);
    if (e > a.tolerance && seenAtBoth(model, line[i], sample[i], l2[i], s2[i], a, x[i], y[i], z[i])) {
      // Two pixels see the point: overlapping push-frame framelets (groundToImage returns the
      // framelet whose centre is closer, QUIRKS S8), or a frame camera's jitter, whose time
      // steps from one line to the next (QUIRKS U4). The other pixel is a right answer too.
      ++elsewhere;
      continue;
    }
    maxError = std::max(maxError, e);
    sumError += e;
    ++counted;
  }
  const double i2gNs = std::chrono::duration<double, std::nano>(t1 - t0).count() / n;
  const double g2iNs = std::chrono::duration<double, std::nano>(t2 - t1).count() / n;
  std::printf("%s: %s, %d lines x %d samples\n", a.isd.c_str(), model.kindName().c_str(),
              model.lines(), model.samples());
  std::printf("  grid            every %d px, %zu points, height %.1f m, %d threads\n", step, n,
              a.height, executor.threads());
  std::printf("  imageToGround   %zu ok, %zu without ground; %.1f ns/point\n",
              down.count(PointStatus::ok), down.failures(), i2gNs);
  std::printf("  groundToImage   %zu ok, %zu of the ground points not found again; %.1f ns/point\n",
              up.count(PointStatus::ok), lost, g2iNs);
  if (elsewhere > 0) {
    std::printf("  elsewhere       %zu points came back at another pixel that sees them within "
                "the tolerance (overlapping framelets, or jitter that steps line by line)\n",
                elsewhere);
  }
  std::printf("  round trip      max %.3e px, mean %.3e px over %zu points\n", maxError,
              counted ? sumError / counted : 0.0, counted);
  const bool pass = counted > 0 && lost == 0 && maxError <= a.tolerance;
  // Why a failure failed, where the error alone does not say.
  const char* why = counted == 0 && lost == 0 && down.count(PointStatus::ok) == 0
                        ? ": no pixel of the grid sees the ground at this height (--height)"
                    : lost > 0 ? ": some ground points came back to no pixel"
                               : "";
  std::printf("  %s (tolerance %.0e px)%s\n", pass ? "ok" : "FAILED", a.tolerance,
              pass ? "" : why);
  return pass ? 0 : 1;
}

}  // namespace

void addCamtestCommand(CLI::App& app) {
  auto a = std::make_shared<CamtestArgs>();
  CLI::App* cmd = app.add_subcommand(
      "camtest",
      "The image -> ground -> image round trip over a grid of the whole image, like the "
      "reference's cam_test: max and mean pixel error and the time per point (exit 1 above the "
      "tolerance).\nExample: swath camtest ctx.json --step 50");
  cmd->add_option("ISD", a->isd, "The ISD of the image")->required();
  cmd->add_option("--step", a->step, "Grid spacing in pixels (default: about 100 x 100 points)")
      ->check(positiveNumber());
  cmd->add_option("--height", a->height, "Height above the ellipsoid, metres (default 0)");
  cmd->add_option("--tolerance", a->tolerance, "Largest acceptable round-trip error, px")
      ->check(positiveNumber());
  cmd->add_option("--threads", a->threads, "Threads (default: every core)")
      ->check(nonNegativeNumber());
  cmd->callback([a] {
    const int rc = runCamtest(*a);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace swath::cli

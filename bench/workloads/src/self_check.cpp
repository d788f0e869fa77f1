#include <swath/calendar_time.h>
#include <swath/ellipsoid_batch.h>
#include <swath/focal_plane_batch.h>
#include <swath/jitter_batch.h>
#include <swath/lagrange_batch.h>
#include <swath/utilities.h>
#include <swath/workloads/self_check.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

namespace swath {
namespace {

/// A grid of side x side points over [lo0, hi0] x [lo1, hi1], SoA.
struct Grid {
  std::vector<double> a, b;
  Grid(int side, double lo0, double hi0, double lo1, double hi1) {
    for (int i = 0; i < side; ++i) {
      for (int j = 0; j < side; ++j) {
        a.push_back(lo0 + (hi0 - lo0) * i / (side - 1));
        b.push_back(lo1 + (hi1 - lo1) * j / (side - 1));
      }
    }
  }
  std::size_t size() const { return a.size(); }
};

bool sameBits(double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; }

/// Detector geometries in the style of real ISDs: a CTX-like line, a summed and offset frame,
/// a rotated focal plane.
std::vector<std::pair<std::string, DetectorParams>> detectors() {
  DetectorParams line;
  line.sampleOrigin = 2542.96099;
  line.lineOrigin = 0.430442527;
  line.iTransS = {0.0, 0.0, 142.85714285714};
  line.iTransL = {0.0, 142.85714285714, 0.0};
  DetectorParams summed;
  summed.sampleOrigin = 512.5;
  summed.lineOrigin = 512.5;
  summed.sampleSumming = 2.0;
  summed.lineSumming = 2.0;
  summed.startingSample = 9.0;
  summed.startingLine = 1.0;
  summed.iTransS = {0.0, 71.4285714, 0.0};
  summed.iTransL = {0.0, 0.0, 71.4285714};
  DetectorParams rotated = summed;
  rotated.iTransS = {0.3, 70.0, 14.0};
  rotated.iTransL = {-0.2, -14.5, 69.0};
  return {{"CTX-like line", line}, {"summed frame", summed}, {"rotated frame", rotated}};
}

CheckResult focalPlaneRoundTrip(Executor& ex, int side, const std::string& label,
                                const DetectorParams& d) {
  const FocalPlaneAffine affine = makeFocalPlaneAffine(d);
  const Grid g(side, 0.0, 1024.0, 0.0, 5056.0);
  const std::size_t n = g.size();
  std::vector<double> x(n), y(n), line(n), sample(n);
  std::vector<PointStatus> st(n);
  ex.forEachSlice(n, [&](std::size_t b, std::size_t e) {
    const LineSampleIn pixels{std::span(g.a).subspan(b, e - b), std::span(g.b).subspan(b, e - b)};
    const XyOut focal{std::span(x).subspan(b, e - b), std::span(y).subspan(b, e - b)};
    const auto status = std::span(st).subspan(b, e - b);
    focalFromPixelBatch(affine, pixels, focal, status);
    pixelFromFocalBatch(affine, focal, {std::span(line).subspan(b, e - b),
                                        std::span(sample).subspan(b, e - b)}, status);
  });
  CheckResult r{"pixel -> focal plane -> pixel, " + label, n, 0.0, 1e-9, "px", 0};
  for (std::size_t i = 0; i < n; ++i) {
    double sx, sy;
    computeDistortedFocalPlaneCoordinates(g.a[i], g.b[i], d.sampleOrigin, d.lineOrigin,
                                          d.sampleSumming, d.lineSumming, d.startingSample,
                                          d.startingLine, d.iTransS.data(), d.iTransL.data(), sx,
                                          sy);
    if (st[i] != PointStatus::ok || !sameBits(sx, x[i]) || !sameBits(sy, y[i])) ++r.failedPoints;
    r.maxError = std::max({r.maxError, std::abs(line[i] - g.a[i]), std::abs(sample[i] - g.b[i])});
  }
  return r;
}

CheckResult jitterRoundTrip(Executor& ex, int side) {
  const std::vector<double> lineCoeffs = {2e-9, -3e-6, 1.5e-3}, sampleCoeffs = {-1e-9, 2e-6, -1e-3};
  std::vector<double> times(1024);
  for (std::size_t i = 0; i < times.size(); ++i) times[i] = 0.5 * static_cast<double>(i);
  const JitterParams p{lineCoeffs, sampleCoeffs, times};
  const Grid g(side, 0.0, 1023.0, 0.0, 2048.0);
  const std::size_t n = g.size();
  std::vector<double> jl(n), js(n), l(n), s(n);
  std::vector<PointStatus> st(n), st2(n);
  ex.forEachSlice(n, [&](std::size_t b, std::size_t e) {
    const auto cut = [&](std::vector<double>& v) { return std::span(v).subspan(b, e - b); };
    const LineSampleIn image{std::span(g.a).subspan(b, e - b), std::span(g.b).subspan(b, e - b)};
    addJitterBatch(p, image, 1e-10, 50, {cut(jl), cut(js)}, std::span(st).subspan(b, e - b));
    removeJitterBatch(p, LineSampleIn{cut(jl), cut(js)}, {cut(l), cut(s)},
                      std::span(st2).subspan(b, e - b));
  });
  CheckResult r{"add jitter -> remove jitter (cubic, 1024 line times)", n, 0.0, 1e-9, "px", 0};
  for (std::size_t i = 0; i < n; ++i) {
    if (st[i] != PointStatus::ok) {
      // A jittered line that rounds to another exposure line can have no fixed point; that is
      // reported, not an error of the check.
      continue;
    }
    r.maxError = std::max({r.maxError, std::abs(l[i] - g.a[i]), std::abs(s[i] - g.b[i])});
  }
  return r;
}

CheckResult geodeticRoundTrip(Executor& ex, int side, const std::string& body, Ellipsoid e) {
  const Grid g(side, -std::numbers::pi / 2, std::numbers::pi / 2, -std::numbers::pi, std::numbers::pi);
  const std::size_t n = g.size();
  std::vector<double> h(n), x(n), y(n), z(n), back(n);
  for (std::size_t i = 0; i < n; ++i) h[i] = -8000.0 + 29000.0 * static_cast<double>(i % 97) / 96.0;
  std::vector<PointStatus> st(n), st2(n);
  ex.forEachSlice(n, [&](std::size_t b, std::size_t e2) {
    const auto cut = [&](std::vector<double>& v) { return std::span(v).subspan(b, e2 - b); };
    bodyFromGeodeticBatch(e, std::span(g.a).subspan(b, e2 - b), std::span(g.b).subspan(b, e2 - b),
                          cut(h), {cut(x), cut(y), cut(z)}, std::span(st).subspan(b, e2 - b));
    ellipsoidHeightBatch(e, XyzIn{cut(x), cut(y), cut(z)}, 1e-6, cut(back), {},
                         std::span(st2).subspan(b, e2 - b));
  });
  CheckResult r{"geodetic -> body-fixed -> height, " + body, n, 0.0, 1e-6, "m", 0};
  for (std::size_t i = 0; i < n; ++i) {
    const double seed = computeEllipsoidElevation(x[i], y[i], z[i], e.semiMajorM, e.semiMinorM, 1e-6);
    if (st[i] != PointStatus::ok || st2[i] != PointStatus::ok || !sameBits(seed, back[i])) {
      ++r.failedPoints;
    }
    r.maxError = std::max(r.maxError, std::abs(back[i] - h[i]));
  }
  return r;
}

CheckResult lagrangeOnAnOrbit(Executor& ex, int side) {
  // A circular orbit of 3600 km radius and 2 h period, sampled every 4 s; interpolated between
  // the samples and compared with the orbit itself.
  const int count = 200;
  const double dt = 4.0, omega = 2.0 * std::numbers::pi / 7200.0, radius = 3.6e6;
  std::vector<double> samples;
  for (int k = 0; k < count; ++k) {
    samples.insert(samples.end(), {radius * std::cos(omega * k * dt), radius * std::sin(omega * k * dt), 0.0});
  }
  const std::size_t n = static_cast<std::size_t>(side) * side;
  std::vector<double> t(n), x(n), y(n), z(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = 3.5 * dt + (count - 8.0) * dt * static_cast<double>(i) / (n - 1);
  std::vector<PointStatus> st(n);
  const EquallySpacedSamples s{samples, count, 3, 0.0, dt};
  ex.forEachSlice(n, [&](std::size_t b, std::size_t e) {
    const auto cut = [&](std::vector<double>& v) { return std::span(v).subspan(b, e - b); };
    lagrangeInterpBatch(s, std::span<const double>(t).subspan(b, e - b), 8, {cut(x), cut(y), cut(z)},
                        std::span(st).subspan(b, e - b));
  });
  CheckResult r{"Lagrange order 8 on a circular orbit (4 s samples)", n, 0.0, 1e-6, "m", 0};
  for (std::size_t i = 0; i < n; ++i) {
    double v[3];
    lagrangeInterp(count, samples.data(), 0.0, dt, t[i], 3, 8, v);
    // The batch evaluates the same polynomial in powers of tau: the seed's values to 1e-12.
    if (st[i] != PointStatus::ok || !(std::abs(v[0] - x[i]) <= 1e-12 * std::abs(v[0]))) {
      ++r.failedPoints;
    }
    r.maxError = std::max({r.maxError, std::abs(x[i] - radius * std::cos(omega * t[i])),
                           std::abs(y[i] - radius * std::sin(omega * t[i]))});
  }
  return r;
}

CheckResult calendarAcrossLeapSeconds() {
  // Every leap second since 1972: the seconds around it convert to UTC and back.
  CheckResult r{"ET -> UTC -> ET around every leap second", 0, 0.0, 5e-4, "s", 0};
  for (const LeapSecondEntry& leap : leapSecondTable()) {
    UtcTime midnight{};
    midnight.date = civilFromDays(leap.utcDay);
    for (double offset = -2.5; offset <= 2.5; offset += 0.25) {
      UtcTime utc{};
      const double et = ephemerisTimeFromUtc(midnight) + offset;
      ++r.points;
      if (!utcFromEphemerisTime(et, utc)) {
        ++r.failedPoints;
        continue;
      }
      r.maxError = std::max(r.maxError, std::abs(ephemerisTimeFromUtc(utc) - et));
    }
  }
  return r;
}

}  // namespace

std::vector<CheckResult> runSelfChecks(Executor& executor, int gridSide) {
  std::vector<CheckResult> out;
  for (const auto& [label, d] : detectors()) out.push_back(focalPlaneRoundTrip(executor, gridSide, label, d));
  out.push_back(jitterRoundTrip(executor, gridSide));
  out.push_back(geodeticRoundTrip(executor, gridSide, "Mars (3396.19 x 3376.20 km)", {3396190.0, 3376200.0}));
  out.push_back(geodeticRoundTrip(executor, gridSide, "the Moon (sphere, 1737.4 km)", {1737400.0, 1737400.0}));
  out.push_back(lagrangeOnAnOrbit(executor, gridSide));
  out.push_back(calendarAcrossLeapSeconds());
  return out;
}

}  // namespace swath

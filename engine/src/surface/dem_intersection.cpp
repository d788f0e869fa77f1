#include <swath/surface/dem_intersection.h>

#include <swath/ellipsoid.h>
#include <swath/error.h>
#include <swath/srs_transform.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <numbers>
#include <optional>
#include <string>
#include <oneapi/tbb/enumerable_thread_specific.h>
#include <tuple>
#include <utility>
#include <vector>

namespace swath {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A ray that stays this many pixels outside the DEM to its segment's end never meets it.
constexpr double kLeavingPx = 2.0;
constexpr const char* kFunction = "DemIntersector::intersect";
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
// Points handled together by one serial call: one batch transformation per step over them.
constexpr std::size_t kChunk = 4096;
// No ray is searched in more steps than this (a ray grazing a vast DEM).
constexpr long kMaxSteps = 1 << 20;
// Every kWarmSpacing-th ray of a chunk (and its last) marches from the top; the rays between
// start from where those two met the DEM. kChunk is a multiple, so that chunks, and with them
// which rays march, are the same whatever the slicing over threads.
constexpr std::size_t kWarmSpacing = 8;
static_assert(kChunk % kWarmSpacing == 0);
// A warm-started ray that has not found a bracket in this many evaluations marches instead.
constexpr int kMaxWarmEvaluations = 6;

/// The smallest ground distance (m) between neighbouring pixel centres at the DEM's centre and
/// corners: the search's step, whatever the SRS's units.
double smallestGroundPixelM(const DemGrid& grid) {
  const SrsTransform toBody = SrsTransform::bodyFromMap(grid.srs);
  const double lines[5] = {0.5, 0.5, grid.height - 0.5, grid.height - 0.5, grid.height / 2.0};
  const double samples[5] = {0.5, grid.width - 0.5, 0.5, grid.width - 0.5, grid.width / 2.0};
  std::vector<double> x(15), y(15), z(15, 0.0);
  for (int k = 0; k < 5; ++k) {
    // The pixel, its neighbour across (towards the inside) and its neighbour down.
    const double across = samples[k] < grid.width / 2.0 ? 1.0 : -1.0;
    const double down = lines[k] < grid.height / 2.0 ? 1.0 : -1.0;
    mapFromPixel(grid.geoTransform, lines[k], samples[k], x[3 * k], y[3 * k]);
    mapFromPixel(grid.geoTransform, lines[k], samples[k] + across, x[3 * k + 1], y[3 * k + 1]);
    mapFromPixel(grid.geoTransform, lines[k] + down, samples[k], x[3 * k + 2], y[3 * k + 2]);
  }
  std::vector<PointStatus> status(15);
  toBody.transform(XyzIn{x, y, z}, XyzOut{x, y, z}, status);
  double smallest = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 5; ++k) {
    for (int j = 1; j <= 2; ++j) {
      const double d = std::hypot(x[3 * k + j] - x[3 * k], y[3 * k + j] - y[3 * k],
                                  z[3 * k + j] - z[3 * k]);
      if (std::isfinite(d) && d > 0.0) smallest = std::min(smallest, d);
    }
  }
  if (!std::isfinite(smallest)) {
    throw Error(Error::INVALID_USE,
                "the DEM's pixel size cannot be measured on the ground (its SRS does not cover "
                "its own grid)",
                "DemIntersector");
  }
  return smallest;
}

/// atan2(y, x) within 1e-5 rad, for (x, y) finite and not both zero: the octant's arctangent
/// by Abramowitz and Stegun's polynomial 4.4.49.
double approximateAtan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const bool steep = ay > ax;
  const double t = steep ? ax / ay : ay / ax;
  const double t2 = t * t;
  double a =
      t * (0.9998660 + t2 * (-0.3302995 + t2 * (0.1801410 + t2 * (-0.0851330 + t2 * 0.0208351))));
  if (steep) a = 0.5 * std::numbers::pi - a;
  if (x < 0.0) a = std::numbers::pi - a;
  return y < 0.0 ? -a : a;
}

/// Angles of directions near a reference direction: a ray's trial points lie within a small
/// angle of its top point's, in longitude and in latitude, and the arctangent of a small
/// angle's tangent is a short series, where libm's atan2 is a long computation (a quarter of
/// the search's time once, two calls at every sample). A ray's reference is the direction of
/// a fixed table nearest to its top point's, so that its result depends on no other ray.
struct NearbyAngle {
  double angle = 0.0;  // of the reference direction (cos, sin)
  double cos = 1.0;
  double sin = 0.0;

  /// The direction nearest to (across, up), unit or not, of the table below: no libm atan2 a
  /// ray (two were 6 % of ortho-grid's instructions).
  static NearbyAngle towards(double across, double up);

  /// atan2(up, across), from the reference: reference angle + atan(tan of the angle between).
  /// Within 1/64 of the reference's tangent (0.9 degrees) the series to the ninth power errs by
  /// at most t^11 / 11 < 1e-21 rad; farther, atan2 itself.
  double angleOf(double up, double across) const {
    const double along = across * cos + up * sin;
    const double normal = up * cos - across * sin;
    if (!(along > 0.0 && std::abs(normal) <= along * (1.0 / 64.0))) return std::atan2(up, across);
    const double t = normal / along;
    const double t2 = t * t;
    return angle +
           t * (1.0 - t2 * (1.0 / 3.0 - t2 * (1.0 / 5.0 - t2 * (1.0 / 7.0 - t2 * (1.0 / 9.0)))));
  }
};

/// Directions at every multiple of pi / kHalfTurn, their cosines and sines from libm once: a
/// direction is at most pi / (2 kHalfTurn) + 1e-5 = 0.0031 rad from its nearest, a fifth of
/// the series' reach (NearbyAngle::angleOf).
struct ReferenceDirections {
  static constexpr int kHalfTurn = 512;
  NearbyAngle direction[2 * kHalfTurn + 1];
  ReferenceDirections() {
    for (int k = -kHalfTurn; k <= kHalfTurn; ++k) {
      const double angle = k * (std::numbers::pi / kHalfTurn);
      direction[k + kHalfTurn] = NearbyAngle{angle, std::cos(angle), std::sin(angle)};
    }
  }
};

NearbyAngle NearbyAngle::towards(double across, double up) {
  if (!(std::isfinite(across) && std::isfinite(up) && (across != 0.0 || up != 0.0))) {
    return NearbyAngle{};
  }
  static const ReferenceDirections table;
  constexpr int kHalfTurn = ReferenceDirections::kHalfTurn;
  const double steps = approximateAtan2(up, across) * (kHalfTurn / std::numbers::pi);
  const int k = static_cast<int>(std::floor(steps + 0.5));
  return table.direction[std::clamp(k, -kHalfTurn, kHalfTurn) + kHalfTurn];
}

/// A DEM whose pixel centres are affine in geodetic longitude and latitude (geographic and
/// equirectangular grids, north-up): body-fixed points reach its pixels in closed form, with
/// no OGR transformation per point.
struct AffineGeodeticGrid {
  double semiMajorM = 0.0;
  double semiMinorM = 0.0;
  double lon0Deg = 0.0;   // column 0's centre
  double lonStepDeg = 0.0;
  double lat0Deg = 0.0;   // row 0's centre
  double latStepDeg = 0.0;
  // Their reciprocals: a trial point's pixel by products, not divisions (of a trial point's
  // seven divisions, five were of constants).
  double samplesPerDeg = 0.0;
  double linesPerDeg = 0.0;
  double centreLonDeg = 0.0;
  GeoTransform geoTransform;

  /// Longitude and (geocentric) latitude directions of body-fixed point p: the references of
  /// heightAboveDem's angles for points near it.
  static std::pair<NearbyAngle, NearbyAngle> referencesAt(const double p[3]) {
    return {NearbyAngle::towards(p[0], p[1]),
            NearbyAngle::towards(std::sqrt(p[0] * p[0] + p[1] * p[1]), p[2])};
  }

  /// Map x, y (the DEM SRS's) and height above its ellipsoid of body-fixed (x, y, z), in
  /// place, and the DEM's height there from `heights`. Latitude and longitude as
  /// geodeticFromBody's, their arctangents taken from directions near `lon` and `lat`.
  double heightAboveDem(double& x, double& y, double& z, DemSurface::Sampler& heights,
                        double precisionM, const NearbyAngle& lon, const NearbyAngle& lat) const {
    double latitudeRad = 0.0, heightM = 0.0;
    if (semiMajorM == semiMinorM) {
      // A sphere: the normal is the radius; no iteration, no three-argument hypot.
      const double horizontal = std::sqrt(x * x + y * y);
      latitudeRad = lat.angleOf(z, horizontal);
      heightM = std::sqrt(horizontal * horizontal + z * z) - semiMajorM;
      if (!std::isfinite(heightM)) {
        x = y = z = kNaN;
        return kNaN;
      }
    } else {
      double normalU = 0.0, normalZ = 0.0;
      const detail::EllipseFoot foot = detail::meridianFoot(
          x, y, z, semiMajorM, semiMinorM, precisionM, kEllipsoidMaxIterations, normalU, normalZ);
      if (foot.status == PointStatus::invalidInput) {
        x = y = z = kNaN;
        return kNaN;
      }
      latitudeRad = lat.angleOf(normalZ, normalU);
      heightM = foot.height;
    }
    double lonDeg = lon.angleOf(y, x) * kDegPerRad;
    // The turn of longitudes the DEM's columns use (-180..180, 0..360, ...); round() is a libm
    // call on the baseline target, and nearly every point is in the DEM's turn already.
    const double turns = (centreLonDeg - lonDeg) * (1.0 / 360.0);
    if (std::abs(turns) >= 0.5) lonDeg += 360.0 * std::round(turns);
    const double sample = (lonDeg - lon0Deg) * samplesPerDeg + 0.5;
    const double line = (latitudeRad * kDegPerRad - lat0Deg) * linesPerDeg + 0.5;
    mapFromPixel(geoTransform, line, sample, x, y);
    z = heightM;
    return heightM - heights.heightAtPixel(line, sample);
  }

  /// Longitude and latitude (degrees, -180..180) of map point (x, y), in place: the inverse
  /// of heightAboveDem's steps from them to the map.
  void geographicFromMap(const GeoTransformInverse& toPixel, double& x, double& y) const {
    double line, sample;
    pixelFromMap(toPixel, x, y, line, sample);
    const double lonDeg = lon0Deg + (sample - 0.5) * lonStepDeg;
    x = lonDeg - 360.0 * std::round(lonDeg / 360.0);
    y = lat0Deg + (line - 0.5) * latStepDeg;
  }
};

/// The grid's affine longitudes and latitudes, when every column's and row's centre holds to
/// 1e-9 degrees (separableGeodeticGrid's own test of separability).
std::optional<AffineGeodeticGrid> affineGeodeticGrid(const DemGrid& grid) {
  if (grid.width < 2 || grid.height < 2) return std::nullopt;
  const std::optional<SeparableGeodeticGrid> g =
      separableGeodeticGrid(grid.srs, grid.geoTransform, grid.width, grid.height);
  if (!g) return std::nullopt;
  AffineGeodeticGrid a;
  a.semiMajorM = grid.srs.semiMajorM;
  a.semiMinorM = grid.srs.semiMinorM;
  a.geoTransform = grid.geoTransform;
  const auto fit = [](const std::vector<double>& v, double& first, double& step) {
    first = v.front();
    step = (v.back() - v.front()) / static_cast<double>(v.size() - 1);
    if (!(std::abs(step) > 0.0)) return false;
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (!(std::abs(first + static_cast<double>(k) * step - v[k]) <= 1e-9)) return false;
    }
    return true;
  };
  if (!fit(g->longitudeDeg, a.lon0Deg, a.lonStepDeg) || !fit(g->latitudeDeg, a.lat0Deg, a.latStepDeg)) {
    return std::nullopt;
  }
  a.centreLonDeg = a.lon0Deg + 0.5 * a.lonStepDeg * (grid.width - 1);
  a.samplesPerDeg = 1.0 / a.lonStepDeg;
  a.linesPerDeg = 1.0 / a.latStepDeg;
  return a;
}

/// Per-chunk arrays, reused by a thread from chunk to chunk.
struct Scratch {
  // The segment of each ray from above the DEM's highest point (a) to below its lowest (b).
  std::vector<double> ax, ay, az, bx, by, bz;
  std::vector<PointStatus> statusA, statusB;
  // The search: the last step's parameter and value, the step count, the bracket.
  std::vector<double> sPrev, fPrev, sLo, fLo, sHi, fHi, segmentM;
  // The march: the parameter of the next sample, the fixed step (half a DEM pixel of
  // horizontal travel), and the fastest the ray can close on the terrain (metres a unit of
  // parameter).
  std::vector<double> sNext, fixedStep, closingRate;
  // The two parts of the closing rate: the ray's own descent, and its horizontal travel (both
  // metres a unit of parameter), for a rate from the DEM's slope near the ray.
  std::vector<double> descentRate, travelRate;
  // How far outside the DEM's pixel rectangle the last trial point was (NaN: on it), and its
  // parameter.
  std::vector<double> outsidePx, outsideT;
  // Where a step from above the terrain found no height (off the DEM, or nodata), while the
  // march halves its way back towards the last height; NaN otherwise.
  std::vector<double> edgeT;
  // Where the search met the DEM (NaN: it did not), and the slope there of the height above
  // the DEM in the parameter (the last bracket's secant): the warm start's guesses.
  std::vector<double> tHit, slopeHit;
  // A warm-started ray: its guessed slope, and the least rate at which its height above the
  // DEM falls along the segment (proven; metres a unit of parameter).
  std::vector<double> slopeGuess, leastFallRate;
  std::vector<int> side, evaluations;
  // The directions each ray's angles are taken near: its top point's
  // (AffineGeodeticGrid::referencesAt).
  std::vector<NearbyAngle> longitudeNear, latitudeNear;
  // This chunk's tallies (DemSearchCounts).
  long rays = 0, samples = 0, warmStarted = 0;
  // Points still searching, and their trial points (body-fixed in, map out).
  std::vector<std::size_t> active;
  // Rays that march, that start warm, that left the warm start, and that hold a bracket.
  std::vector<std::size_t> marching, warm, fallback, bracketed;
  std::vector<double> tx, ty, tz, ts;
  std::vector<PointStatus> tstatus;

  void resize(std::size_t n) {
    for (auto* v : {&ax, &ay, &az, &bx, &by, &bz, &sPrev, &fPrev, &sLo, &fLo, &sHi, &fHi,
                    &segmentM, &sNext, &fixedStep, &closingRate, &descentRate, &travelRate,
                    &outsidePx, &outsideT, &edgeT, &tHit, &slopeHit, &slopeGuess,
                    &leastFallRate}) {
      v->resize(n);
    }
    statusA.resize(n);
    statusB.resize(n);
    side.resize(n);
    evaluations.resize(n);
    longitudeNear.resize(n);
    latitudeNear.resize(n);
    for (auto* v : {&active, &marching, &warm, &fallback, &bracketed}) {
      v->clear();
      v->reserve(n);
    }
    for (auto* v : {&tx, &ty, &tz, &ts}) v->resize(n);
    tstatus.resize(n);
  }
};

}  // namespace

struct DemIntersector::Impl {
  const SensorModel& model;
  const SarModel* sar;  ///< a SAR's pixels see along circles; every other model's along rays
  const DemSurface& dem;
  DemIntersectionOptions options;
  std::optional<AffineGeodeticGrid> affine;  // the closed form, where the DEM's grid allows it
  double topHeightM = kNaN;
  double bottomHeightM = kNaN;
  double stepM = kNaN;
  double radiiGapM = 0.0;
  double slopeBound = kNaN;  // of the bilinear DEM surface, metres a metre
  double groundPixelM = kNaN;  // the smallest, on the ground
  GeoTransformInverse toPixel;  // the DEM's map -> pixel
  SrsTransform prototype;
  std::mutex cloning;  // clone() reads the prototype's OGR object, which is not thread-safe
  tbb::enumerable_thread_specific<SrsTransform> transforms;
  tbb::enumerable_thread_specific<Scratch> scratch;
  std::atomic<long> rays{0}, evaluations{0}, warmStarted{0};

  Impl(const SensorModel& m, const DemSurface& d, DemIntersectionOptions o)
      : model(m),
        sar(m.sarModel()),
        dem(d),
        options(o),
        affine(o.closedForm ? affineGeodeticGrid(d.grid()) : std::nullopt),
        toPixel(invertGeoTransform(d.grid().geoTransform)),
        prototype(SrsTransform::mapFromBody(d.grid().srs)),
        transforms([this] {
          const std::lock_guard lock(cloning);
          return prototype.clone();
        }) {
    if (!(options.toleranceM > 0.0) || options.maxIterations < 1 || !(options.stepPixels > 0.0)) {
      throw Error(Error::INVALID_USE,
                  "DEM intersection options need a positive tolerance, step and iteration limit",
                  "DemIntersector");
    }
    if (std::isnan(dem.minHeightM())) return;  // no finite height: every ray misses
    // Heights of the ISD's ellipsoid bracketing the DEM's, whatever the two ellipsoids' radii.
    const EllipsoidRadii isd = model.ellipsoid();
    radiiGapM = std::max(std::abs(isd.semiMajorM - dem.grid().srs.semiMajorM),
                         std::abs(isd.semiMinorM - dem.grid().srs.semiMinorM));
    const double margin = 1.0 + 1.01 * radiiGapM + 1e-3 * (dem.maxHeightM() - dem.minHeightM());
    topHeightM = dem.maxHeightM() + margin;
    bottomHeightM = dem.minHeightM() - margin;
    groundPixelM = smallestGroundPixelM(dem.grid());
    stepM = options.stepPixels * groundPixelM;
    slopeBound = slopeOf(dem.largestNeighbourStepM());
  }

  /// Bilinear between pixel centres, each partial derivative is a blend of neighbour
  /// differences: the gradient is at most sqrt(2) times the steepest step over the pixel.
  double slopeOf(double neighbourStepM) const {
    return std::sqrt(2.0) * neighbourStepM / groundPixelM;
  }

  /// How fast, per unit of the segment's parameter, a ray can at most close on the terrain:
  /// its own descent (the segment's drop, bent by the body's curvature over its length) plus
  /// the DEM's slope times its horizontal travel, with a quarter to spare. Where the ray is f
  /// metres above the terrain, no crossing lies within f / rate of the parameter.
  static double closingRate(double descentRate, double travelRate, double slope) {
    return 1.25 * (descentRate + slope * travelRate);
  }

  /// How far (in the parameter) ray i can step from its trial point in slot k, f metres above
  /// the terrain, without passing a crossing: the farther of the steepest slope's bound and
  /// the slope near the point's, which holds while the ray stays within half a bound block of
  /// it (and so within the pixels DemSurface::neighbourStepNearM counts).
  double safeStep(const Scratch& s, std::size_t i, std::size_t k, double f) const {
    const double global = f / s.closingRate[i];
    double line, sample;
    pixelFromMap(toPixel, s.tx[k], s.ty[k], line, sample);
    const double near = dem.neighbourStepNearM(line, sample);
    if (!(near < dem.largestNeighbourStepM())) return global;
    const double reach = 0.5 * DemSurface::kStepBlockSize * groundPixelM / s.travelRate[i];
    const double local =
        std::min(reach, f / closingRate(s.descentRate[i], s.travelRate[i], slopeOf(near)));
    return std::max(global, local);
  }

  /// How far map point (x, y) lies outside the DEM's pixel rectangle, in pixels along the
  /// farther axis (a maximum of four affine functions of the point: convex along a line).
  double outsideDemPx(double x, double y) const {
    double line, sample;
    pixelFromMap(toPixel, x, y, line, sample);
    const double w = dem.grid().width, h = dem.grid().height;
    return std::max(std::max(-sample, sample - w), std::max(-line, line - h));
  }

  /// Ray height above the DEM minus the DEM's height, at the trial points tx, ty, tz of the
  /// first `count` active points (turned into map x, y, height in place); NaN off the DEM.
  void evaluate(Scratch& s, std::size_t count, SrsTransform& toMap,
                DemSurface::Sampler& heights) const {
    s.samples += static_cast<long>(count);
    if (affine) {
      const double precisionM = 1e-3 * options.toleranceM;
      for (std::size_t k = 0; k < count; ++k) {
        // Slot k is ray s.active[k]'s (sampleActive).
        const std::size_t i = s.active[k];
        s.ts[k] = affine->heightAboveDem(s.tx[k], s.ty[k], s.tz[k], heights, precisionM,
                                         s.longitudeNear[i], s.latitudeNear[i]);
      }
      return;
    }
    const std::span<double> x(s.tx.data(), count), y(s.ty.data(), count), z(s.tz.data(), count);
    toMap.transform(XyzIn{x, y, z}, XyzOut{x, y, z}, std::span(s.tstatus.data(), count));
    for (std::size_t k = 0; k < count; ++k) {
      s.ts[k] = z[k] - heights.heightAt(x[k], y[k]);
    }
  }

  /// The body-fixed point at parameter t of pixel i's locus: on a ray, the segment's point; on
  /// a SAR's range circle, the circle's point at the height t of the way from top to bottom
  /// (the chord between them would miss the circle by tens of metres over a few km of relief).
  void pointAt(const Scratch& s, LineSampleIn pixels, std::size_t i, double t,
               double out[3]) const {
    if (sar == nullptr) {
      out[0] = s.ax[i] + t * (s.bx[i] - s.ax[i]);
      out[1] = s.ay[i] + t * (s.by[i] - s.ay[i]);
      out[2] = s.az[i] + t * (s.bz[i] - s.az[i]);
      return;
    }
    const GroundResult g = sar->imageToGround(pixels.line[i], pixels.sample[i],
                                              topHeightM + t * (bottomHeightM - topHeightM));
    const bool ok = g.status == PointStatus::ok;
    for (int k = 0; k < 3; ++k) out[k] = ok ? g.xyzM[k] : kNaN;
  }

  /// Puts the point at parameter t of pixel i's locus into trial slot `slot`.
  void pointOnRay(Scratch& s, LineSampleIn pixels, std::size_t i, double t,
                  std::size_t slot) const {
    double p[3];
    pointAt(s, pixels, i, t, p);
    s.tx[slot] = p[0];
    s.ty[slot] = p[1];
    s.tz[slot] = p[2];
  }

  static void miss(DemHitsOut hits, std::span<PointStatus> status, std::size_t i,
                   PointStatus st);
  void hit(const Scratch& s, LineSampleIn pixels, std::size_t i, std::size_t k, double t,
           DemHitsOut hits, std::span<PointStatus> status, PointStatus st) const;
  static void startMarch(Scratch& s, std::size_t i);
  double leastFallRate(const Scratch& s, std::size_t i, std::size_t k) const;
  void march(Scratch& s, LineSampleIn pixels, DemHitsOut hits, std::span<PointStatus> status,
             SrsTransform& toMap, DemSurface::Sampler& heights) const;
  void warmSearch(Scratch& s, LineSampleIn pixels, DemHitsOut hits,
                  std::span<PointStatus> status, SrsTransform& toMap,
                  DemSurface::Sampler& heights) const;
  void refine(Scratch& s, LineSampleIn pixels, DemHitsOut hits, std::span<PointStatus> status,
              SrsTransform& toMap, DemSurface::Sampler& heights) const;
  /// Every active ray at its next parameter: trial slot k gets ray s.active[k]'s point (its
  /// map x, y and height after), s.ts[k] its height above the DEM. The march, the warm
  /// search and the refinement each sample so.
  void sampleActive(Scratch& s, LineSampleIn pixels, SrsTransform& toMap,
                    DemSurface::Sampler& heights) const {
    for (std::size_t k = 0; k < s.active.size(); ++k) {
      pointOnRay(s, pixels, s.active[k], s.sNext[s.active[k]], k);
    }
    evaluate(s, s.active.size(), toMap, heights);
  }

  BatchSummary chunk(std::size_t offset, LineSampleIn pixels, DemHitsOut hits,
                     std::span<PointStatus> status);
};

/// A ray's miss: no point, every output NaN.
void DemIntersector::Impl::miss(DemHitsOut hits, std::span<PointStatus> status, std::size_t i,
                                PointStatus st) {
  hits.bodyM.x[i] = hits.bodyM.y[i] = hits.bodyM.z[i] = kNaN;
  hits.mapX[i] = hits.mapY[i] = hits.heightM[i] = kNaN;
  status[i] = st;
}

/// Ray i's point at parameter t, whose map point and height are in trial slot k.
void DemIntersector::Impl::hit(const Scratch& s, LineSampleIn pixels, std::size_t i,
                               std::size_t k, double t, DemHitsOut hits,
                               std::span<PointStatus> status, PointStatus st) const {
  double p[3];
  pointAt(s, pixels, i, t, p);
  hits.bodyM.x[i] = p[0];
  hits.bodyM.y[i] = p[1];
  hits.bodyM.z[i] = p[2];
  hits.mapX[i] = s.tx[k];
  hits.mapY[i] = s.ty[k];
  hits.heightM[i] = s.tz[k];
  status[i] = st;
}

void DemIntersector::Impl::startMarch(Scratch& s, std::size_t i) {
  s.sNext[i] = 0.0;
  s.fPrev[i] = kNaN;
  s.outsidePx[i] = kNaN;
  s.edgeT[i] = kNaN;
  s.evaluations[i] = 0;
  s.marching.push_back(i);
}

// March from the top: a sign change from above (f > 0) to on or below the DEM brackets the
// first crossing; a value off the DEM breaks the chain of comparisons. Steps are the fixed
// half pixel of travel, or longer where the ray is so far above the terrain that it cannot
// reach it sooner (closingRate): the same crossings, in a few samples instead of dozens.
void DemIntersector::Impl::march(Scratch& s, LineSampleIn pixels, DemHitsOut hits,
                                 std::span<PointStatus> status, SrsTransform& toMap,
                                 DemSurface::Sampler& heights) const {
  std::vector<std::size_t>& active = s.active;
  active.swap(s.marching);
  s.marching.clear();
  while (!active.empty()) {
    sampleActive(s, pixels, toMap, heights);
    std::size_t kept = 0;
    for (std::size_t k = 0; k < active.size(); ++k) {
      const std::size_t i = active[k];
      const double t = s.sNext[i];
      const double f = s.ts[k];
      if (s.fPrev[i] > 0.0 && f <= 0.0) {
        s.sLo[i] = s.sPrev[i];
        s.fLo[i] = s.fPrev[i];
        s.sHi[i] = t;
        s.fHi[i] = f;
        s.side[i] = 0;
        if (f == 0.0) {
          s.sLo[i] = t;
          s.fLo[i] = 0.0;
        }
        s.bracketed.push_back(i);
        continue;
      }
      // A step from above the terrain onto no height may have passed a crossing just before
      // the edge: halve the step back towards the last height until the gap is an eighth of
      // the fixed step (a sixteenth of a pixel of travel), then step onto the edge.
      const double edgeGap = 0.125 * s.fixedStep[i];
      if (std::isnan(f) && s.fPrev[i] > 0.0 && t - s.sPrev[i] > edgeGap) {
        s.edgeT[i] = t;
        s.sNext[i] = 0.5 * (s.sPrev[i] + t);
        active[kept++] = i;
        continue;
      }
      s.sPrev[i] = t;
      s.fPrev[i] = f;
      if (std::isnan(f)) s.edgeT[i] = kNaN;
      if (t >= 1.0) {
        miss(hits, status, i, PointStatus::noIntersection);
        continue;
      }
      // Off the DEM for good: a ray's track in the DEM's pixels is all but straight, and its
      // distance outside the rectangle convex along it, so beyond t it is at least the line
      // through its last two values; when that stays outside to the segment's end, the ray
      // never meets the DEM (a SAR's circle is not a line). Part of the adaptive steps.
      if (std::isnan(f) && sar == nullptr && options.adaptiveSteps) {
        const double outside = outsideDemPx(s.tx[k], s.ty[k]);
        const double before = s.outsidePx[i];
        if (outside > kLeavingPx && before > kLeavingPx && t > s.outsideT[i]) {
          const double slope = (outside - before) / (t - s.outsideT[i]);
          if (outside + std::min(0.0, slope) * (1.0 - t) > kLeavingPx) {
            miss(hits, status, i, PointStatus::noIntersection);
            continue;
          }
        }
        s.outsidePx[i] = outside;
        s.outsideT[i] = t;
      } else {
        s.outsidePx[i] = kNaN;
      }
      const double safe = f > 0.0 && s.closingRate[i] > 0.0 ? safeStep(s, i, k, f) : 0.0;
      s.sNext[i] = std::min(1.0, t + std::max(s.fixedStep[i], safe));
      if (s.edgeT[i] > t) {
        const double gap = s.edgeT[i] - t;
        s.sNext[i] = std::min(s.sNext[i], gap > edgeGap ? t + 0.5 * gap : s.edgeT[i]);
      }
      active[kept++] = i;
    }
    active.resize(kept);
  }
}

/// The least rate at which ray i's height above the DEM falls along its segment, from trial
/// slot k (its first, just evaluated); 0 where no fall can be proven. The height above the
/// DEM's ellipsoid is a convex function of the parameter (the signed distance to a convex
/// body), so it falls along the segment at least as fast as at the lower end b: -n . (b - a),
/// n the normal of b's foot. The gradient of the ellipsoid's quadratic form at b stands in for
/// n, less the most the two can differ by at b's height. The terrain rises at most by its slope
/// times the ray's travel, by the slope bound near the point, which covers the whole segment
/// when the segment's travel is within half a bound block; and nodata nearby could hide a
/// second crossing behind a hole.
double DemIntersector::Impl::leastFallRate(const Scratch& s, std::size_t i,
                                           std::size_t k) const {
  const double reachM = 0.5 * DemSurface::kStepBlockSize * groundPixelM;
  if (!(s.travelRate[i] <= reachM)) return 0.0;
  double line, sample;
  pixelFromMap(toPixel, s.tx[k], s.ty[k], line, sample);
  // Within half a block plus a pixel of the edges, the track may leave the raster or (on a
  // whole-turn geographic DEM) wrap to its other side.
  const double margin = 0.5 * DemSurface::kStepBlockSize + 1.0;
  const DemGrid& g = dem.grid();
  if (!(line >= margin && line <= g.height - margin && sample >= margin &&
        sample <= g.width - margin) ||
      dem.nodataNear(line, sample)) {
    return 0.0;
  }
  const double a2 = g.srs.semiMajorM * g.srs.semiMajorM;
  const double b2 = g.srs.semiMinorM * g.srs.semiMinorM;
  const double gx = s.bx[i] / a2, gy = s.by[i] / a2, gz = s.bz[i] / b2;
  const double norm = std::sqrt(gx * gx + gy * gy + gz * gz);
  const double descent = -(gx * (s.bx[i] - s.ax[i]) + gy * (s.by[i] - s.ay[i]) +
                           gz * (s.bz[i] - s.az[i])) / norm;
  // The angle between that gradient and the foot's normal, at height h: at most
  // |h| |a^2 - b^2| / (a b^2) to first order; twice that, over the shortest axis cubed.
  const double shortest = std::min(g.srs.semiMajorM, g.srs.semiMinorM);
  const double heightM = std::abs(bottomHeightM) + radiiGapM;
  const double angle = 2.0 * heightM * std::abs(a2 - b2) / (shortest * shortest * shortest);
  // A tenth to spare on the descent, a quarter on the rise (as the closing rate has).
  const double rate = 0.9 * (descent - angle * s.segmentM[i]) -
                      1.25 * slopeOf(dem.neighbourStepNearM(line, sample)) * s.travelRate[i];
  return rate > 0.0 ? rate : 0.0;
}

/// The rays of s.warm, each from its guess: secant steps on the height above the DEM, each
/// kept short of the crossing's proven far bound (the fall rate: from f metres above, the
/// crossing is at most f / rate further on; from below, at most that far back), so that a
/// bracket forms within a step or two. A ray that meets no height, cannot be shown to cross
/// once, or finds no bracket in kMaxWarmEvaluations goes to s.fallback to march.
void DemIntersector::Impl::warmSearch(Scratch& s, LineSampleIn pixels, DemHitsOut hits,
                                      std::span<PointStatus> status, SrsTransform& toMap,
                                      DemSurface::Sampler& heights) const {
  std::vector<std::size_t>& active = s.active;
  active.swap(s.warm);
  s.warm.clear();
  while (!active.empty()) {
    sampleActive(s, pixels, toMap, heights);
    std::size_t kept = 0;
    for (std::size_t k = 0; k < active.size(); ++k) {
      const std::size_t i = active[k];
      const double t = s.sNext[i];
      const double f = s.ts[k];
      if (s.evaluations[i]++ == 0) s.leastFallRate[i] = leastFallRate(s, i, k);
      const double rate = s.leastFallRate[i];
      if (std::isnan(f) || !(rate > 0.0) || s.evaluations[i] > kMaxWarmEvaluations) {
        s.fallback.push_back(i);
        continue;
      }
      if (std::abs(f) <= options.toleranceM) {
        hit(s, pixels, i, k, t, hits, status, PointStatus::ok);
        continue;
      }
      if (f > 0.0) {
        s.sLo[i] = t;
        s.fLo[i] = f;
      } else {
        s.sHi[i] = t;
        s.fHi[i] = f;
      }
      if (!std::isnan(s.sLo[i]) && !std::isnan(s.sHi[i])) {
        // Above before below, as a single crossing has them; otherwise the proof's margins
        // did not hold, and the march decides.
        if (s.sLo[i] < s.sHi[i]) {
          s.side[i] = 0;
          s.bracketed.push_back(i);
        } else {
          s.fallback.push_back(i);
        }
        continue;
      }
      double slope = s.slopeGuess[i];
      if (!std::isnan(s.sPrev[i])) {
        const double secant = (f - s.fPrev[i]) / (t - s.sPrev[i]);
        if (secant < 0.0) slope = secant;
      }
      if (!(slope < 0.0)) slope = -rate;
      double next = t - f / slope;
      if (f > 0.0) {
        const double far = std::min(1.0, t + f / rate);
        if (!(next > t && next < far)) next = far;
      } else {
        const double far = std::max(0.0, t + f / rate);
        if (!(next < t && next > far)) next = far;
      }
      s.sPrev[i] = t;
      s.fPrev[i] = f;
      s.sNext[i] = next;
      active[kept++] = i;
    }
    active.resize(kept);
  }
}

// Refine each bracket [lo, hi] (f(lo) > 0 >= f(hi)) by the Illinois method: regula falsi that
// halves the value kept at an end which survived two steps running.
void DemIntersector::Impl::refine(Scratch& s, LineSampleIn pixels, DemHitsOut hits,
                                  std::span<PointStatus> status, SrsTransform& toMap,
                                  DemSurface::Sampler& heights) const {
  std::vector<std::size_t>& active = s.active;
  active.swap(s.bracketed);
  s.bracketed.clear();
  // (A march that landed on the surface exactly has lo = hi there; f(hi) = 0 re-evaluates it.)
  while (!active.empty()) {
    for (const std::size_t i : active) {
      double t = s.sHi[i];
      if (s.fHi[i] != 0.0) {
        t = (s.sLo[i] * s.fHi[i] - s.sHi[i] * s.fLo[i]) / (s.fHi[i] - s.fLo[i]);
        if (!(t > s.sLo[i] && t < s.sHi[i])) t = 0.5 * (s.sLo[i] + s.sHi[i]);
      }
      s.sNext[i] = t;
    }
    sampleActive(s, pixels, toMap, heights);
    std::size_t kept = 0;
    for (std::size_t k = 0; k < active.size(); ++k) {
      const std::size_t i = active[k];
      const double t = s.sNext[i];
      const double f = s.ts[k];
      ++s.evaluations[i];
      const bool converged = std::abs(f) <= options.toleranceM ||
                             (s.sHi[i] - s.sLo[i]) * s.segmentM[i] <= 1e-3 * options.toleranceM;
      if (std::isnan(f)) {
        // Between two heights on the DEM the ray passed over nodata: no surface to meet.
        miss(hits, status, i, PointStatus::noIntersection);
        continue;
      }
      if (converged || s.evaluations[i] >= options.maxIterations) {
        hit(s, pixels, i, k, t, hits, status,
            converged ? PointStatus::ok : PointStatus::notConverged);
        if (converged) {
          s.tHit[i] = t;
          s.slopeHit[i] = (s.fHi[i] - s.fLo[i]) / (s.sHi[i] - s.sLo[i]);
        }
        continue;
      }
      if (f > 0.0) {
        s.sLo[i] = t;
        s.fLo[i] = f;
        if (s.side[i] == +1) s.fHi[i] *= 0.5;
        s.side[i] = +1;
      } else {
        s.sHi[i] = t;
        s.fHi[i] = f;
        if (s.side[i] == -1) s.fLo[i] *= 0.5;
        s.side[i] = -1;
      }
      active[kept++] = i;
    }
    active.resize(kept);
  }
}

BatchSummary DemIntersector::Impl::chunk(std::size_t offset, LineSampleIn pixels, DemHitsOut hits,
                                         std::span<PointStatus> status) {
  const std::size_t n = status.size();
  if (std::isnan(topHeightM)) {
    for (std::size_t i = 0; i < n; ++i) miss(hits, status, i, PointStatus::noIntersection);
    return BatchSummary::of(status, offset);
  }
  Scratch& s = scratch.local();
  SrsTransform& toMap = transforms.local();
  DemSurface::Sampler heights = dem.sampler();
  s.resize(n);
  s.rays = s.samples = s.warmStarted = 0;
  const double top[1] = {topHeightM};
  const double bottom[1] = {bottomHeightM};
  const auto first = [n](std::vector<double>& v) { return std::span(v.data(), n); };
  model.imageToGround(pixels, top, XyzOut{first(s.ax), first(s.ay), first(s.az)}, {},
                      std::span(s.statusA.data(), n));
  model.imageToGround(pixels, bottom, XyzOut{first(s.bx), first(s.by), first(s.bz)}, {},
                      std::span(s.statusB.data(), n));

  // Every ray starts its search at its top point; the step count keeps the horizontal travel of
  // a step within stepM (the travel across the radial direction at the top point).
  const bool warmStart = options.warmStart && options.adaptiveSteps && sar == nullptr;
  for (std::size_t i = 0; i < n; ++i) {
    s.tHit[i] = kNaN;
    if (s.statusA[i] != PointStatus::ok) {
      miss(hits, status, i, s.statusA[i]);
      continue;
    }
    if (s.statusB[i] != PointStatus::ok) {
      // The ray meets the top shell but not the bottom one: it grazes the body near the limb.
      miss(hits, status, i, s.statusB[i]);
      continue;
    }
    const double dx = s.bx[i] - s.ax[i], dy = s.by[i] - s.ay[i], dz = s.bz[i] - s.az[i];
    // Plain square roots: glibc's three-argument hypot is an order of magnitude slower, and
    // these lengths are far from overflow.
    const double r = std::sqrt(s.ax[i] * s.ax[i] + s.ay[i] * s.ay[i] + s.az[i] * s.az[i]);
    const double radial = (dx * s.ax[i] + dy * s.ay[i] + dz * s.az[i]) / r;
    const double lengthSquared = dx * dx + dy * dy + dz * dz;
    const double across = std::sqrt(std::max(0.0, lengthSquared - radial * radial));
    s.segmentM[i] = std::sqrt(lengthSquared);
    const long steps = std::clamp(static_cast<long>(std::ceil(across / stepM)), 1L, kMaxSteps);
    s.fixedStep[i] = 1.0 / static_cast<double>(steps);
    const double bend = s.segmentM[i] * s.segmentM[i] / r;
    s.descentRate[i] = (topHeightM - bottomHeightM) + bend + radiiGapM * s.segmentM[i] / r;
    s.travelRate[i] = across + bend;
    // A SAR's locus is a circle, not the straight segment the closing rate is derived for.
    s.closingRate[i] = options.adaptiveSteps && sar == nullptr
                           ? closingRate(s.descentRate[i], s.travelRate[i], slopeBound)
                           : 0.0;
    ++s.rays;
    if (affine) {
      const double a[3] = {s.ax[i], s.ay[i], s.az[i]};
      std::tie(s.longitudeNear[i], s.latitudeNear[i]) = AffineGeodeticGrid::referencesAt(a);
    }
    if (warmStart && i % kWarmSpacing != 0 && i + 1 != n) {
      s.warm.push_back(i);
    } else {
      startMarch(s, i);
    }
  }
  march(s, pixels, hits, status, toMap, heights);
  refine(s, pixels, hits, status, toMap, heights);

  // The warm rays' guesses: between the marched rays on either side, where both met the DEM;
  // the nearer one's where only one did. Rays with neither march.
  std::size_t kept = 0;
  for (const std::size_t i : s.warm) {
    const std::size_t before = i - i % kWarmSpacing;
    const std::size_t after = std::min(before + kWarmSpacing, n - 1);
    const bool hasBefore = !std::isnan(s.tHit[before]);
    const bool hasAfter = !std::isnan(s.tHit[after]);
    if (!hasBefore && !hasAfter) {
      startMarch(s, i);
      continue;
    }
    const double w = static_cast<double>(i - before) / static_cast<double>(after - before);
    const std::size_t only = hasBefore ? before : after;
    s.sNext[i] = hasBefore && hasAfter ? s.tHit[before] + w * (s.tHit[after] - s.tHit[before])
                                       : s.tHit[only];
    s.slopeGuess[i] = hasBefore && hasAfter
                          ? s.slopeHit[before] + w * (s.slopeHit[after] - s.slopeHit[before])
                          : s.slopeHit[only];
    s.sPrev[i] = s.fPrev[i] = kNaN;
    s.sLo[i] = s.sHi[i] = kNaN;
    s.evaluations[i] = 0;
    s.warm[kept++] = i;
  }
  s.warm.resize(kept);
  warmSearch(s, pixels, hits, status, toMap, heights);
  s.warmStarted = static_cast<long>(kept - s.fallback.size());
  for (const std::size_t i : s.fallback) startMarch(s, i);
  s.fallback.clear();
  march(s, pixels, hits, status, toMap, heights);
  refine(s, pixels, hits, status, toMap, heights);
  rays += s.rays;
  evaluations += s.samples;
  warmStarted += s.warmStarted;
  return BatchSummary::of(status, offset);
}

DemIntersector::DemIntersector(const SensorModel& model, const DemSurface& dem,
                               DemIntersectionOptions options)
    : impl_(std::make_unique<Impl>(model, dem, options)) {}

DemIntersector::~DemIntersector() = default;
DemIntersector::DemIntersector(DemIntersector&&) noexcept = default;

BatchSummary DemIntersector::intersect(LineSampleIn pixels, DemHitsOut hits,
                                       std::span<PointStatus> status) const {
  const std::size_t n = status.size();
  checkBatchSizes(kFunction, n, pixels, hits.bodyM, XyOut{hits.mapX, hits.mapY},
                  XyOut{hits.heightM, hits.heightM});
  BatchSummary total;
  for (std::size_t begin = 0; begin < n; begin += kChunk) {
    const std::size_t count = std::min(kChunk, n - begin);
    const DemHitsOut part{hits.bodyM.subview(begin, count), hits.mapX.subspan(begin, count),
                          hits.mapY.subspan(begin, count), hits.heightM.subspan(begin, count)};
    total.merge(impl_->chunk(begin, pixels.subview(begin, count), part, status.subspan(begin, count)));
  }
  return total;
}

DemSearchCounts DemIntersector::counts() const {
  return DemSearchCounts{impl_->rays.load(), impl_->evaluations.load(), impl_->warmStarted.load()};
}

bool DemIntersector::geographicFromMap(std::span<double> x, std::span<double> y) const {
  if (x.size() != y.size()) {
    throw Error(Error::INVALID_USE,
                "x and y have " + std::to_string(x.size()) + " and " + std::to_string(y.size()) +
                    " values",
                "DemIntersector::geographicFromMap");
  }
  if (!impl_->affine) return false;
  for (std::size_t k = 0; k < x.size(); ++k) {
    impl_->affine->geographicFromMap(impl_->toPixel, x[k], y[k]);
  }
  return true;
}

BatchSummary DemIntersector::intersect(Executor& executor, LineSampleIn pixels, DemHitsOut hits,
                                       std::span<PointStatus> status) const {
  const std::size_t n = status.size();
  checkBatchSizes(kFunction, n, pixels, hits.bodyM, XyOut{hits.mapX, hits.mapY},
                  XyOut{hits.heightM, hits.heightM});
  // Whole chunks to each slice: the serial call's chunks, so that the rays that march (and
  // with them every result) do not depend on the slicing.
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  return executor.summarise(chunks, 1, [&](std::size_t firstChunk, std::size_t endChunk) {
    const std::size_t begin = firstChunk * kChunk;
    const std::size_t count = std::min(n, endChunk * kChunk) - begin;
    const DemHitsOut part{hits.bodyM.subview(begin, count), hits.mapX.subspan(begin, count),
                          hits.mapY.subspan(begin, count), hits.heightM.subspan(begin, count)};
    return intersect(pixels.subview(begin, count), part, status.subspan(begin, count))
        .offsetBy(begin);
  });
}

}  // namespace swath

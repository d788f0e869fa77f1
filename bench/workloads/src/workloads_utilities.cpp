// Workloads for the per-pixel utilities: the seed-compatible scalar function called per point
// against its batch face, on inputs like those of throughput.md (ctx_isd.json's detector, a
// cubic jitter over 1024 line times, a north-up geotransform).
#include <swath/ellipsoid.h>
#include <swath/ellipsoid_batch.h>
#include <swath/focal_plane_batch.h>
#include <swath/geo_transform_batch.h>
#include <swath/jitter_batch.h>
#include <swath/lagrange_batch.h>
#include <swath/look_vector_batch.h>
#include <swath/rotate_batch.h>
#include <swath/utilities.h>
#include <swath/workloads/workload.h>

#include <cmath>
#include <functional>
#include <random>

namespace swath {
namespace {

/// Two input and two or three output coordinates per point, plus a status.
class PointsWorkload : public Workload {
 public:
  using Range = std::pair<double, double>;
  /// One uniform range per input coordinate.
  PointsWorkload(std::string name, std::string detail, std::vector<Range> inputRanges, int outputs)
      : name_(std::move(name)), detail_(std::move(detail)), ranges_(std::move(inputRanges)),
        outputs_(outputs) {}

  std::string name() const override { return name_; }
  std::string detail() const override { return detail_; }
  std::size_t inputBytesPerPoint() const override {
    return ranges_.size() * sizeof(double);
  }
  void prepare(std::size_t points) override {
    in_.assign(3, {});
    out_.assign(3, {});
    std::mt19937_64 rng(20261215);
    for (std::size_t c = 0; c < ranges_.size(); ++c) {
      std::uniform_real_distribution<double> u(ranges_[c].first, ranges_[c].second);
      in_[c].resize(points);
      for (double& v : in_[c]) v = u(rng);
    }
    for (int c = 0; c < outputs_; ++c) out_[c].assign(points, 0.0);
    status_.assign(points, PointStatus::ok);
  }

  std::vector<std::span<const double>> outputs() const override {
    std::vector<std::span<const double>> out;
    for (int c = 0; c < outputs_; ++c) out.emplace_back(out_[c]);
    return out;
  }
  std::span<const PointStatus> statuses() const override { return status_; }

 protected:
  LineSampleIn inLs(std::size_t b, std::size_t e) const {
    return {std::span(in_[0]).subspan(b, e - b), std::span(in_[1]).subspan(b, e - b)};
  }
  XyIn inXy(std::size_t b, std::size_t e) const {
    return {std::span(in_[0]).subspan(b, e - b), std::span(in_[1]).subspan(b, e - b)};
  }
  XyzIn inXyz(std::size_t b, std::size_t e) const {
    return {std::span(in_[0]).subspan(b, e - b), std::span(in_[1]).subspan(b, e - b),
            std::span(in_[2]).subspan(b, e - b)};
  }
  LineSampleOut outLs(std::size_t b, std::size_t e) {
    return {std::span(out_[0]).subspan(b, e - b), std::span(out_[1]).subspan(b, e - b)};
  }
  XyOut outXy(std::size_t b, std::size_t e) {
    return {std::span(out_[0]).subspan(b, e - b), std::span(out_[1]).subspan(b, e - b)};
  }
  XyzOut outXyz(std::size_t b, std::size_t e) {
    return {std::span(out_[0]).subspan(b, e - b), std::span(out_[1]).subspan(b, e - b),
            std::span(out_[2]).subspan(b, e - b)};
  }
  std::span<PointStatus> status(std::size_t b, std::size_t e) {
    return std::span(status_).subspan(b, e - b);
  }

  std::vector<std::vector<double>> in_, out_;
  std::vector<PointStatus> status_;

 private:
  std::string name_, detail_;
  std::vector<Range> ranges_;
  int outputs_;
};

// ctx_isd.json's detector (throughput.md's computeDistortedFocalPlaneCoordinates row).
DetectorParams ctxDetector() {
  DetectorParams d;
  d.sampleOrigin = 2542.96099;
  d.lineOrigin = 0.430442527;
  d.iTransS = {0.0, 0.0, 142.85714285714};
  d.iTransL = {0.0, 142.85714285714, 0.0};
  return d;
}

class FocalFromPixel : public PointsWorkload {
 public:
  FocalFromPixel()
      : PointsWorkload("focal_from_pixel", "ctx_isd.json detector", {{0, 5056}, {0, 5056}}, 2),
        affine_(makeFocalPlaneAffine(ctxDetector())) {}
  void runScalar(std::size_t b, std::size_t e) override {
    const DetectorParams& d = affine_.detector;
    for (std::size_t i = b; i < e; ++i) {
      computeDistortedFocalPlaneCoordinates(in_[0][i], in_[1][i], d.sampleOrigin, d.lineOrigin,
                                            d.sampleSumming, d.lineSumming, d.startingSample,
                                            d.startingLine, d.iTransS.data(), d.iTransL.data(),
                                            out_[0][i], out_[1][i]);
    }
  }
  void runBatch(std::size_t b, std::size_t e) override {
    focalFromPixelBatch(affine_, inLs(b, e), outXy(b, e), status(b, e));
  }

 private:
  FocalPlaneAffine affine_;
};

class PixelFromFocal : public PointsWorkload {
 public:
  PixelFromFocal()
      : PointsWorkload("pixel_from_focal", "ctx_isd.json detector", {{-17.8, 17.8}, {-17.8, 17.8}}, 2),
        affine_(makeFocalPlaneAffine(ctxDetector())) {}
  void runScalar(std::size_t b, std::size_t e) override {
    const DetectorParams& d = affine_.detector;
    for (std::size_t i = b; i < e; ++i) {
      computePixel(in_[0][i], in_[1][i], d.sampleOrigin, d.lineOrigin, d.sampleSumming,
                   d.lineSumming, d.startingSample, d.startingLine, d.iTransS.data(),
                   d.iTransL.data(), out_[0][i], out_[1][i]);
    }
  }
  void runBatch(std::size_t b, std::size_t e) override {
    pixelFromFocalBatch(affine_, inXy(b, e), outLs(b, e), status(b, e));
  }

 private:
  FocalPlaneAffine affine_;
};

/// throughput.md's jitter rows: cubic jitter (3 coefficients per axis), 1024 line times.
struct JitterSet {
  std::vector<double> lineCoeffs{2e-9, -3e-6, 1.5e-3};
  std::vector<double> sampleCoeffs{-1e-9, 2e-6, -1e-3};
  std::vector<double> lineTimes;
  JitterSet() : lineTimes(1024) {
    for (std::size_t i = 0; i < lineTimes.size(); ++i) lineTimes[i] = 0.5 * static_cast<double>(i);
  }
  JitterParams params() const { return {lineCoeffs, sampleCoeffs, lineTimes}; }
};

class RemoveJitter : public PointsWorkload {
 public:
  RemoveJitter()
      : PointsWorkload("remove_jitter", "cubic jitter (3 coefficients per axis), 1024 line times", {{0, 1024}, {0, 2048}}, 2) {}
  void runScalar(std::size_t b, std::size_t e) override {
    for (std::size_t i = b; i < e; ++i) {
      removeJitter(in_[0][i], in_[1][i], set_.lineCoeffs, set_.sampleCoeffs, set_.lineTimes,
                   out_[0][i], out_[1][i]);
    }
  }
  void runBatch(std::size_t b, std::size_t e) override {
    removeJitterBatch(set_.params(), inLs(b, e), outLs(b, e), status(b, e));
  }

 private:
  JitterSet set_;
};

class AddJitter : public PointsWorkload {
 public:
  AddJitter()
      : PointsWorkload("add_jitter",
                       "cubic jitter, 1024 line times, tolerance 1e-6, maxIts 20", {{0, 1024}, {0, 2048}}, 2) {}
  void runScalar(std::size_t b, std::size_t e) override {
    for (std::size_t i = b; i < e; ++i) {
      addJitter(in_[0][i], in_[1][i], 1e-6, 20, set_.lineCoeffs, set_.sampleCoeffs,
                set_.lineTimes, out_[0][i], out_[1][i]);
    }
  }
  void runBatch(std::size_t b, std::size_t e) override {
    addJitterBatch(set_.params(), inLs(b, e), 1e-6, 20, outLs(b, e), status(b, e));
  }

 private:
  JitterSet set_;
};

class LookVector : public PointsWorkload {
 public:
  LookVector()
      : PointsWorkload("look_vector", "ctx_isd.json focal length 352.9 mm, |x|, |y| < 17.8 mm", {{-17.8, 17.8}, {-17.8, 17.8}}, 3) {}
  void runScalar(std::size_t b, std::size_t e) override {
    double look[3];
    for (std::size_t i = b; i < e; ++i) {
      createCameraLookVector(in_[0][i], in_[1][i], 1.0, kFocalLengthMm, look);
      out_[0][i] = look[0];
      out_[1][i] = look[1];
      out_[2][i] = look[2];
    }
  }
  void runBatch(std::size_t b, std::size_t e) override {
    lookFromFocalPlaneBatch(inXy(b, e), 1.0, kFocalLengthMm, outXyz(b, e), status(b, e));
  }

 private:
  static constexpr double kFocalLengthMm = 352.9271664;
};

class RotateVectors : public PointsWorkload {
 public:
  RotateVectors()
      : PointsWorkload("rotate_vectors", "one quaternion, body-fixed vectors of 3e6 m", {{-3e6, 3e6}, {-3e6, 3e6}, {-3e6, 3e6}}, 3) {}
  void runScalar(std::size_t b, std::size_t e) override {
    // The seed way: the matrix from the quaternion for each vector, then the product.
    double r[9];
    for (std::size_t i = b; i < e; ++i) {
      double q[4] = {quat_[0], quat_[1], quat_[2], quat_[3]};
      calculateRotationMatrixFromQuaternions(q, r);
      const double x = in_[0][i], y = in_[1][i], z = in_[2][i];
      out_[0][i] = r[0] * x + r[1] * y + r[2] * z;
      out_[1][i] = r[3] * x + r[4] * y + r[5] * z;
      out_[2][i] = r[6] * x + r[7] * y + r[8] * z;
    }
  }
  void runBatch(std::size_t b, std::size_t e) override {
    rotateVectorsByQuatBatch(quat_, inXyz(b, e), outXyz(b, e), status(b, e));
  }

 private:
  std::array<double, 4> quat_{0.1, -0.7, 0.3, 0.6};
};

constexpr std::array<double, 6> kGeoTransform = {-180.0, 0.01, 0.0, 90.0, 0.0, -0.01};

class PixelToMeter : public PointsWorkload {
 public:
  PixelToMeter()
      : PointsWorkload("pixel_to_meter", "north-up geotransform", {{0, 18000}, {0, 36000}}, 2),
        gt_(GeoTransform::fromGdal(kGeoTransform)) {}
  void runScalar(std::size_t b, std::size_t e) override {
    for (std::size_t i = b; i < e; ++i) {
      const std::vector<double> yx = pixelToMeter(in_[0][i], in_[1][i], gdal_);
      out_[0][i] = yx[1];
      out_[1][i] = yx[0];
    }
  }
  void runBatch(std::size_t b, std::size_t e) override {
    mapFromPixelBatch(gt_, inLs(b, e), outXy(b, e), status(b, e));
  }

 private:
  std::vector<double> gdal_{kGeoTransform.begin(), kGeoTransform.end()};
  GeoTransform gt_;
};

class MeterToPixel : public PointsWorkload {
 public:
  MeterToPixel()
      : PointsWorkload("meter_to_pixel", "north-up geotransform", {{-180, 180}, {-90, 90}}, 2),
        inverse_(invertGeoTransform(
            GeoTransform::fromGdal(kGeoTransform))) {}
  void runScalar(std::size_t b, std::size_t e) override {
    for (std::size_t i = b; i < e; ++i) {
      const std::vector<double> ls = meterToPixel(in_[0][i], in_[1][i], gdal_);
      out_[0][i] = ls[0];
      out_[1][i] = ls[1];
    }
  }
  void runBatch(std::size_t b, std::size_t e) override {
    pixelFromMapBatch(inverse_, inXy(b, e), outLs(b, e), status(b, e));
  }

 private:
  std::vector<double> gdal_{kGeoTransform.begin(), kGeoTransform.end()};
  GeoTransformInverse inverse_;
};

/// throughput.md's lagrangeInterp row: 100 samples, dt 0.5, order 8, random times in range.
class LagrangeInterp : public PointsWorkload {
 public:
  LagrangeInterp()
      : PointsWorkload("lagrange_interp", "order 8, 3 components, 100 samples, dt 0.5 s",
                       {{kT0, kT0 + (kCount - 1) * kDt}}, 3) {
    for (int k = 0; k < kCount; ++k) {
      const double t = kT0 + k * kDt;
      samples_.insert(samples_.end(),
                      {3.6e6 * std::cos(1e-3 * t), 3.6e6 * std::sin(1e-3 * t), 2e3 * t});
    }
  }
  void runScalar(std::size_t b, std::size_t e) override {
    double v[3];
    for (std::size_t i = b; i < e; ++i) {
      lagrangeInterp(kCount, samples_.data(), kT0, kDt, in_[0][i], 3, 8, v);
      out_[0][i] = v[0];
      out_[1][i] = v[1];
      out_[2][i] = v[2];
    }
  }
  void runBatch(std::size_t b, std::size_t e) override {
    lagrangeInterpBatch({samples_, kCount, 3, kT0, kDt}, std::span(in_[0]).subspan(b, e - b), 8,
                        outXyz(b, e), status(b, e));
  }

 private:
  static constexpr int kCount = 100;
  static constexpr double kT0 = 1000.0;
  static constexpr double kDt = 0.5;
  std::vector<double> samples_;
};

constexpr Ellipsoid kMars{3396190.0, 3376200.0};

class EllipsoidHeightWorkload : public PointsWorkload {
 public:
  EllipsoidHeightWorkload()
      : PointsWorkload("ellipsoid_height", "Mars ellipsoid, points within 30 km of the surface",
                       {{-3.4e6, 3.4e6}, {-3.4e6, 3.4e6}, {-3.4e6, 3.4e6}}, 2) {}
  void prepare(std::size_t points) override {
    PointsWorkload::prepare(points);
    // Move every point onto a shell around the surface, the case of a DEM or a ground grid.
    for (std::size_t i = 0; i < points; ++i) {
      const double r = std::hypot(in_[0][i], in_[1][i], in_[2][i]);
      const double scale = (kMars.semiMajorM + (in_[0][i] / 3.4e6) * 3e4) / (r > 0 ? r : 1.0);
      in_[0][i] *= scale;
      in_[1][i] *= scale;
      in_[2][i] *= scale;
    }
  }
  void runScalar(std::size_t b, std::size_t e) override {
    for (std::size_t i = b; i < e; ++i) {
      out_[0][i] = computeEllipsoidElevation(in_[0][i], in_[1][i], in_[2][i], kMars.semiMajorM,
                                             kMars.semiMinorM, 1e-3, &out_[1][i]);
    }
  }
  void runBatch(std::size_t b, std::size_t e) override {
    ellipsoidHeightBatch(kMars, inXyz(b, e), 1e-3, std::span(out_[0]).subspan(b, e - b),
                         std::span(out_[1]).subspan(b, e - b), status(b, e));
  }
};

class GeodeticToBody : public PointsWorkload {
 public:
  GeodeticToBody()
      : PointsWorkload("geodetic_to_body", "Mars ellipsoid, latitude, longitude, height",
                       {{-1.5707963267948966, 1.5707963267948966},
                        {-3.141592653589793, 3.141592653589793},
                        {-8e3, 2.1e4}},
                       3) {}
  void runScalar(std::size_t b, std::size_t e) override {
    for (std::size_t i = b; i < e; ++i) {
      const EcefVector p =
          bodyFromGeodetic(in_[0][i], in_[1][i], in_[2][i], kMars.semiMajorM, kMars.semiMinorM);
      out_[0][i] = p.x;
      out_[1][i] = p.y;
      out_[2][i] = p.z;
    }
  }
  void runBatch(std::size_t b, std::size_t e) override {
    bodyFromGeodeticBatch(kMars, std::span(in_[0]).subspan(b, e - b),
                          std::span(in_[1]).subspan(b, e - b), std::span(in_[2]).subspan(b, e - b),
                          outXyz(b, e), status(b, e));
  }
};

}  // namespace

void addUtilityWorkloads(WorkloadList& out) {
  out.push_back(std::make_unique<FocalFromPixel>());
  out.push_back(std::make_unique<PixelFromFocal>());
  out.push_back(std::make_unique<RemoveJitter>());
  out.push_back(std::make_unique<AddJitter>());
  out.push_back(std::make_unique<LagrangeInterp>());
  out.push_back(std::make_unique<LookVector>());
  out.push_back(std::make_unique<RotateVectors>());
  out.push_back(std::make_unique<EllipsoidHeightWorkload>());
  out.push_back(std::make_unique<GeodeticToBody>());
  out.push_back(std::make_unique<PixelToMeter>());
  out.push_back(std::make_unique<MeterToPixel>());
}

}  // namespace swath

#pragma once
/// The entry points of the SIMD lane loops (kernels/src/simd/*_lanes.cpp): each is compiled
/// once per instruction set by Highway and dispatched at run time to the widest the CPU has
/// (or the one SWATH_SIMD forces, simd_target.h). Private to kernels/: the batch faces check
/// sizes and parameters, then call these on raw arrays of n points.
///
/// Every lane loop computes the same operations in the same order as the per-point function
/// of the scalar face, without FMA (-ffp-contract=off, and no MulAdd), so every target gives
/// the scalar face's bits; but for Lagrange inside the data, which evaluates the same
/// polynomial in powers of tau (lagrange_lanes.cpp): the same bits under every target, the
/// scalar face's values to 1e-12 relative. The ellipsoid's foot (ellipse_foot-inl.h) repeats
/// the scalar face's std::fma error-free products with FMA where the target has it.

#include <swath/detector_curve.h>
#include <swath/distortion/newton_solver.h>
#include <swath/distortion_models.h>
#include <swath/focal_plane.h>
#include <swath/frame_projection_batch.h>
#include <swath/geo_transform.h>
#include <swath/jitter.h>
#include <swath/line_newton.h>
#include <swath/line_projection.h>
#include <swath/line_table.h>
#include <swath/line_time_batch.h>
#include <swath/point_status.h>
#include <swath/pose_batch.h>
#include <swath/pose_pieces.h>
#include <swath/ray_intersection.h>
#include <swath/resample.h>

#include <cstddef>

namespace swath::simd {

/// markMissingHeights and foldHeightRange (dem_heights.h).
std::size_t markMissingHeights(double* heights, unsigned char* missing, std::size_t n,
                               double nodata);
void foldHeightRange(const double* heights, std::size_t n, double& low, double& high);

void focalFromPixel(const FocalPlaneAffine& a, const double* line, const double* sample,
                    double* x, double* y, PointStatus* status, std::size_t n);
void pixelFromFocal(const FocalPlaneAffine& a, const double* x, const double* y, double* line,
                    double* sample, PointStatus* status, std::size_t n);
void mapFromPixel(const GeoTransform& gt, const double* line, const double* sample, double* x,
                  double* y, PointStatus* status, std::size_t n);
void pixelFromMap(const GeoTransformInverse& inv, const double* x, const double* y,
                  double* line, double* sample, PointStatus* status, std::size_t n);

/// lookFromFocalPlane per undistorted focal-plane point, with its closed-form status.
void lookFromFocalPlane(const double* x, const double* y, double zDirection, double focalLength,
                        double* lookX, double* lookY, double* lookZ, PointStatus* status,
                        std::size_t n);

/// pinholeProject per body-fixed point (R = bodyToCamera, row-major), with its status.
void pinholeProject(const double* c, const double* bodyToCamera, double focalLength,
                    const double* x, const double* y, const double* z, double* focalX,
                    double* focalY, PointStatus* status, std::size_t n);

/// out = R in per vector (R row-major), with its closed-form status (batch_status.h).
void rotateVectors(const double* rowMajor, const double* inX, const double* inY,
                   const double* inZ, double* outX, double* outY, double* outZ,
                   PointStatus* status, std::size_t n);

/// intersectAtHeight per ray for one height whose inflated ellipsoid is the surface itself
/// (`inflated.exact` and `inflated.valid`: h = 0 or a sphere), from the sensor at c.
/// `precision` may be null.
void intersectExactHeight(const RaySurface& surface, const InflatedSurface& inflated,
                          const double c[3], const double* dx, const double* dy,
                          const double* dz, double* x, double* y, double* z, double* precision,
                          PointStatus* status, std::size_t n);

/// geodeticHeight per point (heights, last changes in `achieved`, which may be null, and
/// statuses), each lane iterating until the scalar loop would stop.
void ellipsoidHeights(double semiMajor, double semiMinor, double desiredPrecision,
                      int maxIterations, const double* x, const double* y, const double* z,
                      double* heights, double* achieved, PointStatus* status, std::size_t n);
/// bodyFromGeodetic per point, with its closed-form status.
void bodyFromGeodetic(double semiMajor, double semiMinor, const double* lat, const double* lon,
                      const double* h, double* x, double* y, double* z, PointStatus* status,
                      std::size_t n);

/// intersectAtHeight per ray for one finite height that takes Newton along the ray (h != 0
/// on a flattened body), each lane stepping until the one-ray loop would stop; `surface`
/// holds the sensor's height. `precision` may be null.
void intersectAlongRays(const RaySurface& surface, const InflatedSurface& inflated,
                        const double c[3], const double* dx, const double* dy, const double* dz,
                        double* x, double* y, double* z, double* precision, PointStatus* status,
                        std::size_t n);

/// Every image line's jitter (jitterPolynomial at its exposure time), then the polynomials'
/// value at a NaN time, for batches that look them up instead of evaluating.
struct JitterTable {
  const double* line;    ///< one value per image line, then the value at a NaN time
  const double* sample;  ///< one value per image line, then the value at a NaN time
};

/// removeJitterPoint per point; p.lineTimes must not be empty.
void removeJitter(const JitterParams& p, const double* line, const double* sample,
                  double* outLine, double* outSample, PointStatus* status, std::size_t n);
/// addJitterPoint per point, each lane stopping when it converges; p.lineTimes not empty.
void addJitter(const JitterParams& p, const double* line, const double* sample, double tolerance,
               int maxIts, double* outLine, double* outSample, PointStatus* status,
               std::size_t n);

/// Equally spaced samples of 3 values each (time-major), as lagrangeInterpPoint reads them.
struct EphemerisSamples {
  int count;             ///< number of samples, >= 2
  const double* values;  ///< count * 3 values
  double startTime, delTime;
  int orderLimit;        ///< lagrangeOrderLimit of the requested order: 2, 4, 6 or 8
};

/// lagrangeInterpPoint (vectorLength 3) per time, to 1e-12 relative, with its closed-form
/// status.
void lagrangeInterp3(const EphemerisSamples& e, const double* times, double* x, double* y,
                     double* z, PointStatus* status, std::size_t n);

/// removeDistortionPoint / applyDistortionPoint per point (direction.h on vectors), each lane
/// of an iterative direction stopping on its own.
void removeDistortion(const DistortionModel& model, const double* inX, const double* inY,
                      double* outX, double* outY, PointStatus* status, std::size_t n,
                      const distortion::SolveOptions& options);
void applyDistortion(const DistortionModel& model, const double* inX, const double* inY,
                     double* outX, double* outY, PointStatus* status, std::size_t n,
                     const distortion::SolveOptions& options);

/// resampleAt<bilinear> per point into float, `nodata` where it is NaN; the window's pixel
/// offsets (stride times rows) must fit an int32.
void resampleBilinear(const ImageWindow& window, const double* line, const double* sample,
                      float* out, float nodata, std::size_t n);

/// projectFramePoint per point (frame_projection_batch.h).
void projectFrame(const FrameProjection& p, const double* x, const double* y, const double* z,
                  double* line, double* sample, PointStatus* status, std::size_t n);

/// line_scan::tableRoot per point (line_table_batch.h): its line, or NaN where it has none.
void tableRoots(const line_scan::LineTable& t, const double* x, const double* y,
                const double* z, double stopStep, double* lines, std::size_t n);

/// line_scan::exactSearchStart per line, and the sample search's starts (line_table_batch.h).
void exactSearchStarts(const line_scan::LineTable& t, const double* lines, double* starts,
                       std::size_t n);
void sampleStarts(const line_scan::LineTable& t, const double* px, const double* py,
                  const double* samples, double* starts, std::size_t n);

/// line_scan::detectorCurveOf per sample (detector_curve.h), for a model whose removal is
/// closed form (other models: nothing written).
void detectorCurves(const DistortionModel& model, const FocalPlaneAffine& a, const double* s,
                    double* ux, double* uy, double* dux, double* duy, std::size_t n);

/// line_scan::projectAlongLine per point (line_projection.h).
void projectAlongLines(const line_scan::LinePosesIn& poses, const double* x, const double* y,
                       const double* z, double viewSide, double focalScale,
                       const line_scan::LineProjectionsOut& out, std::size_t n);

/// line_scan::lineNewtonStepOf per point (line_newton.h).
void lineNewtonSteps(const line_scan::LineNewtonIn& in, const line_scan::LineNewtonLimits& limits,
                     const line_scan::LineNewtonOut& out, std::size_t n);

/// line_scan::poseValueOf, poseSlopeOf and matrixFromQuat per point (pose_pieces.h).
void poses(const line_scan::PosePiece* pieces, const std::size_t* piece, const double* line,
           const line_scan::PosesWithSlopesOut& out, std::size_t n);

/// line_scan::poseSlopeOf per point (pose_pieces.h).
void poseSlopes(const line_scan::PosePiece* pieces, const std::size_t* piece, const double* line,
                const line_scan::PoseSlopesOut& out, std::size_t n);

/// line_scan::locatePiece per line (pose_pieces.h).
void locatePieces(const line_scan::PosePieceIndex& index, const double* line, std::size_t* piece,
                  std::size_t n);

/// interpolatePose per time (the quaternions not kept); a lane off the grid's order-8
/// interior (a lower order, a NaN time) runs the scalar face.
void interpolatePoses(const PoseEphemeris& e, const double* times, const PosesOut& out,
                      std::size_t n);
/// bodyLook per point, through the matrix r[0..8][k] of point k.
void bodyLooks(double zDirection, double focalLengthMm, const double* ux, const double* uy,
               const double* const* r, double* dirX, double* dirY, double* dirZ, std::size_t n);
/// interpolatePoses and bodyLooks in one pass, the matrices not stored.
void interpolatePoseLooks(const PoseEphemeris& e, const double* times, double zDirection,
                          double focalLengthMm, const double* ux, const double* uy,
                          const PoseLooksOut& out, std::size_t n);

/// lineTimeOf per line (line_time_batch.h); whether every line is finite.
bool lineTimes(const LineRate& rate, const double* lines, double* times, std::size_t n);

/// intersectLineAtHeight per line (origin c_k, direction d_k) at one height whose inflated
/// ellipsoid is the surface itself (`inflated.exact` and `inflated.valid`), with the
/// rounding placeSensor gives each origin. `precision` may be null.
void intersectLinesExactHeight(const RaySurface& surface, const InflatedSurface& inflated,
                               const double* cx, const double* cy, const double* cz,
                               const double* dx, const double* dy, const double* dz, double* x,
                               double* y, double* z, double* precision, PointStatus* status,
                               std::size_t n);

}  // namespace swath::simd

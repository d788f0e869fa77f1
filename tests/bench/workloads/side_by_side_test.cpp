// swath bench --reference: each swath kernel finds the reference's row that timed the same
// thing, and the table puts the two side by side with the ratio.
#include <gtest/gtest.h>
#include <swath/workloads/side_by_side.h>

namespace swath {
namespace {

nlohmann::json referenceReport() {
  return nlohmann::json::parse(R"json({
    "meta": {"loadavg_start": "0.50 0.40 0.30", "loadavg_end": "0.90 0.50 0.30",
             "memcpy_256MiB_GBps_median": 18.3},
    "results": [
      {"kernel": "computeDistortedFocalPlaneCoordinates", "median_points_per_s": 2.0e8},
      {"kernel": "removeDistortion RADIAL", "median_points_per_s": 2.5e8},
      {"kernel": "applyDistortion RADIAL", "median_points_per_s": 1.5e7},
      {"kernel": "lagrangeInterp order 8, vectorLength 3", "median_points_per_s": 2.0e7},
      {"kernel": "frame (MESSENGER MDIS, TRANSVERSE) imageToGround",
       "detail": "messmdis_isd.json (USGS_ASTRO_FRAME_SENSOR_MODEL, 512x512)",
       "median_points_per_s": 6.0e6},
      {"kernel": "frame (MESSENGER MDIS, TRANSVERSE) groundToImage",
       "detail": "messmdis_isd.json (USGS_ASTRO_FRAME_SENSOR_MODEL, 512x512)",
       "median_points_per_s": 1.7e7},
      {"kernel": "line-scan (ALE ctx_isd, RADIAL) groundToImage",
       "detail": "ctx_isd.json (USGS_ASTRO_LINE_SCANNER_SENSOR_MODEL, 400x5056)",
       "median_points_per_s": 8.0e5}
    ]})json");
}

TEST(SideBySide, EachKernelFindsTheReferenceRowOfTheSameWork) {
  const auto ref = referenceReport();
  EXPECT_EQ(referencePointsPerS(ref, "focal_from_pixel"), 2.0e8);
  EXPECT_EQ(referencePointsPerS(ref, "remove_distortion/RADIAL"), 2.5e8);
  EXPECT_EQ(referencePointsPerS(ref, "apply_distortion/RADIAL"), 1.5e7);
  EXPECT_EQ(referencePointsPerS(ref, "lagrange_interp"), 2.0e7);
  EXPECT_EQ(referencePointsPerS(ref, "image_to_ground/messmdis_isd"), 6.0e6);
  EXPECT_EQ(referencePointsPerS(ref, "ground_to_image/messmdis_isd"), 1.7e7);
  EXPECT_EQ(referencePointsPerS(ref, "ground_to_image/ctx_isd"), 8.0e5);
  // At the reference's tolerance: the same row, the same work.
  EXPECT_EQ(referencePointsPerS(ref, "ground_to_image_0.001px/ctx_isd"), 8.0e5);
  EXPECT_FALSE(referencePointsPerS(ref, "image_to_ground/ctx_isd"));  // not timed there
  EXPECT_FALSE(referencePointsPerS(ref, "remove_distortion/CAHVOR"));
  EXPECT_FALSE(referencePointsPerS(ref, "rotate_vectors"));  // no reference kernel
  EXPECT_FALSE(referencePointsPerS(nlohmann::json::object(), "focal_from_pixel"));
}

TEST(SideBySide, TheTableCarriesBothFiguresTheRatioAndTheConditions) {
  ThroughputReport report;
  report.host = "node7";
  report.simd = "avx2";
  report.threads = 2;
  report.memcpyBytesPerS = 9.5e9;
  report.memcpyThreadsBytesPerS = 12.25e9;
  ThroughputResult r;
  r.kernel = "apply_distortion/RADIAL";
  r.points = 1000;
  r.scalarPerS = 2.0e7;
  r.batchPerS = 4.5e7;
  r.threadsPerS = 9.0e7;
  report.kernels.push_back(r);
  r.kernel = "rotate_vectors";
  report.kernels.push_back(r);
  const std::string table = sideBySideMarkdown(report, referenceReport());
  EXPECT_NE(table.find("| apply_distortion/RADIAL | 15.0 | 20.0 | 45.0 | 90.0 | 3.0x |"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("| rotate_vectors | - | 20.0 | 45.0 | 90.0 | - |"), std::string::npos)
      << table;
  EXPECT_NE(table.find("SIMD target avx2"), std::string::npos);
  EXPECT_NE(table.find("start 0.50 0.40 0.30, end 0.90 0.50 0.30"), std::string::npos) << table;
  EXPECT_NE(table.find("date: 20"), std::string::npos);
  EXPECT_NE(table.find("load average after swath bench: "), std::string::npos);
  EXPECT_NE(table.find("single-thread memcpy 9.50 GB/s, 2-thread memcpy 12.25 GB/s"),
            std::string::npos)
      << table;
}

}  // namespace
}  // namespace swath

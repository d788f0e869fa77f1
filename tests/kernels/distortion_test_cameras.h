#pragma once
// One real (or, where no real one exists, the reference's synthetic) coefficient set per model,
// with the half-extent R of its detector in the focal plane, for the typed distortion tests.
// Coefficients are inputs copied from the ISDs named (../shared/isds, as ALE wrote them) and
// from ../shared/reference/distortion.json; no expected value is taken from anywhere.
// A model added to DistortionModels without a Camera here does not compile: add one.

#include <swath/distortion_models.h>

#include <vector>

namespace swath::test {

template <class Model>
struct Camera;

// lrolrocwac_isd.json: the set where the reference's apply fails inside the detector (D3).
template <>
struct Camera<distortion::Radial> {
  static std::vector<double> coeffs() {
    return {-0.0258245827515546, -4.6613948359223396e-05, -0.000144650735580122};
  }
  static constexpr double kFocalLengthMm = 4.6690884;
  static constexpr double kHalfExtentMm = 4.6174378598935695;
};

// messmdis_isd.json.
template <>
struct Camera<distortion::Transverse> {
  static std::vector<double> coeffs() {
    return {0.0, 1.001854269623802, 0.0, 0.0, -0.0005094440474941111, 0.0,
            1.004010471468856e-05, 0.0, 1.004010471468856e-05, 0.0,
            0.0, 0.0, 1.0, 0.0009060010594996751, 0.0, 0.0003574842626620758, 0.0,
            1.004010471468856e-05, 0.0, 1.004010471468856e-05};
  }
  static constexpr double kFocalLengthMm = 549.5535053027719;
  static constexpr double kHalfExtentMm = 7.16799999985664;
};

// kaguyatc_isd.json.
template <>
struct Camera<distortion::KaguyaLism> {
  static std::vector<double> coeffs() {
    return {-0.0725, -0.0009649900000000001, 0.00098441, 8.5773e-06, -3.7438e-06,
            0.0214, -0.0013796, 1.3502e-05, 2.7251e-06, -6.193800000000001e-06};
  }
  static constexpr double kFocalLengthMm = 72.45;
  static constexpr double kHalfExtentMm = 14.328999999999999;
};

// dawnfc_isd.json.
template <>
struct Camera<distortion::DawnFc> {
  static std::vector<double> coeffs() { return {9.2e-06}; }
  static constexpr double kFocalLengthMm = 150.08;
  static constexpr double kHalfExtentMm = 7.1700479999999995;
};

// lrolroc_isd.json.
template <>
struct Camera<distortion::LroLrocNac> {
  static std::vector<double> coeffs() { return {1.81e-05}; }
  static constexpr double kFocalLengthMm = 699.62;
  static constexpr double kHalfExtentMm = 17.832517832517834;
};

// distortion.json's synthetic CAHVOR set (the MSL ISD has all zeros).
template <>
struct Camera<distortion::Cahvor> {
  static std::vector<double> coeffs() { return {1e-4, -2.5e-4, 3e-7, 0.35, -0.2, 0.0}; }
  static constexpr double kFocalLengthMm = 34.0;
  static constexpr double kHalfExtentMm = 12.0;
};

// lohighcamera_isd.json: optical_distortion.lunarorbiter, then INS-533001_OD_K[0..1] (D1).
template <>
struct Camera<distortion::LunarOrbiter> {
  static std::vector<double> coeffs() {
    return {-3e-06, 8e-07, -1.11, 0.3, 0.00027963, -2.869e-08};
  }
  static constexpr double kFocalLengthMm = 609.28;
  static constexpr double kHalfExtentMm = 115.50954565137394;
};

// distortion.json's synthetic OpenCV-like set (strong: 0.4 in normalised units at the edge).
template <>
struct Camera<distortion::RadTan> {
  static std::vector<double> coeffs() { return {-0.28, 0.07, 0.00012, -0.00035, 0.01}; }
  static constexpr double kFocalLengthMm = 150.07;
  static constexpr double kHalfExtentMm = 60.0;
};

// KPLO ShadowCam IK kplo_shadowcam_v00.ti INS-155151_OD_K (as distortion.json).
template <>
struct Camera<distortion::KploShadowCam> {
  static std::vector<double> coeffs() { return {-1.741e-05}; }
  static constexpr double kFocalLengthMm = 699.275;
  static constexpr double kHalfExtentMm = 18.9;
};

template <class Model>
DistortionModel cameraModel() {
  const auto c = Camera<Model>::coeffs();
  return DistortionModel(Model::kType, c, Camera<Model>::kFocalLengthMm);
}

}  // namespace swath::test

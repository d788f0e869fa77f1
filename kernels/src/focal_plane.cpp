#include <swath/focal_plane.h>
#include <swath/utilities.h>

namespace swath {

namespace {

DetectorParams detectorParams(double sampleOrigin, double lineOrigin, double sampleSumming,
                              double lineSumming, double startingSample, double startingLine,
                              const double iTransS[], const double iTransL[]) {
  DetectorParams d;
  d.sampleOrigin = sampleOrigin;
  d.lineOrigin = lineOrigin;
  d.sampleSumming = sampleSumming;
  d.lineSumming = lineSumming;
  d.startingSample = startingSample;
  d.startingLine = startingLine;
  d.iTransS = {iTransS[0], iTransS[1], iTransS[2]};
  d.iTransL = {iTransL[0], iTransL[1], iTransL[2]};
  return d;
}

}  // namespace

void computeDistortedFocalPlaneCoordinates(const double& line, const double& sample,
                                           const double& sampleOrigin, const double& lineOrigin,
                                           const double& sampleSumming, const double& lineSumming,
                                           const double& startingSample,
                                           const double& startingLine, const double iTransS[],
                                           const double iTransL[], double& distortedX,
                                           double& distortedY) {
  const FocalPlaneAffine a = makeFocalPlaneAffine(detectorParams(
      sampleOrigin, lineOrigin, sampleSumming, lineSumming, startingSample, startingLine,
      iTransS, iTransL));
  focalFromPixel(a, line, sample, distortedX, distortedY);
}

void computePixel(const double& distortedX, const double& distortedY, const double& sampleOrigin,
                  const double& lineOrigin, const double& sampleSumming,
                  const double& lineSumming, const double& startingSample,
                  const double& startingLine, const double iTransS[], const double iTransL[],
                  double& line, double& sample) {
  const FocalPlaneAffine a = makeFocalPlaneAffine(detectorParams(
      sampleOrigin, lineOrigin, sampleSumming, lineSumming, startingSample, startingLine,
      iTransS, iTransL));
  pixelFromFocal(a, distortedX, distortedY, line, sample);
}

}  // namespace swath

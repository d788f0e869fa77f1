#include <swath/error.h>
#include <swath/jitter.h>
#include <swath/utilities.h>

#include <string>

namespace swath {

namespace {

// The seed's input checks (QUIRKS U4: an empty exposure-time table has its own message).
JitterParams checkedJitterParams(const std::vector<double>& lineJitterCoeffs,
                                 const std::vector<double>& sampleJitterCoeffs,
                                 const std::vector<double>& lineTimes,
                                 const std::string& function) {
  if (lineJitterCoeffs.size() != sampleJitterCoeffs.size()) {
    throw Error(Error::INDEX_OUT_OF_RANGE, "Jitter coefficient vectors must be the same size.",
                function);
  }
  if (lineTimes.empty()) {
    throw Error(Error::INDEX_OUT_OF_RANGE, "Line exposure times must be non-empty.", function);
  }
  return JitterParams{lineJitterCoeffs, sampleJitterCoeffs, lineTimes};
}

}  // namespace

void removeJitter(const double& line, const double& sample,
                  const std::vector<double>& lineJitterCoeffs,
                  const std::vector<double>& sampleJitterCoeffs,
                  const std::vector<double>& lineTimes, double& dejitteredLine,
                  double& dejitteredSample) {
  const JitterParams p =
      checkedJitterParams(lineJitterCoeffs, sampleJitterCoeffs, lineTimes, "removeJitter");
  removeJitterPoint(p, line, sample, dejitteredLine, dejitteredSample);
}

void addJitter(const double& line, const double& sample, const double& tolerance,
               const int& maxIts, const std::vector<double>& lineJitterCoeffs,
               const std::vector<double>& sampleJitterCoeffs,
               const std::vector<double>& lineTimes, double& jitteredLine,
               double& jitteredSample) {
  const JitterParams p =
      checkedJitterParams(lineJitterCoeffs, sampleJitterCoeffs, lineTimes, "addJitter");
  addJitterPoint(p, line, sample, tolerance, maxIts, jitteredLine, jitteredSample);
}

}  // namespace swath

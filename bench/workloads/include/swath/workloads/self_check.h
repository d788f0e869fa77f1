#pragma once
/// `swath check`: round trips of the seed mathematics over grids that swath makes itself, run
/// through the batch faces on the engine's executor and compared with the scalar seed
/// functions. Each check reports the largest error against a tolerance; a user runs it to see
/// that a build on their machine computes what it should.

#include <swath/execution/executor.h>

#include <string>
#include <vector>

namespace swath {

struct CheckResult {
  std::string name;         ///< what was checked
  std::size_t points = 0;   ///< how many points
  double maxError = 0.0;    ///< largest error seen
  double tolerance = 0.0;   ///< the largest acceptable
  std::string unit;         ///< of the two above
  std::size_t failedPoints = 0;  ///< points whose status was not ok where it had to be
  bool passed() const { return failedPoints == 0 && maxError <= tolerance; }
};

/// Runs every check with about `gridSide`^2 points each.
std::vector<CheckResult> runSelfChecks(Executor& executor, int gridSide);

}  // namespace swath

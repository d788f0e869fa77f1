// Someone else's program on an installed swath: a seed function from kernels/, and the engine's
// parts by their folders' names (<swath/execution/...>, <swath/sensors/...>).
#include <swath/execution/executor.h>
#include <swath/sensors/sensor_model.h>
#include <swath/types.h>
#include <swath/utilities.h>

#include <cmath>
#include <cstdio>

int main() {
  const swath::EcefVector v{3.0, 4.0, 12.0};
  const double n = swath::norm(v);
  swath::Executor executor(swath::ParallelOptions{1});
  std::printf("norm = %.17g, %d thread\n", n, executor.threads());
  return std::abs(n - 13.0) < 1e-12 ? 0 : 1;
}

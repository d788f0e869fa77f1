#include <swath/workload.h>

namespace swath {

std::vector<std::unique_ptr<Workload>> makeWorkloads(const WorkloadConfig& config) {
  (void)config;
  WorkloadList out;
  addUtilityWorkloads(out);
  addDistortionWorkloads(out);
  return out;
}

}  // namespace swath

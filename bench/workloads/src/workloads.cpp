#include <swath/workloads/workload.h>

namespace swath {

std::vector<std::unique_ptr<Workload>> makeWorkloads(const WorkloadConfig& config) {
  WorkloadList out;
  addUtilityWorkloads(out);
  addDistortionWorkloads(out);
  addSensorWorkloads(config.isdDir, out);
  addPipelineWorkloads(out);
  return out;
}

}  // namespace swath

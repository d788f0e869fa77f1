// Distortion workloads for swath bench: written by the distortion performance work.
#include <swath/workload.h>

namespace swath {

void addDistortionWorkloads(WorkloadList&) {}

}  // namespace swath

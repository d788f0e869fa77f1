#include <swath/execution/executor.h>
#include <swath/simd_target.h>
#include <swath/workloads/throughput.h>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <sstream>

namespace swath {
namespace {

template <class F, class G = void (*)()>
double medianSeconds(int repetitions, F&& run, G&& untimedBefore = [] {}) {
  std::vector<double> seconds;
  for (int r = 0; r < std::max(1, repetitions); ++r) {
    untimedBefore();
    const auto t0 = std::chrono::steady_clock::now();
    run();
    const auto t1 = std::chrono::steady_clock::now();
    seconds.push_back(std::chrono::duration<double>(t1 - t0).count());
  }
  std::sort(seconds.begin(), seconds.end());
  return seconds[seconds.size() / 2];
}

// On this project's KVM machine an idle pool thread takes 0.5 to 3.5 ms to run again (its vCPU
// is halted), a third of a 1e6-point run. A user's long raster job pays that once; a timed
// figure would pay it every repetition. So each threaded repetition starts with every thread
// of the pool inside the arena, held until all have arrived (or 100 ms have passed).
void wakeWorkers(Executor& executor) {
  const auto threads = static_cast<std::size_t>(executor.threads());
  if (threads < 2) return;
  std::atomic<std::size_t> arrived{0};
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(100);
  executor.summarise(threads, 1, [&](std::size_t begin, std::size_t end) {
    arrived += end - begin;
    while (arrived.load() < threads && std::chrono::steady_clock::now() < deadline) {
    }
    return BatchSummary{};
  });
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

double measureMemcpy(std::size_t bytes, int repetitions) {
  std::vector<char> src(bytes, 1), dst(bytes, 0);
  std::memcpy(dst.data(), src.data(), bytes);  // fault the pages in before timing
  const double s = medianSeconds(repetitions, [&] {
    std::memcpy(dst.data(), src.data(), bytes);
    asm volatile("" : : "r"(dst.data()) : "memory");
  });
  return static_cast<double>(bytes) / s;
}

double measureMemcpy(std::size_t bytes, int repetitions, Executor& executor) {
  // Uninitialised, so that each thread's first run puts its slice's pages on its own node.
  const std::unique_ptr<char[]> src(new char[bytes]), dst(new char[bytes]);
  const auto slices = static_cast<std::size_t>(std::max(1, executor.threads()));
  const std::size_t slice = (bytes + slices - 1) / slices;
  const auto copyAll = [&](bool fill) {
    executor.summarise(slices, 1, [&](std::size_t first, std::size_t end) {
      for (std::size_t k = first; k < end; ++k) {
        const std::size_t b = std::min(bytes, k * slice), e = std::min(bytes, b + slice);
        if (fill) std::memset(src.get() + b, 1, e - b);
        std::memcpy(dst.get() + b, src.get() + b, e - b);
      }
      asm volatile("" : : "r"(dst.get()) : "memory");
      return BatchSummary{};
    });
  };
  copyAll(true);
  const double s =
      medianSeconds(repetitions, [&] { copyAll(false); }, [&] { wakeWorkers(executor); });
  return static_cast<double>(bytes) / s;
}

ThroughputReport measureThroughput(
    std::vector<std::unique_ptr<Workload>>& workloads, const ThroughputOptions& options,
    const std::function<void(std::size_t, std::size_t, const std::string&)>& progress) {
  Executor one({1, 16384, Partitioner::automatic});
  Executor many({options.threads, 16384, Partitioner::automatic});
  ThroughputReport report;
  report.host = hostName();
  report.threads = many.threads();
  report.simd = simdTargetName();
  const std::size_t n = options.points;
  std::size_t largestInput = 0;
  for (std::size_t i = 0; i < workloads.size(); ++i) {
    Workload& w = *workloads[i];
    if (progress) progress(i, workloads.size(), w.name());
    w.prepare(n);
    w.runBatch(0, std::min<std::size_t>(n, 1024));  // warm caches and lazy set-up
    // The threaded run's start-up (waking the pool's threads, their first slices of each
    // buffer) is paid here, untimed, as the one-thread run's is by the line above.
    if (!w.hasWholeRun()) {
      const std::size_t warm = std::min<std::size_t>(n, 1u << 18);
      many.forEachSlice(warm, [&](std::size_t b, std::size_t e) { w.runBatch(b, e); });
    }
    ThroughputResult r;
    r.kernel = w.name();
    r.detail = w.detail();
    r.points = n;
    r.inputBytesPerPoint = w.inputBytesPerPoint();
    const double dn = static_cast<double>(n);
    r.scalarPerS = dn / medianSeconds(options.repetitions, [&] { w.runScalar(0, n); });
    const auto wake = [&] { wakeWorkers(many); };
    if (w.hasWholeRun()) {
      r.batchPerS = dn / medianSeconds(options.repetitions, [&] { w.runWhole(one); });
      r.threadsPerS =
          dn / medianSeconds(options.repetitions, [&] { w.runWhole(many); }, wake);
    } else {
      const auto sliced = [&](Executor& executor) {
        executor.forEachSlice(n, [&](std::size_t b, std::size_t e) { w.runBatch(b, e); });
      };
      r.batchPerS = dn / medianSeconds(options.repetitions, [&] { sliced(one); });
      r.threadsPerS = dn / medianSeconds(options.repetitions, [&] { sliced(many); }, wake);
    }
    r.memcpyBytesPerS = measureMemcpy(n * r.inputBytesPerPoint, options.repetitions);
    largestInput = std::max(largestInput, n * r.inputBytesPerPoint);
    if (largestInput == n * r.inputBytesPerPoint) report.memcpyBytesPerS = r.memcpyBytesPerS;
    w.prepare(0);  // release the buffers before the next workload
    report.kernels.push_back(std::move(r));
  }
  if (largestInput > 0) {
    report.memcpyThreadsBytesPerS = measureMemcpy(largestInput, options.repetitions, many);
  }
  return report;
}

std::string toMarkdown(const ThroughputReport& report) {
  std::ostringstream out;
  out << "Host `" << report.host << "`, SIMD " << report.simd << ", " << report.threads
      << " threads; single-thread memcpy " << fixed(report.memcpyBytesPerS / 1e9, 2)
      << " GB/s, " << report.threads << "-thread memcpy "
      << fixed(report.memcpyThreadsBytesPerS / 1e9, 2) << " GB/s. Fraction of copy bandwidth: the batch face's input bytes per second over a "
         "memcpy of the same bytes (as bench/'s Google Benchmark).\n\n"
      << "| kernel | points | scalar Mpts/s | batch Mpts/s | threads Mpts/s | batch/scalar | "
         "threads/batch | fraction of copy bandwidth |\n"
      << "|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& r : report.kernels) {
    out << "| " << r.kernel << " | " << r.points << " | " << fixed(r.scalarPerS / 1e6, 1) << " | "
        << fixed(r.batchPerS / 1e6, 1) << " | " << fixed(r.threadsPerS / 1e6, 1) << " | "
        << fixed(r.batchPerS / r.scalarPerS, 2) << " | " << fixed(r.threadsPerS / r.batchPerS, 2)
        << " | " << fixed(r.fractionOfCopy(), 2) << " |\n";
  }
  return out.str();
}

nlohmann::json toJson(const ThroughputReport& report) {
  nlohmann::json kernels = nlohmann::json::array();
  for (const auto& r : report.kernels) {
    kernels.push_back({{"kernel", r.kernel},
                       {"detail", r.detail},
                       {"points", r.points},
                       {"scalar_per_s", r.scalarPerS},
                       {"batch_per_s", r.batchPerS},
                       {"threads_per_s", r.threadsPerS},
                       {"memcpy_bytes_per_s", r.memcpyBytesPerS},
                       {"input_bytes_per_point", r.inputBytesPerPoint}});
  }
  return {{"host", report.host},
          {"simd", report.simd},
          {"threads", report.threads},
          {"memcpy_bytes_per_s", report.memcpyBytesPerS},
          {"memcpy_threads_bytes_per_s", report.memcpyThreadsBytesPerS},
          {"kernels", kernels}};
}

std::string hostName() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

}  // namespace swath

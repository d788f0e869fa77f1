// Turns the JSON of a swath_bench run (--benchmark_format=json) into the table of README.md:
// per kernel and size, scalar, batch and threads in Mpts/s, batch/scalar, threads/batch, and
// the batch face's input rate as a fraction of the memcpy of the same bytes.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

namespace {

struct Row {
  double scalar = 0, batch = 0, threads = 0, memcpyBytes = 0, batchBytes = 0;
  int threadCount = 0;
};

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: swath_bench_report BENCH.json HOST\n";
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::cerr << "swath_bench_report: cannot read " << argv[1] << "\n";
    return 1;
  }
  const nlohmann::json doc = nlohmann::json::parse(in, nullptr, false);
  if (doc.is_discarded() || !doc.contains("benchmarks")) {
    std::cerr << "swath_bench_report: " << argv[1] << " is not Google Benchmark JSON\n";
    return 1;
  }
  // name: BM_<kernel>_<Variant>/<points>/real_time
  std::map<std::pair<std::string, long>, Row> rows;
  for (const auto& b : doc["benchmarks"]) {
    const std::string name = b.value("run_name", b.value("name", ""));
    if (b.value("run_type", "iteration") != "iteration" || name.rfind("BM_", 0) != 0) continue;
    // The kernel name itself may hold '/' (remove_distortion/RADIAL): the points are the
    // second-to-last field.
    const auto lastSlash = name.rfind('/');
    const auto slash = lastSlash == std::string::npos ? lastSlash : name.rfind('/', lastSlash - 1);
    const auto underscore = slash == std::string::npos ? slash : name.rfind('_', slash);
    if (slash == std::string::npos || underscore == std::string::npos) continue;
    const std::string kernel = name.substr(3, underscore - 3);
    const std::string variant = name.substr(underscore + 1, slash - underscore - 1);
    const long points = std::stol(name.substr(slash + 1));
    Row& r = rows[{kernel, points}];
    const double items = b.value("items_per_second", 0.0);
    if (variant == "Scalar") r.scalar = items;
    if (variant == "Batch") {
      r.batch = items;
      r.batchBytes = b.value("bytes_per_second", 0.0);
    }
    if (variant == "Threads") {
      r.threads = items;
      r.threadCount = static_cast<int>(b.value("threads", 0.0));
    }
    if (variant == "Memcpy") r.memcpyBytes = b.value("bytes_per_second", 0.0);
  }
  const auto& ctx = doc["context"];
  std::cout << "# swath throughput on `" << argv[2] << "`\n\n"
            << ctx.value("num_cpus", 0) << " CPUs at " << ctx.value("mhz_per_cpu", 0)
            << " MHz, " << ctx.value("date", "") << ", " << ctx.value("library_build_type", "")
            << " Google Benchmark. Mpts/s = million points per second; threads: every core. "
               "Copy bandwidth: a single-thread memcpy of the kernel's input bytes, same run.\n\n"
            << "| kernel | points | scalar Mpts/s | batch Mpts/s | threads Mpts/s | batch/scalar | "
               "threads/batch | fraction of copy bandwidth |\n"
            << "|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& [key, r] : rows) {
    if (key.second < 1'000'000 || r.scalar == 0 || r.batch == 0) continue;
    std::cout << "| " << key.first << " | " << key.second << " | " << fixed(r.scalar / 1e6, 1)
              << " | " << fixed(r.batch / 1e6, 1) << " | " << fixed(r.threads / 1e6, 1) << " | "
              << fixed(r.batch / r.scalar, 2) << " | "
              << (r.threads > 0 ? fixed(r.threads / r.batch, 2) : std::string("-")) << " | "
              << (r.memcpyBytes > 0 ? fixed(r.batchBytes / r.memcpyBytes, 2) : std::string("-"))
              << " |\n";
  }
  return 0;
}

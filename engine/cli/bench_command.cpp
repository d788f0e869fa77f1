#include "commands.h"
#include "number_checks.h"

#include <swath/error.h>
#include <swath/workloads/side_by_side.h>
#include <swath/workloads/throughput.h>
#include <swath/workloads/workload.h>

#include <filesystem>
#include <fstream>
#include <iostream>

namespace swath::cli {
namespace {

struct BenchArgs {
  double points = 1e7;
  int threads = 0;
  int repetitions = 3;
  std::string isdDir;
  std::string jsonPath;
  std::string markdownPath;
  std::string filter;
  std::string referencePath;
};

/// The reference's report (../shared/reference/bench/run OUT.json), read before any timing.
nlohmann::json readReference(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(Error::FILE_READ, "--reference: cannot open " + path, "swath bench");
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.contains("results") || !j["results"].is_array()) {
    throw Error(Error::FILE_READ,
                "--reference " + path + " is not a report of ../shared/reference/bench/run "
                "(no results[] array)",
                "swath bench");
  }
  return j;
}

std::filesystem::path defaultIsdDir() {
  for (const char* candidate : {"../shared/isds", "../../shared/isds"}) {
    if (std::filesystem::is_directory(candidate)) return candidate;
  }
  return {};
}

void writeFileAtomically(const std::filesystem::path& path, const std::string& contents) {
  const std::filesystem::path tmp = path.string() + ".tmp-swath";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << contents;
    out.close();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw Error(Error::FILE_WRITE, "cannot write " + path.string(), "swath bench");
    }
  }
  std::filesystem::rename(tmp, path);
}

void runBench(const BenchArgs& args) {
  if (!(args.points >= 1 && args.points <= 1e10)) {
    throw Error(Error::INVALID_USE, "--points must be between 1 and 1e10", "swath bench");
  }
  const nlohmann::json reference =
      args.referencePath.empty() ? nlohmann::json() : readReference(args.referencePath);
  WorkloadConfig config;
  config.isdDir = args.isdDir.empty() ? defaultIsdDir() : std::filesystem::path(args.isdDir);
  if (!args.isdDir.empty() && !std::filesystem::is_directory(config.isdDir)) {
    throw Error(Error::FILE_READ, "--isd-dir " + args.isdDir + " is not a folder", "swath bench");
  }
  auto workloads = makeWorkloads(config);
  if (!args.filter.empty()) {
    std::erase_if(workloads, [&](const auto& w) {
      return w->name().find(args.filter) == std::string::npos;
    });
    if (workloads.empty()) {
      throw Error(Error::INVALID_USE, "--filter " + args.filter + " matches no kernel",
                  "swath bench");
    }
  }
  ThroughputOptions options;
  options.points = static_cast<std::size_t>(args.points);
  options.threads = args.threads;
  options.repetitions = args.repetitions;
  const ThroughputReport report =
      measureThroughput(workloads, options, [](std::size_t i, std::size_t n, const std::string& name) {
        std::cerr << "[" << (i + 1) << "/" << n << "] " << name << "\n";
      });
  const std::string table =
      args.referencePath.empty() ? toMarkdown(report) : sideBySideMarkdown(report, reference);
  std::cout << table;
  if (!args.jsonPath.empty()) writeFileAtomically(args.jsonPath, toJson(report).dump(2) + "\n");
  if (!args.markdownPath.empty()) writeFileAtomically(args.markdownPath, table);
}

}  // namespace

void addBenchCommand(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "bench",
      "Throughput of every batch kernel on this machine: the seed-compatible scalar loop, the "
      "batch face on one thread and on T threads, and memcpy of the same bytes.\n"
      "Example: swath bench --points 1e6 --threads 2 --json bench.json");
  cmd->add_option("--points", args->points, "Points per kernel (default 1e7; 1e6 for a quick look)")
      ->check(positiveNumber());
  cmd->add_option("--threads", args->threads, "Threads for the parallel run (default: every core)")
      ->check(nonNegativeNumber());
  cmd->add_option("--repetitions", args->repetitions, "Timed runs per figure; the median is kept")
      ->check(CLI::Range(1, 100));
  cmd->add_option("--isd-dir", args->isdDir,
                  "Folder of ISDs for the sensor-model kernels (default ../shared/isds)");
  cmd->add_option("--json", args->jsonPath, "Also write the figures as JSON to this file");
  cmd->add_option("--markdown", args->markdownPath, "Also write the table to this file");
  cmd->add_option("--filter", args->filter, "Only kernels whose name contains this text");
  cmd->add_option("--reference", args->referencePath,
                  "JSON of ../shared/reference/bench/run, just run on this machine: the table "
                  "puts the reference beside swath (scripts/bench does both)");
  cmd->callback([args] { runBench(*args); });
}

}  // namespace swath::cli

// swath image2ground and swath ground2image: CSV points in, CSV points out, through the sensor
// model an ISD describes, on every core.
#include "commands.h"
#include "number_checks.h"

#include <swath/csv_table.h>
#include <swath/input_output_check.h>
#include <swath/error.h>
#include <swath/sensors/sensor_model.h>

#include <iostream>
#include <string>

namespace swath::cli {
namespace {

struct PointsArgs {
  std::string isd;
  std::string in;
  std::string out;
  double height = 0.0;
  int threads = 0;
};

std::string statusWord(PointStatus s) { return std::string(pointStatusName(s)); }

void summarise(const char* command, const BatchSummary& s, const std::string& out) {
  std::cerr << command << ": " << s.total() << " points, " << s.count(PointStatus::ok) << " ok";
  for (int k = 1; k < kPointStatusCount; ++k) {
    const auto status = static_cast<PointStatus>(k);
    if (s.count(status) > 0) std::cerr << ", " << s.count(status) << " " << pointStatusName(status);
  }
  std::cerr << "; wrote " << out << "\n";
}

void runImageToGround(const PointsArgs& a) {
  refuseOutputsThatAreInputs({{"ISD", a.isd}, {"--in", a.in}}, {{"--out", a.out}});
  const SensorModel model = SensorModel::fromIsdFile(a.isd);
  const CsvColumns in = readCsvColumns(a.in, {"line", "sample"}, {"height"});
  const std::size_t n = in.rows();
  std::vector<double> heights = in.find("height") ? *in.find("height") : std::vector<double>(n, a.height);
  std::vector<double> x(n), y(n), z(n), precision(n);
  std::vector<PointStatus> status(n);
  Executor executor({a.threads});
  const BatchSummary s = model.imageToGround(executor, {*in.find("line"), *in.find("sample")},
                                             heights, {x, y, z}, precision, status);
  CsvWriter out(a.out, {"line", "sample", "height", "x", "y", "z", "status"});
  for (std::size_t i = 0; i < n; ++i) {
    out.row({CsvWriter::number((*in.find("line"))[i]), CsvWriter::number((*in.find("sample"))[i]),
             CsvWriter::number(heights[i]), CsvWriter::number(x[i]), CsvWriter::number(y[i]),
             CsvWriter::number(z[i]), statusWord(status[i])});
  }
  out.commit();
  summarise("image2ground", s, a.out);
}

void runGroundToImage(const PointsArgs& a) {
  refuseOutputsThatAreInputs({{"ISD", a.isd}, {"--in", a.in}}, {{"--out", a.out}});
  const SensorModel model = SensorModel::fromIsdFile(a.isd);
  const CsvColumns in = readCsvColumns(a.in, {"x", "y", "z"});
  const std::size_t n = in.rows();
  std::vector<double> line(n), sample(n), precision(n);
  std::vector<PointStatus> status(n);
  Executor executor({a.threads});
  const BatchSummary s = model.groundToImage(executor, {*in.find("x"), *in.find("y"), *in.find("z")},
                                             {line, sample}, precision, status);
  CsvWriter out(a.out, {"x", "y", "z", "line", "sample", "precision", "status"});
  for (std::size_t i = 0; i < n; ++i) {
    out.row({CsvWriter::number((*in.find("x"))[i]), CsvWriter::number((*in.find("y"))[i]),
             CsvWriter::number((*in.find("z"))[i]), CsvWriter::number(line[i]),
             CsvWriter::number(sample[i]), CsvWriter::number(precision[i]),
             statusWord(status[i])});
  }
  out.commit();
  summarise("ground2image", s, a.out);
}

void addCommon(CLI::App* cmd, PointsArgs& a, const char* inHelp, const char* outHelp) {
  cmd->add_option("ISD", a.isd, "The ISD of the image (JSON or MessagePack)")->required();
  cmd->add_option("--in", a.in, inHelp)->required();
  cmd->add_option("--out", a.out, outHelp)->required();
  cmd->add_option("--threads", a.threads, "Threads (default: every core)")
      ->check(nonNegativeNumber());
}

}  // namespace

void addPointsCommands(CLI::App& app) {
  auto i2g = std::make_shared<PointsArgs>();
  CLI::App* cmd = app.add_subcommand(
      "image2ground",
      "Where each image pixel's ray meets the surface at a geodetic height: CSV with columns "
      "line,sample[,height] in; line,sample,height,x,y,z,status out (body-fixed metres, 17 "
      "digits).\nExample: swath image2ground ctx.json --in pixels.csv --out ground.csv --height 0");
  addCommon(cmd, *i2g, "Input CSV: header with line,sample and optionally height",
            "Output CSV (written only when complete)");
  cmd->add_option("--height", i2g->height,
                  "Height above the ellipsoid, metres, where the input has no height column")
      ->check(CLI::Range(-1e6, 1e7));
  cmd->callback([i2g] { runImageToGround(*i2g); });

  auto g2i = std::make_shared<PointsArgs>();
  cmd = app.add_subcommand(
      "ground2image",
      "Which pixel sees each body-fixed point: CSV with columns x,y,z (metres) in; "
      "x,y,z,line,sample,precision,status out.\n"
      "Example: swath ground2image ctx.json --in ground.csv --out pixels.csv");
  addCommon(cmd, *g2i, "Input CSV: header with x,y,z (body-fixed metres)",
            "Output CSV (written only when complete)");
  cmd->callback([g2i] { runGroundToImage(*g2i); });
}

}  // namespace swath::cli

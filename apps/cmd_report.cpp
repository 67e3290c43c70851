// `sinew report DIR`: regenerates DIR/report.html from the results of a `sinew batch` run
// (or of a `sinew calibrate` run when DIR holds calibration.json: sinew/report/calibration_report.hpp).
#include <CLI/CLI.hpp>

#include <sinew/batch/batch.hpp>
#include <sinew/report/batch_report.hpp>

#include <cstdio>
#include <filesystem>
#include <string>

#include <sinew/report/calibration_report.hpp>
#include "cli_common.hpp"
#include "command.hpp"

namespace {

int run(int argc, char** argv) {
  CLI::App app("Regenerate OUT/report.html (self-contained HTML + SVG charts) from the outputs of `sinew batch` "
               "in OUT (summary.json and the per-trial tables), or of `sinew calibrate` when OUT holds "
               "calibration.json; nothing is recomputed.",
               argv[0]);
  std::string dir;
  app.add_option("DIR", dir, "output directory of sinew batch (summary.json) or sinew calibrate (calibration.json)")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return sinew::app::parseFailure(app, e);
  }
  const std::string path = std::filesystem::exists(std::filesystem::path(dir) / "calibration.json")
                               ? sinew::report::writeCalibrationReport(dir)
                               : sinew::report::writeBatchReport(dir);
  std::printf("sinew report: wrote %s\n", path.c_str());
  return 0;
}

const bool registered = sinew::app::registerCommand(
    {"report", "regenerate OUT/report.html of a sinew batch or calibrate run from its existing results", &run});

}  // namespace

// `sinew view RESULT_DIR [--out FILE]`: one self-contained offline HTML page
// (three.js inlined) animating any result folder: sinew id, a sinew batch trial,
// sinew simulate --model, a sinew simulate scene run. Everything is in viewer/.
#include <sinew/viewer/view.hpp>

#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>

#include "cli_common.hpp"
#include "command.hpp"

namespace {

int run(int argc, char** argv) {
  CLI::App app{"Writes a self-contained HTML page (three.js, no network) animating a result folder: the skeleton, "
               "muscles along their NGV paths coloured by activation or force, wrap surfaces, joint reaction "
               "arrows; time slider, play/pause.",
               "sinew view"};
  std::string dir, out;
  sinew::viewer::ViewOptions opt;
  app.add_option("result", dir,
                 "result folder of sinew id, a sinew batch trial, sinew simulate --model or sinew simulate SCENE "
                 "(or its paths.json)")
      ->required();
  app.add_option("--out", out, "HTML file (default RESULT/view.html)")->check(sinew::app::checkOutputPath);
  app.add_option("--model", opt.model_file, "model file, when the one summary.json names is not found");
  app.add_option("--motion", opt.motion_file, "motion file, when the one summary.json names is not found");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return sinew::app::parseFailure(app, e);
  }
  sinew::viewer::ViewData d;
  const std::string path = sinew::viewer::writeViewPage(dir, out, opt, &d);
  std::printf("wrote %s (%s, %zu frames, %zu bodies, %zu muscles, %zu wrap surfaces, %zu joint reactions)\n",
              path.c_str(), sinew::viewer::toString(d.kind), d.frames.size(), d.bodies.size(), d.muscles.size(),
              d.surfaces.size(), d.reactions.size());
  return 0;
}

const bool registered = sinew::app::registerCommand(
    {"view", "HTML page animating any result folder (three.js, offline, no network)", &run});

}  // namespace

// formsim plot: the paper-style figure of a finished run.
#include "commands.hpp"
#include "exit_codes.hpp"
#include "cli_support.hpp"

#if FORMSIM_HAVE_RENDER
#include <formsim/render/plot.hpp>
#endif

#include <filesystem>
#include <iostream>
#include <memory>
#include <tuple>

namespace formsim::app {

namespace {
struct PlotArguments {
  std::string runDir;
  std::string out;
  std::string size;
};
}  // namespace

CommandAction addPlotCommand(CLI::App& app) {
  auto args = std::make_shared<PlotArguments>();
  CLI::App* plot = app.add_subcommand("plot", "Draw the paper-style figure of a finished run");
  plot->footer("Panels: (a) trajectories with snapshots at t0, tf/3, 2tf/3; (b) formation error;\n"
               "(c) virtual-centre position estimation error per robot; (d) orientation estimation\n"
               "error per robot; fault windows shaded. Reads RUN_DIR/timeseries.csv and summary.json.");
  plot->add_option("run_dir", args->runDir, "Output directory of formsim run")->required()->check(CLI::ExistingDirectory);
  plot->add_option("--out,-o", args->out, "PNG file to write (default: RUN_DIR/plot.png)");
  plot->add_option("--size", args->size, "Figure size WIDTHxHEIGHT (default 1600x1200)");
  return [args] {
#if FORMSIM_HAVE_RENDER
    render::PlotSettings settings;
    if (!args->size.empty()) {
      const auto size = parseSize(args->size);
      if (!size) {
        std::cerr << "formsim plot: --size: expected WIDTHxHEIGHT, got \"" << args->size << "\"\n";
        return kExitBadInput;
      }
      std::tie(settings.width, settings.height) = *size;
    }
    const std::filesystem::path out =
        args->out.empty() ? std::filesystem::path(args->runDir) / "plot.png" : std::filesystem::path(args->out);
    std::string error;
    if (!render::plotRun(args->runDir, out, error, settings)) {
      std::cerr << "formsim plot: " << error << "\n";
      return kExitFailure;
    }
    std::cout << "wrote " << out.string() << "\n";
    return kExitOk;
#else
    std::cerr << "formsim plot: this formsim was built without the renderer (FORMSIM_BUILD_RENDER=OFF)\n";
    return kExitBadInput;
#endif
  };
}

}  // namespace formsim::app

// formsim play: a scenario live in a window, with faults injected by hand.
#include "../cli_support.hpp"
#include "../commands.hpp"
#include "../exit_codes.hpp"

#include "window/play_window.hpp"

#include <iostream>
#include <memory>

namespace formsim::app {

namespace {

struct PlayArguments {
  std::string scenario;
  std::vector<std::string> overrides;
  std::string size;
  play::PlayOptions options;
};

int playScenario(PlayArguments& args) {
  std::vector<std::string> warnings;
  auto scenario = loadAndReport(args.scenario, args.overrides, &warnings);
  if (!scenario) return kExitBadInput;
  if (!args.size.empty()) {
    const auto parsed = parseSize(args.size);
    if (!parsed) {
      std::cerr << "formsim play: --size: expected WIDTHxHEIGHT such as 1280x720, got \""
                << args.size << "\"\n";
      return kExitBadInput;
    }
    args.options.width = parsed->first;
    args.options.height = parsed->second;
  }
  return play::runPlayWindow(*scenario, args.options);
}

}  // namespace

CommandAction addPlayCommand(CLI::App& app) {
  auto args = std::make_shared<PlayArguments>();
  CLI::App* play =
      app.add_subcommand("play", "Run a scenario live in a window and inject faults by hand");
  play->footer(
      "Space pauses, S steps, +/- change the speed, H lists every shortcut (docs/play.md).\n"
      "Every action is a fault added to the running scheduler; --save writes a scenario\n"
      "that replays the live run exactly. Example:\n"
      "  formsim play scenarios/paper/case1.toml --save runs/case1-live.toml");
  play->add_option("scenario", args->scenario, "Scenario TOML file")
      ->required()
      ->check(CLI::ExistingFile);
  play->add_option("--set", args->overrides,
                   "Override a scenario value: key.path=value (repeatable)")
      ->allow_extra_args(false);
  play->add_option("--size", args->size, "Window size WIDTHxHEIGHT (default 1280x720)");
  play->add_option("--script", args->options.scriptFile,
                   "Timed input events to apply (docs/play.md)")
      ->check(CLI::ExistingFile);
  play->add_option("--screenshot", args->options.screenshotFile,
                   "Save the window's last frame as PNG on exit");
  play->add_option("--save", args->options.saveFile,
                   "Write the replay scenario (TOML) on exit and on Ctrl+S");
  play->add_option("--record-video", args->options.recordVideo,
                   "Where Record writes an mp4 (default NAME-live.mp4)");
  play->add_option("--record-frames", args->options.recordFrames, "Where Record writes PNG frames");
  play->add_option("--speed", args->options.speed, "Initial speed, 0.1 to 32 (default 1)")
      ->check(CLI::Range(0.1, 32.0));
  play->add_flag("--paused", args->options.paused, "Start paused");
  play->add_option("--benchmark-frames", args->options.benchmarkFrames,
                   "Draw N frames as fast as possible, print the frame rate, and exit")
      ->check(CLI::PositiveNumber);
  play->add_flag("--stats", args->options.stats, "Print the frame-rate statistics on exit");
  play->add_flag("--redraw-always", args->options.redrawAlways,
                 "Redraw the team view every frame, not only when it changes (for measuring)");
  return [args] { return playScenario(*args); };
}

}  // namespace formsim::app

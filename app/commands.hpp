#pragma once
// Each subcommand registers itself on the CLI11 app and returns the function that runs it.

#include <CLI/CLI.hpp>

#include <functional>

namespace formsim::app {

using CommandAction = std::function<int()>;

CommandAction addRunCommand(CLI::App& app);
CommandAction addValidateCommand(CLI::App& app);
CommandAction addGraphCommand(CLI::App& app);
CommandAction addCheckCommand(CLI::App& app);
CommandAction addSweepCommand(CLI::App& app);
CommandAction addPlotCommand(CLI::App& app);
CommandAction addPlayCommand(CLI::App& app);  ///< only with FORMSIM_HAVE_PLAY (app/play)

}  // namespace formsim::app

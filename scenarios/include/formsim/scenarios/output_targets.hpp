#pragma once
// Where one command may write, checked before it runs. An output must not be one of the
// run's inputs, must not hold or sit inside another output, and may replace only what
// formsim wrote there before: a regular file for a file output, for a frames folder a
// folder that holds formsim's marker file. Anything else (a source tree, the scenario
// itself, /dev/null) is refused, naming it, so that a mistyped flag destroys nothing.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace formsim::scenarios {

/// The file formsim puts in every frames folder it writes; `--overwrite` replaces a folder
/// only when it finds it there.
inline constexpr std::string_view kFramesMarker = ".formsim-frames";

struct OutputTarget {
  std::filesystem::path path;
  std::string flag;        ///< how the command line named it, for messages: "--frames"
  bool folder = false;     ///< a folder replaced whole (frames), not a file
  bool replaces = false;   ///< an existing one is replaced (--overwrite)
  /// For a file: what bytes 4..7 of one formsim wrote hold ("ftyp": an MP4), so that an
  /// existing file is replaced only when it is one; empty: any regular file.
  std::string signature = {};
};

/// The first reason the outputs cannot be written as asked, or empty. `inputs` are the
/// files the run reads (the scenario and its profiles).
std::string checkOutputTargets(const std::vector<OutputTarget>& outputs, const std::vector<std::string>& inputs);

}  // namespace formsim::scenarios

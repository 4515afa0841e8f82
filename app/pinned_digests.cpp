#include "pinned_digests.hpp"

#include <box2d/b2_common.h>

#include <fstream>
#include <sstream>

namespace formsim::app {

std::string box2dVersion() {
#ifdef FORMSIM_BOX2D_VERSION
  // The version CMake found: Box2D 2.4.1's own b2_version still says 2.4.0.
  return FORMSIM_BOX2D_VERSION;
#else
  return std::to_string(b2_version.major) + "." + std::to_string(b2_version.minor) + "." +
         std::to_string(b2_version.revision);
#endif
}

bool readPinnedDigests(const std::string& path, PinnedDigests& out, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = "cannot read " + path;
    return false;
  }
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    std::string name, digest, extra;
    std::uint64_t seed = 0;
    if (!(fields >> name >> seed >> digest) || (fields >> extra) || digest.size() != 16 ||
        digest.find_first_not_of("0123456789abcdef") != std::string::npos) {
      error = path + ":" + std::to_string(number) + ": expected `NAME SEED DIGEST` (16 hex digits), got \"" + line + "\"";
      return false;
    }
    out[{name, seed}] = PinnedDigest{digest, number};
  }
  return true;
}

std::string pinnedDigestsText(const PinnedDigests& digests, const std::string& regenerate) {
  std::string text =
      "# Pinned digests of the recorded results (timeseries and events) of the shipped scenarios:\n"
      "# NAME SEED DIGEST per line. `formsim check --digests` fails a run whose digest differs.\n"
      "# Pinned to Box2D " + box2dVersion() + " on this platform (x86-64, IEEE doubles, no fast-math):\n"
      "# another Box2D version, compiler or platform may change them without a bug.\n"
      "# After an intended change of results, regenerate with\n"
      "#   " + regenerate + "\n";
  for (const auto& [key, pinned] : digests)
    text += key.first + " " + std::to_string(key.second) + " " + pinned.digest + "\n";
  return text;
}

}  // namespace formsim::app

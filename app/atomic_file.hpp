#pragma once
// Files that appear whole or not at all: written under a hidden temporary name beside the
// target (.NAME.partial) and renamed into place.

#include <string>

namespace formsim::app {

/// Writes `content` to `path` atomically, creating its directory. False with `error` set.
bool writeFileAtomically(const std::string& path, const std::string& content, std::string& error);

}  // namespace formsim::app

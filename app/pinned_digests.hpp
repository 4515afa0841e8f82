#pragma once
// A file of pinned result digests, one `NAME SEED DIGEST` line per scenario run, with `#`
// comments: `formsim check --digests FILE` fails a run whose digest differs from its pinned
// one, `--update-digests FILE` rewrites the file from the runs.

#include <cstdint>
#include <map>
#include <string>
#include <utility>

namespace formsim::app {

struct PinnedDigest {
  std::string digest;  ///< 16 hex digits
  int line = 0;        ///< where it is in the file
};

/// (scenario name, seed) -> digest.
using PinnedDigests = std::map<std::pair<std::string, std::uint64_t>, PinnedDigest>;

/// Reads `path`. False with `error` set (naming the line) when the file cannot be read or a
/// line is malformed.
bool readPinnedDigests(const std::string& path, PinnedDigests& out, std::string& error);

/// The file's text: a header saying what the digests are pinned to (the Box2D version this
/// program runs with) and how to regenerate them, then one line per entry, sorted.
std::string pinnedDigestsText(const PinnedDigests& digests, const std::string& regenerate);

/// "2.4.1", the Box2D this program runs with.
std::string box2dVersion();

}  // namespace formsim::app

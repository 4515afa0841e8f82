#pragma once
// How formsim writes files that must appear whole or not at all, in folders a person (or
// another user) may have planted things in: a temporary file with an unpredictable name,
// created with O_CREAT|O_EXCL|O_NOFOLLOW (never through a symlink), locked while it is
// written so that a later run can tell a dead run's leftovers from a live run's, and
// renamed over the final name when complete (a symlink there is replaced, not followed).

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace formsim::scenarios {

/// ".NAME.partial-XXXXXX" beside `target`: the names formsim's temporary files have.
inline constexpr std::string_view kPartialTag = ".partial-";

class PartialFile {
 public:
  PartialFile() = default;
  ~PartialFile();  ///< removes the temporary file unless commit() succeeded
  PartialFile(const PartialFile&) = delete;
  PartialFile& operator=(const PartialFile&) = delete;

  /// Creates DIR/.NAME.partial-XXXXXX for `target` = DIR/NAME (DIR must exist). False with
  /// `error` set.
  bool open(const std::filesystem::path& target, std::string& error);
  /// Appends `bytes` (buffered). False once any write failed (a full disk): error() says
  /// why, and nothing more is written.
  bool write(std::string_view bytes);
  /// Writes what is buffered, closes and renames over the target. False with `error`.
  bool commit(std::string& error);
  /// Closes and removes the temporary file.
  void discard();

  bool isOpen() const { return fd_ >= 0; }
  bool failed() const { return !error_.empty(); }
  const std::string& error() const { return error_; }
  const std::filesystem::path& path() const { return partial_; }

 private:
  bool flushBuffer();

  int fd_ = -1;
  std::filesystem::path target_, partial_;
  std::string buffer_;
  std::string error_;
};

/// Writes `content` to `target` whole or not at all through a PartialFile, creating the
/// directory it is in: the one way formsim writes a file. False with `error` set.
bool writeFileAtomically(const std::filesystem::path& target, std::string_view content, std::string& error);

/// Opens a file formsim adds lines to as it goes (a sweep's results.csv and accounting),
/// from its start (`truncate`) or at its end: never through a link, and only a regular
/// file. Null with `error` set. The caller fcloses it.
std::FILE* openLog(const std::filesystem::path& path, bool truncate, std::string& error);

/// Why `target` cannot be written: it exists and is a directory, a device, a FIFO or a
/// socket (which a rename would replace). Empty when it is absent, a file or a link.
std::string nonRegularTarget(const std::filesystem::path& target);

/// Removes the temporary files of runs that died in `dir` (a formsim partial that no live
/// process holds locked, and the fixed names older formsim used) and returns their paths.
/// A live run's partials are left alone.
std::vector<std::string> removeStalePartials(const std::filesystem::path& dir);

/// Bytes free for an unprivileged writer on the file system that holds `path` (or its
/// nearest existing parent); nothing when it cannot be told.
std::optional<std::uintmax_t> freeBytes(const std::filesystem::path& path);

/// `name` as one safe path component: [A-Za-z0-9._+-] kept, anything else (a slash, a
/// control character, a space) as '_', a leading '.' as '_', at most 100 bytes, never
/// empty: "../../escaped" -> "_._.._escaped".
std::string safePathComponent(std::string_view name);

}  // namespace formsim::scenarios

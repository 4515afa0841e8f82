#include <formsim/scenarios/output_files.hpp>

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace formsim::scenarios {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kBufferBytes = 1 << 16;
// The fixed temporary names of formsim before they were made unpredictable.
constexpr const char* kLegacyPartials[] = {".summary.json.partial", ".timeseries.csv.partial",
                                           ".events.jsonl.partial"};

std::string randomSuffix() {
  constexpr char kChars[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
  unsigned char bytes[6] = {};
  if (getrandom(bytes, sizeof bytes, 0) != static_cast<ssize_t>(sizeof bytes)) {
    // No entropy source: the clock and the pid still make a clash unlikely, and O_EXCL
    // makes one harmless.
    const auto mix = static_cast<unsigned long long>(::getpid()) * 2654435761ULL ^
                     static_cast<unsigned long long>(::clock());
    for (std::size_t i = 0; i < sizeof bytes; ++i) bytes[i] = static_cast<unsigned char>(mix >> (8 * i));
  }
  std::string out;
  for (const unsigned char b : bytes) out += kChars[b % (sizeof kChars - 1)];
  return out;
}

bool writeAll(int fd, const char* data, std::size_t size, std::string& error) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error = std::strerror(n < 0 ? errno : EIO);
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

bool isFormsimPartial(const std::string& name) {
  for (const char* legacy : kLegacyPartials)
    if (name == legacy) return true;
  const std::size_t tag = name.rfind(kPartialTag);
  return !name.empty() && name[0] == '.' && tag != std::string::npos && name.size() - tag - kPartialTag.size() == 6;
}

}  // namespace

std::string nonRegularTarget(const fs::path& target) {
  struct stat info{};
  if (::lstat(target.c_str(), &info) != 0) return {};  // not there: created
  const mode_t type = info.st_mode & S_IFMT;
  const char* kind = type == S_IFDIR    ? "a directory"
                     : type == S_IFCHR  ? "a character device"
                     : type == S_IFBLK  ? "a block device"
                     : type == S_IFIFO  ? "a FIFO"
                     : type == S_IFSOCK ? "a socket"
                                        : nullptr;
  if (!kind) return {};  // a regular file, or a link (replaced, never followed)
  return target.string() + " is " + kind + ", not a regular file: formsim writes only files, and replaces nothing else";
}

PartialFile::~PartialFile() { discard(); }

bool PartialFile::open(const fs::path& target, std::string& error) {
  discard();
  target_ = target;
  error_.clear();
  // Renaming over a device node (as root, /dev/null) would replace the node itself.
  if (std::string problem = nonRegularTarget(target); !problem.empty()) {
    error = std::move(problem);
    return false;
  }
  const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  for (int attempt = 0; attempt < 100; ++attempt) {
    partial_ = dir / ("." + target.filename().string() + std::string(kPartialTag) + randomSuffix());
    fd_ = ::open(partial_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd_ >= 0 || errno != EEXIST) break;
  }
  if (fd_ < 0) {
    error = "cannot create " + partial_.string() + ": " + std::strerror(errno);
    partial_.clear();
    return false;
  }
  // Held until the file is renamed or removed: a run that finds it unlocked knows its
  // writer is dead (removeStalePartials).
  ::flock(fd_, LOCK_EX | LOCK_NB);
  return true;
}

bool PartialFile::flushBuffer() {
  if (buffer_.empty() || failed()) return !failed();
  std::string why;
  if (!writeAll(fd_, buffer_.data(), buffer_.size(), why)) {
    error_ = "writing " + partial_.string() + " failed: " + why;
  }
  buffer_.clear();
  return !failed();
}

bool PartialFile::write(std::string_view bytes) {
  if (fd_ < 0 || failed()) return false;
  buffer_.append(bytes);
  return buffer_.size() < kBufferBytes || flushBuffer();
}

bool PartialFile::commit(std::string& error) {
  if (fd_ < 0) {
    error = "the file " + target_.string() + " is not open";
    return false;
  }
  flushBuffer();
  if (::close(fd_) != 0 && !failed()) error_ = "writing " + partial_.string() + " failed: " + std::strerror(errno);
  fd_ = -1;
  if (failed()) {
    error = error_;
    discard();
    return false;
  }
  if (::rename(partial_.c_str(), target_.c_str()) != 0) {
    error = "cannot move " + partial_.string() + " to " + target_.string() + ": " + std::strerror(errno);
    discard();
    return false;
  }
  partial_.clear();
  return true;
}

void PartialFile::discard() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  buffer_.clear();
  if (!partial_.empty()) ::unlink(partial_.c_str());
  partial_.clear();
}

std::vector<std::string> removeStalePartials(const fs::path& dir) {
  std::vector<std::string> removed;
  DIR* listing = ::opendir(dir.c_str());
  if (!listing) return removed;
  while (const dirent* entry = ::readdir(listing)) {
    const std::string name = entry->d_name;
    if (!isFormsimPartial(name)) continue;
    const fs::path path = dir / name;
    const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    // A symlink under a partial's name was planted; removing it removes only the link.
    const bool planted = fd < 0 && errno == ELOOP;
    const bool dead = fd >= 0 && ::flock(fd, LOCK_EX | LOCK_NB) == 0;
    if ((planted || dead) && ::unlink(path.c_str()) == 0) removed.push_back(path.string());
    if (fd >= 0) ::close(fd);
  }
  ::closedir(listing);
  return removed;
}

std::optional<std::uintmax_t> freeBytes(const fs::path& path) {
  fs::path probe = path.empty() ? fs::path(".") : path;
  std::error_code ec;
  while (!fs::exists(probe, ec) && probe.has_parent_path() && probe != probe.parent_path()) probe = probe.parent_path();
  struct statvfs st {};
  // A file system of no blocks (/proc, /sys) has no free space to tell: its writes fail,
  // and say why, on their own.
  if (::statvfs(probe.c_str(), &st) != 0 || st.f_blocks == 0) return std::nullopt;
  return static_cast<std::uintmax_t>(st.f_bavail) * st.f_frsize;
}

std::string safePathComponent(std::string_view name) {
  std::string out;
  for (const char c : name.substr(0, 100)) {
    const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                      c == '_' || c == '-' || c == '+';
    out += safe ? c : '_';
  }
  if (out.empty()) return "_";
  if (out[0] == '.') out[0] = '_';  // no hidden files, no "." or ".."
  return out;
}

bool writeFileAtomically(const fs::path& target, std::string_view content, std::string& error) {
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  PartialFile file;
  if (!file.open(target, error)) return false;
  file.write(content);
  return file.commit(error);
}

std::FILE* openLog(const fs::path& path, bool truncate, std::string& error) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_NOFOLLOW | O_CLOEXEC | (truncate ? O_TRUNC : O_APPEND), 0644);
  struct stat info{};
  if (fd < 0 || ::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    error = "cannot write " + path.string() + ": " +
            (fd < 0 ? std::strerror(errno) : "it is not a regular file");
    if (fd >= 0) ::close(fd);
    return nullptr;
  }
  std::FILE* file = ::fdopen(fd, "ab");
  if (!file) {
    error = "cannot write " + path.string() + ": " + std::strerror(errno);
    ::close(fd);
  }
  return file;
}

}  // namespace formsim::scenarios

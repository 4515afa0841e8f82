#include "atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace formsim::app {

bool writeFileAtomically(const std::string& path, const std::string& content, std::string& error) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  std::string hidden = ".";  // (built in steps: GCC 12 warns falsely about "." + string)
  hidden += target.filename().string();
  hidden += ".partial";
  const fs::path partial = target.parent_path() / hidden;
  std::FILE* file = std::fopen(partial.c_str(), "wb");
  if (!file) {
    error = "cannot write " + partial.string() + ": " + std::strerror(errno);
    return false;
  }
  const bool written = std::fwrite(content.data(), 1, content.size(), file) == content.size();
  const bool flushed = std::fflush(file) == 0;
  const bool closed = std::fclose(file) == 0;
  if (!written || !flushed || !closed) {
    error = "writing " + partial.string() + " failed: " + std::strerror(errno);
    fs::remove(partial, ec);
    return false;
  }
  fs::rename(partial, target, ec);
  if (ec) {
    error = "cannot move " + partial.string() + " to " + path + ": " + ec.message();
    fs::remove(partial, ec);
    return false;
  }
  return true;
}

}  // namespace formsim::app

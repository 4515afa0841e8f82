#include <formsim/scenarios/output_targets.hpp>

#include <formsim/scenarios/output_files.hpp>

#include <sys/stat.h>

#include <fstream>

namespace formsim::scenarios {

namespace fs = std::filesystem;

namespace {

// The path as the file system resolves it, for comparing two spellings of one place.
fs::path resolved(const fs::path& path) {
  std::error_code ec;
  fs::path out = fs::weakly_canonical(fs::absolute(path, ec), ec);
  return ec ? path.lexically_normal() : out;
}

// `inner` is `outer` or lies somewhere below it.
bool within(const fs::path& inner, const fs::path& outer) {
  auto o = outer.begin(), i = inner.begin();
  for (; o != outer.end() && !o->empty(); ++o, ++i) {
    if (i == inner.end() || *i != *o) return false;
  }
  return true;
}

bool sameFile(const fs::path& a, const fs::path& b) {
  struct stat sa{}, sb{};
  return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

std::string named(const OutputTarget& t) { return t.flag + " " + t.path.string(); }

// What is there now, and whether this output may replace it.
std::string checkExisting(const OutputTarget& t) {
  struct stat info{};
  if (::lstat(t.path.c_str(), &info) != 0) return {};
  if (!t.folder) {
    if (std::string problem = nonRegularTarget(t.path); !problem.empty()) return t.flag + ": " + problem;
    if (t.replaces && !t.signature.empty() && !S_ISLNK(info.st_mode)) {
      char head[8] = {};
      std::ifstream in(t.path, std::ios::binary);
      in.read(head, sizeof head);
      if (in.gcount() < 8 || std::string_view(head + 4, 4) != t.signature) {
        return named(t) + " is not a file formsim wrote (no " + t.signature +
               " header): --overwrite replaces only those";
      }
    }
    return {};
  }
  if (!S_ISDIR(info.st_mode)) return named(t) + " exists and is not a folder: formsim replaces only a frames folder it wrote";
  std::error_code ec;
  if (t.replaces && !fs::exists(t.path / kFramesMarker, ec)) {
    return named(t) + " is not a frames folder formsim wrote (it holds no " + std::string(kFramesMarker) +
           "): --overwrite replaces only those";
  }
  return {};
}

}  // namespace

std::string checkOutputTargets(const std::vector<OutputTarget>& outputs, const std::vector<std::string>& inputs) {
  for (std::size_t a = 0; a < outputs.size(); ++a) {
    const OutputTarget& t = outputs[a];
    const fs::path here = resolved(t.path);
    for (const std::string& input : inputs) {
      if (sameFile(t.path, input) || (t.folder && within(resolved(input), here))) {
        return named(t) + (t.folder ? " holds " : " is ") + input + ", an input of the run: it would be destroyed";
      }
    }
    if (std::string problem = checkExisting(t); !problem.empty()) return problem;
    for (std::size_t b = 0; b < outputs.size(); ++b) {
      if (a == b) continue;
      const fs::path there = resolved(outputs[b].path);
      if (here == there) return named(t) + " is also " + outputs[b].flag + ": each output needs its own place";
      if (t.folder && within(there, here)) {
        return named(t) + " holds " + named(outputs[b]) + ": replacing the one would destroy the other";
      }
    }
  }
  return {};
}

}  // namespace formsim::scenarios

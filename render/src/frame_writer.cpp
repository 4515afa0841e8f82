#include <formsim/render/frame_writer.hpp>

#include <formsim/scenarios/output_files.hpp>
#include <formsim/scenarios/output_targets.hpp>

#include "partial_lock.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <random>

#include <sys/stat.h>

namespace formsim::render {
namespace {

std::string frameName(std::int64_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06lld.png", static_cast<long long>(index));
  return name;
}

bool writeBytes(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes,
                std::string& error) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) {
    error = "cannot create " + path.string() + ": " + std::strerror(errno);
    return false;
  }
  const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  const int savedErrno = errno;
  if (std::fclose(f) != 0 || !ok) {
    error = "cannot write " + path.string() + ": " + std::strerror(ok ? errno : savedErrno);
    return false;
  }
  return true;
}

}  // namespace

std::filesystem::path makeTempDirectory(const std::filesystem::path& target, const std::string& tag,
                                        std::string& error) {
  // Not mkdtemp: it makes the folder 0700 whatever the umask, and this folder becomes the
  // frames folder by rename. mkdir gives it 0777 less the umask, as every other output.
  std::random_device entropy;
  for (int attempt = 0; attempt < 100; ++attempt) {
    char suffix[16];
    std::snprintf(suffix, sizeof suffix, "%06x", static_cast<unsigned>(entropy()) & 0xffffffu);
    const std::string path = target.string() + tag + suffix;
    if (mkdir(path.c_str(), 0777) == 0) return path;
    if (errno != EEXIST) break;
  }
  error = "cannot create a directory next to " + target.string() + ": " + std::strerror(errno);
  return {};
}

FrameWriter::~FrameWriter() { abort(); }

bool FrameWriter::open(const FrameWriterSettings& settings, std::string& error) {
  if (isOpen()) {
    error = "the frame writer is already open";
    return false;
  }
  settings_ = settings;
  std::filesystem::path dir = settings.dir;
  while (!dir.empty() && !dir.has_filename()) {
    dir = dir.parent_path();  // "out/frames/" -> "out/frames"
  }
  if (dir.empty()) {
    error = "no frames directory was given";
    return false;
  }
  settings_.dir = dir;
  std::error_code ec;
  if (std::filesystem::exists(dir, ec) && !settings.overwrite) {
    error = "frames directory " + dir.string() +
            " already exists (choose another or allow overwriting)";
    return false;
  }
  // Overwriting replaces a folder whole: only one that formsim wrote (its marker inside).
  if (std::string problem = scenarios::checkOutputTargets({{dir, "frames directory", true, settings.overwrite}}, {});
      !problem.empty()) {
    error = problem;
    return false;
  }
  if (const auto parent = dir.parent_path(); !parent.empty()) {
    std::filesystem::create_directories(parent, ec);
    if (ec) {
      error = "cannot create " + parent.string() + ": " + ec.message();
      return false;
    }
  }
  // Frames of killed runs into the same DIR (and their moved-aside old sets) go first.
  const std::string name = dir.filename().string();
  removedStale_ = removeStalePartials(dir.parent_path(), [&](const std::string& entry) {
    return matchesPartialName(entry, name + ".partial-", "") || matchesPartialName(entry, name + ".old-", "");
  });
  partial_ = makeTempDirectory(dir, ".partial-", error);
  if (partial_.empty()) {
    return false;
  }
  partialLock_ = lockPartial(partial_);  // held while this writer lives

  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const int workers = settings.workers > 0 ? settings.workers : static_cast<int>(hardware);
  depth_ = static_cast<std::size_t>(settings.queueDepth > 0 ? settings.queueDepth : 2 * workers);
  closing_ = false;
  failure_.clear();
  nextIndex_ = 0;
  queue_.clear();
  for (int i = 0; i < workers; ++i) {
    workers_.emplace_back(&FrameWriter::work, this);
  }
  return true;
}

std::shared_ptr<Image> FrameWriter::takeBuffer(int width, int height) {
  {
    // A written frame that only this writer still holds can be drawn over.
    std::lock_guard lock(mutex_);
    for (auto it = written_.begin(); it != written_.end(); ++it) {
      if (it->use_count() != 1) {
        continue;
      }
      auto image = std::const_pointer_cast<Image>(std::move(*it));
      written_.erase(it);
      image->resize(width, height);
      return image;
    }
  }
  auto image = std::make_shared<Image>();
  image->resize(width, height);
  return image;
}

bool FrameWriter::push(std::shared_ptr<const Image> frame, int copies, std::string& error) {
  std::unique_lock lock(mutex_);
  if (!failure_.empty() || !isOpen()) {
    error = failure_.empty() ? "the frame writer is not open" : failure_;
    return false;
  }
  if (copies <= 0) {
    return true;
  }
  if (!frame || frame->rgba.size() < static_cast<std::size_t>(frame->width) * frame->height * 4) {
    error = "frame buffer does not match its size";
    return false;
  }
  hasRoom_.wait(lock, [&] { return queue_.size() < depth_ || !failure_.empty(); });
  if (!failure_.empty()) {
    error = failure_;
    return false;
  }
  queue_.push_back(Job{nextIndex_, copies, std::move(frame)});
  nextIndex_ += copies;
  hasJob_.notify_one();
  return true;
}

void FrameWriter::work() {
  std::vector<std::uint8_t> bytes;
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      hasJob_.wait(lock, [&] { return !queue_.empty() || closing_; });
      if (queue_.empty()) {
        return;
      }
      job = std::move(queue_.front());
      queue_.pop_front();
      hasRoom_.notify_one();
      if (!failure_.empty()) {
        continue;  // a frame already failed: the set is lost, drain quickly
      }
    }
    std::string error;
    bool ok = encodePng(job.frame->rgba, job.frame->width, job.frame->height, settings_.png, bytes,
                        error);
    for (int k = 0; ok && k < job.copies; ++k) {
      ok = writeBytes(partial_ / frameName(job.index + k), bytes, error);
    }
    std::lock_guard lock(mutex_);
    if (!ok && failure_.empty()) {
      failure_ = error;
      hasRoom_.notify_all();
    }
    if (written_.size() < depth_ + workers_.size()) {
      written_.push_back(std::move(job.frame));
    }
  }
}

void FrameWriter::stopWorkers(bool discard) {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
    if (discard) {
      queue_.clear();
    }
  }
  hasJob_.notify_all();
  hasRoom_.notify_all();
  for (auto& w : workers_) {
    w.join();
  }
  workers_.clear();
}

bool FrameWriter::finish(std::string& error) {
  if (!isOpen()) {
    error = "the frame writer is not open";
    return false;
  }
  stopWorkers(false);
  if (!failure_.empty()) {
    error = failure_;
    std::error_code ec;
    std::filesystem::remove_all(partial_, ec);
    return false;
  }
  // The marker says that formsim wrote this folder, so that --overwrite may replace it.
  std::string markerError;
  if (!scenarios::writeFileAtomically(partial_ / scenarios::kFramesMarker, "frames written by formsim\n", markerError)) {
    error = markerError;
    std::error_code ec;
    std::filesystem::remove_all(partial_, ec);
    return false;
  }
  // With overwrite, the old frames are moved aside first and deleted only once the new
  // ones are in place, so DIR always holds one complete set.
  std::error_code ec;
  std::filesystem::path old;
  if (std::filesystem::exists(settings_.dir, ec)) {
    if (!settings_.overwrite) {
      error = "frames directory " + settings_.dir.string() +
              " appeared while writing; frames discarded";
      std::filesystem::remove_all(partial_, ec);
      return false;
    }
    old = makeTempDirectory(settings_.dir, ".old-", error);
    if (old.empty()) {
      return false;
    }
    std::filesystem::remove(old, ec);
    std::filesystem::rename(settings_.dir, old, ec);
    if (ec) {
      error = "cannot move the old " + settings_.dir.string() + " aside: " + ec.message();
      std::filesystem::remove_all(partial_, ec);
      return false;
    }
  }
  std::filesystem::rename(partial_, settings_.dir, ec);
  if (ec) {
    error = "cannot rename " + partial_.string() + " to " + settings_.dir.string() + ": " +
            ec.message();
    if (!old.empty()) {
      std::filesystem::rename(old, settings_.dir, ec);
    }
    return false;
  }
  if (!old.empty()) {
    std::filesystem::remove_all(old, ec);
  }
  partial_.clear();
  releaseLock();
  return true;
}

void FrameWriter::releaseLock() {
  if (partialLock_ >= 0) ::close(partialLock_);
  partialLock_ = -1;
}

void FrameWriter::abort() {
  if (isOpen()) {
    stopWorkers(true);
  }
  if (!partial_.empty()) {
    std::error_code ec;
    std::filesystem::remove_all(partial_, ec);
    partial_.clear();
  }
  releaseLock();
}

}  // namespace formsim::render

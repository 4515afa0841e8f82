#pragma once
// An OpenGL 3.3 core context with no display and no GPU: Mesa's OSMesa (llvmpipe)
// renders into a buffer in memory. It owns the GL state; drawing is done by whoever
// resolves GL functions through procAddress (SceneDrawer, the figure).

#include <formsim/render/gl_loader.hpp>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace formsim::render {

class OffscreenContext {
 public:
  OffscreenContext() = default;
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  /// Creates the context with a width x height RGBA8 colour buffer and makes it current
  /// on this thread. False with a message if OSMesa cannot give GL 3.3 core. The first
  /// call also tells glibc's malloc to keep freed memory in the heap (mallopt
  /// M_MMAP_THRESHOLD 32 MiB, M_TRIM_THRESHOLD 512 MiB): llvmpipe frees and reallocates
  /// its scene memory every frame, and the page faults cost a third of the frame.
  bool create(int width, int height, std::string& error);
  /// Makes the context current on the calling thread (a context is current on one
  /// thread at a time).
  bool makeCurrent();
  /// Changes the buffer size; the context and its GL objects stay.
  bool resize(int width, int height, std::string& error);
  /// Renders into `rgba` (width*height*4 bytes, owned by the caller, alive until the
  /// next setTarget) instead of the context's own buffer, so that a finished frame is
  /// already where it is going; nullptr goes back to the own buffer.
  bool setTarget(std::uint8_t* rgba);

  /// Waits for GL to finish and returns the frame: RGBA8, top row first, width*4 bytes
  /// a row. Valid until the next draw or resize.
  std::span<const std::uint8_t> finishFrame();

  int width() const { return width_; }
  int height() const { return height_; }
  /// "Mesa ... llvmpipe ..." and the GL version, for logs.
  std::string description() const;

  /// The OSMesa GL function resolver, as a GlProcLoader.
  static void* procAddress(const char* name);

 private:
  void* context_ = nullptr;  // OSMesaContext, kept opaque so that callers need no OSMesa header
  std::vector<std::uint8_t> buffer_;
  std::uint8_t* target_ = nullptr;  // caller's buffer, or nullptr for buffer_
  int width_ = 0, height_ = 0;
};

}  // namespace formsim::render

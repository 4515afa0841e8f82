#include <formsim/render/offscreen_context.hpp>

#include <GL/osmesa.h>
#include <dlfcn.h>
#include <malloc.h>

#include <cstdlib>
#include <thread>

#if defined(__SANITIZE_ADDRESS__)
// Mesa keeps OSMesa's framebuffers in a process-wide list that it never frees, so every
// program that renders off screen "leaks" them at exit. Weak, so that a program with
// its own suppressions keeps them.
extern "C" __attribute__((weak)) const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\n";
}
#endif

namespace formsim::render {
namespace {

using GetStringFn = const unsigned char* (*)(unsigned);
using FinishFn = void (*)();

// OSMesa is opened when the first context is made, not linked: it pulls in LLVM, whose
// relocation costs about 80 ms at every start of the program, also for the many runs that
// draw nothing (formsim run without --frames, check, sweep).
struct OsMesa {
  decltype(&::OSMesaCreateContextAttribs) createContextAttribs = nullptr;
  decltype(&::OSMesaDestroyContext) destroyContext = nullptr;
  decltype(&::OSMesaMakeCurrent) makeCurrent = nullptr;
  decltype(&::OSMesaGetCurrentContext) getCurrentContext = nullptr;
  decltype(&::OSMesaGetColorBuffer) getColorBuffer = nullptr;
  decltype(&::OSMesaPixelStore) pixelStore = nullptr;
  decltype(&::OSMesaGetProcAddress) getProcAddress = nullptr;
  std::string error;  ///< why it could not be opened; empty when it was

  bool loaded() const { return error.empty(); }
};

template <typename Fn>
bool bind(void* library, const char* name, Fn& out) {
  out = reinterpret_cast<Fn>(dlsym(library, name));
  return out != nullptr;
}

const OsMesa& osMesa() {
  static const OsMesa lib = [] {
    OsMesa l;
    // Frames are encoded on worker threads, one per hardware thread. On a machine with
    // few cores, llvmpipe's own rasteriser threads compete with them: measured on 2 cores,
    // rasterising in the drawing thread took frames to PNG from 103 to 113-116 frames/s.
    // With more cores its threads pay for themselves. A value the user set is kept.
    if (std::thread::hardware_concurrency() < 4) setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
    void* library = nullptr;
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so"}) {
      library = dlopen(name, RTLD_NOW | RTLD_LOCAL);
      if (library != nullptr) break;
    }
    if (library == nullptr) {
      const char* why = dlerror();
      l.error = std::string("cannot load OSMesa (Debian package libosmesa6): ") +
                (why != nullptr ? why : "not found");
      return l;
    }
    if (!bind(library, "OSMesaCreateContextAttribs", l.createContextAttribs) ||
        !bind(library, "OSMesaDestroyContext", l.destroyContext) ||
        !bind(library, "OSMesaMakeCurrent", l.makeCurrent) ||
        !bind(library, "OSMesaGetCurrentContext", l.getCurrentContext) ||
        !bind(library, "OSMesaGetColorBuffer", l.getColorBuffer) ||
        !bind(library, "OSMesaPixelStore", l.pixelStore) ||
        !bind(library, "OSMesaGetProcAddress", l.getProcAddress)) {
      l.error = "the OSMesa library found lacks the OSMesa 11.2 functions";
    }
    return l;  // the library stays open for the life of the process
  }();
  return lib;
}

std::string glString(unsigned name) {
  auto fn = reinterpret_cast<GetStringFn>(osMesa().getProcAddress("glGetString"));
  const unsigned char* s = fn != nullptr ? fn(name) : nullptr;
  return s != nullptr ? reinterpret_cast<const char*>(s) : "?";
}

}  // namespace

OffscreenContext::~OffscreenContext() {
  if (context_ != nullptr) {
    osMesa().destroyContext(static_cast<OSMesaContext>(context_));
  }
}

void* OffscreenContext::procAddress(const char* name) {
  const OsMesa& lib = osMesa();
  return lib.loaded() ? reinterpret_cast<void*>(lib.getProcAddress(name)) : nullptr;
}

bool OffscreenContext::create(int width, int height, std::string& error) {
  if (context_ != nullptr) {
    return resize(width, height, error);
  }
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         0,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  // llvmpipe allocates and frees tens of megabytes of scene memory every frame; with
  // glibc's defaults that memory goes back to the kernel each time and is faulted in
  // again, which costs about a third of a 1280x720 frame. Keep it in the heap instead.
  static const bool heapKept = [] {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
    return true;
  }();
  (void)heapKept;
  const OsMesa& lib = osMesa();
  if (!lib.loaded()) {
    error = lib.error;
    return false;
  }
  OSMesaContext ctx = lib.createContextAttribs(attribs, nullptr);
  if (ctx == nullptr) {
    error =
        "OSMesa could not create an OpenGL 3.3 core context (Mesa with llvmpipe, libosmesa6, is "
        "needed)";
    return false;
  }
  context_ = ctx;
  return resize(width, height, error);
}

bool OffscreenContext::resize(int width, int height, std::string& error) {
  if (context_ == nullptr) {
    error = "the off-screen context was not created";
    return false;
  }
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384) {
    error = "frame size " + std::to_string(width) + "x" + std::to_string(height) +
            " is out of range (1..16384)";
    return false;
  }
  buffer_.assign(static_cast<std::size_t>(width) * height * 4, 0);
  target_ = nullptr;
  width_ = width;
  height_ = height;
  if (!makeCurrent()) {
    error = "OSMesaMakeCurrent failed for a " + std::to_string(width) + "x" +
            std::to_string(height) + " buffer";
    return false;
  }
  return true;
}

bool OffscreenContext::setTarget(std::uint8_t* rgba) {
  target_ = rgba;
  return makeCurrent();
}

bool OffscreenContext::makeCurrent() {
  if (context_ == nullptr) {
    return false;
  }
  std::uint8_t* pixels = target_ != nullptr ? target_ : buffer_.data();
  const OsMesa& lib = osMesa();
  if (lib.getCurrentContext() == context_) {
    // Already current on this buffer: nothing to do (a rebind costs a framebuffer lookup).
    void* current = nullptr;
    GLint w = 0, h = 0, format = 0;
    if (lib.getColorBuffer(static_cast<OSMesaContext>(context_), &w, &h, &format, &current) !=
            0 &&
        current == pixels && w == width_ && h == height_) {
      return true;
    }
  }
  if (lib.makeCurrent(static_cast<OSMesaContext>(context_), pixels, GL_UNSIGNED_BYTE, width_,
                      height_) == 0) {
    return false;
  }
  // Row 0 of the buffer is the top of the image, as image files want it.
  lib.pixelStore(OSMESA_Y_UP, 0);
  return true;
}

std::span<const std::uint8_t> OffscreenContext::finishFrame() {
  // glFinish makes OSMesa copy the rendered image into our buffer.
  if (auto finish = reinterpret_cast<FinishFn>(osMesa().getProcAddress("glFinish"));
      finish != nullptr) {
    finish();
  }
  if (target_ != nullptr) {
    return {target_, static_cast<std::size_t>(width_) * height_ * 4};
  }
  return buffer_;
}

std::string OffscreenContext::description() const {
  if (context_ == nullptr) {
    return "no context";
  }
  return glString(0x1F01 /* GL_RENDERER */) + ", OpenGL " + glString(0x1F02 /* GL_VERSION */);
}

}  // namespace formsim::render

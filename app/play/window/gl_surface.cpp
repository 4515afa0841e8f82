#include "window/gl_surface.hpp"

#include <GL/glcorearb.h>

#include <cstring>
#include <vector>

namespace formsim::play {

#define FORMSIM_PLAY_GL(X)                                     \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                 \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)           \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                 \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer) \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)   \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)               \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)         \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)               \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)         \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)                 \
  X(PFNGLREADPIXELSPROC, ReadPixels)                           \
  X(PFNGLREADBUFFERPROC, ReadBuffer)                           \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                         \
  X(PFNGLFINISHPROC, Finish)                                   \
  X(PFNGLVIEWPORTPROC, Viewport)                               \
  X(PFNGLCLEARCOLORPROC, ClearColor)                           \
  X(PFNGLCLEARPROC, Clear)                                     \
  X(PFNGLDISABLEPROC, Disable)                                 \
  X(PFNGLENABLEPROC, Enable)                                   \
  X(PFNGLSCISSORPROC, Scissor)

struct SceneSurface::Gl {
#define FORMSIM_PLAY_GL_DECLARE(type, name) type name = nullptr;
  FORMSIM_PLAY_GL(FORMSIM_PLAY_GL_DECLARE)
#undef FORMSIM_PLAY_GL_DECLARE
};

SceneSurface::SceneSurface() = default;
SceneSurface::~SceneSurface() { delete gl_; }

bool SceneSurface::init(render::GlProcLoader loader, std::string& error) {
  auto* gl = new Gl;
  std::string missing;
#define FORMSIM_PLAY_GL_LOAD(type, name)                 \
  gl->name = reinterpret_cast<type>(loader("gl" #name)); \
  if (gl->name == nullptr) missing += std::string(" gl") + #name;
  FORMSIM_PLAY_GL(FORMSIM_PLAY_GL_LOAD)
#undef FORMSIM_PLAY_GL_LOAD
  if (!missing.empty()) {
    delete gl;
    error = "the window's OpenGL lacks" + missing;
    return false;
  }
  delete gl_;
  gl_ = gl;
  gl_->GenFramebuffers(1, &framebuffer_);
  gl_->GenRenderbuffers(1, &colour_);
  return true;
}

bool SceneSurface::resize(int width, int height, std::string& error) {
  if (width == width_ && height == height_) return true;
  gl_->BindRenderbuffer(GL_RENDERBUFFER, colour_);
  gl_->RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  gl_->BindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  gl_->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
  const GLenum status = gl_->CheckFramebufferStatus(GL_FRAMEBUFFER);
  gl_->BindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    error = "the scene framebuffer is incomplete at " + std::to_string(width) + "x" +
            std::to_string(height);
    return false;
  }
  width_ = width;
  height_ = height;
  return true;
}

void SceneSurface::bind() { gl_->BindFramebuffer(GL_FRAMEBUFFER, framebuffer_); }

void SceneSurface::blitToWindow(int x, int y) {
  gl_->BindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  gl_->BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  gl_->BlitFramebuffer(0, 0, width_, height_, x, y, x + width_, y + height_, GL_COLOR_BUFFER_BIT,
                       GL_NEAREST);
  gl_->BindFramebuffer(GL_FRAMEBUFFER, 0);
}

void SceneSurface::clearWindow(int width, int height, float r, float g, float b) {
  gl_->BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl_->Viewport(0, 0, width, height);
  gl_->Disable(GL_SCISSOR_TEST);
  gl_->ClearColor(r, g, b, 1.0f);
  gl_->Clear(GL_COLOR_BUFFER_BIT);
}

void SceneSurface::clearWindowRect(int x, int y, int width, int height, float r, float g, float b) {
  gl_->BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl_->Enable(GL_SCISSOR_TEST);
  gl_->Scissor(x, y, width, height);
  gl_->ClearColor(r, g, b, 1.0f);
  gl_->Clear(GL_COLOR_BUFFER_BIT);
  gl_->Disable(GL_SCISSOR_TEST);
}

void SceneSurface::bindWindow() { gl_->BindFramebuffer(GL_FRAMEBUFFER, 0); }

namespace {

// GL rows run bottom up; images top down.
void flipRows(render::Image& image) {
  const std::size_t row = static_cast<std::size_t>(image.width) * 4;
  std::vector<std::uint8_t> swap(row);
  for (int y = 0; y < image.height / 2; ++y) {
    std::uint8_t* a = image.rgba.data() + static_cast<std::size_t>(y) * row;
    std::uint8_t* b = image.rgba.data() + static_cast<std::size_t>(image.height - 1 - y) * row;
    std::memcpy(swap.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, swap.data(), row);
  }
}

}  // namespace

void SceneSurface::read(render::Image& image) {
  image.resize(width_, height_);
  gl_->BindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  gl_->ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl_->PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_->ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  gl_->BindFramebuffer(GL_FRAMEBUFFER, 0);
  flipRows(image);
}

void SceneSurface::readWindow(int width, int height, render::Image& image) {
  image.resize(width, height);
  gl_->BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  gl_->ReadBuffer(GL_BACK);
  gl_->PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_->ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  flipRows(image);
  // The window is opaque; a GL alpha left below 1 by blending must not show in a PNG.
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
}

void SceneSurface::finish() { gl_->Finish(); }

void SceneSurface::release() {
  if (!gl_) return;
  if (framebuffer_) gl_->DeleteFramebuffers(1, &framebuffer_);
  if (colour_) gl_->DeleteRenderbuffers(1, &colour_);
  framebuffer_ = colour_ = 0;
  width_ = height_ = 0;
}

}  // namespace formsim::play

#pragma once
// The few GL objects the play window owns itself, in the window's own context: an
// off-screen framebuffer that the scene drawer draws the team view into (the drawer
// always draws at the origin of the bound framebuffer), blitted next to the side panel;
// and reading pixels back, for screenshots and recordings.

#include <formsim/render/gl_loader.hpp>
#include <formsim/render/image.hpp>

#include <string>

namespace formsim::play {

class SceneSurface {
 public:
  SceneSurface();
  ~SceneSurface();
  SceneSurface(const SceneSurface&) = delete;
  SceneSurface& operator=(const SceneSurface&) = delete;

  /// Resolves the GL functions; the window's context must be current.
  bool init(render::GlProcLoader loader, std::string& error);
  /// Makes the colour buffer width x height px (kept when the size is the same).
  bool resize(int width, int height, std::string& error);
  /// Binds it for drawing.
  void bind();
  /// Copies it to the default framebuffer with its bottom-left corner at (x, y) (GL pixels,
  /// from the bottom), and binds the default framebuffer.
  void blitToWindow(int x, int y);
  /// Clears the whole default framebuffer, width x height, to a colour.
  void clearWindow(int width, int height, float r, float g, float b);
  /// Clears a rectangle of the default framebuffer (GL pixels, from the bottom left).
  void clearWindowRect(int x, int y, int width, int height, float r, float g, float b);
  /// Binds the default framebuffer for drawing.
  void bindWindow();
  /// Reads this surface into `image` (top row first).
  void read(render::Image& image);
  /// Reads the default framebuffer's back buffer, width x height from the origin.
  void readWindow(int width, int height, render::Image& image);
  /// Waits for GL to finish (for timing phases).
  void finish();
  /// Frees the GL objects; call with the context current.
  void release();

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  struct Gl;
  Gl* gl_ = nullptr;
  unsigned framebuffer_ = 0, colour_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace formsim::play

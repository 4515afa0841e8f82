#pragma once
// How the renderer finds OpenGL functions. The drawer never links a GL library itself:
// it asks the context that owns the GL state (OSMesa off screen, GLFW on screen) for
// each entry point, so one process can use both without their symbols clashing.

namespace formsim::render {

/// Returns the address of the GL function `name` in the current context's library, or
/// nullptr. OffscreenContext::procAddress and glfwGetProcAddress both fit.
using GlProcLoader = void* (*)(const char* name);

}  // namespace formsim::render

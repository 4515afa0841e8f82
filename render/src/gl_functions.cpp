#include "gl_functions.hpp"

namespace formsim::render {

bool GlFunctions::load(GlProcLoader loader, std::string& error) {
  if (loader == nullptr) {
    error = "no OpenGL function loader was given";
    return false;
  }
  std::string missing;
#define FORMSIM_GL_LOAD(type, name)                  \
  name = reinterpret_cast<type>(loader("gl" #name)); \
  if (name == nullptr) missing += (missing.empty() ? "gl" : ", gl") + std::string(#name);
  FORMSIM_GL_FUNCTIONS(FORMSIM_GL_LOAD)
#undef FORMSIM_GL_LOAD
  if (!missing.empty()) {
    error = "the OpenGL library lacks " + missing + " (OpenGL 3.3 core is required)";
    return false;
  }
  return true;
}

}  // namespace formsim::render

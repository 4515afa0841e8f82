#include "canvas_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace formsim::render {
namespace {

// Each kind passes on only what its fragment shader reads: llvmpipe pays for every value
// handed to the fragment shader, at every pixel.
constexpr const char* kVertexShader = R"(
layout(location = 0) in vec2 position;
layout(location = 1) in vec2 localIn;
layout(location = 2) in vec4 shapeIn;
layout(location = 3) in vec4 fillIn;
layout(location = 4) in vec4 auxIn;
uniform vec2 viewport;  // px
flat out vec4 fill;
#if KIND != 0
out vec2 local;
#endif
#if KIND >= 1 && KIND <= 3
flat out vec4 shape;
#endif
#if KIND == 2
flat out vec3 dash;
#endif
void main() {
  gl_Position = vec4(2.0 * position.x / viewport.x - 1.0, 1.0 - 2.0 * position.y / viewport.y, 0.0, 1.0);
  fill = vec4(fillIn.rgb * fillIn.a, fillIn.a);  // premultiplied from here on
#if KIND != 0
  local = localIn;
#endif
#if KIND >= 1 && KIND <= 3
  // A ring width of 0 means a filled shape: a ring too wide to have a hole.
  shape = vec4(shapeIn.xyz, shapeIn.w > 0.0 ? shapeIn.w : 1e9);
#endif
#if KIND == 2
  dash = auxIn.xyz;
#endif
}
)";

constexpr const char* kFragmentShader = R"(
flat in vec4 fill;
#if KIND != 0
in vec2 local;
#endif
#if KIND >= 1 && KIND <= 3
flat in vec4 shape;
#endif
#if KIND == 2
flat in vec3 dash;
#endif
uniform sampler2D atlas;
uniform vec2 atlasScale;  // 1 / atlas size in texels
out vec4 color;

float boxDistance(vec2 p, vec2 ext, float r) {
  vec2 q = abs(p) - ext + r;
  return length(max(q, 0.0)) + min(max(q.x, q.y), 0.0) - r;
}

// Coverage from the signed distance (negative inside): a one-pixel ramp across the edge.
float coverage(float d) { return clamp(0.5 - d, 0.0, 1.0); }

void main() {
#if KIND == 0
  // Pixel rectangle: whole pixels, nothing to shade.
  color = fill;
#elif KIND == 1
  // Rounded box; discs and round-capped strokes are rounded boxes whose radius is half
  // their size, and a ring keeps only the band of width shape.w inside the edge.
  float d = boxDistance(local, shape.xy, shape.z);
  color = fill * coverage(max(d, -d - shape.w));
#elif KIND == 2
  // A stroke cut into dashes with round ends.
  float d = boxDistance(local, shape.xy, shape.z);
  float hw = shape.y;
  float period = dash.x + dash.y;
  float core = max(dash.x - 2.0 * hw, 0.0);
  float s = mod(local.x + dash.z - hw, period);
  float along = s <= core ? 0.0 : min(s - core, period - s);
  color = fill * coverage(max(d, length(vec2(along, local.y)) - hw));
#elif KIND == 3
  // Isosceles triangle, tip at (+ext.x, 0), base at x = -ext.x (Inigo Quilez's exact
  // distance, with the apex moved to the origin and the axis turned to +y).
  vec2 ext = shape.xy;
  vec2 p = vec2(abs(local.y), ext.x - local.x);
  vec2 q = vec2(ext.y, 2.0 * ext.x);
  vec2 a = p - q * clamp(dot(p, q) / dot(q, q), 0.0, 1.0);
  vec2 b = p - q * vec2(clamp(p.x / q.x, 0.0, 1.0), 1.0);
  vec2 d = min(vec2(dot(a, a), -(p.x * q.y - p.y * q.x)), vec2(dot(b, b), -(p.y - q.y)));
  color = fill * coverage(-sqrt(d.x) * sign(d.y));
#else
  // Glyph: local is the atlas texel position.
  color = fill * texture(atlas, local * atlasScale).r;
#endif
}
)";

GLuint compile(const GlFunctions& gl, GLenum type, int kind, const char* body, std::string& error) {
  const std::string header = "#version 330 core\n#define KIND " + std::to_string(kind) + "\n";
  const char* sources[2] = {header.c_str(), body};
  const GLuint shader = gl.CreateShader(type);
  gl.ShaderSource(shader, 2, sources, nullptr);
  gl.CompileShader(shader);
  GLint ok = 0;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == 0) {
    char log[2048] = {};
    gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
    error = std::string(type == GL_VERTEX_SHADER ? "vertex" : "fragment") + " shader: " + log;
    gl.DeleteShader(shader);
    return 0;
  }
  return shader;
}

/// Appends the quad that covers [x0, x1] x [y0, y1] of shape `s`'s own frame.
void appendQuad(const ShapeInstance& s, float x0, float y0, float x1, float y1,
                std::vector<CanvasRenderer::Vertex>& out) {
  const float c = s.frame[0], sn = s.frame[1];
  for (int v = 0; v < 4; ++v) {
    CanvasRenderer::Vertex& o = out.emplace_back();
    const bool right = (v & 1) != 0, bottom = (v & 2) != 0;
    const float lx = right ? x1 : x0, ly = bottom ? y1 : y0;
    o.position[0] = s.geometry[0] + c * lx - sn * ly;
    o.position[1] = s.geometry[1] + sn * lx + c * ly;
    if (s.kind == ShapeKind::kGlyph) {
      // Glyphs look up the atlas at the texel under the pixel.
      o.local[0] = right ? s.aux[2] : s.aux[0];
      o.local[1] = bottom ? s.aux[3] : s.aux[1];
    } else {
      o.local[0] = lx;
      o.local[1] = ly;
    }
    o.shape[0] = s.geometry[2];
    o.shape[1] = s.geometry[3];
    o.shape[2] = s.frame[2];
    o.shape[3] = s.frame[3];
    for (int k = 0; k < 4; ++k) {
      o.fill[k] = s.fill[k];
      o.aux[k] = s.aux[k];
    }
  }
}

/// Appends the quads of one shape; returns how many. Shaded shapes reach half a pixel
/// beyond their edge: every pixel centre with any coverage (distance < 0.5 px) lies
/// inside. Pixel rectangles and glyphs are exact. A box with a hole is four bands around
/// it: a large ring around the part no pixel of it covers, a panel's fill around the
/// pixel rectangle that stands in for its middle.
std::size_t expand(const ShapeInstance& s, std::vector<CanvasRenderer::Vertex>& out) {
  const bool exact = s.kind == ShapeKind::kPixelRect || s.kind == ShapeKind::kGlyph;
  const float pad = exact ? 0.0f : 0.5f;
  const float ex = s.geometry[2] + pad, ey = s.geometry[3] + pad;
  float hole[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  if (s.kind == ShapeKind::kBox) {
    std::copy(s.aux, s.aux + 4, hole);
    if (s.frame[3] > 0.0f && hole[2] <= hole[0]) {
      // Inside this margin from a ring's edge the distance is below -(width + 0.5).
      const float margin = std::max(s.frame[2], s.frame[3] + 0.5f);
      const float hx = s.geometry[2] - margin, hy = s.geometry[3] - margin;
      if (hx > 8.0f && hy > 8.0f) {
        hole[0] = -hx;
        hole[1] = -hy;
        hole[2] = hx;
        hole[3] = hy;
      }
    }
  }
  if (hole[2] > hole[0] && hole[3] > hole[1]) {
    appendQuad(s, -ex, -ey, ex, hole[1], out);
    appendQuad(s, -ex, hole[3], ex, ey, out);
    appendQuad(s, -ex, hole[1], hole[0], hole[3], out);
    appendQuad(s, hole[2], hole[1], ex, hole[3], out);
    return 4;
  }
  appendQuad(s, -ex, -ey, ex, ey, out);
  return 1;
}

}  // namespace

CanvasRenderer::~CanvasRenderer() = default;

bool CanvasRenderer::init(GlProcLoader loader, std::string& error) {
  if (!gl_.load(loader, error)) {
    return false;
  }
  for (int kind = 0; kind < kShapeKinds; ++kind) {
    const GLuint vs = compile(gl_, GL_VERTEX_SHADER, kind, kVertexShader, error);
    const GLuint fs = vs != 0 ? compile(gl_, GL_FRAGMENT_SHADER, kind, kFragmentShader, error) : 0;
    if (fs == 0) {
      if (vs != 0) {
        gl_.DeleteShader(vs);
      }
      release();
      return false;
    }
    Program& p = programs_[static_cast<std::size_t>(kind)];
    p.id = gl_.CreateProgram();
    gl_.AttachShader(p.id, vs);
    gl_.AttachShader(p.id, fs);
    gl_.LinkProgram(p.id);
    gl_.DeleteShader(vs);
    gl_.DeleteShader(fs);
    GLint ok = 0;
    gl_.GetProgramiv(p.id, GL_LINK_STATUS, &ok);
    if (ok == 0) {
      char log[2048] = {};
      gl_.GetProgramInfoLog(p.id, sizeof log, nullptr, log);
      error = std::string("shader link: ") + log;
      release();
      return false;
    }
    p.viewport = gl_.GetUniformLocation(p.id, "viewport");
    p.atlas = gl_.GetUniformLocation(p.id, "atlas");
    p.atlasScale = gl_.GetUniformLocation(p.id, "atlasScale");
  }

  gl_.GenVertexArrays(1, &vao_);
  gl_.BindVertexArray(vao_);
  gl_.GenBuffers(1, &vertices_);
  gl_.GenBuffers(1, &indices_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, vertices_);
  gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_);
  const auto attribute = [&](GLuint index, GLint size, GLenum type, GLboolean normalised,
                             std::size_t offset) {
    gl_.EnableVertexAttribArray(index);
    gl_.VertexAttribPointer(index, size, type, normalised, sizeof(Vertex),
                            reinterpret_cast<const void*>(offset));
  };
  attribute(0, 2, GL_FLOAT, GL_FALSE, offsetof(Vertex, position));
  attribute(1, 2, GL_FLOAT, GL_FALSE, offsetof(Vertex, local));
  attribute(2, 4, GL_FLOAT, GL_FALSE, offsetof(Vertex, shape));
  attribute(3, 4, GL_UNSIGNED_BYTE, GL_TRUE, offsetof(Vertex, fill));
  attribute(4, 4, GL_FLOAT, GL_FALSE, offsetof(Vertex, aux));
  gl_.BindVertexArray(0);

  gl_.GenTextures(1, &atlasTexture_);
  gl_.BindTexture(GL_TEXTURE_2D, atlasTexture_);
  // Glyph quads sit on whole pixels, one texel each: nearest sampling is exact, and
  // fetches one texel where linear fetches four.
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  const unsigned char blank = 0;
  gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, 1, 1, 0, GL_RED, GL_UNSIGNED_BYTE, &blank);
  if (const GLenum e = gl_.GetError(); e != GL_NO_ERROR) {
    error = "OpenGL error " + std::to_string(e) + " while setting up the canvas renderer";
    release();
    return false;
  }
  return true;
}

void CanvasRenderer::release() {
  if (gl_.DeleteProgram == nullptr) {
    return;
  }
  for (Program& p : programs_) {
    if (p.id != 0) {
      gl_.DeleteProgram(p.id);
    }
    p = Program{};
  }
  if (vertices_ != 0) {
    gl_.DeleteBuffers(1, &vertices_);
  }
  if (indices_ != 0) {
    gl_.DeleteBuffers(1, &indices_);
  }
  if (vao_ != 0) {
    gl_.DeleteVertexArrays(1, &vao_);
  }
  if (atlasTexture_ != 0) {
    gl_.DeleteTextures(1, &atlasTexture_);
  }
  vao_ = vertices_ = indices_ = atlasTexture_ = 0;
  vertexCapacity_ = quadIndexCapacity_ = 0;
  atlasGeneration_ = 0;
  atlasWidth_ = atlasHeight_ = 0;
}

void CanvasRenderer::uploadAtlas(const FontAtlas& atlas) {
  gl_.BindTexture(GL_TEXTURE_2D, atlasTexture_);
  gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  if (atlas.width() != atlasWidth_ || atlas.height() != atlasHeight_) {
    gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, atlas.width(), atlas.height(), 0, GL_RED,
                   GL_UNSIGNED_BYTE, atlas.pixels());
    atlasWidth_ = atlas.width();
    atlasHeight_ = atlas.height();
  } else {
    gl_.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, atlas.width(), atlas.height(), GL_RED,
                      GL_UNSIGNED_BYTE, atlas.pixels());
  }
  atlasGeneration_ = atlas.generation();
}

void CanvasRenderer::render(const Canvas& canvas) {
  if (!ready()) {
    return;
  }
  const int width = canvas.width(), height = canvas.height();
  gl_.Viewport(0, 0, width, height);
  const Color bg = canvas.background();
  gl_.ClearColor(bg.r, bg.g, bg.b, 1.0f);
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Disable(GL_SCISSOR_TEST);
  gl_.Clear(GL_COLOR_BUFFER_BIT);
  const auto shapes = canvas.instances();
  if (shapes.empty()) {
    return;
  }
  if (canvas.atlas() != nullptr && canvas.atlas()->generation() != atlasGeneration_) {
    uploadAtlas(*canvas.atlas());
  }

  gl_.BindVertexArray(vao_);
  // This frame's vertices. The storage is reused, not orphaned: with a software
  // rasteriser a new multi-megabyte allocation per frame costs more than the wait.
  canvas.drawOrder(order_, batches_);
  staging_.clear();
  quadRanges_.clear();
  for (const Canvas::Batch& batch : batches_) {
    QuadRange range{staging_.size() / 4, 0, true};
    for (std::size_t i = batch.first; i < batch.first + batch.count; ++i) {
      const ShapeInstance& shape = shapes[order_[i]];
      range.count += expand(shape, staging_);
      range.opaque = range.opaque && shape.fill[3] == 255;
    }
    quadRanges_.push_back(range);
  }
  const std::size_t quads = staging_.size() / 4;
  gl_.BindBuffer(GL_ARRAY_BUFFER, vertices_);
  const std::size_t bytes = staging_.size() * sizeof(Vertex);
  if (bytes > vertexCapacity_) {
    vertexCapacity_ = bytes + bytes / 2;
    gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertexCapacity_), nullptr,
                   GL_DYNAMIC_DRAW);
  }
  gl_.BufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), staging_.data());
  // Quad q uses vertices 4q..4q+3; the index list only grows.
  if (quads > quadIndexCapacity_) {
    quadIndexCapacity_ = std::max<std::size_t>(quads * 2, 4096);
    std::vector<GLuint> index(quadIndexCapacity_ * 6);
    for (std::size_t q = 0; q < quadIndexCapacity_; ++q) {
      const GLuint v = static_cast<GLuint>(q * 4);
      const GLuint quad[6] = {v, v + 1, v + 2, v + 2, v + 1, v + 3};
      std::copy(quad, quad + 6, &index[q * 6]);
    }
    gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_);
    gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(index.size() * sizeof(GLuint)),
                   index.data(), GL_STATIC_DRAW);
  }

  gl_.Enable(GL_BLEND);
  gl_.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied alpha
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.BindTexture(GL_TEXTURE_2D, atlasTexture_);
  for (Program& p : programs_) {
    gl_.UseProgram(p.id);
    gl_.Uniform2f(p.viewport, static_cast<float>(width), static_cast<float>(height));
    if (p.atlas >= 0) {
      gl_.Uniform1i(p.atlas, 0);
    }
    if (p.atlasScale >= 0) {
      gl_.Uniform2f(p.atlasScale, 1.0f / static_cast<float>(std::max(atlasWidth_, 1)),
                    1.0f / static_cast<float>(std::max(atlasHeight_, 1)));
    }
  }
  ShapeKind current = ShapeKind::kPixelRect;
  bool bound = false, blending = true;
  for (std::size_t b = 0; b < batches_.size(); ++b) {
    const Canvas::Batch& batch = batches_[b];
    const QuadRange& range = quadRanges_[b];
    if (batch.clip.width > 0) {
      gl_.Enable(GL_SCISSOR_TEST);
      // GL counts scissor rows from the bottom.
      gl_.Scissor(batch.clip.x, height - batch.clip.y - batch.clip.height, batch.clip.width,
                  batch.clip.height);
    } else {
      gl_.Disable(GL_SCISSOR_TEST);
    }
    if (!bound || batch.kind != current) {
      gl_.UseProgram(programs_[static_cast<std::size_t>(batch.kind)].id);
      current = batch.kind;
      bound = true;
    }
    // Opaque pixel rectangles cover whole pixels: they need no blending, which saves
    // reading the framebuffer back.
    const bool blend = !(batch.kind == ShapeKind::kPixelRect && range.opaque);
    if (blend != blending) {
      blend ? gl_.Enable(GL_BLEND) : gl_.Disable(GL_BLEND);
      blending = blend;
    }
    // The explicit vertex range matters: without it llvmpipe transforms every vertex in
    // the buffer for each draw call.
    const std::size_t start = range.first, stop = range.first + range.count;
    gl_.DrawRangeElements(GL_TRIANGLES, static_cast<GLuint>(start * 4),
                          static_cast<GLuint>(stop * 4 - 1), static_cast<GLsizei>(range.count * 6),
                          GL_UNSIGNED_INT,
                          reinterpret_cast<const void*>(start * 6 * sizeof(GLuint)));
  }
  gl_.Disable(GL_SCISSOR_TEST);
  gl_.Enable(GL_BLEND);
  gl_.BindVertexArray(0);
  gl_.UseProgram(0);
}

}  // namespace formsim::render

#pragma once
// Which part of the world a frame shows. The camera keeps its state between frames so
// that a follow camera glides instead of jumping; its filter runs on simulated time,
// so a recording is the same however fast it was rendered.

#include <formsim/engine/snapshot.hpp>

#include <Eigen/Core>

#include <utility>

namespace formsim::render {

enum class CameraMode {
  kFollow,  ///< tracks the team's centroid and zooms to fit the team
  kFixed,   ///< a fixed centre and width
};

struct CameraSettings {
  CameraMode mode = CameraMode::kFollow;
  engine::Vec2 centre{0.0, 0.0};  ///< m, view centre (fixed)
  double width = 4.0;             ///< m, visible world width (fixed)
  double margin = 0.4;            ///< m, kept around the team's extent (follow)
  double minWidth = 2.0;          ///< m, the follow camera never zooms in further
  double smoothing = 0.8;  ///< s, time constant of the follow filter (simulated time); 0: none
};

/// The part of the viewport (px, top-left origin) the team is fitted into, so that the
/// HUD cards do not hide it. The whole viewport still shows the world.
struct FocusArea {
  float left = 0.0f, top = 0.0f, right = 0.0f, bottom = 0.0f;  ///< px insets from each edge
};

class Camera {
 public:
  explicit Camera(CameraSettings settings = {}) : settings_(std::move(settings)) {}

  void setSettings(const CameraSettings& settings);
  const CameraSettings& settings() const { return settings_; }
  /// Forget the state: the next update snaps to the team.
  void reset() { initialised_ = false; }

  /// Moves the camera for a frame of `snapshot` drawn at width x height px.
  void update(const engine::WorldSnapshot& snapshot, int width, int height,
              const FocusArea& focus = {});

  /// World (m, y up) to pixel (px, y down) for the last update.
  Eigen::Vector2f toPixel(const engine::Vec2& world) const {
    return {static_cast<float>((world.x() - centre_.x()) * scale_ + originX_),
            static_cast<float>(originY_ - (world.y() - centre_.y()) * scale_)};
  }
  engine::Vec2 toWorld(const Eigen::Vector2f& pixel) const {
    return {centre_.x() + (pixel.x() - originX_) / scale_,
            centre_.y() - (pixel.y() - originY_) / scale_};
  }
  double pixelsPerMetre() const { return scale_; }
  /// m, the world point drawn at the centre of the focus area.
  const engine::Vec2& centre() const { return centre_; }

 private:
  CameraSettings settings_;
  bool initialised_ = false;
  double lastTime_ = 0.0;
  engine::Vec2 centre_{0.0, 0.0};
  double viewWidth_ = 4.0;                // m across the focus area
  double scale_ = 100.0;                  // px per m
  double originX_ = 0.0, originY_ = 0.0;  // px where centre_ lands
};

}  // namespace formsim::render

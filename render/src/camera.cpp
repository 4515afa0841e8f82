#include <formsim/render/camera.hpp>

#include <algorithm>
#include <cmath>

namespace formsim::render {

void Camera::setSettings(const CameraSettings& settings) {
  settings_ = settings;
  initialised_ = false;
}

void Camera::update(const engine::WorldSnapshot& snapshot, int width, int height,
                    const FocusArea& focus) {
  const double areaW = std::max(1.0, width - static_cast<double>(focus.left + focus.right));
  const double areaH = std::max(1.0, height - static_cast<double>(focus.top + focus.bottom));
  originX_ = focus.left + 0.5 * areaW;
  originY_ = focus.top + 0.5 * areaH;

  engine::Vec2 targetCentre = settings_.centre;
  double targetWidth = std::max(settings_.width, 1e-3);
  if (settings_.mode == CameraMode::kFollow) {
    // The team's extent: every present robot's body, plus the reference frame it chases.
    engine::Vec2 lo = snapshot.reference.xi.head<2>(), hi = lo;
    engine::Vec2 sum = engine::Vec2::Zero();
    int count = 0;
    for (const auto& robot : snapshot.robots) {
      if (!robot.present) {
        continue;
      }
      const double r = 0.5 * std::hypot(robot.length, robot.width);
      const engine::Vec2 p = robot.pose.head<2>();
      lo = lo.cwiseMin(p - engine::Vec2(r, r));
      hi = hi.cwiseMax(p + engine::Vec2(r, r));
      sum += p;
      ++count;
    }
    // Centred on the centroid, wide enough for the robot farthest from it on each axis.
    targetCentre =
        count > 0 ? engine::Vec2(sum / count) : engine::Vec2(snapshot.reference.xi.head<2>());
    const engine::Vec2 reach = (hi - targetCentre).cwiseMax(targetCentre - lo);
    const engine::Vec2 extent = 2.0 * reach + engine::Vec2::Constant(2.0 * settings_.margin);
    targetWidth = std::max({extent.x(), extent.y() * areaW / areaH, settings_.minWidth});
  }

  const double dt = snapshot.t - lastTime_;
  if (!initialised_ || settings_.mode == CameraMode::kFixed || settings_.smoothing <= 0.0 ||
      dt < 0.0) {
    centre_ = targetCentre;
    viewWidth_ = targetWidth;
  } else {
    // First-order filter on simulated time; zoom filtered in log space so zooming in and
    // out feel alike. Zooming out runs twice as fast, so robots leaving the view return soon.
    const double a = 1.0 - std::exp(-dt / settings_.smoothing);
    const double aZoom =
        targetWidth > viewWidth_ ? 1.0 - std::exp(-2.0 * dt / settings_.smoothing) : a;
    centre_ += a * (targetCentre - centre_);
    viewWidth_ =
        std::exp(std::log(viewWidth_) + aZoom * (std::log(targetWidth) - std::log(viewWidth_)));
  }
  initialised_ = true;
  lastTime_ = snapshot.t;
  scale_ = areaW / viewWidth_;
}

}  // namespace formsim::render

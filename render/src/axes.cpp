#include "axes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace formsim::render {

double niceStep(double rough) {
  if (!(rough > 0.0) || !std::isfinite(rough)) {
    return 1.0;
  }
  const double magnitude = std::pow(10.0, std::floor(std::log10(rough)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * magnitude >= rough * (1.0 - 1e-9)) {
      return m * magnitude;
    }
  }
  return 10.0 * magnitude;
}

std::vector<double> ticks(double lo, double hi, double step) {
  std::vector<double> out;
  if (!(step > 0.0) || hi < lo) {
    return out;
  }
  const double eps = 1e-6 * step;
  for (double k = std::ceil((lo - eps) / step); k * step <= hi + eps && out.size() < 1000;
       k += 1.0) {
    out.push_back(k * step);
  }
  return out;
}

std::string formatNumber(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", std::clamp(decimals, 0, 9), value);
  std::string s = buffer;
  if (s.find_first_not_of("-0.") == std::string::npos && s.front() == '-') {
    s.erase(0, 1);
  }
  return s;
}

std::string formatTick(double value, int decimals) {
  std::string s = formatNumber(value, decimals);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') {
      s.pop_back();
    }
    if (s.back() == '.') {
      s.pop_back();
    }
  }
  return s == "-0" ? "0" : s;
}

int decimalsFor(double step) {
  int decimals = 0;
  while (decimals < 6 &&
         std::abs(step * std::pow(10.0, decimals) - std::round(step * std::pow(10.0, decimals))) >
             1e-6 * std::pow(10.0, decimals)) {
    ++decimals;
  }
  return decimals;
}

ClipRect PlotArea::clip() const {
  const int x = static_cast<int>(std::floor(left)), y = static_cast<int>(std::floor(top));
  return {x, y, static_cast<int>(std::ceil(right)) - x, static_cast<int>(std::ceil(bottom)) - y};
}

void plotSeries(Canvas& canvas, const PlotArea& area, const std::vector<double>& t,
                const std::vector<double>& v, const Stroke& stroke, double scale) {
  const std::size_t n = std::min(t.size(), v.size());
  const double columns = std::max(1.0, static_cast<double>(area.right - area.left));
  const bool reduce = static_cast<double>(n) > 2.0 * columns;
  std::vector<Point> points;
  const auto flush = [&] {
    if (points.size() == 1) {
      points.push_back(points.front());
    }
    canvas.polyline(points, stroke);
    points.clear();
  };
  std::size_t i = 0;
  while (i < n) {
    if (!std::isfinite(v[i])) {
      flush();
      ++i;
      continue;
    }
    if (!reduce) {
      points.push_back(area.map(t[i], v[i] * scale));
      ++i;
      continue;
    }
    // Min and max of each pixel column, in the order they occur, keep spikes visible.
    const float column = std::floor(area.map(t[i], 0.0).x());
    std::size_t iMin = i, iMax = i, j = i;
    for (; j < n && std::isfinite(v[j]) && std::floor(area.map(t[j], 0.0).x()) == column; ++j) {
      if (v[j] < v[iMin]) {
        iMin = j;
      }
      if (v[j] > v[iMax]) {
        iMax = j;
      }
    }
    points.push_back(area.map(t[std::min(iMin, iMax)], v[std::min(iMin, iMax)] * scale));
    if (iMin != iMax) {
      points.push_back(area.map(t[std::max(iMin, iMax)], v[std::max(iMin, iMax)] * scale));
    }
    i = j;
  }
  flush();
}

}  // namespace formsim::render

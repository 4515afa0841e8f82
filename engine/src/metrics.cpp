#include <formsim/engine/metrics.hpp>

#include <algorithm>
#include <cmath>

namespace formsim::engine {

std::string_view metricName(Metric metric) {
  switch (metric) {
    case Metric::kFormationError: return "formation_error_m";
    case Metric::kEstimationError: return "estimation_error_m";
    case Metric::kEstimationErrorRad: return "estimation_error_rad";
    case Metric::kTrackingError: return "tracking_error_m";
  }
  return "?";
}

double TeamSample::value(Metric metric) const {
  switch (metric) {
    case Metric::kFormationError: return formationError;
    case Metric::kEstimationError: return estimationError;
    case Metric::kEstimationErrorRad: return estimationErrorRad;
    case Metric::kTrackingError: return trackingError;
  }
  return 0.0;
}

void MetricAccumulator::add(double value, bool settled) {
  value = std::abs(value);
  sum_ += value;
  max_ = count_ == 0 ? value : std::max(max_, value);
  last_ = value;
  ++count_;
  if (settled) {
    settledSum_ += value;
    settledMax_ = settledCount_ == 0 ? value : std::max(settledMax_, value);
    ++settledCount_;
  }
}

MetricSummary MetricAccumulator::summary() const {
  MetricSummary s;
  s.samples = count_;
  if (count_ == 0) return s;
  s.mean = sum_ / static_cast<double>(count_);
  s.max = max_;
  s.final = last_;
  if (settledCount_ > 0) {
    s.settledMean = settledSum_ / static_cast<double>(settledCount_);
    s.settledMax = settledMax_;
  }
  return s;
}

}  // namespace formsim::engine

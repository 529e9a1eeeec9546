// SignalStore: appending a record to every series, state spans, trimming to the retention.
#include "ui/model/signal_store.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace handover::ui {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

SignalStore::SignalStore(int robotCount) {
  for (auto& robot : series_) {
    for (auto& series : robot) {
      series = Series::create();
      // QCustomPlot's own squeeze lets the dropped front grow to 1.5× the data and then
      // reallocates: memory would swing with the run's length. trim() compacts in place instead.
      series->setAutoSqueeze(false);
    }
  }
  reset(robotCount);
}

void SignalStore::reset(int robotCount) {
  robotCount_ = std::clamp(robotCount, 1, app::kMaxRobots);
  for (auto& robot : series_) {
    for (auto& series : robot) series->clear();
  }
  for (auto& spans : states_) spans.clear();
  latest_ = app::TelemetryRecord{};
  samples_ = 0;
  ++revision_;
  trimmedUpTo_ = 0.0;
}

void SignalStore::append(const app::TelemetryRecord& record) {
  const double t = record.time;
  const int robots = std::min<int>(robotCount_, record.robotCount);
  for (int robot = 0; robot < robots; ++robot) {
    const app::RobotTelemetry& r = record.robots[robot];
    auto& series = series_[static_cast<std::size_t>(robot)];
    for (const SignalInfo& info : signalTable()) {
      const double value = info.read(r) * info.scale;
      // Non-finite values (f_z,i^w before the capture) are gaps in the plot.
      series[static_cast<std::size_t>(info.id)]->add(
          QCPGraphData(t, std::isfinite(value) ? value : kNaN));
    }
    extendStateSpans(states_[static_cast<std::size_t>(robot)], t, r);
  }
  latest_ = record;
  ++samples_;
  ++revision_;
  if (retention_ > 0.0 && t - retention_ > trimmedUpTo_ + kTrimStep) trim();
}

void SignalStore::trim() {
  const double cut = latest_.time - retention_;
  for (auto& robot : series_) {
    for (auto& series : robot) {
      series->removeBefore(cut);
      series->squeeze(true, false);  // the retained samples to the front; capacity kept
    }
  }
  for (auto& spans : states_) {
    while (spans.size() > 1 && spans.front().end < cut) spans.pop_front();
  }
  trimmedUpTo_ = cut;
}

const SignalStore::Series& SignalStore::series(SignalId id, int robot) const {
  return series_[static_cast<std::size_t>(std::clamp(robot, 0, app::kMaxRobots - 1))]
                [static_cast<std::size_t>(id)];
}

double SignalStore::firstTime() const {
  const Series& s = series_[0][0];
  return s->isEmpty() ? 0.0 : s->constBegin()->key;
}

double SignalStore::valueAt(SignalId id, int robot, double t) const {
  const Series& s = series(id, robot);
  if (s->isEmpty() || t < s->constBegin()->key || t > (s->constEnd() - 1)->key + 1e-9) return kNaN;
  // The last sample at or before t.
  auto it = std::upper_bound(s->constBegin(), s->constEnd(), t,
                             [](double key, const QCPGraphData& d) { return key < d.key; });
  if (it == s->constBegin()) return kNaN;
  return (it - 1)->value;
}

const std::deque<StateSpan>& SignalStore::states(int robot) const {
  return states_[static_cast<std::size_t>(std::clamp(robot, 0, app::kMaxRobots - 1))];
}

const StateSpan* SignalStore::stateAt(int robot, double t) const {
  const auto& spans = states(robot);
  for (auto it = spans.rbegin(); it != spans.rend(); ++it) {
    if (it->start <= t + 1e-9) return t <= it->end + 1e-9 ? &*it : nullptr;
  }
  return nullptr;
}

}  // namespace handover::ui

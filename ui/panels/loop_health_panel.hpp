// Loop health: the worker's period (mean, p99, max), execution time, overruns and miss streaks,
// the telemetry it dropped, the camera's frame rate and latency, the real-time factor and what
// the system granted of the realtime requests.
#pragma once

#include <QWidget>

#include "app/runtime/loop_statistics.hpp"

class QLabel;

namespace handover::ui {

struct LoopHealth {
  app::LoopStatistics statistics;
  bool running = false;
  QString mode;  // "real time at 500 Hz", "lockstep, 5×" …
  double realTimeFactor = 0.0;
  double cameraFrameRate = 0.0;  // Hz (task clock); 0: no camera
  double cameraLatency = 0.0;    // s
  bool hasCamera = false;
  std::uint32_t staleVisionTicks = 0;  // ticks the servo needed the camera and had no fresh output
  std::uint64_t recorderDropped = 0;
  QString realtimeMessage;
};

class LoopHealthPanel : public QWidget {
  Q_OBJECT

 public:
  explicit LoopHealthPanel(QWidget* parent = nullptr);
  void show(const LoopHealth& health);
  QString text() const;  // every line, for tests

 private:
  QLabel* mode_;
  QLabel* period_;
  QLabel* execution_;
  QLabel* overruns_;
  QLabel* dropped_;
  QLabel* camera_;
  QLabel* factor_;
  QLabel* realtime_;
};

}  // namespace handover::ui

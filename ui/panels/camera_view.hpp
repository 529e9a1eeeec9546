// The camera view while robot 0 servos (H2R robot, R2R receiver; docs/method.md §4): the
// eye-in-hand image, the features the servo tracks (s, green), where Eq. 5 wants them now (s*(t),
// blue crosses) and the points Eq. 7 removed at the last matching (red ×), the servo state and ‖e‖.
#pragma once

#include <QImage>
#include <QWidget>
#include <cstdint>
#include <vector>

#include "app/vision/camera_snapshot.hpp"

namespace handover::ui {

class CameraView : public QWidget {
  Q_OBJECT

 public:
  explicit CameraView(QWidget* parent = nullptr);

  // A new frame (copied); the view repaints.
  void setSnapshot(const app::CameraSnapshot& snapshot);
  // No camera in this run (text shown instead of an image), or a fresh run (no frame yet).
  void setNoCamera(const QString& reason);
  void clear();
  // The task's clock: a frame older than half a second is marked as the last one (the servo
  // has ended or the camera stalled).
  void setTaskTime(double time);

  std::uint64_t frameSequence() const { return sequence_; }
  int trackedCount() const { return static_cast<int>(tracked_.size()); }
  int desiredCount() const { return static_cast<int>(desired_.size()); }
  int removedCount() const { return static_cast<int>(removed_.size()); }
  QSize sizeHint() const override { return {320, 260}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QImage image_;
  std::vector<QPointF> tracked_, desired_, removed_;
  QString status_;
  double stamp_ = 0.0;
  bool stale_ = false;
  QString placeholder_ = QStringLiteral("no run yet");
  std::uint64_t sequence_ = 0;
};

}  // namespace handover::ui

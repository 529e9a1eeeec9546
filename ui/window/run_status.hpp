// The run's state as the window shows it: the banner above the plots (a message, green or red),
// the status bar (task clock, real-time factor, each robot's machine and state, why a robot
// holds, the parameter version the worker runs with) and the loop health panel.
#pragma once

#include <QString>

class QLabel;
class QVBoxLayout;
class QWidget;

namespace handover::ui {

struct WindowParts;

class RunStatus {
 public:
  explicit RunStatus(WindowParts& parts) : parts_(parts) {}

  // The banner, hidden until there is something to say, first in `layout` of `central`.
  void buildBanner(QWidget* central, QVBoxLayout* layout);
  void buildStatusBar();

  // An empty text hides the banner.
  void showBanner(const QString& text, bool error);
  QString bannerText() const;

  void updateStatus();
  QString statusText() const;
  // `cameraSeen`: a camera frame has reached the view in this run.
  void updateLoopHealth(bool cameraSeen);

 private:
  WindowParts& parts_;
  QLabel* banner_ = nullptr;
  QLabel* statusTime_ = nullptr;
  QLabel* statusFactor_ = nullptr;
  QLabel* statusRobots_ = nullptr;
  QLabel* statusHold_ = nullptr;
  QLabel* statusVersion_ = nullptr;
};

}  // namespace handover::ui

// The timeline of an opened recording: play / pause, a seek slider over the recording's time,
// the playhead's time, the playback speed (0.1×–50×) and closing the recording.
#pragma once

#include <QWidget>

class QComboBox;
class QLabel;
class QSlider;
class QToolButton;

namespace handover::ui {

class TimelineBar : public QWidget {
  Q_OBJECT

 public:
  explicit TimelineBar(QWidget* parent = nullptr);

  void setRange(double start, double end);
  void setPlayhead(double time);
  void setPlaying(bool playing);
  void setSource(const QString& text);  // what is open: file, scenario, software version
  double speed() const;
  void setSpeed(double factor);  // the nearest offered speed

  QSlider* slider() const { return slider_; }
  QToolButton* playButton() const { return play_; }

 signals:
  void playToggled(bool playing);
  void seekRequested(double time);
  void speedChosen(double factor);
  void closeRequested();

 private:
  double timeOf(int position) const;

  QToolButton* play_ = nullptr;
  QSlider* slider_ = nullptr;
  QLabel* time_ = nullptr;
  QComboBox* speed_ = nullptr;
  QLabel* source_ = nullptr;
  double start_ = 0.0;
  double end_ = 1.0;
  bool updating_ = false;
};

}  // namespace handover::ui

// TimelineBar: the widgets and the mapping between slider positions and recording time.
#include "ui/panels/timeline_bar.hpp"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QToolButton>
#include <algorithm>
#include <cmath>

namespace handover::ui {
namespace {

constexpr int kTimelineSliderSteps = 10000;
constexpr double kReplaySpeeds[] = {0.1, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0};

}  // namespace

TimelineBar::TimelineBar(QWidget* parent) : QWidget(parent) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 2, 4, 2);
  play_ = new QToolButton(this);
  play_->setObjectName(QStringLiteral("timelinePlay"));
  play_->setCheckable(true);
  play_->setText(QStringLiteral("▶ Play"));
  play_->setToolTip(QStringLiteral("Play the recording from the playhead (Space)"));
  play_->setShortcut(QKeySequence(Qt::Key_Space));
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName(QStringLiteral("timelineSlider"));
  slider_->setRange(0, kTimelineSliderSteps);
  slider_->setToolTip(
      QStringLiteral("Seek: the plots, the state band and the event log show the "
                     "recording up to here"));
  time_ = new QLabel(this);
  time_->setMinimumWidth(150);
  time_->setToolTip(QStringLiteral("the playhead and the recording's end (task time)"));
  speed_ = new QComboBox(this);
  speed_->setObjectName(QStringLiteral("timelineSpeed"));
  for (const double s : kReplaySpeeds) speed_->addItem(QStringLiteral("%1×").arg(s), s);
  speed_->setCurrentIndex(3);
  speed_->setToolTip(QStringLiteral("Playback speed (0.1×–50× of the recorded time)"));
  auto* close = new QToolButton(this);
  close->setObjectName(QStringLiteral("timelineClose"));
  close->setText(QStringLiteral("Close recording"));
  close->setToolTip(QStringLiteral("Back to the simulated world"));
  source_ = new QLabel(this);
  source_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(play_);
  layout->addWidget(slider_, 1);
  layout->addWidget(time_);
  layout->addWidget(new QLabel(QStringLiteral("Speed"), this));
  layout->addWidget(speed_);
  layout->addWidget(close);
  layout->addWidget(source_);

  connect(play_, &QToolButton::toggled, this, [this](bool on) {
    play_->setText(on ? QStringLiteral("❚❚ Pause") : QStringLiteral("▶ Play"));
    if (!updating_) emit playToggled(on);
  });
  connect(slider_, &QSlider::valueChanged, this, [this](int position) {
    if (!updating_) emit seekRequested(timeOf(position));
  });
  connect(speed_, qOverload<int>(&QComboBox::activated), this,
          [this](int index) { emit speedChosen(speed_->itemData(index).toDouble()); });
  connect(close, &QToolButton::clicked, this, &TimelineBar::closeRequested);
}

double TimelineBar::timeOf(int position) const {
  return start_ + (end_ - start_) * static_cast<double>(position) / kTimelineSliderSteps;
}

void TimelineBar::setRange(double start, double end) {
  start_ = start;
  end_ = std::max(end, start + 1e-6);
}

void TimelineBar::setPlayhead(double time) {
  updating_ = true;
  slider_->setValue(
      static_cast<int>(std::lround((time - start_) / (end_ - start_) * kTimelineSliderSteps)));
  updating_ = false;
  time_->setText(QStringLiteral("t = %1 / %2 s").arg(time, 0, 'f', 3).arg(end_, 0, 'f', 3));
}

void TimelineBar::setPlaying(bool playing) {
  updating_ = true;
  play_->setChecked(playing);
  updating_ = false;
}

void TimelineBar::setSource(const QString& text) {
  source_->setText(text);
}

double TimelineBar::speed() const {
  return speed_->currentData().toDouble();
}

void TimelineBar::setSpeed(double factor) {
  int best = 0;
  for (int i = 0; i < speed_->count(); ++i) {
    if (std::abs(std::log(speed_->itemData(i).toDouble() / factor)) <
        std::abs(std::log(speed_->itemData(best).toDouble() / factor))) {
      best = i;
    }
  }
  speed_->setCurrentIndex(best);
}

}  // namespace handover::ui

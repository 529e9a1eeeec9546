// LoopHealthPanel: the worker's statistics in words and milliseconds.
#include "ui/panels/loop_health_panel.hpp"

#include <QFormLayout>
#include <QLabel>

namespace handover::ui {
namespace {

QString ms(double seconds) {
  return QString::number(seconds * 1e3, 'f', seconds < 0.01 ? 3 : 2) + QStringLiteral(" ms");
}

QString us(double seconds) {
  return QString::number(seconds * 1e6, 'f', 0) + QStringLiteral(" µs");
}

}  // namespace

LoopHealthPanel::LoopHealthPanel(QWidget* parent) : QWidget(parent) {
  auto* form = new QFormLayout(this);
  form->setContentsMargins(8, 6, 8, 6);
  form->setLabelAlignment(Qt::AlignRight);
  const auto row = [&](const QString& name, const QString& tip) {
    auto* value = new QLabel(QStringLiteral("—"), this);
    value->setTextInteractionFlags(Qt::TextSelectableByMouse);
    value->setToolTip(tip);
    auto* label = new QLabel(name, this);
    label->setToolTip(tip);
    form->addRow(label, value);
    return value;
  };
  mode_ = row(QStringLiteral("loop"), QStringLiteral("how the worker ticks the task"));
  period_ = row(QStringLiteral("period"),
                QStringLiteral("time between tick starts (wall clock): mean / p99 / max"));
  execution_ =
      row(QStringLiteral("execution"), QStringLiteral("time spent in one tick: mean / p99 / max"));
  overruns_ = row(QStringLiteral("deadlines"),
                  QStringLiteral("ticks that started late, releases skipped, longest streak of "
                                 "late ticks (a streak of 5 puts the task in its safe hold)"));
  dropped_ = row(QStringLiteral("dropped"),
                 QStringLiteral("telemetry records and events a full ring refused (the window's "
                                "and the recorder's)"));
  camera_ = row(QStringLiteral("camera"),
                QStringLiteral("frames per second of the task's clock and the age of the newest "
                               "output when the controller first read it"));
  factor_ = row(QStringLiteral("speed"),
                QStringLiteral("seconds of the task's clock per second of wall time"));
  realtime_ = row(QStringLiteral("realtime"),
                  QStringLiteral("what the system granted of SCHED_FIFO and mlockall"));
  realtime_->setWordWrap(true);
}

void LoopHealthPanel::show(const LoopHealth& h) {
  const app::LoopStatistics& s = h.statistics;
  mode_->setText(h.running ? h.mode : h.mode + QStringLiteral(" (not running)"));
  if (s.ticks < 2) {
    period_->setText(QStringLiteral("—"));
    execution_->setText(QStringLiteral("—"));
  } else {
    period_->setText(
        QStringLiteral("%1 / %2 / %3  (nominal %4)")
            .arg(ms(s.period.mean), ms(s.period.p99), ms(s.period.max), ms(s.nominalPeriod)));
    execution_->setText(QStringLiteral("%1 / %2 / %3")
                            .arg(us(s.execution.mean), us(s.execution.p99), us(s.execution.max)));
  }
  overruns_->setText(QStringLiteral("%1 overruns, %2 skipped, longest streak %3 (%4 ticks)")
                         .arg(s.overruns)
                         .arg(s.skippedPeriods)
                         .arg(s.longestMissStreak)
                         .arg(s.ticks));
  dropped_->setText(QStringLiteral("%1 telemetry, %2 events%3")
                        .arg(s.telemetryDropped)
                        .arg(s.eventsDropped)
                        .arg(h.recorderDropped > 0
                                 ? QStringLiteral(" (%1 recording rows)").arg(h.recorderDropped)
                                 : QString()));
  camera_->setText(h.hasCamera
                       ? QStringLiteral("%1 Hz, latency %2, %3 ticks without a fresh "
                                        "output while servoing (the arm stops)")
                             .arg(QString::number(h.cameraFrameRate, 'f', 1), ms(h.cameraLatency))
                             .arg(h.staleVisionTicks)
                       : QStringLiteral("no camera in this run"));
  camera_->setStyleSheet(h.staleVisionTicks > 0 ? QStringLiteral("color: #b01c1c;") : QString());
  factor_->setText(QStringLiteral("×%1").arg(QString::number(h.realTimeFactor, 'f', 2)));
  realtime_->setText(h.realtimeMessage.isEmpty() ? QStringLiteral("—") : h.realtimeMessage);
}

QString LoopHealthPanel::text() const {
  return QStringList{mode_->text(),    period_->text(), execution_->text(), overruns_->text(),
                     dropped_->text(), camera_->text(), factor_->text(),    realtime_->text()}
      .join(QLatin1Char('\n'));
}

}  // namespace handover::ui

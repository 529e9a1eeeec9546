// LimitSurfacePlot: the LS boundary from the tabulated curves, the trail from the signal store.
#include "ui/plots/limit_surface_plot.hpp"

#include <cmath>

#include "core/params/control_parameters.hpp"
#include "ui/plots/plot_style.hpp"

namespace handover::ui {
namespace {

const QColor kInside(0, 158, 115);
const QColor kOutside(213, 60, 0);
constexpr int kTrailStride = 4;  // every 4th sample of the last 2 s (≈ 250 points at 500 Hz)

// "robot 1 · " when there are several robots.
QString robotPrefix(int robot, int robots) {
  return robots > 1 ? QStringLiteral("robot %1 · ").arg(robot) : QString();
}

SignalId fingerSignal(SignalId finger0, int finger) {
  return static_cast<SignalId>(static_cast<int>(finger0) + finger);
}

}  // namespace

LimitSurfacePlot::LimitSurfacePlot(const SignalStore& store, QWidget* parent)
    : QCustomPlot(parent), store_(store) {
  setPlottingHint(QCP::phCacheLabels, true);
  setNotAntialiasedElements(QCP::aeScatters);
  setAutoAddPlottableToLegend(false);
  setMinimumSize(260, 200);
  // Until a run configures it: the default k.
  configure(1, std::make_shared<const core::LimitSurfaceCurves>(
                   core::ControlParameters{}.pressureExponent));
}

void LimitSurfacePlot::configure(int robots,
                                 std::shared_ptr<const core::LimitSurfaceCurves> curves) {
  curves_ = std::move(curves);
  clearPlottables();
  plotLayout()->clear();
  robots_.assign(static_cast<std::size_t>(std::max(1, robots)), {});
  for (std::size_t r = 0; r < robots_.size(); ++r) {
    for (int f = 0; f < 2; ++f) {
      buildFinger(robots_[r][static_cast<std::size_t>(f)], static_cast<int>(r) * 2, f,
                  QStringLiteral("%1finger %2\nno contact")
                      .arg(robotPrefix(static_cast<int>(r), static_cast<int>(robots_.size())))
                      .arg(f));
    }
  }
  seenRevision_ = ~0ull;
  refresh();
}

void LimitSurfacePlot::buildFinger(Finger& finger, int row, int column, const QString& name) {
  finger.title = new QCPTextElement(this, name, smallFont(7.5, true));
  plotLayout()->addElement(row, column, finger.title);
  finger.rect = new QCPAxisRect(this, true);
  plotLayout()->addElement(row + 1, column, finger.rect);
  QCPAxis* x = finger.rect->axis(QCPAxis::atBottom);
  QCPAxis* y = finger.rect->axis(QCPAxis::atLeft);
  x->setRange(0.0, 1.15);
  y->setRange(-1.15, 1.15);
  x->setLabel(QStringLiteral("f_t / μ·f_n"));
  y->setLabel(QStringLiteral("τ_n / τ_n,max"));
  for (QCPAxis* axis : {x, y}) {
    axis->setLabelFont(smallFont(7.5));
    axis->setTickLabelFont(smallFont(7));
    axis->grid()->setPen(QPen(QColor(230, 230, 230), 0, Qt::DotLine));
  }
  finger.rect->setupFullAxesBox(false);

  // The boundary: (|f̃_LS(c̃)|, τ̃_LS(c̃)) from c̃ = 0 (pure rotation, (0, 1)) to c̃ → ∞ (pure
  // translation, (1, 0)), and its mirror for τ̃_n < 0.
  finger.boundary = new QCPCurve(x, y);
  QVector<double> t, fx, fy;
  const int nodes = 120;
  for (int i = -nodes; i <= nodes; ++i) {
    // c̃ spaced finely near 0 where the curve turns: c̃ = 0.02·(e^{|i|/12} − 1).
    const double c = 0.02 * (std::exp(std::abs(i) / 12.0) - 1.0);
    t << i;
    fx << std::abs(curves_->normalisedForce(c));
    fy << (i < 0 ? -1.0 : 1.0) * curves_->normalisedTorque(c);
  }
  finger.boundary->setData(t, fx, fy, true);
  finger.boundary->setPen(QPen(QColor(60, 60, 60), 1.5));
  finger.boundary->setBrush(QColor(0, 158, 115, 18));

  finger.trail = new QCPCurve(x, y);
  finger.trail->setPen(QPen(QColor(150, 150, 150, 70), 1.0));  // faint: the dots carry it
  finger.trail->setAntialiased(false);                         // 2 s of points redrawn every frame
  finger.inside = new QCPCurve(x, y);
  finger.inside->setLineStyle(QCPCurve::lsNone);
  finger.inside->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, kInside, 3.5));
  finger.outside = new QCPCurve(x, y);
  finger.outside->setLineStyle(QCPCurve::lsNone);
  finger.outside->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, kOutside, 3.5));
  finger.lsPoint = new QCPCurve(x, y);
  finger.lsPoint->setLineStyle(QCPCurve::lsNone);
  finger.lsPoint->setScatterStyle(
      QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(QColor(40, 40, 40), 1.5), Qt::NoBrush, 9));
  finger.head = new QCPCurve(x, y);
  finger.head->setLineStyle(QCPCurve::lsNone);
}

void LimitSurfacePlot::refresh() {
  if (store_.revision() == seenRevision_) return;
  seenRevision_ = store_.revision();
  const double now = store_.latestTime();
  for (std::size_t r = 0; r < robots_.size(); ++r) {
    const int robot = static_cast<int>(r);
    for (int f = 0; f < 2; ++f) {
      Finger& finger = robots_[r][static_cast<std::size_t>(f)];
      const auto& force = store_.series(fingerSignal(SignalId::Finger0LsForce, f), robot);
      const auto& torque = store_.series(fingerSignal(SignalId::Finger0LsTorque, f), robot);
      const auto& loaded = store_.series(fingerSignal(SignalId::Finger0Loaded, f), robot);
      const auto& inside = store_.series(fingerSignal(SignalId::Finger0Inside, f), robot);
      QVector<double> tt, tx, ty, ix, iy, ox, oy;
      int index = 0;
      auto itForce = force->findBegin(now - kTrailSeconds, false);
      const auto offset = itForce - force->constBegin();
      for (auto it = itForce; it != force->constEnd(); ++it, ++index) {
        const auto k = offset + (it - itForce);
        const bool isLoaded = (loaded->constBegin() + k)->value != 0.0;
        if (!isLoaded || (index % kTrailStride != 0 && it + 1 != force->constEnd())) continue;
        const double x = it->value;
        const double y = (torque->constBegin() + k)->value;
        if (!std::isfinite(x) || !std::isfinite(y)) continue;
        tt << it->key;
        tx << x;
        ty << y;
        if ((inside->constBegin() + k)->value != 0.0) {
          ix << x;
          iy << y;
        } else {
          ox << x;
          oy << y;
        }
      }
      finger.trail->setData(tt, tx, ty, true);
      QVector<double> ik(ix.size()), ok(ox.size());
      for (int i = 0; i < ik.size(); ++i) ik[i] = i;
      for (int i = 0; i < ok.size(); ++i) ok[i] = i;
      finger.inside->setData(ik, ix, iy, true);
      finger.outside->setData(ok, ox, oy, true);

      const app::RobotTelemetry& latest = store_.latest().robots[r];
      const bool loadedNow = latest.fingerLoaded[f];
      const double fn = latest.fingerNormalForce[f];
      const double fnLs = latest.fingerMinGripForce[f];
      if (loadedNow) {
        const double x = latest.fingerNormalisedForce[f];
        const double y = latest.fingerNormalisedTorque[f];
        const bool in = latest.fingerInside[f];
        finger.head->setScatterStyle(
            QCPScatterStyle(QCPScatterStyle::ssDisc, in ? kInside : kOutside, 10));
        finger.head->setData(QVector<double>{0.0}, QVector<double>{x}, QVector<double>{y});
        const double c = latest.fingerCor[f];
        finger.lsPoint->setData(
            QVector<double>{0.0}, QVector<double>{std::abs(curves_->normalisedForce(c))},
            QVector<double>{(y < 0.0 ? -1.0 : 1.0) * curves_->normalisedTorque(c)});
        // Two short lines: the view is narrow, most of all with two robots.
        finger.title->setText(
            QStringLiteral("%1finger %2 · %5\nf_nLS %3 · f_n %4 N")
                .arg(robotPrefix(robot, static_cast<int>(robots_.size())))
                .arg(f)
                .arg(QString::number(fnLs, 'f', 2), QString::number(fn, 'f', 2),
                     in ? QStringLiteral("load inside") : QStringLiteral("load outside")));
        finger.title->setTextColor(in ? QColor(0, 110, 80) : kOutside);
      } else {
        finger.head->data()->clear();
        finger.lsPoint->data()->clear();
        finger.title->setText(QStringLiteral("%1finger %2\n%3")
                                  .arg(robotPrefix(robot, static_cast<int>(robots_.size())))
                                  .arg(f)
                                  .arg(fn >= 0.03 ? QStringLiteral("in contact, no load")
                                                  : QStringLiteral("no contact")));
        finger.title->setTextColor(QColor(110, 110, 110));
      }
    }
  }
  replot(QCustomPlot::rpQueuedReplot);
}

int LimitSurfacePlot::trailPoints(int robot, int finger) const {
  const Finger& f =
      robots_.at(static_cast<std::size_t>(robot)).at(static_cast<std::size_t>(finger));
  return f.inside->dataCount() + f.outside->dataCount();
}

QString LimitSurfacePlot::caption(int robot, int finger) const {
  return robots_.at(static_cast<std::size_t>(robot))
      .at(static_cast<std::size_t>(finger))
      .title->text();
}

}  // namespace handover::ui

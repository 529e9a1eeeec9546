// CameraView: the frame scaled to fit, the three kinds of features drawn over it, a legend.
#include "ui/panels/camera_view.hpp"

#include <QPainter>
#include <cmath>
#include <cstring>

namespace handover::ui {
namespace {

const QColor kTracked(0, 200, 120);
const QColor kDesired(60, 150, 255);
const QColor kRemoved(240, 60, 40);

}  // namespace

CameraView::CameraView(QWidget* parent) : QWidget(parent) {
  setMinimumSize(200, 160);
  setAttribute(Qt::WA_OpaquePaintEvent);
  setToolTip(QStringLiteral(
      "Eye-in-hand camera of robot 0 (H2R robot, R2R receiver): green ○ the tracked features s, "
      "blue + their desired positions s*(t) (Eq. 5), red × the points Eq. 7 removed at the last "
      "matching"));
}

void CameraView::setSnapshot(const app::CameraSnapshot& s) {
  sequence_ = s.sequence;
  if (image_.width() != s.width || image_.height() != s.height) {
    image_ = QImage(s.width, s.height, QImage::Format_RGB32);
  }
  for (int row = 0; row < s.height; ++row) {
    std::memcpy(image_.scanLine(row), s.pixels.data() + static_cast<std::size_t>(row) * s.width,
                static_cast<std::size_t>(s.width) * sizeof(std::uint32_t));
  }
  const auto copy = [](const auto& points, int count, std::vector<QPointF>& out) {
    out.clear();
    for (int i = 0; i < count; ++i)
      out.emplace_back(points[static_cast<std::size_t>(i)].u,
                       points[static_cast<std::size_t>(i)].v);
  };
  copy(s.tracked, s.trackedCount, tracked_);
  copy(s.desired, s.desiredCount, desired_);
  copy(s.removed, s.removedCount, removed_);
  stamp_ = s.stamp;
  stale_ = false;
  status_ = QStringLiteral("t = %1 s · %2 · ‖e‖ = %3 mm · %4 tracked, %5 removed")
                .arg(QString::number(s.stamp, 'f', 2), QString::fromUtf8(core::toString(s.state)),
                     QString::number(s.errorNorm * 1e3, 'f', 1))
                .arg(s.trackedCount)
                .arg(s.removedCount);
  update();
}

void CameraView::setTaskTime(double time) {
  const bool stale = !image_.isNull() && time - stamp_ > 0.5;
  if (stale != stale_) {
    stale_ = stale;
    update();
  }
}

void CameraView::setNoCamera(const QString& reason) {
  clear();
  placeholder_ = reason;
  update();
}

void CameraView::clear() {
  image_ = QImage();
  tracked_.clear();
  desired_.clear();
  removed_.clear();
  status_.clear();
  sequence_ = 0;
  placeholder_ = QStringLiteral("waiting for the first camera frame");
  update();
}

void CameraView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(38, 38, 42));
  painter.setRenderHint(QPainter::Antialiasing);
  if (image_.isNull()) {
    painter.setPen(QColor(200, 200, 200));
    painter.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, placeholder_);
    return;
  }
  // The status wraps onto a second line when the dock is too narrow for it.
  const QString status = stale_ ? QStringLiteral("servo off — last frame: ") + status_ : status_;
  const int statusLines = fontMetrics().horizontalAdvance(status) > width() - 12 ? 2 : 1;
  const int statusHeight = statusLines * fontMetrics().height() + 6;
  const int lineHeight = fontMetrics().height() + 6;
  const QRectF area(0, lineHeight, width(), height() - statusHeight - lineHeight);
  const double scale = std::min(area.width() / image_.width(), area.height() / image_.height());
  const QSizeF size(image_.width() * scale, image_.height() * scale);
  const QRectF target(
      QPointF(area.center().x() - size.width() / 2, area.center().y() - size.height() / 2), size);
  painter.drawImage(target, image_);
  const auto map = [&](const QPointF& p) {
    return QPointF(target.left() + p.x() * scale, target.top() + p.y() * scale);
  };
  if (stale_) painter.fillRect(target, QColor(20, 20, 24, 110));
  // Each mark twice: a dark outline under the colour, so it reads on any texture.
  const auto marks = [&](const std::vector<QPointF>& points, const QColor& colour, auto draw) {
    for (const auto& [pen, width] :
         {std::pair{QColor(0, 0, 0, 200), 4.0}, std::pair{colour, 2.0}}) {
      painter.setPen(QPen(pen, width));
      painter.setBrush(Qt::NoBrush);
      for (const QPointF& p : points) draw(map(p));
    }
  };
  marks(removed_, kRemoved, [&](const QPointF& c) {
    painter.drawLine(c + QPointF(-5, -5), c + QPointF(5, 5));
    painter.drawLine(c + QPointF(-5, 5), c + QPointF(5, -5));
  });
  marks(desired_, kDesired, [&](const QPointF& c) {
    painter.drawLine(c + QPointF(-5, 0), c + QPointF(5, 0));
    painter.drawLine(c + QPointF(0, -5), c + QPointF(0, 5));
  });
  marks(tracked_, kTracked, [&](const QPointF& c) { painter.drawEllipse(c, 4.0, 4.0); });

  // Legend and status on dark strips.
  painter.fillRect(QRectF(0, 0, width(), lineHeight), QColor(20, 20, 24, 210));
  painter.fillRect(QRectF(0, height() - statusHeight, width(), statusHeight), QColor(20, 20, 24));
  painter.setPen(QColor(230, 230, 230));
  const QRectF statusRect(6, height() - statusHeight, width() - 12, statusHeight);
  painter.drawText(statusRect, Qt::AlignVCenter | Qt::AlignLeft | Qt::TextWordWrap, status);
  const int y = 3 + fontMetrics().ascent();
  int x = 8;
  const auto legend = [&](const QColor& colour, const QString& text) {
    painter.setPen(colour);
    painter.drawText(x, y, text);
    x += fontMetrics().horizontalAdvance(text) + 12;
  };
  legend(kTracked, QStringLiteral("○ s (tracked)"));
  legend(kDesired, QStringLiteral("+ s*(t)"));
  legend(kRemoved, QStringLiteral("× removed (Eq. 7)"));
}

}  // namespace handover::ui

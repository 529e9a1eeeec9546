// exportPlot: QCustomPlot's own PNG and PDF writers, SVG through QSvgGenerator.
#include "ui/plots/plot_export.hpp"

#include <QFileInfo>
#include <QSvgGenerator>

namespace handover::ui {

bool exportPlot(QCustomPlot& plot, const QString& path, const QString& title, QString* error) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  bool ok = false;
  if (suffix == QLatin1String("png")) {
    ok = plot.savePng(path, plot.width(), plot.height(), 2.0);
  } else if (suffix == QLatin1String("pdf")) {
    ok = plot.savePdf(path, plot.width(), plot.height(), QCP::epNoCosmetic,
                      QStringLiteral("Handover Studio"), title);
  } else if (suffix == QLatin1String("svg")) {
    QSvgGenerator generator;
    generator.setFileName(path);
    generator.setSize(plot.size());
    generator.setViewBox(QRect(QPoint(0, 0), plot.size()));
    generator.setTitle(title);
    QCPPainter painter;
    ok = painter.begin(&generator);
    if (ok) {
      plot.toPainter(&painter, plot.width(), plot.height());
      ok = painter.end();
    }
    ok = ok && QFileInfo::exists(path);
  } else {
    if (error != nullptr) {
      *error = QStringLiteral("%1: unknown image format \"%2\"; allowed .png, .pdf, .svg")
                   .arg(path, suffix);
    }
    return false;
  }
  if (!ok && error != nullptr) *error = QStringLiteral("%1: could not be written").arg(path);
  return ok;
}

}  // namespace handover::ui

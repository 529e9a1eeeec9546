// Writes a QCustomPlot to an image file by its suffix: .png (at twice the widget's size), .pdf or
// .svg — the window's export and the --figure command's.
#pragma once

#include <qcustomplot.h>

#include <QString>

namespace handover::ui {

// False, with the message (the path and what is allowed or went wrong), for another suffix or a
// file that could not be written. `title` is the PDF's and SVG's document title.
bool exportPlot(QCustomPlot& plot, const QString& path, const QString& title,
                QString* error = nullptr);

}  // namespace handover::ui

// What the plots share in how they look: the small fonts of their labels and titles.
#pragma once

#include <QFont>

namespace handover::ui {

// A font of `pointSize` points (bold on request) for axis labels, titles and annotations.
inline QFont smallFont(double pointSize, bool bold = false) {
  QFont font;
  font.setPointSizeF(pointSize);
  font.setBold(bold);
  return font;
}

}  // namespace handover::ui

// What the plots share in how they look: the small fonts of their labels and titles, the colour
// of a safe hold.
#pragma once

#include <QColor>
#include <QFont>

namespace handover::ui {

// A font of `pointSize` points (bold on request) for axis labels, titles and annotations.
inline QFont smallFont(double pointSize, bool bold = false) {
  QFont font;
  font.setPointSizeF(pointSize);
  font.setBold(bold);
  return font;
}

// A safe hold: its markers on the time plots and (lighter, hatched) its spans in the state band.
inline const QColor kHoldColour(200, 30, 30);

}  // namespace handover::ui

// CursorLayer: the cursor's line in every row and band of every column.
#include "ui/plots/cursor_layer.hpp"

namespace handover::ui {

void CursorLayer::reset() {
  columns_.clear();
  time_.reset();
}

void CursorLayer::addColumn(int index) {
  columns_.push_back(grid_.rowPools<QCPItemStraightLine>(index));
}

void CursorLayer::update() {
  for (RowPools<QCPItemStraightLine>& pools : columns_) {
    for (auto& pool : pools) {
      pool.begin();
      if (time_) {
        QCPItemStraightLine* line = pool.next();
        line->setPen(QPen(QColor(220, 0, 60), 1.2));
        line->point1->setCoords(*time_, 0.0);
        line->point2->setCoords(*time_, 1.0);
      }
      pool.end();
    }
  }
}

}  // namespace handover::ui

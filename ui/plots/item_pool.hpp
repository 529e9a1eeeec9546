// A pool of QCustomPlot items of one kind in one axis rect: the plots re-use items from frame to
// frame (visible ones first, the rest hidden) instead of creating and deleting them.
#pragma once

#include <qcustomplot.h>

#include <vector>

namespace handover::ui {

template <typename Item>
class ItemPool {
 public:
  ItemPool() = default;
  // `layer`: where new items go (nullptr: the plot's current layer).
  ItemPool(QCustomPlot* plot, QCPAxisRect* rect, QCPLayer* layer = nullptr)
      : plot_(plot), rect_(rect), layer_(layer) {}

  // Starts a frame: every item becomes available again.
  void begin() { used_ = 0; }
  // The next item (created on first use), visible, clipped to the rect, positions on its axes.
  Item* next() {
    if (used_ == items_.size()) {
      auto* item = new Item(plot_);
      if (layer_ != nullptr) item->setLayer(layer_);
      item->setClipAxisRect(rect_);
      item->setClipToAxisRect(true);
      for (QCPItemPosition* position : item->positions()) {
        position->setAxes(rect_->axis(QCPAxis::atBottom), rect_->axis(QCPAxis::atLeft));
      }
      items_.push_back(item);
    }
    Item* item = items_[used_++];
    item->setVisible(true);
    return item;
  }
  // Ends a frame: the items not used are hidden.
  void end() {
    for (std::size_t i = used_; i < items_.size(); ++i) items_[i]->setVisible(false);
  }
  std::size_t used() const { return used_; }
  Item* at(std::size_t index) const { return items_[index]; }

 private:
  QCustomPlot* plot_ = nullptr;
  QCPAxisRect* rect_ = nullptr;
  QCPLayer* layer_ = nullptr;
  std::vector<Item*> items_;  // owned by the plot
  std::size_t used_ = 0;
};

}  // namespace handover::ui

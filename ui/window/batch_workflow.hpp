// Seed batches: N seeds of the selected scenario in the background (as --seeds N --jobs J), the
// batch panel's progress, result and report, and a run of the batch opened as a recording.
#pragma once

#include <QObject>

class QDockWidget;

namespace handover::ui {

struct WindowParts;
class BatchPanel;

class BatchWorkflow : public QObject {
  Q_OBJECT

 public:
  explicit BatchWorkflow(WindowParts& parts);

  // The batch panel in its dock (the window tabs it with the others).
  QDockWidget* buildDock();
  BatchPanel* batchPanel() const { return batchPanel_; }

  bool runBatch(int seeds, int jobs);

 private:
  void onBatchFinished();

  WindowParts& parts_;
  BatchPanel* batchPanel_ = nullptr;
};

}  // namespace handover::ui

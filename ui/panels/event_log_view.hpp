// The event log view: the log's table (time, robot, machine, from → to, guard, values), kept
// scrolled to the newest entry unless the user scrolled away; activating an entry asks the
// window to pause the view with the cursor at its time.
#pragma once

#include <QTableView>

#include "ui/model/event_log.hpp"

namespace handover::ui {

class EventLogView : public QTableView {
  Q_OBJECT

 public:
  explicit EventLogView(EventLog& log, QWidget* parent = nullptr);

 signals:
  void entryActivated(double time);

 private:
  EventLog& log_;
};

}  // namespace handover::ui

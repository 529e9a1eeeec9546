// MainWindow: building the toolbar, docks and menus, the scenario choice, run control, the view
// timer, the status bar and the persisted layout.
#include "ui/main_window.hpp"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDateTime>
#include <QDialog>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStandardItemModel>
#include <QStatusBar>
#include <QTableWidget>
#include <QToolBar>
#include <QToolButton>
#include <QVBoxLayout>

#include "app/config/parameter_schema.hpp"
#include "app/config/scenario_file.hpp"
#include "app/recording/recording_format.hpp"
#include "app/vision/object_targets.hpp"
#include "ui/panels/camera_view.hpp"
#include "ui/panels/compare_panel.hpp"
#include "ui/panels/cursor_readout.hpp"
#include "ui/panels/event_log_view.hpp"
#include "ui/panels/loop_health_panel.hpp"
#include "ui/panels/parameter_panel.hpp"
#include "ui/plots/limit_surface_plot.hpp"
#include "ui/plots/time_plots.hpp"

// The window's icon lives in the library's resources (ui_resources.qrc); a static library must
// register them itself.
static void initialiseUiResources() {
  Q_INIT_RESOURCE(ui_resources);
}

namespace handover::ui {
namespace {

constexpr int kFrameIntervalMs = 16;  // the view's 60 Hz
constexpr const char* kDefaultScenario = "h2r_r2h_object_A.json";

const app::RunSpeed kRunSpeeds[] = {app::RunSpeed::RealTime, app::RunSpeed::Double,
                                    app::RunSpeed::Quintuple, app::RunSpeed::AsFastAsPossible};

QString speedLabel(app::RunSpeed speed) {
  switch (speed) {
    case app::RunSpeed::RealTime:
      return QStringLiteral("Real time");
    case app::RunSpeed::Double:
      return QStringLiteral("2×");
    case app::RunSpeed::Quintuple:
      return QStringLiteral("5×");
    case app::RunSpeed::AsFastAsPossible:
      return QStringLiteral("As fast as possible");
  }
  return {};
}

QString roleOf(app::MachineKind machine) {
  switch (machine) {
    case app::MachineKind::H2R:
      return QStringLiteral("receives from the human (H2R)");
    case app::MachineKind::R2H:
      return QStringLiteral("gives to the human (R2H)");
    case app::MachineKind::R2RGiver:
      return QStringLiteral("giver (R2R)");
    case app::MachineKind::R2RReceiver:
      return QStringLiteral("receiver (R2R)");
    case app::MachineKind::None:
      break;
  }
  return {};
}

QString taskLabel(const std::string& task) {
  if (task == "h2r+r2h") return QStringLiteral("H2R then R2H");
  if (task == "h2r") return QStringLiteral("H2R (human gives)");
  if (task == "r2h") return QStringLiteral("R2H (robot gives)");
  if (task == "r2r") return QStringLiteral("R2R (robot to robot)");
  return QString::fromStdString(task);
}

void setItemEnabled(QComboBox* box, int index, bool enabled, const QString& tip) {
  auto* model = qobject_cast<QStandardItemModel*>(box->model());
  if (model == nullptr) return;
  QStandardItem* item = model->item(index);
  item->setEnabled(enabled);
  item->setToolTip(tip);
}

}  // namespace

MainWindow::MainWindow(MainWindowOptions options, QWidget* parent)
    : QMainWindow(parent), options_(std::move(options)) {
  const QDir resources(options_.resources);
  objects_ = app::ObjectDatabase::load(resources.filePath(QStringLiteral("objects.json")));
  catalog_ = std::make_unique<app::ScenarioCatalog>(resources.filePath(QStringLiteral("scenarios")),
                                                    objects_);
  settings_ = options_.settingsFile.isEmpty()
                  ? std::make_unique<QSettings>(QStringLiteral("Handover Studio"),
                                                QStringLiteral("Handover Studio"))
                  : std::make_unique<QSettings>(options_.settingsFile, QSettings::IniFormat);
  log_ = new EventLog(this);
  parameters_ = new ParameterSet(
      app::ParameterSchema::load(resources.filePath(QStringLiteral("parameters.json"))), this);
  controller_ = new RunController(store_, *log_, *parameters_, this);
  session_ = new RecordingSession(store_, *log_, this);
  batch_ = new BatchController(this);
  setAcceptDrops(true);

  initialiseUiResources();
  setWindowIcon(QIcon(QStringLiteral(":/icons/handover-studio.svg")));
  auto* central = new QWidget(this);
  auto* layout = new QVBoxLayout(central);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->setSpacing(2);
  banner_ = new QLabel(central);
  banner_->setWordWrap(true);
  banner_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  banner_->setVisible(false);
  banner_->setMargin(6);
  layout->addWidget(banner_);
  plots_ = new TimePlots(store_, *log_, central);
  plots_->setToolTip(QString());
  layout->addWidget(plots_, 1);
  setCentralWidget(central);

  buildActions();
  buildToolBar();
  buildDocks();
  buildMenus();

  statusTime_ = new QLabel(this);
  statusFactor_ = new QLabel(this);
  statusRobots_ = new QLabel(this);
  statusHold_ = new QLabel(this);
  statusVersion_ = new QLabel(this);
  statusTime_->setToolTip(QStringLiteral("the task's clock (simulated time)"));
  statusFactor_->setToolTip(QStringLiteral("real-time factor: task seconds per wall second"));
  statusRobots_->setToolTip(QStringLiteral("each robot's state machine and state"));
  statusHold_->setToolTip(
      QStringLiteral("why a robot holds the object safely (arm stopped, state machine frozen) and "
                     "what the grip does: slip avoidance stays on while the fingertips are "
                     "trusted, the reference freezes when they are not"));
  statusVersion_->setToolTip(QStringLiteral("the parameter version the worker runs with"));
  statusBar()->addWidget(statusTime_);
  statusBar()->addWidget(statusFactor_);
  statusBar()->addWidget(statusRobots_, 1);
  statusBar()->addPermanentWidget(statusHold_);
  statusBar()->addPermanentWidget(statusVersion_);

  connect(controller_, &RunController::stateChanged, this, &MainWindow::updateRunControls);
  connect(controller_, &RunController::message, this,
          [this](const QString& text) { showBanner(text, true); });
  connect(parameters_, &ParameterSet::changed, this,
          [this] { plots_->setParameters(parameters_->values()); });
  connect(plots_, &TimePlots::followingChanged, this, [this](bool following) {
    pauseAction_->setChecked(!following);
    cursor_->showAt(plots_->cursorTime());
  });
  connect(plots_, &TimePlots::cursorMoved, this,
          [this](double t) { cursor_->showAt(std::optional<double>(t)); });
  connect(eventView_, &EventLogView::entryActivated, this, [this](double t) {
    setViewPaused(true);
    plots_->centreOn(t);
    plots_->setCursorTime(t);
  });
  plots_->setParameters(parameters_->values());

  frameTimer_.setInterval(kFrameIntervalMs);
  connect(&frameTimer_, &QTimer::timeout, this, &MainWindow::frame);
  frameTimer_.start();

  loadSettings();
  if (selection_.json.isEmpty()) selectShippedScenario(QString::fromLatin1(kDefaultScenario));
  updateRunControls();
  updateStatus();
  for (const QString& problem : catalog_->problems()) showBanner(problem, true);
}

MainWindow::~MainWindow() {
  frameTimer_.stop();
  if (controller_->running()) controller_->stop();
}

QAction* MainWindow::action(const QString& objectName) const {
  return findChild<QAction*>(objectName);
}

void MainWindow::buildActions() {
  const auto make = [this](const QString& name, const QString& text, const QKeySequence& key,
                           const QString& tip) {
    auto* a = new QAction(text, this);
    a->setObjectName(name);
    a->setShortcut(key);
    a->setToolTip(QStringLiteral("%1 (%2)").arg(tip, key.toString(QKeySequence::NativeText)));
    a->setStatusTip(tip);
    addAction(a);
    return a;
  };
  startAction_ = make(QStringLiteral("start"), QStringLiteral("▶ Start"), QKeySequence(Qt::Key_F5),
                      QStringLiteral("Start the selected scenario"));
  stopAction_ =
      make(QStringLiteral("stop"), QStringLiteral("■ Stop"), QKeySequence(Qt::SHIFT | Qt::Key_F5),
           QStringLiteral("End the run: the object is held, the task stops, the "
                          "recording is completed"));
  holdAction_ = make(QStringLiteral("hold"), QStringLiteral("❚❚ Hold"), QKeySequence(Qt::Key_F6),
                     QStringLiteral("Hold: stop the arm and the state machine; the grip keeps "
                                    "the object, slip avoidance on (again to resume)"));
  estopAction_ = make(QStringLiteral("estop"), QStringLiteral("E-STOP"), QKeySequence(Qt::Key_F12),
                      QStringLiteral("Emergency stop: arm stopped, grip kept with slip "
                                     "avoidance on, nothing resumes until Stop"));
  estopAction_->setShortcutContext(Qt::ApplicationShortcut);
  recordAction_ =
      make(QStringLiteral("record"), QStringLiteral("● Record"), QKeySequence(Qt::CTRL | Qt::Key_R),
           QStringLiteral("Record the next run (CSV + JSON sidecar)"));
  recordAction_->setCheckable(true);
  pauseAction_ =
      make(QStringLiteral("pauseView"), QStringLiteral("Pause view"), QKeySequence(Qt::Key_F8),
           QStringLiteral("Freeze the plots (the run goes on); zoom, pan and the "
                          "cursor work while paused"));
  pauseAction_->setCheckable(true);
  exportAction_ =
      make(QStringLiteral("export"), QStringLiteral("Export plots…"),
           QKeySequence(Qt::CTRL | Qt::Key_E), QStringLiteral("Save the plots as PNG, PDF or SVG"));
  openAction_ = make(QStringLiteral("openScenario"), QStringLiteral("Open scenario…"),
                     QKeySequence(Qt::CTRL | Qt::Key_O), QStringLiteral("Run a scenario file"));
  quitAction_ =
      make(QStringLiteral("quit"), QStringLiteral("Quit"), QKeySequence(Qt::CTRL | Qt::Key_Q),
           QStringLiteral("Quit (a running task is held, stopped and its recording "
                          "completed)"));

  connect(startAction_, &QAction::triggered, this, [this] { startRun(); });
  connect(stopAction_, &QAction::triggered, this, &MainWindow::stopRun);
  connect(holdAction_, &QAction::triggered, this, &MainWindow::toggleHold);
  connect(estopAction_, &QAction::triggered, this, &MainWindow::emergencyStop);
  connect(recordAction_, &QAction::toggled, this, &MainWindow::setRecording);
  connect(pauseAction_, &QAction::toggled, this, &MainWindow::setViewPaused);
  connect(exportAction_, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        this, QStringLiteral("Export plots"), QStringLiteral("handover-plots.png"),
        QStringLiteral("PNG image (*.png);;PDF document (*.pdf);;SVG drawing (*.svg)"));
    if (!path.isEmpty()) exportPlots(path);
  });
  connect(openAction_, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getOpenFileName(
        this, QStringLiteral("Open scenario"), options_.resources + QStringLiteral("/scenarios"),
        QStringLiteral("Scenarios (*.json)"));
    if (!path.isEmpty()) openScenarioFile(path);
  });
  connect(quitAction_, &QAction::triggered, this, &QWidget::close);
}

void MainWindow::buildToolBar() {
  auto* bar = addToolBar(QStringLiteral("Run"));
  bar->setObjectName(QStringLiteral("runToolBar"));
  bar->setMovable(false);

  source_ = new QComboBox(bar);
  source_->setObjectName(QStringLiteral("source"));
  source_->addItems({QStringLiteral("Simulated"), QStringLiteral("Recording"),
                     QStringLiteral("Hardware profile")});
  setItemEnabled(source_, 0, true, QStringLiteral("The simulated world (drivers/sim)"));
  setItemEnabled(source_, 1, true,
                 QStringLiteral("A recorded run (CSV + JSON sidecar): replay it, tune any "
                                "parameter on it (what-if), compare runs"));
  setItemEnabled(source_, 2, true,
                 QStringLiteral("A hardware profile (resources/hardware/*.json): the WSG grippers, "
                                "SUNTouch fingertips and RGB-D camera it names (the arm is "
                                "simulated); Start connects them and runs in real time (README, "
                                "\"Real devices\")"));
  source_->setToolTip(QStringLiteral("Where the run's data come from"));
  connect(source_, qOverload<int>(&QComboBox::activated), this, [this](int index) {
    if (index == 1 && !session_->isOpen()) {
      openRecordingAction_->trigger();
    } else if (index == 2 && !hardware_) {
      const QString path =
          QFileDialog::getOpenFileName(this, QStringLiteral("Open a hardware profile"),
                                       options_.resources + QStringLiteral("/hardware"),
                                       QStringLiteral("Hardware profiles (*.json)"));
      if (!path.isEmpty()) openHardwareProfile(path);
    } else if (index == 0) {
      if (session_->isOpen()) closeRecording();
      if (hardware_) closeHardwareProfile();
    }
    source_->setCurrentIndex(currentSourceIndex());
  });
  bar->addWidget(new QLabel(QStringLiteral(" Source "), bar));
  bar->addWidget(source_);

  scenario_ = new QComboBox(bar);
  scenario_->setObjectName(QStringLiteral("scenario"));
  scenario_->setToolTip(QStringLiteral("A shipped scenario (resources/scenarios) or a file"));
  scenario_->setMinimumContentsLength(16);
  for (const app::ShippedScenario& s : catalog_->shipped()) {
    scenario_->addItem(QString::fromStdString(s.name), s.fileName);
    scenario_->setItemData(scenario_->count() - 1, QString::fromStdString(s.description),
                           Qt::ToolTipRole);
  }
  scenarioGroup_ = {bar->addWidget(new QLabel(QStringLiteral("  Scenario "), bar)),
                    bar->addWidget(scenario_)};

  task_ = new QComboBox(bar);
  task_->setObjectName(QStringLiteral("task"));
  task_->setToolTip(
      QStringLiteral("The task; with the object it picks a shipped scenario or "
                     "composes one from the task's template"));
  for (const std::string& task : app::scenarioTaskNames()) {
    task_->addItem(taskLabel(task), QString::fromStdString(task));
  }
  object_ = new QComboBox(bar);
  object_->setObjectName(QStringLiteral("object"));
  object_->setToolTip(QStringLiteral("The object (resources/objects.json, Table 1)"));
  for (const app::ObjectSpec& o : objects_.objects()) {
    object_->addItem(
        QStringLiteral("%1 — %2").arg(QString::fromStdString(o.id), QString::fromStdString(o.name)),
        QString::fromStdString(o.id));
  }
  scenarioGroup_.push_back(bar->addWidget(new QLabel(QStringLiteral("  Task "), bar)));
  scenarioGroup_.push_back(bar->addWidget(task_));
  scenarioGroup_.push_back(bar->addWidget(new QLabel(QStringLiteral(" Object "), bar)));
  scenarioGroup_.push_back(bar->addWidget(object_));
  // In place of the scenario choosers while a hardware profile is the source.
  profileLabel_ = new QLabel(bar);
  profileLabel_->setObjectName(QStringLiteral("profileLabel"));
  profileAction_ = bar->addWidget(profileLabel_);
  profileAction_->setVisible(false);
  connect(scenario_, qOverload<int>(&QComboBox::activated), this, [this](int index) {
    const QString key = scenario_->itemData(index).toString();
    if (key == QLatin1String("composed")) return;
    if (QFileInfo(key).isAbsolute()) {
      openScenarioFile(key);
    } else {
      selectShippedScenario(key);
    }
  });
  const auto onTaskOrObject = [this] {
    if (selecting_) return;
    selectTaskAndObject(task_->currentData().toString().toStdString(),
                        object_->currentData().toString().toStdString());
  };
  connect(task_, qOverload<int>(&QComboBox::activated), this, onTaskOrObject);
  connect(object_, qOverload<int>(&QComboBox::activated), this, onTaskOrObject);

  bar->addSeparator();
  bar->addAction(startAction_);
  bar->addAction(stopAction_);
  bar->addAction(holdAction_);
  estopButton_ = new QToolButton(bar);
  estopButton_->setDefaultAction(estopAction_);
  estopButton_->setObjectName(QStringLiteral("estopButton"));
  estopButton_->setStyleSheet(QStringLiteral(
      "QToolButton { background: #c8102e; color: white; font-weight: bold; padding: 4px 10px;"
      " border: 2px solid #7a0a1c; border-radius: 4px; }"
      "QToolButton:disabled { background: #e7b3bb; color: #f8e8ea; border-color: #d9a0a9; }"
      "QToolButton:pressed { background: #8f0b21; }"));
  bar->addWidget(estopButton_);
  bar->addAction(recordAction_);
  speedBox_ = new QComboBox(bar);
  speedBox_->setObjectName(QStringLiteral("speed"));
  for (const app::RunSpeed speed : kRunSpeeds) speedBox_->addItem(speedLabel(speed));
  speedBox_->setToolTip(QStringLiteral(
      "Real time: the worker at its 500 Hz deadlines, the camera in its own thread. 2×, 5× and "
      "as fast as possible tick in lockstep (the camera between ticks, reproducible per seed); "
      "the plots still redraw at 60 Hz. Lockstep speeds can change during a run."));
  connect(speedBox_, qOverload<int>(&QComboBox::activated), this,
          [this](int index) { setSpeed(kRunSpeeds[index]); });
  bar->addWidget(new QLabel(QStringLiteral("  Speed "), bar));
  bar->addWidget(speedBox_);

  bar->addSeparator();
  windowBox_ = new QDoubleSpinBox(bar);
  windowBox_->setObjectName(QStringLiteral("window"));
  windowBox_->setRange(TimePlots::kMinWindow, TimePlots::kMaxWindow);
  windowBox_->setDecimals(0);
  windowBox_->setSuffix(QStringLiteral(" s"));
  windowBox_->setValue(plots_->window());
  windowBox_->setToolTip(QStringLiteral("Length of the plots' time window (2–60 s)"));
  connect(windowBox_, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          [this](double seconds) { plots_->setWindow(seconds); });
  bar->addWidget(new QLabel(QStringLiteral(" Window "), bar));
  bar->addWidget(windowBox_);
  bar->addAction(pauseAction_);
}

QDockWidget* MainWindow::addDock(QWidget* widget, const QString& title, const QString& name,
                                 Qt::DockWidgetArea area, bool closable) {
  auto* dock = new QDockWidget(title, this);
  dock->setObjectName(name);
  dock->setWidget(widget);
  QDockWidget::DockWidgetFeatures features =
      QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable;
  if (closable) features |= QDockWidget::DockWidgetClosable;
  dock->setFeatures(features);
  addDockWidget(area, dock);
  return dock;
}

void MainWindow::buildDocks() {
  thresholds_ = new ThresholdStrip(*parameters_, this);
  thresholds_->setToolTip(QStringLiteral("The guards' thresholds; each is a line on its plot"));
  limitSurface_ = new LimitSurfacePlot(store_, this);
  camera_ = new CameraView(this);
  eventView_ = new EventLogView(*log_, this);
  parameterPanel_ = new ParameterPanel(*parameters_, this);
  loopHealth_ = new LoopHealthPanel(this);
  cursor_ = new CursorReadout(store_, this);

  addDock(thresholds_, QStringLiteral("Thresholds"), QStringLiteral("thresholdsDock"),
          Qt::RightDockWidgetArea, false);
  auto* ls = addDock(limitSurface_, QStringLiteral("Limit surface (Figure 3)"),
                     QStringLiteral("limitSurfaceDock"), Qt::RightDockWidgetArea);
  auto* cam = addDock(camera_, QStringLiteral("Camera"), QStringLiteral("cameraDock"),
                      Qt::RightDockWidgetArea);
  auto* events = addDock(eventView_, QStringLiteral("Event log"), QStringLiteral("eventDock"),
                         Qt::BottomDockWidgetArea);
  auto* params = addDock(parameterPanel_, QStringLiteral("Parameters"),
                         QStringLiteral("parameterDock"), Qt::BottomDockWidgetArea);
  auto* health = addDock(loopHealth_, QStringLiteral("Loop health"), QStringLiteral("healthDock"),
                         Qt::BottomDockWidgetArea);
  auto* readout = addDock(cursor_, QStringLiteral("Cursor"), QStringLiteral("cursorDock"),
                          Qt::BottomDockWidgetArea);
  tabifyDockWidget(events, params);
  tabifyDockWidget(params, health);
  tabifyDockWidget(health, readout);
  buildStudies(events);
  events->raise();
  resizeDocks({events}, {230}, Qt::Vertical);
  resizeDocks({ls, cam}, {300, 260}, Qt::Vertical);
  resizeDocks({ls}, {430}, Qt::Horizontal);
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(QStringLiteral("&File"));
  file->addAction(openAction_);
  file->addAction(openRecordingAction_);
  file->addSeparator();
  QAction* saveParameters = file->addAction(QStringLiteral("Save parameters…"));
  saveParameters->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_S));
  connect(saveParameters, &QAction::triggered, parameterPanel_, [this] {
    const QString path = QFileDialog::getSaveFileName(this, QStringLiteral("Save parameter set"),
                                                      QStringLiteral("parameters.json"),
                                                      QStringLiteral("Parameter sets (*.json)"));
    if (!path.isEmpty()) parameterPanel_->saveTo(path);
  });
  QAction* loadParameters = file->addAction(QStringLiteral("Load parameters…"));
  loadParameters->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_L));
  connect(loadParameters, &QAction::triggered, this, [this] {
    const QString path =
        QFileDialog::getOpenFileName(this, QStringLiteral("Load parameter set"), QString(),
                                     QStringLiteral("Parameter sets (*.json)"));
    if (!path.isEmpty()) parameterPanel_->loadFrom(path);
  });
  QAction* recordFolder = file->addAction(QStringLiteral("Recording folder…"));
  connect(recordFolder, &QAction::triggered, this, [this] {
    const QString folder = QFileDialog::getExistingDirectory(
        this, QStringLiteral("Where Record writes"), recordFolder_);
    if (!folder.isEmpty()) recordFolder_ = folder;
  });
  file->addAction(exportAction_);
  file->addSeparator();
  file->addAction(quitAction_);

  QMenu* run = menuBar()->addMenu(QStringLiteral("&Run"));
  run->addActions({startAction_, stopAction_, holdAction_, estopAction_});
  run->addSeparator();
  run->addAction(recordAction_);

  QMenu* view = menuBar()->addMenu(QStringLiteral("&View"));
  view->addAction(pauseAction_);
  view->addSeparator();
  for (QDockWidget* dock : findChildren<QDockWidget*>()) view->addAction(dock->toggleViewAction());

  QMenu* help = menuBar()->addMenu(QStringLiteral("&Help"));
  QAction* shortcuts = help->addAction(QStringLiteral("Keyboard shortcuts"));
  shortcuts->setObjectName(QStringLiteral("shortcuts"));
  shortcuts->setShortcut(QKeySequence(Qt::Key_F1));
  connect(shortcuts, &QAction::triggered, this, &MainWindow::showShortcuts);
  QAction* about = help->addAction(QStringLiteral("About Handover Studio"));
  about->setObjectName(QStringLiteral("about"));
  connect(about, &QAction::triggered, this, &MainWindow::showAbout);
}

void MainWindow::showBanner(const QString& text, bool error) {
  banner_->setStyleSheet(error ? QStringLiteral("background: #fbe3e4; color: #7a1010; border: 1px "
                                                "solid #e0a0a0;")
                               : QStringLiteral("background: #e6f2e6; color: #1d4d1d; border: 1px "
                                                "solid #a8cca8;"));
  banner_->setText(text);
  banner_->setVisible(!text.isEmpty());
}

QString MainWindow::bannerText() const {
  return banner_->isVisible() ? banner_->text() : QString();
}

bool MainWindow::selectShippedScenario(const QString& fileName) {
  for (const app::ShippedScenario& s : catalog_->shipped()) {
    if (s.fileName != fileName) continue;
    ScenarioSelection selection;
    try {
      selection.json = app::readJsonObjectFile(s.path);
    } catch (const std::exception& error) {
      showBanner(QString::fromUtf8(error.what()), true);
      return false;
    }
    selection.label = QString::fromStdString(s.name);
    selection.origin = s.path;
    selection.file = s.path;
    selection.comboKey = s.fileName;
    selection.task = s.task;
    selection.object = s.object;
    applySelection(std::move(selection));
    return true;
  }
  showBanner(QStringLiteral("%1: no such shipped scenario in %2/scenarios")
                 .arg(fileName, options_.resources),
             true);
  return false;
}

bool MainWindow::selectTaskAndObject(const std::string& task, const std::string& object) {
  const app::ComposedScenario composed = catalog_->compose(task, object);
  if (!composed.available) {
    showBanner(QStringLiteral("%1 × %2 is not available: %3")
                   .arg(taskLabel(task), QString::fromStdString(object), composed.reason),
               true);
    showSelectionInChoosers();  // the choosers go back to what runs next
    return false;
  }
  for (const app::ShippedScenario& s : catalog_->shipped()) {
    if (s.task == task && s.object == object) return selectShippedScenario(s.fileName);
  }
  ScenarioSelection selection;
  selection.label = composed.json.value(QStringLiteral("name")).toString();
  selection.origin = composed.origin;
  selection.comboKey = QStringLiteral("composed");
  selection.task = task;
  selection.object = object;
  selection.json = composed.json;
  applySelection(std::move(selection));
  return true;
}

bool MainWindow::openScenarioFile(const QString& path) {
  try {
    const QJsonObject json = app::readJsonObjectFile(path);
    const drivers::sim::ScenarioSpec spec = app::loadScenario(json, path, objects_);
    ScenarioSelection selection;
    selection.label = QString::fromStdString(spec.name);
    selection.origin = path;
    selection.file = QFileInfo(path).absoluteFilePath();
    selection.comboKey = selection.file;
    selection.task = drivers::sim::taskKindName(spec.task);
    selection.object = spec.object.id;
    selection.json = json;
    if (scenario_->findData(selection.file) < 0) {
      scenario_->addItem(QStringLiteral("file: %1").arg(QFileInfo(path).fileName()),
                         selection.file);
      scenario_->setItemData(scenario_->count() - 1, selection.file, Qt::ToolTipRole);
    }
    applySelection(std::move(selection));
    return true;
  } catch (const std::exception& error) {
    showBanner(QString::fromUtf8(error.what()), true);
    return false;
  }
}

void MainWindow::resetRunViews(int robots,
                               const std::vector<std::vector<app::MachineKind>>& machines,
                               const QStringList& titles) {
  store_.reset(robots);
  log_->clear();
  plots_->configure(machines, titles);
  plots_->setParameters(parameters_->values());
  overlay_.reset();
  compare_->setStatus(QStringLiteral("No overlay."));
  limitSurface_->configure(robots, std::make_shared<const core::LimitSurfaceCurves>(
                                       parameters_->values().pressureExponent));
  cursor_->configure(robots);
}

void MainWindow::applySelection(ScenarioSelection selection) {
  if (session_->isOpen()) session_->close();  // back to the simulated world
  hardware_.reset();
  source_->setCurrentIndex(currentSourceIndex());
  selection_ = std::move(selection);
  showSelectionInChoosers();
  setWindowTitle(QStringLiteral("Handover Studio — %1").arg(selection_.label));
  if (!controller_->running()) {
    // Show the run's columns already (one per robot) so the window is ready to start.
    const drivers::sim::ScenarioSpec spec =
        app::loadScenario(selection_.json, selection_.origin, objects_);
    const int robots = std::min<int>(static_cast<int>(spec.robots.size()), app::kMaxRobots);
    const auto machines = machinesOfTask(selection_.task, robots);
    QStringList titles;
    for (int r = 0; r < robots; ++r) {
      QStringList roles;
      for (const app::MachineKind m : machines[static_cast<std::size_t>(r)]) roles << roleOf(m);
      titles << QStringLiteral("robot %1 — %2, %3")
                    .arg(r)
                    .arg(QString::fromStdString(spec.robots[static_cast<std::size_t>(r)].robot),
                         roles.join(QStringLiteral(", then ")));
    }
    resetRunViews(robots, machines, titles);
    // robots[0] servos through its eye-in-hand camera as the H2R robot and the R2R receiver.
    if (app::taskServosThroughCamera(spec.task)) {
      camera_->clear();
    } else {
      camera_->setNoCamera(
          QStringLiteral("No eye-in-hand camera in this task (the H2R robot and the R2R "
                         "receiver carry one)"));
    }
  }
  showBanner(QString(), false);
}

void MainWindow::showSelectionInChoosers() {
  selecting_ = true;
  if (selection_.comboKey == QLatin1String("composed")) {
    // A composed scenario is an entry of its own (replaced by the next one).
    const int existing = scenario_->findData(selection_.comboKey);
    if (existing >= 0) scenario_->removeItem(existing);
    scenario_->addItem(QStringLiteral("%1 (composed)").arg(selection_.label), selection_.comboKey);
    scenario_->setItemData(scenario_->count() - 1, selection_.origin, Qt::ToolTipRole);
  }
  scenario_->setCurrentIndex(scenario_->findData(selection_.comboKey));
  task_->setCurrentIndex(task_->findData(QString::fromStdString(selection_.task)));
  object_->setCurrentIndex(object_->findData(QString::fromStdString(selection_.object)));
  selecting_ = false;
}

QString MainWindow::recordPathFor(const QString& label) const {
  const QString stamp = QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss"));
  return QDir(recordFolder_).filePath(QStringLiteral("%1_%2.csv").arg(label, stamp));
}

bool MainWindow::prepareRecording(const QString& label, QString& path) {
  if (!QDir().mkpath(recordFolder_)) {
    showBanner(QStringLiteral("recording folder %1 cannot be created; choose another with "
                              "File ▸ Recording folder")
                   .arg(recordFolder_),
               true);
    return false;
  }
  path = recordPathFor(label);
  return true;
}

bool MainWindow::startRun() {
  if (controller_->running() || controller_->connecting()) return false;
  if (hardware_) return startHardwareRun();
  drivers::sim::ScenarioSpec spec;
  try {
    spec = app::loadScenario(selection_.json, selection_.origin, objects_);
  } catch (const std::exception& error) {
    showBanner(QString::fromUtf8(error.what()), true);
    return false;
  }
  app::LiveRunOptions options;
  options.speed = speed_;
  options.scenarioFile = selection_.file.isEmpty() ? selection_.origin : selection_.file;
  options.targetDirectory = options_.targetDirectory.toStdString();
  options.realtimePriority = options_.realtimePriority;
  if (recording_ && !prepareRecording(selection_.label, options.recordPath)) return false;
  applySelection(selection_);  // fresh columns, store and log for this run
  if (const std::optional<QString> refusal = controller_->start(spec, selection_.label, options)) {
    showBanner(*refusal, true);
    return false;
  }
  seenCameraSequence_ = 0;
  setViewPaused(false);
  return true;
}

void MainWindow::stopRun() {
  controller_->stop();
}

int MainWindow::currentSourceIndex() const {
  if (session_->isOpen()) return 1;
  return hardware_ ? 2 : 0;
}

bool MainWindow::openHardwareProfile(const QString& path) {
  if (controller_->running() || controller_->connecting()) {
    showBanner(QStringLiteral("Stop the run before choosing a hardware profile (%1)").arg(path),
               true);
    return false;
  }
  app::HardwareProfile profile;
  try {
    profile = app::loadHardwareProfile(path);
  } catch (const std::exception& error) {
    showBanner(QString::fromUtf8(error.what()), true);
    source_->setCurrentIndex(currentSourceIndex());
    return false;
  }
  if (session_->isOpen()) closeRecording();
  hardware_ = std::move(profile);
  showHardwareProfile();
  updateRunControls();
  return true;
}

void MainWindow::closeHardwareProfile() {
  if (!hardware_ || controller_->running() || controller_->connecting()) return;
  hardware_.reset();
  applySelection(selection_);  // the simulated scenario chosen before
  updateRunControls();
}

void MainWindow::showHardwareProfile() {
  const app::HardwareProfile& profile = *hardware_;
  const QString name = QString::fromStdString(profile.name);
  setWindowTitle(QStringLiteral("Handover Studio — %1 (hardware)").arg(name));
  const int robots = std::min<int>(static_cast<int>(profile.robots.size()), app::kMaxRobots);
  const auto machines = machinesOfTask(profile.task, robots);
  QStringList titles, devices;
  for (int r = 0; r < robots; ++r) {
    const app::HardwareRobotProfile& robot = profile.robots[static_cast<std::size_t>(r)];
    QStringList roles;
    for (const app::MachineKind m : machines[static_cast<std::size_t>(r)]) roles << roleOf(m);
    titles << QStringLiteral("robot %1 — %2, %3")
                  .arg(r)
                  .arg(QString::fromStdString(robot.robot), roles.join(QStringLiteral(", then ")));
    const QString camera =
        robot.camera.kind == "none"
            ? QString()
            : QStringLiteral(", camera %1")
                  .arg(QString::fromStdString(robot.camera.kind == "uvc" ? robot.camera.colorDevice
                                                                         : robot.camera.folder));
    devices << QStringLiteral("%1: %2 at %3:%4, fingertips on %5 and %6%8, %7 arm")
                   .arg(QString::fromStdString(robot.robot),
                        QString::fromStdString(robot.gripper.model),
                        QString::fromStdString(robot.gripper.address))
                   .arg(robot.gripper.port)
                   .arg(QString::fromStdString(robot.fingertips.devices[0]),
                        QString::fromStdString(robot.fingertips.devices[1]),
                        QString::fromStdString(robot.arm.kind), camera);
  }
  resetRunViews(robots, machines, titles);
  const app::HardwareCameraProfile& rigCamera = profile.robots.front().camera;
  camera_->setNoCamera(
      rigCamera.kind == "none"
          ? QStringLiteral("No camera on this rig (its profile's camera is \"none\")")
          : QStringLiteral("The rig's camera (%1) feeds the servo; its images are not shown in "
                           "this view yet — the servo error plot shows what it does")
                .arg(QString::fromStdString(rigCamera.kind == "uvc" ? rigCamera.colorDevice
                                                                    : rigCamera.folder)));
  showBanner(
      QStringLiteral(
          "Hardware profile %1 (%2): %3. Start connects every device (up to "
          "%4 s in all) and runs in real time; Source ▸ Simulated goes back to the scenarios.")
          .arg(name, taskLabel(profile.task), devices.join(QStringLiteral("; ")))
          .arg(options_.connectTimeout, 0, 'g', 3),
      false);
}

bool MainWindow::startHardwareRun() {
  app::LiveRunOptions options;
  options.speed = app::RunSpeed::RealTime;
  options.scenarioFile = hardware_->file;
  options.realtimePriority = options_.realtimePriority;
  const QString label = QString::fromStdString(hardware_->name);
  if (recording_ && !prepareRecording(label, options.recordPath)) return false;
  showHardwareProfile();  // fresh columns, store and log for this run
  if (const std::optional<QString> refusal =
          controller_->startHardware(*hardware_, label, options, options_.connectTimeout)) {
    showBanner(*refusal, true);
    return false;
  }
  showBanner(QStringLiteral("Connecting to the devices of %1 …").arg(label), false);
  connectingBanner_ = true;
  setViewPaused(false);
  return true;
}

void MainWindow::toggleHold() {
  if (!controller_->running() || controller_->emergencyStopped()) return;
  if (controller_->holdRequested()) {
    controller_->resume();
  } else {
    controller_->hold();
  }
}

void MainWindow::emergencyStop() {
  controller_->emergencyStop();
}

void MainWindow::setSpeed(app::RunSpeed speed) {
  if (controller_->running() && !controller_->setSpeed(speed)) {
    showBanner(QStringLiteral("A real-time run keeps its speed; the speed between real time and "
                              "lockstep changes at the next Start"),
               false);
  } else {
    speed_ = speed;
    if (!controller_->running()) controller_->setSpeed(speed);
  }
  updateRunControls();
}

void MainWindow::setRecording(bool on) {
  recording_ = on;
  if (recordAction_->isChecked() != on) recordAction_->setChecked(on);
}

void MainWindow::setViewPaused(bool paused) {
  plots_->setFollowing(!paused);
  if (pauseAction_->isChecked() != paused) pauseAction_->setChecked(paused);
  if (!paused) cursor_->showAt(std::nullopt);
}

bool MainWindow::exportPlots(const QString& path) {
  QString error;
  if (!plots_->exportTo(path, &error)) {
    showBanner(error, true);
    return false;
  }
  showBanner(QStringLiteral("plots exported to %1").arg(path), false);
  return true;
}

void MainWindow::updateRunControls() {
  const bool connecting = controller_->connecting();
  const bool running = controller_->running();
  const bool estopped = controller_->emergencyStopped();
  startAction_->setEnabled(!running && !connecting);
  stopAction_->setEnabled(running || connecting);
  holdAction_->setEnabled(running && !estopped);
  holdAction_->setText(controller_->holdRequested() ? QStringLiteral("▶ Resume")
                                                    : QStringLiteral("❚❚ Hold"));
  estopAction_->setEnabled(running);
  recordAction_->setEnabled(!running && !connecting);
  recordAction_->setToolTip(running ? QStringLiteral("Record applies to the next run")
                                    : QStringLiteral("Record the next run (CSV + JSON sidecar) "
                                                     "into %1 (Ctrl+R)")
                                          .arg(recordFolder_));
  source_->setEnabled(!running && !connecting);
  source_->setCurrentIndex(currentSourceIndex());
  const bool simulated = !running && !connecting && !hardware_;
  for (QAction* item : scenarioGroup_) item->setVisible(!hardware_);
  profileAction_->setVisible(hardware_.has_value());
  if (hardware_) {
    profileLabel_->setText(QStringLiteral("  Profile <b>%1</b> (%2) ")
                               .arg(QString::fromStdString(hardware_->name).toHtmlEscaped(),
                                    taskLabel(hardware_->task)));
    profileLabel_->setToolTip(hardware_->file);
  }
  if (connectingBanner_ && !connecting) {
    connectingBanner_ = false;  // connected (the log lists the devices) or refused (message)
    if (running) showBanner(QString(), false);
  }
  scenario_->setEnabled(simulated);
  task_->setEnabled(simulated);
  object_->setEnabled(simulated);
  speedBox_->setCurrentIndex(
      static_cast<int>(std::find(std::begin(kRunSpeeds), std::end(kRunSpeeds),
                                 controller_->running() ? controller_->speed() : speed_) -
                       std::begin(kRunSpeeds)));
  // While a run goes, only the lockstep speeds can change (among themselves).
  const bool realTimeRun = running && controller_->speed() == app::RunSpeed::RealTime;
  for (int i = 0; i < speedBox_->count(); ++i) {
    const bool realTimeItem = kRunSpeeds[i] == app::RunSpeed::RealTime;
    const bool enabled = !running || (!realTimeRun && !realTimeItem);
    setItemEnabled(speedBox_, i, enabled,
                   enabled ? QString()
                           : QStringLiteral("changes between real time and lockstep at the next "
                                            "Start"));
  }
  // A rig runs on the devices' clock: real time only.
  speedBox_->setEnabled(!realTimeRun && !hardware_ && !connecting);
  if (hardware_) speedBox_->setCurrentIndex(0);
  updateStatus();
}

void MainWindow::updateStatus() {
  const app::TelemetryRecord& latest = store_.latest();
  statusTime_->setText(QStringLiteral("t = %1 s").arg(controller_->simulatedTime(), 0, 'f', 3));
  statusFactor_->setText(controller_->running()
                             ? QStringLiteral("×%1 (%2)")
                                   .arg(controller_->realTimeFactor(), 0, 'f', 2)
                                   .arg(QString::fromUtf8(app::runSpeedName(controller_->speed())))
                             : QStringLiteral("stopped"));
  QStringList robots;
  QStringList holds;
  for (int r = 0; r < store_.robotCount(); ++r) {
    const app::RobotTelemetry& robot = latest.robots[r];
    const auto machine = static_cast<app::MachineKind>(robot.machine);
    robots << QStringLiteral("robot %1: %2 · %3")
                  .arg(r)
                  .arg(QString::fromUtf8(app::machineKindName(machine)),
                       QString::fromUtf8(machineStateName(machine, robot.fsmState)));
    if (robot.holdReason != 0) {
      QString hold = QStringLiteral("robot %1 %2")
                         .arg(r)
                         .arg(QString::fromUtf8(
                             app::holdReasonName(static_cast<app::HoldReason>(robot.holdReason))));
      hold += app::holdTrustsFingertips(static_cast<app::HoldReason>(robot.holdReason))
                  ? QStringLiteral(": slip avoidance on")
                  : QStringLiteral(": grip frozen");
      if (robot.holdReason == static_cast<std::uint8_t>(app::HoldReason::ForceNoise)) {
        // SPEC §6 live: which force the measured noise hides.
        hold += QStringLiteral(" (σ_g %1 N hides %2)")
                    .arg(robot.guardNoise, 0, 'f', 2)
                    .arg(robot.noiseRefusal ==
                                 static_cast<std::uint8_t>(app::NoiseRefusal::PullThreshold)
                             ? QStringLiteral("ψ_p")
                             : QStringLiteral("(ν_w − ν_s)·|f_z,i^w|"));
      }
      holds << hold;
    }
  }
  statusRobots_->setText(store_.empty() ? QStringLiteral("ready: press Start (F5)")
                                        : robots.join(QStringLiteral("   ")));
  statusHold_->setText(holds.isEmpty()
                           ? QStringLiteral("hold: none")
                           : QStringLiteral("HOLD: ") + holds.join(QStringLiteral(", ")));
  statusHold_->setStyleSheet(
      holds.isEmpty() ? QString() : QStringLiteral("color: #b01c1c; font-weight: bold;"));
  statusVersion_->setText(
      QStringLiteral("parameters v%1").arg(controller_->workerParameterVersion()));
  parameterPanel_->setVersions(controller_->publishedParameterVersion(),
                               controller_->workerParameterVersion(), controller_->running());
}

QString MainWindow::statusText() const {
  return QStringList{statusTime_->text(), statusFactor_->text(), statusRobots_->text(),
                     statusHold_->text(), statusVersion_->text()}
      .join(QStringLiteral(" | "));
}

void MainWindow::updateLoopHealth() {
  LoopHealth health;
  health.running = controller_->running();
  health.statistics = controller_->statistics();
  const app::LiveRun* run = controller_->run();
  const double rate = parameters_->values().loopRate;
  health.mode = controller_->speed() == app::RunSpeed::RealTime
                    ? QStringLiteral("real time at %1 Hz").arg(rate)
                    : QStringLiteral("lockstep at %1 Hz ticks, %2")
                          .arg(rate)
                          .arg(QString::fromUtf8(app::runSpeedName(controller_->speed())));
  health.realTimeFactor = controller_->realTimeFactor();
  health.hasCamera = controller_->cameraFrameRate() > 0.0 || seenCameraSequence_ > 0;
  health.cameraFrameRate = controller_->cameraFrameRate();
  health.cameraLatency = controller_->cameraLatency();
  health.staleVisionTicks = store_.latest().robots[0].visionStaleTicks;
  if (run != nullptr) {
    health.realtimeMessage = QString::fromStdString(run->realtimeReport().message);
    health.recorderDropped = run->recordedRowsDropped();
  }
  loopHealth_->show(health);
}

void MainWindow::frame() {
  ++frameCount_;
  if (controller_->running()) controller_->drain();
  if (session_->playing()) {
    session_->advance(static_cast<double>(playClock_.restart()) * 1e-3);
  }
  plots_->refresh();
  if (limitSurface_->isVisible()) limitSurface_->refresh();
  if (const app::CameraSnapshot* snapshot = controller_->cameraSnapshot()) {
    if (snapshot->sequence != 0 && snapshot->sequence != seenCameraSequence_) {
      seenCameraSequence_ = snapshot->sequence;
      camera_->setSnapshot(*snapshot);
    }
  }
  if (frameCount_ % 6 == 0) {
    camera_->setTaskTime(store_.latestTime());
    updateStatus();
    if (plots_->following() && cursor_->isVisible()) cursor_->showAt(std::nullopt);
  }
  if (frameCount_ % 15 == 0) updateLoopHealth();
}

void MainWindow::showShortcuts() {
  auto* dialog = new QDialog(this);
  dialog->setObjectName(QStringLiteral("shortcutsDialog"));
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->setWindowTitle(QStringLiteral("Keyboard shortcuts"));
  auto* layout = new QVBoxLayout(dialog);
  const QList<QAction*> listed{startAction_,  stopAction_,         holdAction_,   estopAction_,
                               recordAction_, pauseAction_,        exportAction_, openAction_,
                               quitAction_,   openRecordingAction_};
  auto* table = new QTableWidget(static_cast<int>(listed.size()), 2, dialog);
  table->setHorizontalHeaderLabels({QStringLiteral("key"), QStringLiteral("action")});
  for (int i = 0; i < listed.size(); ++i) {
    table->setItem(i, 0,
                   new QTableWidgetItem(listed[i]->shortcut().toString(QKeySequence::NativeText)));
    table->setItem(i, 1, new QTableWidgetItem(listed[i]->statusTip()));
  }
  table->horizontalHeader()->setStretchLastSection(true);
  table->verticalHeader()->setVisible(false);
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table->resizeColumnToContents(0);
  layout->addWidget(table);
  layout->addWidget(new QLabel(QStringLiteral("Plots, when paused: drag to pan, wheel to zoom, "
                                              "click to place the cursor."),
                               dialog));
  dialog->resize(640, 360);
  dialog->show();
}

void MainWindow::showAbout() {
  QMessageBox::about(
      this, QStringLiteral("About Handover Studio"),
      QStringLiteral("<h3>Handover Studio %1</h3>"
                     "<p>Human-to-robot, robot-to-human and robot-to-robot handovers with "
                     "visual servoing and grip-force control from fingertip sensing.</p>"
                     "<p>Implements the method of: M. Costanzo, G. De Maria, C. Natale, "
                     "<i>Handover Control for Human-Robot and Robot-Robot Collaboration</i>, "
                     "Frontiers in Robotics and AI 8:672995, 2021.</p>"
                     "<p>Qt %2 · QCustomPlot %3</p>")
          .arg(QString::fromLatin1(app::softwareVersion()), QString::fromLatin1(qVersion()),
               QString::fromLatin1(QCUSTOMPLOT_VERSION_STR)));
}

void MainWindow::loadSettings() {
  QSettings& s = *settings_;
  restoreGeometry(s.value(QStringLiteral("window/geometry")).toByteArray());
  restoreState(s.value(QStringLiteral("window/state")).toByteArray());
  const int speed = s.value(QStringLiteral("run/speed"), 0).toInt();
  if (speed >= 0 && speed < 4) speed_ = kRunSpeeds[speed];
  controller_->setSpeed(speed_);
  windowBox_->setValue(s.value(QStringLiteral("view/window"), plots_->window()).toDouble());
  recordFolder_ = options_.recordFolder;
  if (recordFolder_.isEmpty()) {
    recordFolder_ = s.value(QStringLiteral("run/recordFolder"),
                            QDir::home().filePath(QStringLiteral("HandoverStudio/recordings")))
                        .toString();
  }
  setRecording(s.value(QStringLiteral("run/record"), false).toBool());
  const QString file = s.value(QStringLiteral("scenario/file")).toString();
  const QString task = s.value(QStringLiteral("scenario/task")).toString();
  const QString object = s.value(QStringLiteral("scenario/object")).toString();
  bool chosen = false;
  if (!file.isEmpty()) {
    chosen = QFileInfo(file).isAbsolute() ? openScenarioFile(file) : selectShippedScenario(file);
  } else if (!task.isEmpty() && !object.isEmpty()) {
    chosen = selectTaskAndObject(task.toStdString(), object.toStdString());
  }
  if (!chosen) selection_ = {};
}

void MainWindow::saveSettings() {
  QSettings& s = *settings_;
  s.setValue(QStringLiteral("window/geometry"), saveGeometry());
  s.setValue(QStringLiteral("window/state"), saveState());
  s.setValue(QStringLiteral("run/speed"),
             static_cast<int>(std::find(std::begin(kRunSpeeds), std::end(kRunSpeeds), speed_) -
                              std::begin(kRunSpeeds)));
  s.setValue(QStringLiteral("run/record"), recording_);
  s.setValue(QStringLiteral("run/recordFolder"), recordFolder_);
  s.setValue(QStringLiteral("view/window"), plots_->window());
  s.setValue(QStringLiteral("scenario/file"),
             selection_.comboKey == QLatin1String("composed") ? QString() : selection_.comboKey);
  s.setValue(QStringLiteral("scenario/task"), QString::fromStdString(selection_.task));
  s.setValue(QStringLiteral("scenario/object"), QString::fromStdString(selection_.object));
  s.sync();
}

void MainWindow::closeEvent(QCloseEvent* event) {
  // A running task is put in its safe hold, stopped, and its recording completed.
  if (controller_->running()) controller_->stop();
  saveSettings();
  event->accept();
}

}  // namespace handover::ui

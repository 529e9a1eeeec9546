// MainWindow: builds the models, the views and their docks, the toolbar (from the workflows'
// parts) and the menus, and delegates its public API to the workflows of ui/window.
#include "ui/main_window.hpp"

#include <QAction>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QMenuBar>
#include <QToolBar>
#include <QVBoxLayout>

#include "app/config/parameter_schema.hpp"
#include "ui/panels/camera_view.hpp"
#include "ui/panels/cursor_readout.hpp"
#include "ui/panels/event_log_view.hpp"
#include "ui/panels/loop_health_panel.hpp"
#include "ui/panels/parameter_panel.hpp"
#include "ui/plots/limit_surface_plot.hpp"
#include "ui/plots/time_plots.hpp"
#include "ui/window/batch_workflow.hpp"
#include "ui/window/hardware_workflow.hpp"
#include "ui/window/help_dialogs.hpp"
#include "ui/window/recordings_workflow.hpp"
#include "ui/window/run_control.hpp"
#include "ui/window/run_status.hpp"
#include "ui/window/scenario_choice.hpp"
#include "ui/window/window_settings.hpp"
#include "ui/window/window_widgets.hpp"

// The window's icon lives in the library's resources (ui_resources.qrc); a static library must
// register them itself.
static void initialiseUiResources() {
  Q_INIT_RESOURCE(ui_resources);
}

namespace handover::ui {
namespace {

constexpr const char* kDefaultScenario = "h2r_r2h_object_A.json";

}  // namespace

MainWindow::MainWindow(MainWindowOptions options, QWidget* parent)
    : QMainWindow(parent), options_(std::move(options)) {
  const QDir resources(options_.resources);
  objects_ = app::ObjectDatabase::load(resources.filePath(QStringLiteral("objects.json")));
  catalog_ = std::make_unique<app::ScenarioCatalog>(resources.filePath(QStringLiteral("scenarios")),
                                                    objects_);
  auto* log = new EventLog(this);
  auto* parameters = new ParameterSet(
      app::ParameterSchema::load(resources.filePath(QStringLiteral("parameters.json"))), this);
  auto* controller = new RunController(store_, *log, *parameters, this);
  auto* session = new RecordingSession(store_, *log, this);
  auto* batch = new BatchController(this);
  parts_ =
      std::make_unique<WindowParts>(WindowParts{*this, options_, objects_, *catalog_, store_, *log,
                                                *parameters, *controller, *session, *batch});
  status_ = std::make_unique<RunStatus>(*parts_);
  run_ = std::make_unique<RunControl>(*parts_);
  scenarios_ = std::make_unique<ScenarioChoice>(*parts_);
  hardware_ = std::make_unique<HardwareWorkflow>(*parts_);
  recordings_ = std::make_unique<RecordingsWorkflow>(*parts_);
  batches_ = std::make_unique<BatchWorkflow>(*parts_);
  settings_ = std::make_unique<WindowSettings>(*parts_);
  parts_->status = status_.get();
  parts_->run = run_.get();
  parts_->scenarios = scenarios_.get();
  parts_->hardware = hardware_.get();
  parts_->recordings = recordings_.get();
  parts_->batches = batches_.get();
  parts_->settings = settings_.get();
  setAcceptDrops(true);

  initialiseUiResources();
  setWindowIcon(QIcon(QStringLiteral(":/icons/handover-studio.svg")));
  auto* central = new QWidget(this);
  auto* layout = new QVBoxLayout(central);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->setSpacing(2);
  status_->buildBanner(central, layout);
  parts_->plots = new TimePlots(store_, *log, central);
  parts_->plots->setToolTip(QString());
  layout->addWidget(parts_->plots, 1);
  setCentralWidget(central);

  run_->buildActions();
  auto* bar = addToolBar(QStringLiteral("Run"));
  bar->setObjectName(QStringLiteral("runToolBar"));
  bar->setMovable(false);
  scenarios_->buildChoosers(*bar);
  hardware_->buildProfileLabel(*bar);  // in place of the scenario choosers
  run_->buildToolBar(*bar);
  buildDocks();
  buildMenus();
  status_->buildStatusBar();

  run_->connectRunAndViews();
  parts_->plots->setParameters(parameters->values());
  run_->startFrames();

  settings_->load();
  if (scenarios_->selection().json.isEmpty()) {
    scenarios_->selectShippedScenario(QString::fromLatin1(kDefaultScenario));
  }
  run_->updateRunControls();
  status_->updateStatus();
  for (const QString& problem : catalog_->problems()) status_->showBanner(problem, true);
}

MainWindow::~MainWindow() {
  run_->stopFrames();
  if (parts_->controller.running()) parts_->controller.stop();
}

void MainWindow::buildDocks() {
  WindowParts& parts = *parts_;
  parts.thresholds = new ThresholdStrip(parts.parameters, this);
  parts.thresholds->setToolTip(
      QStringLiteral("The guards' thresholds; each is a line on its plot"));
  parts.limitSurface = new LimitSurfacePlot(store_, this);
  parts.camera = new CameraView(this);
  parts.eventView = new EventLogView(parts.log, this);
  parts.parameterPanel = new ParameterPanel(parts.parameters, this);
  parts.loopHealth = new LoopHealthPanel(this);
  parts.cursor = new CursorReadout(store_, this);

  addPanelDock(*this, parts.thresholds, QStringLiteral("Thresholds"),
               QStringLiteral("thresholdsDock"), Qt::RightDockWidgetArea, false);
  auto* ls = addPanelDock(*this, parts.limitSurface, QStringLiteral("Limit surface (Figure 3)"),
                          QStringLiteral("limitSurfaceDock"), Qt::RightDockWidgetArea);
  auto* cam = addPanelDock(*this, parts.camera, QStringLiteral("Camera"),
                           QStringLiteral("cameraDock"), Qt::RightDockWidgetArea);
  auto* events = addPanelDock(*this, parts.eventView, QStringLiteral("Event log"),
                              QStringLiteral("eventDock"), Qt::BottomDockWidgetArea);
  auto* params = addPanelDock(*this, parts.parameterPanel, QStringLiteral("Parameters"),
                              QStringLiteral("parameterDock"), Qt::BottomDockWidgetArea);
  auto* health = addPanelDock(*this, parts.loopHealth, QStringLiteral("Loop health"),
                              QStringLiteral("healthDock"), Qt::BottomDockWidgetArea);
  auto* readout = addPanelDock(*this, parts.cursor, QStringLiteral("Cursor"),
                               QStringLiteral("cursorDock"), Qt::BottomDockWidgetArea);
  tabifyDockWidget(events, params);
  tabifyDockWidget(params, health);
  tabifyDockWidget(health, readout);
  recordings_->buildStudies();
  QDockWidget* batchDock = batches_->buildDock();
  tabifyDockWidget(events, recordings_->whatIfDock());
  tabifyDockWidget(recordings_->whatIfDock(), recordings_->compareDock());
  tabifyDockWidget(recordings_->compareDock(), batchDock);
  events->raise();
  resizeDocks({events}, {230}, Qt::Vertical);
  resizeDocks({ls, cam}, {300, 260}, Qt::Vertical);
  resizeDocks({ls}, {430}, Qt::Horizontal);
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
}

void MainWindow::buildMenus() {
  const RunActions& actions = run_->actions();
  ParameterPanel* parameterPanel = parts_->parameterPanel;
  QMenu* file = menuBar()->addMenu(QStringLiteral("&File"));
  file->addAction(actions.openScenario);
  file->addAction(recordings_->openAction());
  file->addSeparator();
  QAction* saveParameters = file->addAction(QStringLiteral("Save parameters…"));
  saveParameters->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_S));
  connect(saveParameters, &QAction::triggered, parameterPanel, [this, parameterPanel] {
    const QString path = QFileDialog::getSaveFileName(this, QStringLiteral("Save parameter set"),
                                                      QStringLiteral("parameters.json"),
                                                      QStringLiteral("Parameter sets (*.json)"));
    if (!path.isEmpty()) parameterPanel->saveTo(path);
  });
  QAction* loadParameters = file->addAction(QStringLiteral("Load parameters…"));
  loadParameters->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_L));
  connect(loadParameters, &QAction::triggered, this, [this, parameterPanel] {
    const QString path =
        QFileDialog::getOpenFileName(this, QStringLiteral("Load parameter set"), QString(),
                                     QStringLiteral("Parameter sets (*.json)"));
    if (!path.isEmpty()) parameterPanel->loadFrom(path);
  });
  QAction* recordFolder = file->addAction(QStringLiteral("Recording folder…"));
  connect(recordFolder, &QAction::triggered, this, [this] { settings_->chooseRecordFolder(); });
  file->addAction(actions.exportPlots);
  file->addSeparator();
  file->addAction(actions.quit);

  QMenu* run = menuBar()->addMenu(QStringLiteral("&Run"));
  run->addActions({actions.start, actions.stop, actions.hold, actions.estop});
  run->addSeparator();
  run->addAction(actions.record);

  QMenu* view = menuBar()->addMenu(QStringLiteral("&View"));
  view->addAction(actions.pauseView);
  view->addSeparator();
  for (QDockWidget* dock : findChildren<QDockWidget*>()) view->addAction(dock->toggleViewAction());

  QMenu* help = menuBar()->addMenu(QStringLiteral("&Help"));
  QAction* shortcuts = help->addAction(QStringLiteral("Keyboard shortcuts"));
  shortcuts->setObjectName(QStringLiteral("shortcuts"));
  shortcuts->setShortcut(QKeySequence(Qt::Key_F1));
  connect(shortcuts, &QAction::triggered, this, [this] {
    const RunActions& a = run_->actions();
    showShortcutsDialog(this, {a.start, a.stop, a.hold, a.estop, a.record, a.pauseView,
                               a.exportPlots, a.openScenario, a.quit, recordings_->openAction()});
  });
  QAction* about = help->addAction(QStringLiteral("About Handover Studio"));
  about->setObjectName(QStringLiteral("about"));
  connect(about, &QAction::triggered, this, [this] { showAboutDialog(this); });
}

void MainWindow::closeEvent(QCloseEvent* event) {
  // A running task is put in its safe hold, stopped, and its recording completed.
  if (parts_->controller.running()) parts_->controller.stop();
  settings_->save();
  event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  recordings_->dragEnter(event);
}

void MainWindow::dropEvent(QDropEvent* event) {
  recordings_->drop(event);
}

// --- the public API, delegated -----------------------------------------------------------

bool MainWindow::startRun() {
  return run_->startRun();
}
void MainWindow::stopRun() {
  run_->stopRun();
}
void MainWindow::toggleHold() {
  run_->toggleHold();
}
void MainWindow::emergencyStop() {
  run_->emergencyStop();
}
void MainWindow::setSpeed(app::RunSpeed speed) {
  run_->setSpeed(speed);
}
void MainWindow::setRecording(bool on) {
  run_->setRecording(on);
}
void MainWindow::setViewPaused(bool paused) {
  run_->setViewPaused(paused);
}
bool MainWindow::exportPlots(const QString& path) {
  return run_->exportPlots(path);
}
void MainWindow::frame() {
  run_->frame();
}
QAction* MainWindow::action(const QString& objectName) const {
  return findChild<QAction*>(objectName);
}
QString MainWindow::bannerText() const {
  return status_->bannerText();
}
QString MainWindow::statusText() const {
  return status_->statusText();
}

bool MainWindow::selectShippedScenario(const QString& fileName) {
  return scenarios_->selectShippedScenario(fileName);
}
bool MainWindow::selectTaskAndObject(const std::string& task, const std::string& object) {
  return scenarios_->selectTaskAndObject(task, object);
}
bool MainWindow::openScenarioFile(const QString& path) {
  return scenarios_->openScenarioFile(path);
}
const ScenarioSelection& MainWindow::selection() const {
  return scenarios_->selection();
}

bool MainWindow::openHardwareProfile(const QString& path) {
  return hardware_->openHardwareProfile(path);
}
void MainWindow::closeHardwareProfile() {
  hardware_->closeHardwareProfile();
}
const app::HardwareProfile* MainWindow::hardwareProfile() const {
  return hardware_->profile();
}

bool MainWindow::openRecording(const QString& csvPath) {
  return recordings_->openRecording(csvPath);
}
void MainWindow::closeRecording() {
  recordings_->closeRecording();
}
bool MainWindow::overlayRecording(const QString& csvPath) {
  return recordings_->overlayRecording(csvPath);
}
bool MainWindow::overlayLastRun() {
  return recordings_->overlayLastRun();
}
bool MainWindow::alignOverlayAt(const QString& transitionKey) {
  return recordings_->alignOverlayAt(transitionKey);
}
void MainWindow::clearOverlay() {
  recordings_->clearOverlay();
}
const RunSnapshot* MainWindow::overlay() const {
  return recordings_->overlay();
}
double MainWindow::overlayOffset() const {
  return recordings_->overlayOffset();
}
bool MainWindow::runBatch(int seeds, int jobs) {
  return batches_->runBatch(seeds, jobs);
}

// --- parts ---------------------------------------------------------------------------------

TimelineBar* MainWindow::timeline() const {
  return recordings_->timeline();
}
WhatIfPanel* MainWindow::whatIfPanel() const {
  return recordings_->whatIfPanel();
}
ComparePanel* MainWindow::comparePanel() const {
  return recordings_->comparePanel();
}
BatchPanel* MainWindow::batchPanel() const {
  return batches_->batchPanel();
}

}  // namespace handover::ui

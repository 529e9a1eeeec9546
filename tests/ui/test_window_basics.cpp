// The window as it opens and as a desktop application: title and ready state, the source
// chooser, task × object scenarios, shortcuts and help, plot export, remembered choices, and the
// one-line refusal without a display.
#include <QImage>
#include <QProcess>
#include <QProcessEnvironment>
#include <QSignalSpy>
#include <QStandardItemModel>
#include <QTest>

#include "ui/panels/camera_view.hpp"
#include "ui/plots/time_plots.hpp"
#include "window_test_support.hpp"

using namespace handover;
using namespace handover::ui;
using ui::testing::WindowFixture;

class WindowBasics : public QObject {
  Q_OBJECT

 private slots:
  void opensOnObjectAReadyToStart();
  void sourceChooserOffersTheWorldRecordingsAndHardwareProfiles();
  void taskAndObjectComposeAScenarioOrSayWhyNot();
  void everyRunControlHasAShortcutListedUnderHelp();
  void plotsExportAsPngPdfAndSvg();
  void layoutAndLastChoicesPersist();
  void withoutADisplayItSaysSoInOneLineAndExitsWith2();
};

void WindowBasics::opensOnObjectAReadyToStart() {
  WindowFixture f;
  MainWindow& w = f.open();
  QCOMPARE(w.windowTitle(), QStringLiteral("Handover Studio — h2r_r2h_object_A"));
  QCOMPARE(w.selection().task, std::string("h2r+r2h"));
  QCOMPARE(w.selection().object, std::string("A"));
  QVERIFY(w.action(QStringLiteral("start"))->isEnabled());
  QVERIFY(!w.action(QStringLiteral("stop"))->isEnabled());
  QVERIFY(!w.action(QStringLiteral("hold"))->isEnabled());
  QVERIFY(!w.action(QStringLiteral("estop"))->isEnabled());
  QCOMPARE(w.timePlots()->columns(), 1);
  QVERIFY(w.statusText().contains(QStringLiteral("press Start")));
  QVERIFY(w.bannerText().isEmpty());
  // Every control says what it does.
  for (const QString& name :
       {QStringLiteral("start"), QStringLiteral("stop"), QStringLiteral("hold"),
        QStringLiteral("estop"), QStringLiteral("record"), QStringLiteral("pauseView")}) {
    QVERIFY2(!w.action(name)->toolTip().isEmpty(), qPrintable(name));
  }
  for (const QString& name :
       {QStringLiteral("source"), QStringLiteral("scenario"), QStringLiteral("task"),
        QStringLiteral("object"), QStringLiteral("speed")}) {
    auto* box = w.findChild<QComboBox*>(name);
    QVERIFY2(box != nullptr && !box->toolTip().isEmpty(), qPrintable(name));
  }
}

void WindowBasics::sourceChooserOffersTheWorldRecordingsAndHardwareProfiles() {
  WindowFixture f;
  MainWindow& w = f.open();
  auto* source = w.findChild<QComboBox*>(QStringLiteral("source"));
  QVERIFY(source != nullptr);
  QCOMPARE(source->count(), 3);
  auto* model = qobject_cast<QStandardItemModel*>(source->model());
  QVERIFY(model != nullptr);
  QVERIFY(model->item(0)->isEnabled());
  QVERIFY(model->item(1)->isEnabled());  // recordings open in the window
  QVERIFY(model->item(2)->isEnabled());  // hardware profiles too (test_window_hardware)
  QVERIFY(model->item(1)->toolTip().contains(QStringLiteral("what-if")));
  QVERIFY(model->item(2)->toolTip().contains(QStringLiteral("WSG")));
}

void WindowBasics::taskAndObjectComposeAScenarioOrSayWhyNot() {
  WindowFixture f;
  MainWindow& w = f.open();
  QVERIFY(w.selectTaskAndObject("r2h", "B"));
  QCOMPARE(w.selection().task, std::string("r2h"));
  QCOMPARE(w.selection().object, std::string("B"));
  QVERIFY(w.selection().origin.contains(QStringLiteral("composed from")));
  QVERIFY(w.windowTitle().contains(QStringLiteral("r2h_object_B")));
  auto* scenario = w.findChild<QComboBox*>(QStringLiteral("scenario"));
  QVERIFY(scenario->currentText().contains(QStringLiteral("composed")));

  // A shipped combination picks the shipped file.
  QVERIFY(w.selectTaskAndObject("r2r", "C"));
  QCOMPARE(w.selection().label, QStringLiteral("r2r_object_C"));
  QCOMPARE(w.timePlots()->columns(), 2);

  // R2R with the bottle cannot be composed (the template's grasp points lie outside it): the
  // loader's message says which field.
  QVERIFY(!w.selectTaskAndObject("r2r", "A"));
  QVERIFY2(w.bannerText().contains(QStringLiteral("not available")) &&
               w.bannerText().contains(QStringLiteral("robots[")),
           qPrintable(w.bannerText()));
  QCOMPARE(w.selection().label, QStringLiteral("r2r_object_C"));  // unchanged

  // Choosing in the toolbar: task H2R, object E.
  auto* task = w.findChild<QComboBox*>(QStringLiteral("task"));
  auto* object = w.findChild<QComboBox*>(QStringLiteral("object"));
  ui::testing::chooseInCombo(w, QStringLiteral("task"), task->findData(QStringLiteral("h2r")));
  ui::testing::chooseInCombo(w, QStringLiteral("object"), object->findData(QStringLiteral("E")));
  QCOMPARE(w.selection().task, std::string("h2r"));
  QCOMPARE(w.selection().object, std::string("E"));

  // Any scenario file; a broken one is refused with the loader's message.
  QVERIFY(w.openScenarioFile(QString::fromUtf8(HANDOVER_RESOURCE_DIR) +
                             QStringLiteral("/scenarios/h2r_r2h_object_B.json")));
  QCOMPARE(w.selection().object, std::string("B"));
  const QString broken = QDir(f.folder.path()).filePath(QStringLiteral("broken.json"));
  QFile file(broken);
  QVERIFY(file.open(QIODevice::WriteOnly));
  file.write("{\"schema\": \"handover-studio/scenario\", \"version\": 1, \"task\": \"h2x\"}");
  file.close();
  QVERIFY(!w.openScenarioFile(broken));
  QVERIFY2(w.bannerText().contains(broken), qPrintable(w.bannerText()));
  QCOMPARE(w.selection().object, std::string("B"));
}

void WindowBasics::everyRunControlHasAShortcutListedUnderHelp() {
  WindowFixture f;
  MainWindow& w = f.open();
  for (const QString& name :
       {QStringLiteral("start"), QStringLiteral("stop"), QStringLiteral("hold"),
        QStringLiteral("estop"), QStringLiteral("record"), QStringLiteral("pauseView"),
        QStringLiteral("export"), QStringLiteral("openScenario"), QStringLiteral("quit")}) {
    QAction* a = w.action(name);
    QVERIFY2(a != nullptr && !a->shortcut().isEmpty(), qPrintable(name));
  }
  QCOMPARE(w.action(QStringLiteral("estop"))->shortcutContext(), Qt::ApplicationShortcut);
  w.action(QStringLiteral("shortcuts"))->trigger();
  auto* dialog = w.findChild<QDialog*>(QStringLiteral("shortcutsDialog"));
  QVERIFY(dialog != nullptr);
  auto* table = dialog->findChild<QTableWidget*>();
  QVERIFY(table != nullptr);
  QStringList keys;
  for (int row = 0; row < table->rowCount(); ++row) keys << table->item(row, 0)->text();
  QVERIFY(keys.contains(
      w.action(QStringLiteral("estop"))->shortcut().toString(QKeySequence::NativeText)));
  QVERIFY(keys.contains(QStringLiteral("F5")));
  QVERIFY(w.action(QStringLiteral("about")) != nullptr);
  dialog->close();
}

void WindowBasics::plotsExportAsPngPdfAndSvg() {
  WindowFixture f;
  MainWindow& w = f.open();
  const QDir dir(f.folder.path());
  QVERIFY(w.exportPlots(dir.filePath(QStringLiteral("plots.png"))));
  const QImage png(dir.filePath(QStringLiteral("plots.png")));
  QVERIFY(!png.isNull());
  QCOMPARE(png.width(), 2 * w.timePlots()->width());
  QVERIFY(w.exportPlots(dir.filePath(QStringLiteral("plots.pdf"))));
  QFile pdf(dir.filePath(QStringLiteral("plots.pdf")));
  QVERIFY(pdf.open(QIODevice::ReadOnly));
  QVERIFY(pdf.read(5) == "%PDF-");
  QVERIFY(w.exportPlots(dir.filePath(QStringLiteral("plots.svg"))));
  QFile svg(dir.filePath(QStringLiteral("plots.svg")));
  QVERIFY(svg.open(QIODevice::ReadOnly));
  const QByteArray text = svg.readAll();
  QVERIFY(text.contains("<svg"));
  QVERIFY(text.contains("force [N]"));  // vector text, not a picture of it
  QVERIFY(!w.exportPlots(dir.filePath(QStringLiteral("plots.bmpx"))));
  QVERIFY(w.bannerText().contains(QStringLiteral("allowed .png, .pdf, .svg")));
}

void WindowBasics::layoutAndLastChoicesPersist() {
  WindowFixture f;
  {
    MainWindow& w = f.open();
    QVERIFY(w.selectTaskAndObject("r2h", "C"));
    w.setSpeed(app::RunSpeed::Quintuple);
    w.setRecording(true);
    w.findChild<QDoubleSpinBox*>(QStringLiteral("window"))->setValue(25.0);
    w.close();
  }
  MainWindow& again = f.open();
  QCOMPARE(again.selection().task, std::string("r2h"));
  QCOMPARE(again.selection().object, std::string("C"));
  QCOMPARE(again.controller().speed(), app::RunSpeed::Quintuple);
  QVERIFY(again.action(QStringLiteral("record"))->isChecked());
  QCOMPARE(again.timePlots()->window(), 25.0);
}

void WindowBasics::withoutADisplayItSaysSoInOneLineAndExitsWith2() {
  for (const bool unreachable : {false, true}) {
    QProcess process;
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    environment.remove(QStringLiteral("QT_QPA_PLATFORM"));
    environment.remove(QStringLiteral("WAYLAND_DISPLAY"));
    environment.remove(QStringLiteral("DISPLAY"));
    if (unreachable) environment.insert(QStringLiteral("DISPLAY"), QStringLiteral(":93517"));
    environment.insert(QStringLiteral("HOME"), QDir::tempPath());
    process.setProcessEnvironment(environment);
    process.start(QString::fromUtf8(HANDOVER_STUDIO_BINARY), {});
    QVERIFY(process.waitForFinished(120000));
    QCOMPARE(process.exitStatus(), QProcess::NormalExit);
    QCOMPARE(process.exitCode(), 2);
    const QString err = QString::fromLocal8Bit(process.readAllStandardError()).trimmed();
    QVERIFY2(err.contains(QStringLiteral("--headless")), qPrintable(err));
    QVERIFY2(!err.contains(QLatin1Char('\n')), qPrintable(err));  // one line
  }
}

QTEST_MAIN(WindowBasics)
#include "test_window_basics.moc"

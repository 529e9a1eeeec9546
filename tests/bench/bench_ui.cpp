// The window's figures (reported, never asserted), with Qt on the offscreen platform:
// - BM_GuiFrame: one 60 Hz frame (new samples in, every plot redrawn) with every plot live, two
//   robots (an R2R layout) and a 10 s window of 500 Hz data: median and p99 frame time, fps.
// - BM_WorkerPeriodWindowVsHeadless: the worker's period p99 and overruns at 500 Hz real time on
//   the simulated world, once drained by a plain thread (headless) and once with the window open
//   and redrawing, alternating (HANDOVER_BENCH_ROUNDS rounds, default 3, of
//   HANDOVER_BENCH_RUNTIME_SECONDS each, default 10).
// - BM_ResidentMemoryOverALongRun: resident memory of the window running as fast as possible
//   after 1, 2 and 10 minutes of the task's clock (HANDOVER_BENCH_LONG_RUN_MINUTES, default 10);
//   the signal store fills its 61 s retention in the first minute and stays flat after it.
#include <benchmark/benchmark.h>

#include <unistd.h>
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QThread>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "app/config/object_database.hpp"
#include "app/config/parameter_schema.hpp"
#include "app/config/scenario_file.hpp"
#include "app/session/live_run.hpp"
#include "build_paths.hpp"
#include "scenario_runner_support.hpp"
#include "ui/main_window.hpp"
#include "ui/plots/limit_surface_plot.hpp"
#include "ui/plots/time_plots.hpp"

namespace {

using namespace handover;

double envNumber(const char* name, double fallback) {
  const char* text = std::getenv(name);
  if (text == nullptr) return fallback;
  const double value = std::atof(text);
  return value > 0.0 ? value : fallback;
}

ui::MainWindowOptions windowOptions(const QTemporaryDir& folder) {
  ui::MainWindowOptions o;
  o.resources = QString::fromUtf8(HANDOVER_RESOURCE_DIR);
  o.settingsFile = QDir(folder.path()).filePath(QStringLiteral("settings.ini"));
  o.recordFolder = folder.path();
  return o;
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto index = static_cast<std::size_t>(std::clamp(q, 0.0, 1.0) * (values.size() - 1));
  return values[index];
}

// Telemetry of two robots with signals that move (so every graph and the LS trail are busy).
app::TelemetryRecord syntheticRecord(std::uint64_t tick) {
  app::TelemetryRecord r;
  r.tick = tick;
  r.time = static_cast<double>(tick) * 0.002;
  r.robotCount = 2;
  for (int i = 0; i < 2; ++i) {
    app::RobotTelemetry& robot = r.robots[i];
    const double t = r.time + i;
    robot.machine = static_cast<std::uint8_t>(i == 0 ? app::MachineKind::R2RReceiver
                                                     : app::MachineKind::R2RGiver);
    robot.fsmState = static_cast<std::uint8_t>(static_cast<int>(t / 3.0) % 3);
    robot.gripForce = 8.0 + 3.0 * std::sin(t);
    robot.gripReference = robot.gripForce + 0.2;
    robot.minGripForce = 6.0 + 2.0 * std::sin(1.3 * t);
    robot.tangentialForce = 1.0 + 0.3 * std::cos(2.0 * t);
    robot.pullForce = 0.5 * std::sin(0.7 * t);
    robot.verticalForce = -0.8 + 0.1 * std::sin(5.0 * t);
    robot.torsion = 0.02 * std::sin(3.0 * t);
    robot.slipVelocity = 0.05 * std::sin(11.0 * t);
    robot.virtualSlipVelocity = 0.03 * std::sin(7.0 * t);
    robot.virtualAngle = 0.05 * std::sin(0.5 * t);
    robot.servoError = 0.01 * std::exp(-0.1 * t);
    for (int f = 0; f < 2; ++f) {
      robot.fingerLoaded[f] = true;
      robot.fingerNormalForce[f] = robot.gripForce / 2;
      robot.fingerNormalisedForce[f] = 0.5 + 0.3 * std::sin(t + f);
      robot.fingerNormalisedTorque[f] = 0.5 * std::cos(t + f);
      robot.fingerInside[f] = std::sin(t + f) < 0.5;
      robot.fingerCor[f] = 1.0 + std::sin(t);
    }
  }
  return r;
}

void BM_GuiFrame(benchmark::State& state) {
  QTemporaryDir folder;
  ui::MainWindow window(windowOptions(folder));
  window.resize(1600, 1000);
  window.show();
  window.selectShippedScenario(QStringLiteral("r2r_object_C.json"));  // two robot columns
  window.timePlots()->setWindow(10.0);
  ui::SignalStore& store = window.store();
  std::uint64_t tick = 0;
  for (; tick < 5000; ++tick) store.append(syntheticRecord(tick));  // a full 10 s window
  QApplication::processEvents();
  // Each plot's replot is timed between its beforeReplot and afterReplot signals.
  QElapsedTimer replotClock;
  replotClock.start();
  qint64 timePlotsNs = 0, limitSurfaceNs = 0, replotStart = 0;
  for (QCustomPlot* plot : {static_cast<QCustomPlot*>(window.timePlots()),
                            static_cast<QCustomPlot*>(window.limitSurfacePlot())}) {
    qint64* total = plot == window.timePlots() ? &timePlotsNs : &limitSurfaceNs;
    QObject::connect(plot, &QCustomPlot::beforeReplot, plot,
                     [&replotStart, &replotClock] { replotStart = replotClock.nsecsElapsed(); });
    QObject::connect(plot, &QCustomPlot::afterReplot, plot, [&replotStart, &replotClock, total] {
      *total += replotClock.nsecsElapsed() - replotStart;
    });
  }
  std::vector<double> frames, updates, timePlots, limitSurface;
  for (auto _ : state) {
    timePlotsNs = limitSurfaceNs = 0;
    QElapsedTimer timer;
    timer.start();
    for (int i = 0; i < 8; ++i) store.append(syntheticRecord(tick++));  // 1/60 s at 500 Hz
    window.frame();  // the 60 Hz timer's work: drain, update the views, queue their replots
    const qint64 updated = timer.nsecsElapsed();
    QApplication::processEvents();  // the queued replots and the widgets' paint events
    frames.push_back(static_cast<double>(timer.nsecsElapsed()) * 1e-9);
    updates.push_back(static_cast<double>(updated) * 1e-9);
    timePlots.push_back(static_cast<double>(timePlotsNs) * 1e-9);
    limitSurface.push_back(static_cast<double>(limitSurfaceNs) * 1e-9);
  }
  state.counters["median_ms"] = quantile(frames, 0.5) * 1e3;
  state.counters["p99_ms"] = quantile(frames, 0.99) * 1e3;
  // Where a frame goes (medians): the window's update, the time plots' and the LS view's replot.
  state.counters["update_ms"] = quantile(updates, 0.5) * 1e3;
  state.counters["time_plots_ms"] = quantile(timePlots, 0.5) * 1e3;
  state.counters["limit_surface_ms"] = quantile(limitSurface, 0.5) * 1e3;
  state.counters["fps_at_median"] = 1.0 / std::max(1e-9, quantile(frames, 0.5));
  state.counters["points_per_graph"] =
      window.timePlots()->graph(ui::SignalId::GripForce, 0)->dataCount();
}
BENCHMARK(BM_GuiFrame)->Unit(benchmark::kMillisecond);

// Argument 1: the worker asks for SCHED_FIFO and mlockall as the application does (as root here
// it gets them); 0: a normal thread, where the window's redraws compete with it.
void BM_WorkerPeriodWindowVsHeadless(benchmark::State& state) {
  const bool realtimePriority = state.range(0) != 0;
  const double seconds = envNumber("HANDOVER_BENCH_RUNTIME_SECONDS", 10.0);
  const auto parameters = app::testing::defaultParameters();
  const auto curves = std::make_shared<const core::LimitSurfaceCurves>(4.0);
  const int rounds = static_cast<int>(envNumber("HANDOVER_BENCH_ROUNDS", 3.0));
  for (auto _ : state) {
    // Headless and window segments alternate, so that the machine's own jitter (a VM's timer
    // wake-ups vary by minutes) falls on both alike; the figures are medians over the rounds.
    std::vector<double> headlessP99, windowP99, headlessMax, windowMax;
    double headlessOverruns = 0.0, windowOverruns = 0.0, headlessTicks = 0.0, windowTicks = 0.0;
    for (int round = 0; round < rounds; ++round) {
      {
        // Headless: the run drained by a plain loop at 60 Hz.
        app::LiveRunOptions options;
        options.speed = app::RunSpeed::RealTime;
        options.realtimePriority = realtimePriority;
        app::LiveRun run(app::testing::r2hFromHoldingScenario(seconds), parameters, curves,
                         options);
        run.start();
        while (!run.workerFinished()) {
          app::TelemetryRecord record;
          while (run.telemetry().pop(record)) benchmark::DoNotOptimize(record.tick);
          app::RuntimeEvent event;
          while (run.events().pop(event)) benchmark::DoNotOptimize(event.time);
          std::this_thread::sleep_for(std::chrono::milliseconds(16));
        }
        const app::LoopStatistics s = run.statistics();
        headlessP99.push_back(s.period.p99);
        headlessMax.push_back(s.period.max);
        headlessOverruns += static_cast<double>(s.overruns);
        headlessTicks += static_cast<double>(s.ticks);
        state.counters["fifo_granted"] = run.realtimeReport().fifoGranted ? 1.0 : 0.0;
        run.finish(true);
      }
      {
        // The window: R2H of A composed and started from the window, redrawing at 60 Hz.
        QTemporaryDir folder;
        ui::MainWindowOptions o = windowOptions(folder);
        o.realtimePriority = realtimePriority;
        ui::MainWindow window(o);
        window.resize(1600, 1000);
        window.show();
        window.selectTaskAndObject("r2h", "A");
        window.setSpeed(app::RunSpeed::RealTime);
        window.startRun();
        QElapsedTimer timer;
        timer.start();
        while (timer.elapsed() < static_cast<qint64>(seconds * 1000.0)) {
          QApplication::processEvents(QEventLoop::AllEvents, 5);
          QThread::msleep(1);
        }
        const app::LoopStatistics s = window.controller().statistics();
        windowP99.push_back(s.period.p99);
        windowMax.push_back(s.period.max);
        windowOverruns += static_cast<double>(s.overruns);
        windowTicks += static_cast<double>(s.ticks);
        window.stopRun();
      }
    }
    state.counters["headless_period_p99_us"] = quantile(headlessP99, 0.5) * 1e6;
    state.counters["window_period_p99_us"] = quantile(windowP99, 0.5) * 1e6;
    state.counters["headless_period_max_us"] = quantile(headlessMax, 1.0) * 1e6;
    state.counters["window_period_max_us"] = quantile(windowMax, 1.0) * 1e6;
    state.counters["headless_overruns_per_10k"] = 1e4 * headlessOverruns / headlessTicks;
    state.counters["window_overruns_per_10k"] = 1e4 * windowOverruns / windowTicks;
    state.counters["p99_ratio"] =
        quantile(windowP99, 0.5) / std::max(1e-12, quantile(headlessP99, 0.5));
  }
}
BENCHMARK(BM_WorkerPeriodWindowVsHeadless)
    ->ArgName("fifo")
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

double residentMegabytes() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1048576.0;
}

void BM_ResidentMemoryOverALongRun(benchmark::State& state) {
  const double minutes = envNumber("HANDOVER_BENCH_LONG_RUN_MINUTES", 10.0);
  for (auto _ : state) {
    QTemporaryDir folder;
    const QString scenario = QDir(folder.path()).filePath(QStringLiteral("long.json"));
    {
      // The object A experiment, lasting the whole measurement: after R2H End the world goes on
      // and every plot keeps receiving data.
      QJsonObject json =
          app::readJsonObjectFile(QString::fromUtf8(HANDOVER_RESOURCE_DIR) +
                                  QStringLiteral("/scenarios/h2r_r2h_object_A.json"));
      json[QStringLiteral("duration")] = minutes * 60.0 + 5.0;
      QFile file(scenario);
      file.open(QIODevice::WriteOnly);
      file.write(QJsonDocument(json).toJson());
    }
    ui::MainWindow window(windowOptions(folder));
    window.resize(1600, 1000);
    window.show();
    window.openScenarioFile(scenario);
    window.timePlots()->setWindow(60.0);
    window.setSpeed(app::RunSpeed::AsFastAsPossible);
    window.startRun();
    double atOne = 0.0;
    double atTwo = 0.0;  // the store has reached its retention (61 s) by then
    double atTen = 0.0;
    QElapsedTimer wall;
    wall.start();
    while (window.controller().running()) {
      QApplication::processEvents(QEventLoop::AllEvents, 5);
      const double t = window.controller().simulatedTime();
      if (atOne == 0.0 && t >= 60.0) atOne = residentMegabytes();
      if (atTwo == 0.0 && t >= 120.0) atTwo = residentMegabytes();
      if (t >= minutes * 60.0) {
        atTen = residentMegabytes();
        break;
      }
    }
    state.counters["rss_after_1_min_MB"] = atOne;
    state.counters["rss_after_2_min_MB"] = atTwo;
    state.counters["rss_after_run_MB"] = atTen;
    state.counters["minutes_of_task_time"] = minutes;
    state.counters["change_percent"] = atOne > 0.0 ? 100.0 * (atTen - atOne) / atOne : 0.0;
    state.counters["change_after_2_min_percent"] =
        atTwo > 0.0 ? 100.0 * (atTen - atTwo) / atTwo : 0.0;
    state.counters["wall_s"] = static_cast<double>(wall.elapsed()) * 1e-3;
    window.stopRun();
  }
}
BENCHMARK(BM_ResidentMemoryOverALongRun)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", qgetenv("QT_QPA_PLATFORM").isEmpty() ? QByteArray("offscreen")
                                                                  : qgetenv("QT_QPA_PLATFORM"));
  QApplication application(argc, argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

// The real main window, shown on a (virtual) X display and driven like a user drives it:
// open the sample session, edit a bound, run a pipeline in the worker, cancel, import a bad
// file, look at the screen.

#include <QVTKOpenGLNativeWidget.h>
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QImage>
#include <QMenuBar>
#include <QMouseEvent>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

#include "core/common/units.h"
#include "core/session/session_file.h"
#include "ui/mainwindow/main_window.h"
#include "ui/plots/chart_view.h"
#include "ui/plots/session_plots.h"
#include "ui/plots/trial_plots.h"
#include "ui/run/analysis_runner.h"
#include "ui/session/session_document.h"
#include "ui/session/session_panel.h"
#include "ui/settings/settings_panel.h"
#include "ui/view3d/putter_view.h"

namespace {

using puttkin::ui::MainWindow;

// Standard deviation of the grey level: a blank (one-colour) image has none.
double greyLevelSpread(const QImage& image) {
  double sum = 0.0, sumSquares = 0.0;
  const int step = 4;
  int count = 0;
  for (int y = 0; y < image.height(); y += step) {
    for (int x = 0; x < image.width(); x += step) {
      const double grey = qGray(image.pixel(x, y));
      sum += grey;
      sumSquares += grey * grey;
      ++count;
    }
  }
  const double mean = sum / count;
  return std::sqrt(std::max(0.0, sumSquares / count - mean * mean));
}

/// Pixels of `image` within a Manhattan distance `tolerance` of `colour`, below the top
/// `skipTop_px` rows (where the 3D view's legend shows every colour whatever the scene).
int pixelsNear(const QImage& image, const QColor& colour, int tolerance, int skipTop_px) {
  int count = 0;
  for (int y = skipTop_px; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const QRgb pixel = image.pixel(x, y);
      if (std::abs(qRed(pixel) - colour.red()) + std::abs(qGreen(pixel) - colour.green()) +
              std::abs(qBlue(pixel) - colour.blue()) <=
          tolerance) {
        ++count;
      }
    }
  }
  return count;
}

/// Drags with the left button on `view` from time from_s to time to_s, as a hand does
/// (press, moves, release); with `escape` the Esc key is pressed before the release.
void dragOnChart(puttkin::ui::ChartView* view, double from_s, double to_s, bool escape = false) {
  QWidget* viewport = view->viewport();
  const QPoint from = view->viewportPositionOf(from_s);
  const QPoint to = view->viewportPositionOf(to_s);
  const auto send = [&](QEvent::Type type, const QPoint& at, Qt::MouseButtons buttons) {
    QMouseEvent event(type, at, viewport->mapToGlobal(at), Qt::LeftButton, buttons, Qt::NoModifier);
    QApplication::sendEvent(viewport, &event);
  };
  send(QEvent::MouseButtonPress, from, Qt::LeftButton);
  for (int step = 1; step <= 4; ++step) {
    send(QEvent::MouseMove, from + (to - from) * step / 4, Qt::LeftButton);
  }
  if (escape) QTest::keyClick(view, Qt::Key_Escape);
  send(QEvent::MouseButtonRelease, to, Qt::NoButton);
}

/// The head sensor's mount rotation in the window's current model.
Eigen::Quaterniond headMount(MainWindow& window) {
  const puttkin::model::PutterModel& model = window.document()->model();
  return Eigen::Quaterniond(model.sensors[*model.findSensor("head")].rotationSensorToLink);
}

double angleBetween_deg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b) * puttkin::kRadToDeg;
}

/// A shown main window with the sample session open, errors not modal.
void openSample(MainWindow& window) {
  window.setInteractive(false);
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  QVERIFY2(window.openSampleSession(), qPrintable(window.lastMessage()));
  QCOMPARE(window.document()->trialCount(), std::size_t{22});
}

}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    // Keep the tests' layout and recent files away from the user's.
    QStandardPaths::setTestModeEnabled(true);
    QSettings().clear();
  }

  void showsMenusDocksAndA3dView() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.windowTitle().contains(QStringLiteral("Puttkin")));
    QStringList menus;
    for (QAction* action : window.menuBar()->actions()) menus << action->text();
    QCOMPARE(menus, (QStringList{"&File", "&Edit", "&Run", "&View", "&Help"}));
    QStringList docks;
    for (QDockWidget* dock : window.findChildren<QDockWidget*>()) docks << dock->windowTitle();
    for (const char* expected :
         {"Session", "Settings", "Putter model", "Trial plots", "Session plots", "Log"}) {
      QVERIFY2(docks.contains(QString::fromLatin1(expected)), expected);
    }
    QVERIFY(window.findChild<QVTKOpenGLNativeWidget*>() != nullptr);
  }

  void runsTheProposedPipelineOnOneTrialInTheWorker() {
    MainWindow window;
    openSample(window);
    QVERIFY(!window.isWindowModified());
    window.sessionPanel()->setCurrentTrial(0);
    QCOMPARE(window.sessionPanel()->statusText(0), QStringLiteral("not run"));

    // Edit the head-height bound as a user would: the document takes it, the title is marked.
    QVERIFY(
        window.settingsPanel()->setNumber(QStringLiteral("estimation.swing.height_m.upper"), 0.08));
    QCOMPARE(window.document()->settings().estimation.swing.height_m.upper, 0.08);
    QVERIFY(window.isWindowModified());

    window.setCheckedPipelines({QStringLiteral("proposed")});
    QSignalSpy finished(&window, &MainWindow::runFinished);
    window.runSelectedTrial();
    QVERIFY(window.isRunning());
    QVERIFY(finished.wait(60000));
    QCOMPARE(finished.first().first().toBool(), false);  // not cancelled

    const puttkin::ui::TrialState& state = window.document()->trials()[0];
    QVERIFY2(state.analysis != nullptr, qPrintable(state.error));
    QVERIFY(!state.stale);
    QCOMPARE(state.analysis->pipelines.size(), std::size_t{1});
    QCOMPARE(state.analysis->pipelines[0].pipeline, std::string("proposed"));
    QVERIFY(state.analysis->reference.has_value());
    QCOMPARE(window.sessionPanel()->statusText(0), QStringLiteral("done"));
    // The plots and the 3D view show it: the pipeline's series plus the reference.
    QVERIFY(window.trialPlots()->seriesCount(QStringLiteral("Position")) >= 2);
    QVERIFY(window.putterView()->pathCount() >= 2);
    QCOMPARE(window.sessionPlots()->barSetCount(), 1);

    // A phase-detection edit moves the drawn static window at once, before any re-run.
    const double addressEnd_s = window.trialPlots()->shownPhases().staticBefore.end_s;
    QVERIFY(
        window.settingsPanel()->setNumber(QStringLiteral("estimation.phases.staticMargin_s"), 0.6));
    QVERIFY(std::abs(window.trialPlots()->shownPhases().staticBefore.end_s - (addressEnd_s - 0.3)) <
            0.015);
    window.undoStack()->undo();
    QCOMPARE(window.trialPlots()->shownPhases().staticBefore.end_s, addressEnd_s);

    // Another edit (the beta range) makes the result stale; undo brings the range back and
    // leaves the height bound as it was.
    QVERIFY(window.settingsPanel()->setNumber(QStringLiteral("estimation.bounds.beta_rad_s.upper"),
                                              0.3));
    QCOMPARE(window.sessionPanel()->statusText(0), QStringLiteral("stale"));
    window.undoStack()->undo();
    QCOMPARE(window.document()->settings().estimation.bounds.beta_rad_s.upper, 0.5);
    QCOMPARE(window.document()->settings().estimation.swing.height_m.upper, 0.08);
  }

  void theReferencesLowPassIsASettingThatRescoresTheTrial() {
    MainWindow window;
    openSample(window);
    window.sessionPanel()->setCurrentTrial(0);
    window.setCheckedPipelines({QStringLiteral("fused")});
    QSignalSpy finished(&window, &MainWindow::runFinished);
    const auto runAndScoreHead = [&]() {
      finished.clear();
      window.runSelectedTrial();
      if (!finished.wait(60000)) return -1.0;
      const puttkin::ui::TrialState& state = window.document()->trials()[0];
      if (state.analysis == nullptr || state.analysis->validations.size() != 1) return -1.0;
      const std::size_t head = *state.analysis->input.model.findSensor("head");
      return state.analysis->validations[0].sensors.at(head).metrics.window.orientation_deg();
    };
    QCOMPARE(window.document()->settings().validation.reference.lowPassCutoff_hz, 12.0);
    const double lowPassed_deg = runAndScoreHead();
    QVERIFY(lowPassed_deg > 0.0);

    // Each frame's own fit, as a researcher would compare: the trial is stale until run again,
    // and then scores the markers' noise too (0.3 mm on a head plate: about 0.4 deg per frame).
    QVERIFY(window.settingsPanel()->setNumber(
        QStringLiteral("validation.reference.lowPassCutoff_hz"), 0.0));
    QCOMPARE(window.sessionPanel()->statusText(0), QStringLiteral("stale"));
    const double perFrame_deg = runAndScoreHead();
    QVERIFY(perFrame_deg > 0.0);
    QVERIFY2(perFrame_deg > lowPassed_deg + 0.05,
             qPrintable(QStringLiteral("per-frame fits %1 deg, low-passed %2 deg")
                            .arg(perFrame_deg)
                            .arg(lowPassed_deg)));
    window.undoStack()->undo();
    QCOMPARE(window.document()->settings().validation.reference.lowPassCutoff_hz, 12.0);
  }

  void dragsAPhaseBoundaryToOverrideTheDetection() {
    MainWindow window;
    window.resize(1500, 950);
    openSample(window);
    window.sessionPanel()->setCurrentTrial(0);
    window.setCheckedPipelines({QStringLiteral("standard")});
    QSignalSpy finished(&window, &MainWindow::runFinished);
    window.runSelectedTrial();
    QVERIFY(finished.wait(60000));
    auto* tabs = window.trialPlots()->findChild<QTabWidget*>();
    QVERIFY(tabs != nullptr);
    for (int i = 0; i < tabs->count(); ++i) {
      if (tabs->tabText(i) == QLatin1String("Signals")) tabs->setCurrentIndex(i);
    }
    QTest::qWait(100);
    puttkin::ui::ChartView* gyro = window.trialPlots()->phaseHandleViews().at(2);
    QVERIFY(gyro->isVisible());
    const puttkin::estimation::PhaseSegmentation detected = window.trialPlots()->shownPhases();
    QCOMPARE(gyro->timeHandleTimes().size(), 6);
    QCOMPARE(gyro->timeHandleTimes().at(1), detected.swing.begin_s);

    // Esc during the drag puts the boundary back and leaves the session alone.
    const int edits = window.undoStack()->count();
    dragOnChart(gyro, detected.swing.begin_s, detected.swing.begin_s - 0.4, true);
    QCOMPARE(window.undoStack()->count(), edits);
    QCOMPARE(gyro->timeHandleTimes().at(1), detected.swing.begin_s);

    // Drag the takeaway side of the address window 0.4 s earlier: stored in the session,
    // the trial stale, the phases redrawn at once, undoable.
    const double target_s = detected.swing.begin_s - 0.4;
    dragOnChart(gyro, detected.swing.begin_s, target_s);
    const puttkin::io::SessionTrial& trial = window.document()->session().trials[0];
    QVERIFY2(std::abs(trial.phases.swingBegin_s - target_s) < 0.01,
             qPrintable(QString::number(trial.phases.swingBegin_s)));
    QVERIFY(std::isnan(trial.phases.impact_s));
    QCOMPARE(window.sessionPanel()->statusText(0), QStringLiteral("stale"));
    QVERIFY(std::abs(window.trialPlots()->shownPhases().swing.begin_s - target_s) < 0.006);
    QCOMPARE(window.trialPlots()->shownPhases().impact.time_s, detected.impact.time_s);
    QCOMPARE(window.undoStack()->count(), edits + 1);
    QDir().mkpath(QStringLiteral(PUTTKIN_SCREENSHOT_DIR));
    QVERIFY(window.trialPlots()->grab().save(
        QStringLiteral(PUTTKIN_SCREENSHOT_DIR "/phase_boundaries.png")));

    // A top dragged past the impact is refused with the reason; nothing changes.
    dragOnChart(gyro, detected.top.time_s, detected.impact.time_s + 0.2);
    QVERIFY2(window.lastMessage().contains(QLatin1String("order")),
             qPrintable(window.lastMessage()));
    QVERIFY(std::isnan(window.document()->session().trials[0].phases.top_s));
    QCOMPARE(window.undoStack()->count(), edits + 1);

    // The next run uses the boundary set by hand; so does a saved and reopened session.
    const double byHand_s = window.document()->session().trials[0].phases.swingBegin_s;
    window.runSelectedTrial();
    QVERIFY(finished.wait(60000));
    const auto& analysis = window.document()->trials()[0].analysis;
    QVERIFY(std::abs(analysis->input.phases.swing.begin_s - byHand_s) < 0.006);
    QVERIFY(std::abs(analysis->input.phases.staticBefore.end_s - byHand_s) < 0.006);
    QTemporaryDir folder;
    QVERIFY(window.saveSessionAs(folder.filePath(QStringLiteral("s.json"))));
    const puttkin::io::Session saved =
        puttkin::io::loadSession(folder.filePath(QStringLiteral("s.json")).toStdString());
    QCOMPARE(saved.trials[0].phases.swingBegin_s, byHand_s);

    // Undo the move (past the run, which is not an edit): the detected phases are back.
    window.undoStack()->undo();
    QVERIFY(window.document()->session().trials[0].phases.empty());
    QCOMPARE(window.trialPlots()->shownPhases().swing.begin_s, detected.swing.begin_s);
    window.undoStack()->redo();
    QCOMPARE(window.document()->session().trials[0].phases.swingBegin_s, byHand_s);
    window.resetPhaseBoundaries();
    QVERIFY(window.document()->session().trials[0].phases.empty());
  }

  void appliesTheFusedMountCorrectionAsAnUndoableModelEdit() {
    MainWindow window;
    openSample(window);
    window.sessionPanel()->setCurrentTrial(0);
    QVERIFY(!window.applyFusedMountCorrection());  // nothing estimated yet
    QVERIFY(window.lastMessage().contains(QLatin1String("fused")));
    window.setCheckedPipelines({QStringLiteral("fused")});
    QSignalSpy finished(&window, &MainWindow::runFinished);
    window.runSelectedTrial();
    QVERIFY(finished.wait(60000));
    const auto& analysis = window.document()->trials()[0].analysis;
    QVERIFY(analysis && !analysis->pipelines.empty());
    QVERIFY(!analysis->pipelines[0].mountCorrections.empty());
    const Eigen::Quaterniond before = headMount(window);
    QVERIFY(window.applyFusedMountCorrection());
    const double turned_deg = angleBetween_deg(before, headMount(window));
    const double estimated_deg = analysis->pipelines[0].mountCorrections[0].rotation_deg.norm();
    QVERIFY2(std::abs(turned_deg - estimated_deg) < 1e-6,
             qPrintable(QStringLiteral("%1 vs %2 deg").arg(turned_deg).arg(estimated_deg)));
    QVERIFY(turned_deg > 0.1);  // the sample session's head sits off the model's mount
    QCOMPARE(window.sessionPanel()->statusText(0), QStringLiteral("stale"));
    QVERIFY(!window.applyFusedMountCorrection());  // stale: it would turn the mount twice
    window.undoStack()->undo();
    QVERIFY(before.angularDistance(headMount(window)) < 1e-12);
  }

  void appliesTheSessionsMountCorrectionAsTheMedianOfItsTrials() {
    MainWindow window;
    openSample(window);
    QVERIFY(!window.applySessionMountCorrection());  // nothing estimated yet
    QVERIFY(window.lastMessage().contains(QLatin1String("fused")));
    window.setCheckedPipelines({QStringLiteral("fused")});
    QSignalSpy finished(&window, &MainWindow::runFinished);
    for (int trial : {0, 1}) {
      window.sessionPanel()->setCurrentTrial(trial);
      window.runSelectedTrial();
      QVERIFY(finished.wait(60000));
    }
    // The median of two trials is their mean, per axis.
    Eigen::Vector3d mean_deg = Eigen::Vector3d::Zero();
    for (std::size_t trial : {0u, 1u}) {
      const auto& analysis = window.document()->trials()[trial].analysis;
      QVERIFY(analysis && !analysis->pipelines.empty());
      QVERIFY(!analysis->pipelines[0].mountCorrections.empty());
      mean_deg += 0.5 * analysis->pipelines[0].mountCorrections[0].rotation_deg;
    }
    const Eigen::Quaterniond before = headMount(window);
    QVERIFY(window.applySessionMountCorrection());
    const double turned_deg = angleBetween_deg(before, headMount(window));
    QVERIFY2(std::abs(turned_deg - mean_deg.norm()) < 1e-6,
             qPrintable(QStringLiteral("%1 vs %2 deg").arg(turned_deg).arg(mean_deg.norm())));
    QVERIFY2(window.undoStack()->undoText().contains(QLatin1String("median of 2 trials")),
             qPrintable(window.undoStack()->undoText()));
    QCOMPARE(window.sessionPanel()->statusText(0), QStringLiteral("stale"));
    // The stale results are relative to the old model: not applied a second time.
    QVERIFY(!window.applySessionMountCorrection());
    QVERIFY(window.lastMessage().contains(QLatin1String("stale")));
    window.undoStack()->undo();
    QVERIFY(before.angularDistance(headMount(window)) < 1e-12);
  }

  void cancelStopsARunWithinAFractionOfASecond() {
    MainWindow window;
    openSample(window);
    QSignalSpy started(window.runner(), &puttkin::ui::AnalysisRunner::progress);
    QSignalSpy finished(&window, &MainWindow::runFinished);
    window.runAllTrials();
    QVERIFY(started.wait(30000));  // an optimiser is running
    QElapsedTimer clock;
    clock.start();
    window.cancelRun();
    QVERIFY(finished.wait(5000));
    const qint64 stop_ms = clock.elapsed();
    QCOMPARE(finished.first().first().toBool(), true);
    QVERIFY2(stop_ms < 500, qPrintable(QStringLiteral("stopped after %1 ms").arg(stop_ms)));
    std::size_t analysed = 0;
    for (const auto& trial : window.document()->trials()) analysed += trial.analysis ? 1 : 0;
    QVERIFY(analysed < 22);
    QVERIFY(!window.isRunning());
  }

  void theWindowNeverStallsWhileASessionRuns() {
    MainWindow window;
    openSample(window);
    window.setCheckedPipelines({QStringLiteral("standard"), QStringLiteral("proposed")});
    // A 5 ms timer on the GUI thread: the longest gap between its ticks is the longest
    // time the event loop was blocked. "While the session runs" ends when the last trial's
    // result has been taken in; the redraw of the shown trial's 3D scene after that (one
    // render, about 0.1 s on this machine's software OpenGL) is reported separately.
    QElapsedTimer clock;
    qint64 last_ms = 0;
    qint64 longestGapWhileRunning_ms = 0;
    qint64 longestGapOverall_ms = 0;
    int finishedTrials = 0;
    QTimer ticker;
    ticker.setInterval(5);
    QObject::connect(&ticker, &QTimer::timeout, [&] {
      const qint64 now_ms = clock.elapsed();
      const qint64 gap_ms = now_ms - last_ms;
      longestGapOverall_ms = std::max(longestGapOverall_ms, gap_ms);
      if (finishedTrials < 22)
        longestGapWhileRunning_ms = std::max(longestGapWhileRunning_ms, gap_ms);
      last_ms = now_ms;
    });
    QObject::connect(window.runner(), &puttkin::ui::AnalysisRunner::trialFinished,
                     [&] { ++finishedTrials; });
    QSignalSpy finished(&window, &MainWindow::runFinished);
    window.runAllTrials();
    clock.start();
    ticker.start();
    QVERIFY(finished.wait(120000));
    const qint64 run_ms = clock.elapsed();
    QTest::qWait(300);  // a tick after the end-of-run redraw
    ticker.stop();
    std::size_t analysed = 0;
    for (const auto& trial : window.document()->trials()) analysed += trial.analysis ? 1 : 0;
    QCOMPARE(analysed, std::size_t{22});
    qInfo(
        "22 trials in %lld ms; longest event-loop stall while running: %lld ms, including "
        "the redraw when the run ended: %lld ms",
        run_ms, longestGapWhileRunning_ms, longestGapOverall_ms);
    QVERIFY2(longestGapWhileRunning_ms < 50,
             qPrintable(QStringLiteral("stalled %1 ms").arg(longestGapWhileRunning_ms)));
  }

  void exportsTheReportInAWorker() {
    MainWindow window;
    openSample(window);
    window.setCheckedPipelines({QStringLiteral("standard")});
    QSignalSpy ran(&window, &MainWindow::runFinished);
    window.runAllTrials();
    QVERIFY(ran.wait(60000));
    // The run's end redraws the shown trial (one 3D render, 0.1-0.2 s on software OpenGL,
    // theWindowNeverStallsWhileASessionRuns reports it apart): let it land before the
    // export's window opens, or it is counted as the export's stall (measured 60-180 ms).
    QTest::qWait(500);
    QTemporaryDir folder;
    const QString pdf = folder.filePath(QStringLiteral("report.pdf"));

    // The event loop keeps turning while the worker writes (a 5 ms timer's longest gap).
    QElapsedTimer clock;
    qint64 last_ms = 0;
    qint64 longestGap_ms = 0;
    QTimer ticker;
    ticker.setInterval(5);
    QObject::connect(&ticker, &QTimer::timeout, [&] {
      longestGap_ms = std::max(longestGap_ms, clock.elapsed() - last_ms);
      last_ms = clock.elapsed();
    });

    QSignalSpy finished(&window, &MainWindow::reportFinished);
    QVERIFY(window.exportReport(pdf));
    clock.start();  // as the run's stall test: from the moment the action has returned
    ticker.start();
    QVERIFY(window.isExportingReport());
    QVERIFY(!window.exportReport(pdf));  // one at a time
    QVERIFY(finished.wait(60000));
    const qint64 export_ms = clock.elapsed();
    ticker.stop();
    const int pages = finished.first().at(0).toInt();
    QVERIFY2(pages >= 1 + 22, qPrintable(finished.first().at(1).toString()));
    QFile written(pdf);
    QVERIFY(written.open(QIODevice::ReadOnly));
    QCOMPARE(written.read(5), QByteArray("%PDF-"));
    qInfo("report of 22 trials: %d pages in %lld ms; longest event-loop stall %lld ms", pages,
          export_ms, longestGap_ms);
    QVERIFY2(longestGap_ms < 50, qPrintable(QStringLiteral("stalled %1 ms").arg(longestGap_ms)));

    // Cancel (Esc's action) stops it and leaves no file.
    const QString cancelled = folder.filePath(QStringLiteral("cancelled.pdf"));
    QVERIFY(window.exportReport(cancelled));
    window.cancelRun();
    QVERIFY(finished.wait(60000));
    QCOMPARE(finished.last().at(0).toInt(), 0);
    QVERIFY(finished.last().at(1).toString().isEmpty());
    QVERIFY(!QFile::exists(cancelled));
  }

  void aMalformedImportIsRefusedAndTheSessionStaysAsItWas() {
    MainWindow window;
    openSample(window);
    const std::string before = puttkin::io::formatSession(window.document()->session());
    QTemporaryDir folder;
    const QString path = folder.filePath(QStringLiteral("broken_imu.txt"));
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("PacketCounter\tAcc_X\tAcc_Y\n1\t0.1\tabc\n");
    file.close();
    QVERIFY(!window.importRecording(path, false));
    QVERIFY2(window.lastMessage().contains(QStringLiteral("broken_imu.txt")),
             qPrintable(window.lastMessage()));
    QCOMPARE(puttkin::io::formatSession(window.document()->session()), before);
    QCOMPARE(window.document()->trialCount(), std::size_t{22});
    QVERIFY(!window.isWindowModified());
  }

  void rendersANonBlankScreenshotOfTheWindowAndThe3dView() {
    MainWindow window;
    window.resize(1500, 950);
    openSample(window);
    window.sessionPanel()->setCurrentTrial(0);
    window.setCheckedPipelines(
        {QStringLiteral("standard"), QStringLiteral("partial"), QStringLiteral("proposed")});
    QSignalSpy finished(&window, &MainWindow::runFinished);
    window.runSelectedTrial();
    QVERIFY(finished.wait(60000));
    QTest::qWait(300);
    const QImage view = window.putterView()->grabImage();
    QVERIFY(!view.isNull());
    QDir().mkpath(QStringLiteral(PUTTKIN_SCREENSHOT_DIR));
    QVERIFY(window.grab().save(QStringLiteral(PUTTKIN_SCREENSHOT_DIR "/main_window.png")));
    QVERIFY(view.save(QStringLiteral(PUTTKIN_SCREENSHOT_DIR "/view3d.png")));
    QVERIFY(window.export3dView(QStringLiteral(PUTTKIN_SCREENSHOT_DIR "/view3d_export.png")));
    QVERIFY(window.trialPlots()->exportCurrentChart(
        QStringLiteral(PUTTKIN_SCREENSHOT_DIR "/trial_plot.svg")));
    QVERIFY(window.sessionPlots()->exportChart(
        QStringLiteral(PUTTKIN_SCREENSHOT_DIR "/session_plot.png")));
    QVERIFY2(greyLevelSpread(view) > 5.0, "the 3D view rendered a blank image");
    // The scene itself, not only its legend: the proposed pipeline's path is drawn.
    const int pathPixels = pixelsNear(view, QColor(40, 170, 80), 60, view.height() / 3);
    qInfo("3D view: %d pixels of the proposed path below its legend", pathPixels);
    QVERIFY2(pathPixels > 50, qPrintable(QStringLiteral("%1 pixels of the proposed path in the "
                                                        "3D view")
                                             .arg(pathPixels)));
    QVERIFY2(greyLevelSpread(window.grab().toImage()) > 5.0, "the window rendered blank");
    // The stacked position charts share their height out evenly although the top one also
    // carries the title and the legend (its plot was a third as tall, its axis title cut).
    auto* tabs = window.trialPlots()->findChild<QTabWidget*>();
    QVERIFY(tabs != nullptr);
    const QList<puttkin::ui::ChartView*> stacked =
        tabs->currentWidget()->findChildren<puttkin::ui::ChartView*>();
    QCOMPARE(stacked.size(), 3);
    double lowest_px = 1e9, highest_px = 0.0;
    for (puttkin::ui::ChartView* chart : stacked) {
      lowest_px = std::min(lowest_px, chart->chart()->plotArea().height());
      highest_px = std::max(highest_px, chart->chart()->plotArea().height());
    }
    qInfo("position plot heights %.0f-%.0f px", lowest_px, highest_px);
    QVERIFY2(highest_px - lowest_px < 0.15 * highest_px,
             qPrintable(QStringLiteral("plot heights %1-%2 px").arg(lowest_px).arg(highest_px)));
  }

  void exportsTheResultsAsTheBatchCommandWritesThem() {
    MainWindow window;
    openSample(window);
    window.sessionPanel()->setCurrentTrial(1);
    window.setCheckedPipelines({QStringLiteral("standard")});
    QSignalSpy finished(&window, &MainWindow::runFinished);
    window.runSelectedTrial();
    QVERIFY(finished.wait(60000));
    QTemporaryDir folder;
    QSignalSpy exported(&window, &MainWindow::resultsExported);
    QVERIFY2(window.exportResults(folder.path()), qPrintable(window.lastMessage()));
    QVERIFY(exported.wait(60000));
    QVERIFY2(exported.first().first().toString().isEmpty(), qPrintable(window.lastMessage()));
    for (const char* file : {"table.csv", "runtimes.csv", "trial_02/summary.json",
                             "trial_02/standard/shaft.csv", "trial_02/standard/head.csv"}) {
      QVERIFY2(QFileInfo::exists(folder.filePath(QString::fromLatin1(file))), file);
    }
  }
};

int main(int argc, char** argv) {
  puttkin::ui::PutterView::setDefaultSurfaceFormat();
  QApplication application(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("Puttkin"));
  QApplication::setApplicationName(QStringLiteral("Puttkin UI tests"));
  MainWindowTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_main_window.moc"

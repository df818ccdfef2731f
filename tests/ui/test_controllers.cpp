// The main window's parts without the window: the session document's undoable edits, the run
// controller taking results into the document, and the export controller writing the files
// `puttkin-cli batch` writes (compared byte for byte, runtimes aside).

#include <QApplication>
#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QProcess>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoCommand>
#include <QUndoStack>

#include <cmath>
#include <filesystem>
#include <memory>

#include "core/common/resources.h"
#include "ui/run/export_controller.h"
#include "ui/run/run_controller.h"
#include "ui/run/status_progress.h"
#include "ui/session/session_document.h"

namespace {

using puttkin::ui::ExportController;
using puttkin::ui::RunController;
using puttkin::ui::SessionDocument;
using puttkin::ui::StatusProgress;

QString sampleSession() {
  return QString::fromStdString(puttkin::findSampleSession().string());
}

/// The file's bytes; summary.json and table.csv without their runtime lines (they differ run
/// to run).
QByteArray comparable(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return {};
  if (!path.endsWith(QLatin1String("summary.json")) && !path.endsWith(QLatin1String("table.csv")))
    return file.readAll();
  QByteArray kept;
  while (!file.atEnd()) {
    const QByteArray line = file.readLine();
    if (!line.contains("runtime_s")) kept += line;
  }
  return kept;
}

/// The files below `folder`, relative to it, sorted.
QStringList filesBelow(const QString& folder) {
  QStringList files;
  QDirIterator it(folder, QDir::Files, QDirIterator::Subdirectories);
  while (it.hasNext()) files << QDir(folder).relativeFilePath(it.next());
  files.sort();
  return files;
}

/// The sample session open in a document, with a status bar for the controllers' progress.
struct SampleSession {
  SampleSession() { document.open(sampleSession()); }
  QStatusBar statusBar;
  StatusProgress progress{&statusBar};
  SessionDocument document;
};

}  // namespace

class ControllerTest : public QObject {
  Q_OBJECT
 private slots:
  void aSessionEditIsUndoneThroughTheDocumentsCommand() {
    SessionDocument document;
    document.open(sampleSession());
    QUndoStack undoStack;
    const std::size_t trials = document.trialCount();
    QVERIFY(trials > 0);

    // A marker file into a new trial: pushing applies it, undo takes it back, redo again.
    puttkin::ui::ImportPlacement placement;
    placement.newTrialName = QStringLiteral("extra");
    const std::filesystem::path markers = "/data/extra_markers.csv";
    undoStack.push(
        document.recordingEdit(markers, false, placement, QStringLiteral("Import")).release());
    QCOMPARE(document.trialCount(), trials + 1);
    QCOMPARE(document.session().trials.back().name, std::string("extra"));
    QCOMPARE(document.session().trials.back().markerFile, markers);
    QVERIFY(document.isModified());
    undoStack.undo();
    QCOMPARE(document.trialCount(), trials);
    undoStack.redo();
    QCOMPARE(document.session().trials.back().markerFile, markers);

    // An IMU file into an existing trial replaces that sensor's file only.
    placement.trial = 0;
    placement.sensor = "head";
    const auto shaftBefore = document.session().trials[0].imuFiles.at("shaft");
    undoStack.push(
        document.recordingEdit("/data/head.txt", true, placement, QStringLiteral("Import"))
            .release());
    QCOMPARE(document.session().trials[0].imuFiles.at("head"),
             std::filesystem::path("/data/head.txt"));
    QCOMPARE(document.session().trials[0].imuFiles.at("shaft"), shaftBefore);
    undoStack.undo();
    QVERIFY(document.session().trials[0].imuFiles.at("head") !=
            std::filesystem::path("/data/head.txt"));

    // Phase boundaries set by hand, then the model and static capture files.
    puttkin::estimation::PhaseOverride phases;
    phases.swingBegin_s = 1.25;
    undoStack.push(document.trialPhasesEdit(0, phases, QStringLiteral("Move")).release());
    QCOMPARE(document.session().trials[0].phases.swingBegin_s, 1.25);
    QVERIFY(document.trials()[0].stale);
    undoStack.push(
        document.staticCaptureEdit("/data/static.c3d", QStringLiteral("Capture")).release());
    undoStack.push(document.modelFileEdit("/data/model.json", QStringLiteral("Model")).release());
    QCOMPARE(document.session().staticCaptureFile, std::filesystem::path("/data/static.c3d"));
    QCOMPARE(document.session().modelFile, std::filesystem::path("/data/model.json"));
    QCOMPARE(undoStack.undoText(), QStringLiteral("Model"));
    undoStack.undo();
    undoStack.undo();
    undoStack.undo();
    QVERIFY(document.session().trials[0].phases.empty());
    QVERIFY(document.session().modelFile != std::filesystem::path("/data/model.json"));
  }

  void theRunControllerTakesResultsIntoTheDocument() {
    SampleSession sample;
    SessionDocument& document = sample.document;
    RunController controller(&document, &sample.progress);
    QSignalSpy problems(&controller, &RunController::problem);
    QSignalSpy running(&controller, &RunController::trialRunning);
    QSignalSpy messages(&controller, &RunController::message);
    QSignalSpy finished(&controller, &RunController::finished);

    QVERIFY(!controller.start({0}, {}));  // no pipeline: said why
    QCOMPARE(problems.size(), 1);
    QVERIFY(!controller.start({}, {QStringLiteral("standard")}));  // no trial
    QVERIFY(document.trials()[1].stale);
    QVERIFY(controller.start({1}, {QStringLiteral("standard")}));
    QVERIFY(controller.isRunning());
    QVERIFY(!controller.start({0}, {QStringLiteral("standard")}));  // one run at a time
    QVERIFY(finished.wait(60000));
    QCOMPARE(finished.first().first().toBool(), false);
    QVERIFY(!controller.isRunning());
    const puttkin::ui::TrialState& state = document.trials()[1];
    QVERIFY2(state.analysis != nullptr, qPrintable(state.error));
    QVERIFY(!state.stale);
    QCOMPARE(state.analysis->pipelines.at(0).pipeline, std::string("standard"));
    QCOMPARE(running.size(), 2);
    QCOMPARE(running.at(0).at(1).toBool(), true);
    QCOMPARE(running.at(1).at(1).toBool(), false);
    QVERIFY(messages.last().first().toString().contains(QLatin1String("Run finished: 1 trials")));
    document.setSettings(document.settings());  // any settings edit: the result is stale
    QVERIFY(document.trials()[1].stale);
  }

  void aResultOfInputsEditedDuringTheRunStaysStale() {
    SampleSession sample;
    SessionDocument& document = sample.document;
    RunController controller(&document, &sample.progress);
    QSignalSpy finished(&controller, &RunController::finished);
    QUndoStack undoStack;
    puttkin::estimation::PhaseOverride phases;
    phases.swingBegin_s = 1.25;

    // A settings edit while trial 1 runs: its result comes in computed from the old ones.
    QVERIFY(controller.start({1}, {QStringLiteral("standard")}));
    document.setSettings(document.settings());
    QVERIFY(finished.wait(60000));
    QVERIFY(document.trials()[1].analysis != nullptr);
    QVERIFY(document.trials()[1].stale);

    // An edit of trial 0 made before the run and undone during it: the same.
    undoStack.push(document.trialPhasesEdit(0, phases, QStringLiteral("Move")).release());
    QVERIFY(controller.start({0}, {QStringLiteral("standard")}));
    undoStack.undo();
    QVERIFY(finished.wait(60000));
    QVERIFY(document.trials()[0].analysis != nullptr);
    QVERIFY(document.trials()[0].stale);

    // Nothing edited: fresh.
    QVERIFY(controller.start({1}, {QStringLiteral("standard")}));
    QVERIFY(finished.wait(60000));
    QVERIFY(!document.trials()[1].stale);
  }

  void theExportWritesWhatTheBatchCommandWrites() {
    SampleSession sample;
    SessionDocument& document = sample.document;
    RunController runs(&document, &sample.progress);
    ExportController exports(&document, &sample.progress);
    QSignalSpy problems(&exports, &ExportController::problem);
    QTemporaryDir folder;
    QVERIFY(!exports.exportResults(folder.filePath(QStringLiteral("none"))));  // nothing run
    QCOMPARE(problems.size(), 1);
    QVERIFY(!exports.exportReport(folder.filePath(QStringLiteral("none.pdf"))));
    QCOMPARE(problems.size(), 2);

    std::vector<std::size_t> all(document.trialCount());
    for (std::size_t t = 0; t < all.size(); ++t) all[t] = t;
    QSignalSpy finished(&runs, &RunController::finished);
    QVERIFY(runs.start(all, {QStringLiteral("standard"), QStringLiteral("proposed")}));
    QVERIFY(finished.wait(120000));
    const QString exported = folder.filePath(QStringLiteral("exported"));
    QSignalSpy written(&exports, &ExportController::resultsFinished);
    QVERIFY2(exports.exportResults(exported),
             qPrintable(problems.isEmpty() ? QString() : problems.last().at(1).toString()));
    QVERIFY(!exports.exportResults(exported));  // one results export at a time
    QVERIFY(written.wait(60000));
    QVERIFY2(written.first().first().toString().isEmpty(),
             qPrintable(problems.isEmpty() ? QString() : problems.last().at(1).toString()));

    const QString batch = folder.filePath(QStringLiteral("batch"));
    QProcess cli;
    cli.start(QStringLiteral(PUTTKIN_CLI_PATH),
              {QStringLiteral("batch"), sampleSession(), QStringLiteral("--out"), batch,
               QStringLiteral("--pipelines"), QStringLiteral("standard,proposed"),
               QStringLiteral("--jobs"), QStringLiteral("1")});
    QVERIFY(cli.waitForFinished(120000));
    QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());

    const QStringList files = filesBelow(batch);
    QCOMPARE(filesBelow(exported), files);
    for (const char* expected : {"table.csv", "runtimes.csv", "metrics.csv", "consistency.csv",
                                 "trial_01/summary.json", "trial_01/proposed/head.csv"}) {
      QVERIFY2(files.contains(QString::fromLatin1(expected)), expected);
    }
    for (const QString& file : files) {
      if (file == QLatin1String("runtimes.csv")) continue;
      QVERIFY2(comparable(exported + QLatin1Char('/') + file) ==
                   comparable(batch + QLatin1Char('/') + file),
               qPrintable(file));
    }
  }

  void theStatusBarsProgressHidesWhenTheLastWorkEnds() {
    QStatusBar statusBar;
    StatusProgress progress(&statusBar);
    statusBar.show();
    const auto barVisible = [&statusBar] {
      for (QWidget* child : statusBar.findChildren<QWidget*>()) {
        if (child->inherits("QProgressBar")) return child->isVisible();
      }
      return false;
    };
    QVERIFY(!barVisible());
    progress.begin(10, QStringLiteral("run"));
    progress.begin(3, QStringLiteral("report"));
    QVERIFY(barVisible());
    progress.end(QStringLiteral("run done"));
    QVERIFY(barVisible());  // the report still goes
    progress.end(QStringLiteral("report written"));
    QVERIFY(!barVisible());
  }
};

int main(int argc, char** argv) {
  QApplication application(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("Puttkin"));
  QApplication::setApplicationName(QStringLiteral("Puttkin UI tests"));
  ControllerTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_controllers.moc"

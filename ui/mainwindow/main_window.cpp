#include "ui/mainwindow/main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDateTime>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QScopedValueRollback>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>
#include <QUndoCommand>
#include <QUndoStack>
#include <QUrl>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>

#include "core/analysis/session_analysis.h"
#include "core/analysis/trial_files.h"
#include "core/common/resources.h"
#include "core/estimation/fused_smoother.h"
#include "core/estimation/pipeline.h"
#include "core/io/analysis_writer.h"
#include "core/io/file_format.h"
#include "core/model/putter_model_json.h"
#include "ui/model/model_panel.h"
#include "ui/plots/chart_view.h"
#include "ui/plots/session_plots.h"
#include "ui/plots/trial_plots.h"
#include "ui/report/report_exporter.h"
#include "ui/run/analysis_runner.h"
#include "ui/session/import_dialog.h"
#include "ui/session/session_panel.h"
#include "ui/settings/settings_panel.h"
#include "ui/view3d/playback_bar.h"
#include "ui/view3d/putter_view.h"

namespace puttkin::ui {
namespace {

constexpr int kMaxRecentSessions = 8;
const QString kRecentKey = QStringLiteral("recentSessions");

/// An edit of the session (files imported, model replaced): undo restores the snapshot
/// before, redo the one after.
class SessionEditCommand : public QUndoCommand {
 public:
  SessionEditCommand(SessionDocument* document, const QString& text, SessionSnapshot before)
      : QUndoCommand(text),
        document_(document),
        before_(std::move(before)),
        after_(document->snapshot()) {}
  void undo() override { document_->restore(before_); }
  void redo() override {
    if (firstRedo_) {  // the edit is already applied when the command is pushed
      firstRedo_ = false;
      return;
    }
    document_->restore(after_);
  }

 private:
  SessionDocument* document_;
  SessionSnapshot before_;
  SessionSnapshot after_;
  bool firstRedo_ = true;
};

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName(QStringLiteral("mainWindow"));
  document_ = new SessionDocument(this);
  undoStack_ = new QUndoStack(this);
  runner_ = new AnalysisRunner(this);
  reportExporter_ = new ReportExporter(this);
  setAcceptDrops(true);
  setDockNestingEnabled(true);
  createPanels();
  createActions();
  createMenusAndToolbar();
  connectDocument();
  defaultState_ = saveState();
  restoreLayout();
  resize(1500, 950);
  try {
    document_->reset(QString::fromStdString(findResource("models/blade_putter.json").string()));
  } catch (const std::exception& error) {
    log(tr("No bundled putter model: %1").arg(QString::fromLocal8Bit(error.what())));
  }
  updateTitle();
  updateActions();
}

MainWindow::~MainWindow() = default;

void MainWindow::createPanels() {
  auto* centre = new QWidget(this);
  putterView_ = new PutterView(centre);
  playbackBar_ = new PlaybackBar(centre);
  auto* centreLayout = new QVBoxLayout(centre);
  centreLayout->setContentsMargins(0, 0, 0, 0);
  centreLayout->setSpacing(2);
  centreLayout->addWidget(putterView_, 1);
  centreLayout->addWidget(playbackBar_);
  setCentralWidget(centre);

  auto addDock = [this](const QString& title, const QString& name, QWidget* content,
                        Qt::DockWidgetArea area) {
    auto* dock = new QDockWidget(title, this);
    dock->setObjectName(name);
    dock->setWidget(content);
    addDockWidget(area, dock);
    return dock;
  };
  sessionPanel_ = new SessionPanel(document_, this);
  addDock(tr("Session"), QStringLiteral("sessionDock"), sessionPanel_, Qt::LeftDockWidgetArea);
  settingsPanel_ = new SettingsPanel(undoStack_, this);
  QDockWidget* settingsDock = addDock(tr("Settings"), QStringLiteral("settingsDock"),
                                      settingsPanel_, Qt::RightDockWidgetArea);
  modelPanel_ = new ModelPanel(undoStack_, this);
  QDockWidget* modelDock = addDock(tr("Putter model"), QStringLiteral("modelDock"), modelPanel_,
                                   Qt::RightDockWidgetArea);
  tabifyDockWidget(settingsDock, modelDock);
  settingsDock->raise();
  trialPlots_ = new TrialPlots(this);
  QDockWidget* plotsDock = addDock(tr("Trial plots"), QStringLiteral("trialPlotsDock"), trialPlots_,
                                   Qt::BottomDockWidgetArea);
  sessionPlots_ = new SessionPlots(this);
  QDockWidget* sessionPlotsDock = addDock(tr("Session plots"), QStringLiteral("sessionPlotsDock"),
                                          sessionPlots_, Qt::BottomDockWidgetArea);
  tabifyDockWidget(plotsDock, sessionPlotsDock);
  plotsDock->raise();
  logView_ = new QPlainTextEdit(this);
  logView_->setObjectName(QStringLiteral("logView"));
  logView_->setReadOnly(true);
  logView_->setMaximumBlockCount(5000);
  addDock(tr("Log"), QStringLiteral("logDock"), logView_, Qt::BottomDockWidgetArea);

  progressLabel_ = new QLabel(this);
  // A fixed size (width and height): a label whose size may change asks its layout to redo
  // the status bar, and the window with its docked charts, on every progress report (about
  // 30 ms on the GUI thread each time).
  progressLabel_->setFixedSize(600, progressLabel_->sizeHint().height());
  progressLabel_->setTextFormat(Qt::PlainText);
  progressBar_ = new QProgressBar(this);
  progressBar_->setMaximumWidth(260);
  progressBar_->setVisible(false);
  statusBar()->addPermanentWidget(progressLabel_);
  statusBar()->addPermanentWidget(progressBar_);
}

void MainWindow::createActions() {
  pipelineActions_ = new QActionGroup(this);
  pipelineActions_->setExclusive(false);
  for (const std::string& name : estimation::pipelineNames()) {
    QAction* action = pipelineActions_->addAction(QString::fromStdString(name));
    action->setCheckable(true);
    action->setChecked(true);
  }
}

void MainWindow::createMenusAndToolbar() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* newAction = file->addAction(tr("&New session"), this, &MainWindow::newSession);
  newAction->setShortcut(QKeySequence::New);
  QAction* openAction = file->addAction(tr("&Open session…"), this, [this] {
    if (!maybeSave()) return;
    const QString path = QFileDialog::getOpenFileName(this, tr("Open session"), sessionFolderHint_,
                                                      tr("Puttkin sessions (*.json)"));
    if (!path.isEmpty()) openSession(path);
  });
  openAction->setShortcut(QKeySequence::Open);
  QAction* sampleAction = file->addAction(tr("Open the &sample session"), this, [this] {
    if (maybeSave()) openSampleSession();
  });
  sampleAction->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
  recentMenu_ = file->addMenu(tr("Open &recent"));
  rebuildRecentMenu();
  file->addSeparator();
  saveAction_ = file->addAction(tr("&Save session"), this, &MainWindow::saveSession);
  saveAction_->setShortcut(QKeySequence::Save);
  QAction* saveAsAction = file->addAction(tr("Save session &as…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Save session as"), sessionFolderHint_, tr("Puttkin sessions (*.json)"));
    if (!path.isEmpty()) saveSessionAs(path);
  });
  saveAsAction->setShortcut(QKeySequence::SaveAs);
  file->addSeparator();
  QAction* importAction = file->addAction(tr("&Import recording (IMU or markers)…"), this, [this] {
    const QStringList paths =
        QFileDialog::getOpenFileNames(this, tr("Import recordings"), sessionFolderHint_,
                                      tr("Recordings (*.txt *.csv *.c3d *.tsv);;All files (*)"));
    for (const QString& path : paths) importRecording(path);
  });
  importAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_I));
  file->addAction(tr("Import static &capture…"), this, [this] {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Import static capture"), sessionFolderHint_,
                                     tr("Marker recordings (*.csv *.c3d)"));
    if (!path.isEmpty()) importStaticCapture(path);
  });
  file->addAction(tr("Import putter &model…"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Import putter model"), sessionFolderHint_, tr("Putter models (*.json)"));
    if (!path.isEmpty()) importPutterModel(path);
  });
  file->addSeparator();
  exportAction_ = file->addAction(tr("&Export results…"), this, [this] {
    const QString folder =
        QFileDialog::getExistingDirectory(this, tr("Export results to"), sessionFolderHint_);
    if (!folder.isEmpty()) exportResults(folder);
  });
  exportAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
  exportReportAction_ = file->addAction(tr("Export &report (PDF)…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export report"), sessionFolderHint_,
                                                      tr("PDF documents (*.pdf)"));
    if (!path.isEmpty())
      exportReport(path.endsWith(QLatin1String(".pdf"), Qt::CaseInsensitive)
                       ? path
                       : path + QStringLiteral(".pdf"));
  });
  exportReportAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E));
  file->addAction(tr("Export 3D view as &PNG…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export 3D view"),
                                                      sessionFolderHint_, tr("PNG images (*.png)"));
    if (!path.isEmpty()) export3dView(path);
  });
  file->addAction(tr("Export current p&lot…"), this, [this] {
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Export plot"), sessionFolderHint_,
                                     tr("PNG images (*.png);;SVG drawings (*.svg)"));
    if (path.isEmpty()) return;
    if (!trialPlots_->exportCurrentChart(path))
      showError(tr("Export plot"), tr("Could not write %1").arg(path));
  });
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = undoStack_->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = undoStack_->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  edit->addAction(tr("Reset &phase boundaries of the trial"), this,
                  &MainWindow::resetPhaseBoundaries);

  QMenu* run = menuBar()->addMenu(tr("&Run"));
  runTrialAction_ = run->addAction(tr("Run selected &trial"), this, &MainWindow::runSelectedTrial);
  runTrialAction_->setShortcut(QKeySequence(Qt::Key_F5));
  runAllAction_ = run->addAction(tr("Run &all trials"), this, &MainWindow::runAllTrials);
  runAllAction_->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_F5));
  cancelAction_ = run->addAction(tr("&Cancel"), this, &MainWindow::cancelRun);
  cancelAction_->setShortcut(QKeySequence(Qt::Key_Escape));
  run->addSeparator();
  run->addAction(tr("Apply the fused &mount correction of the trial"), this,
                 &MainWindow::applyFusedMountCorrection);
  run->addAction(tr("Apply the fused mount correction of the &session"), this,
                 &MainWindow::applySessionMountCorrection);
  run->addSeparator();
  QMenu* pipelines = run->addMenu(tr("&Pipelines"));
  pipelines->addActions(pipelineActions_->actions());

  viewMenu_ = menuBar()->addMenu(tr("&View"));
  QAction* reset = viewMenu_->addAction(tr("&Reset 3D view"), putterView_, &PutterView::resetView);
  reset->setShortcut(QKeySequence(Qt::Key_R));
  QAction* target =
      viewMenu_->addAction(tr("View from &target"), putterView_, &PutterView::viewFromTarget);
  target->setShortcut(QKeySequence(Qt::Key_1));
  QAction* side =
      viewMenu_->addAction(tr("View from &side"), putterView_, &PutterView::viewFromSide);
  side->setShortcut(QKeySequence(Qt::Key_2));
  QAction* above =
      viewMenu_->addAction(tr("View from &above"), putterView_, &PutterView::viewFromAbove);
  above->setShortcut(QKeySequence(Qt::Key_3));
  viewMenu_->addSeparator();
  for (QDockWidget* dock : findChildren<QDockWidget*>())
    viewMenu_->addAction(dock->toggleViewAction());
  viewMenu_->addSeparator();
  viewMenu_->addAction(tr("Restore default &layout"), this,
                       [this] { restoreState(defaultState_); });

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About Puttkin"), this, [this] {
    QMessageBox::about(this, tr("About Puttkin"),
                       tr("Puttkin %1\nPutting-stroke analysis from inertial sensors.")
                           .arg(QStringLiteral(PUTTKIN_VERSION)));
  });

  QToolBar* toolbar = addToolBar(tr("Main"));
  toolbar->setObjectName(QStringLiteral("mainToolbar"));
  toolbar->addAction(openAction);
  toolbar->addAction(saveAction_);
  toolbar->addSeparator();
  toolbar->addAction(undo);
  toolbar->addAction(redo);
  toolbar->addSeparator();
  toolbar->addAction(runTrialAction_);
  toolbar->addAction(runAllAction_);
  toolbar->addAction(cancelAction_);
  toolbar->addSeparator();
  toolbar->addWidget(new QLabel(tr(" Show in 3D: "), toolbar));
  shownPipelineBox_ = new QComboBox(toolbar);
  shownPipelineBox_->setObjectName(QStringLiteral("shownPipeline"));
  for (const std::string& name : estimation::pipelineNames()) {
    shownPipelineBox_->addItem(QString::fromStdString(name));
  }
  shownPipelineBox_->setCurrentText(QStringLiteral("proposed"));
  toolbar->addWidget(shownPipelineBox_);
  connect(shownPipelineBox_, &QComboBox::currentTextChanged, this, [this](const QString& name) {
    sessionPanel_->setShownPipeline(name);
    showTrial(shownTrial_);
  });
}

void MainWindow::connectDocument() {
  connect(document_, &SessionDocument::sessionReplaced, this, [this] {
    undoStack_->clear();
    {
      // The panels echo what they are given as changes; the document has them already.
      const QScopedValueRollback<bool> syncing(syncingPanels_, true);
      settingsPanel_->setSettings(document_->settings());
      modelPanel_->setModel(document_->model());
    }
    trialPlots_->setSettings(document_->settings());
    const io::Session& session = document_->session();
    modelPanel_->setStaticCapture(
        session.staticCaptureFile.empty()
            ? QString()
            : QString::fromStdString(session.resolve(session.staticCaptureFile).string()));
    putterView_->setModel(document_->model());
    for (const QString& note : document_->modelNotes()) log(note);
    shownTrial_ = -1;
    drawnTrial_ = -1;
    drawnAnalysis_.reset();
    showTrial(sessionPanel_->currentTrial());
    refreshSessionPlots();
    updateTitle();
    updateActions();
  });
  connect(document_, &SessionDocument::structureChanged, this, [this] {
    showTrial(shownTrial_);  // an undo may have moved its phase boundaries
    updateTitle();
    updateActions();
    refreshSessionPlots();
  });
  connect(document_, &SessionDocument::modifiedChanged, this, &MainWindow::updateTitle);
  connect(document_, &SessionDocument::trialChanged, this, [this](int trial) {
    if (trial == shownTrial_) showTrial(trial);
  });
  connect(settingsPanel_, &SettingsPanel::settingsChanged, this,
          [this](const io::AnalysisSettings& settings) {
            if (syncingPanels_) return;
            document_->setSettings(settings);
            trialPlots_->setSettings(settings);
          });
  connect(modelPanel_, &ModelPanel::modelChanged, this, [this](const model::PutterModel& model) {
    if (syncingPanels_) return;
    document_->setModel(model);
    putterView_->setModel(model);
    drawnTrial_ = -1;  // the putter is posed anew along the same results
    showTrial(shownTrial_);
  });
  connect(modelPanel_, &ModelPanel::markerResidualsChanged, putterView_,
          &PutterView::setMarkerResiduals);
  connect(modelPanel_, &ModelPanel::message, this, &MainWindow::log);
  connect(sessionPanel_, &SessionPanel::currentTrialChanged, this, &MainWindow::onTrialSelected);

  connect(playbackBar_, &PlaybackBar::timeChanged, this, [this](double time_s) {
    putterView_->setTime(time_s);
    trialPlots_->setCursorTime(time_s);
  });
  connect(trialPlots_, &TrialPlots::phaseBoundaryMoved, this,
          [this](estimation::PhaseBoundary boundary, double time_s) {
            setPhaseBoundary(shownTrial_, boundary, time_s);
          });
  connect(trialPlots_, &TrialPlots::cursorMoved, this, [this](double time_s) {
    playbackBar_->setTime(time_s);
    putterView_->setTime(time_s);
  });

  connect(runner_, &AnalysisRunner::trialStarted, this,
          [this](int trial) { sessionPanel_->setRunning(trial, true); });
  connect(runner_, &AnalysisRunner::progress, this,
          [this](int trial, const QString& stage, double fraction, int evaluation, double objective,
                 double maxViolation) {
            // Determinate, over the whole run: a busy indicator would repaint (and, with the
            // OpenGL view in the window, recompose the window) at animation rate.
            constexpr int perTrial = 1000;
            progressBar_->setRange(0, static_cast<int>(runTotal_) * perTrial);
            progressBar_->setValue(static_cast<int>(runDone_) * perTrial +
                                   static_cast<int>(std::lround(fraction * perTrial)));
            const QString name = QString::fromStdString(
                document_->session().trials.at(static_cast<std::size_t>(trial)).name);
            progressLabel_->setText(tr("%1 of %2: %3 %4, evaluation %5, objective %6, violation %7")
                                        .arg(runDone_ + 1)
                                        .arg(runTotal_)
                                        .arg(name, stage)
                                        .arg(evaluation)
                                        .arg(objective, 0, 'g', 4)
                                        .arg(maxViolation, 0, 'g', 3));
          });
  connect(runner_, &AnalysisRunner::trialFinished, this,
          [this](int trial, SharedTrialAnalysis result) {
            ++runDone_;
            sessionPanel_->setRunning(trial, false);
            for (const estimation::PipelineResult& pipeline : result->pipelines) {
              log(tr("%1: %2 %3 in %4 s (%5 evaluations)%6")
                      .arg(QString::fromStdString(result->trialName),
                           QString::fromStdString(pipeline.pipeline),
                           QString::fromUtf8(estimation::toString(pipeline.status)))
                      .arg(pipeline.runtime_s, 0, 'f', 3)
                      .arg(pipeline.evaluations)
                      .arg(pipeline.message.empty()
                               ? QString()
                               : QStringLiteral(": ") + QString::fromStdString(pipeline.message)));
            }
            for (const std::string& note : result->notes) log(QString::fromStdString(note));
            document_->setTrialResult(static_cast<std::size_t>(trial), std::move(result));
          });
  connect(runner_, &AnalysisRunner::trialFailed, this, [this](int trial, const QString& reason) {
    ++runDone_;
    sessionPanel_->setRunning(trial, false);
    document_->setTrialError(static_cast<std::size_t>(trial), reason);
    log(tr("%1 failed: %2")
            .arg(QString::fromStdString(
                     document_->session().trials.at(static_cast<std::size_t>(trial)).name),
                 reason));
  });
  // Only the bar moves while the report is written: a new label text relays the status bar
  // out, and with it the docked charts (about 30 ms a time).
  connect(reportExporter_, &ReportExporter::progress, this, [this](int done, int total) {
    if (progressBar_->maximum() != total) progressBar_->setRange(0, total);
    progressBar_->setValue(done);
  });
  connect(reportExporter_, &ReportExporter::finished, this,
          [this](int pages, const QString& error) {
            if (!isRunning()) progressBar_->setVisible(false);
            if (!error.isEmpty()) {
              progressLabel_->setText(tr("Report failed"));
              showError(tr("Export report"), error);
            } else if (pages == 0) {
              progressLabel_->setText(tr("Report cancelled"));
              log(tr("Report export cancelled; no file written"));
            } else {
              progressLabel_->setText(tr("Report written"));
              log(tr("Report written: %1 (%2 pages)").arg(reportPath_).arg(pages));
              statusBar()->showMessage(tr("Report written (%1 pages)").arg(pages), 5000);
            }
            updateActions();
            emit reportFinished(pages, error);
          });
  connect(runner_, &AnalysisRunner::finished, this, [this](bool cancelled) {
    progressBar_->setVisible(false);
    progressLabel_->setText(cancelled ? tr("Cancelled") : tr("Done"));
    statusBar()->showMessage(cancelled ? tr("Run cancelled") : tr("Run finished"), 5000);
    log(cancelled ? tr("Run cancelled after %1 of %2 trials").arg(runDone_).arg(runTotal_)
                  : tr("Run finished: %1 trials").arg(runDone_));
    refreshSessionPlots();
    updateActions();
    if (redrawPending_) showTrial(shownTrial_);
    emit runFinished(cancelled);
  });
}

void MainWindow::restoreLayout() {
  QSettings settings;
  restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
  restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
  sessionFolderHint_ = settings.value(QStringLiteral("lastFolder")).toString();
}

void MainWindow::saveLayout() {
  QSettings settings;
  settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
  settings.setValue(QStringLiteral("window/state"), saveState());
  settings.setValue(QStringLiteral("lastFolder"), sessionFolderHint_);
}

bool MainWindow::openSession(const QString& path) {
  if (isRunning()) cancelRun();
  QApplication::setOverrideCursor(Qt::WaitCursor);
  try {
    document_->open(path);
  } catch (const std::exception& error) {
    QApplication::restoreOverrideCursor();
    showError(tr("Open session"), QString::fromLocal8Bit(error.what()));
    return false;
  }
  QApplication::restoreOverrideCursor();
  sessionFolderHint_ = QFileInfo(path).absolutePath();
  addRecentSession(QFileInfo(path).absoluteFilePath());
  log(tr("Opened %1: %2 trials").arg(path).arg(document_->trialCount()));
  return true;
}

bool MainWindow::openSampleSession() {
  try {
    return openSession(QString::fromStdString(findSampleSession().string()));
  } catch (const std::exception& error) {
    showError(tr("Open the sample session"), QString::fromLocal8Bit(error.what()));
    return false;
  }
}

void MainWindow::newSession() {
  if (!maybeSave()) return;
  if (isRunning()) cancelRun();
  try {
    document_->reset(QString::fromStdString(findResource("models/blade_putter.json").string()));
  } catch (const std::exception& error) {
    showError(tr("New session"), QString::fromLocal8Bit(error.what()));
  }
}

bool MainWindow::saveSession() {
  if (document_->filePath().isEmpty()) {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save session"), sessionFolderHint_,
                                                      tr("Puttkin sessions (*.json)"));
    return !path.isEmpty() && saveSessionAs(path);
  }
  return saveSessionAs(document_->filePath());
}

bool MainWindow::saveSessionAs(const QString& path) {
  try {
    document_->saveAs(path);
  } catch (const std::exception& error) {
    showError(tr("Save session"), QString::fromLocal8Bit(error.what()));
    return false;
  }
  undoStack_->setClean();
  addRecentSession(document_->filePath());
  statusBar()->showMessage(tr("Saved %1").arg(document_->filePath()), 5000);
  log(tr("Saved %1").arg(document_->filePath()));
  return true;
}

void MainWindow::pushSessionEdit(const QString& text, const SessionSnapshot& before) {
  undoStack_->push(new SessionEditCommand(document_, text, before));
}

bool MainWindow::importRecording(const QString& path, bool askUser) {
  io::Recording recording;
  try {
    recording = io::readRecordingFile(path.toStdString());
  } catch (const std::exception& error) {
    showError(tr("Import recording"), QString::fromLocal8Bit(error.what()));
    return false;
  }
  const io::Session& session = document_->session();
  ImportDialog dialog(path, recording, document_->model(), session, sessionPanel_->currentTrial(),
                      this);
  if (askUser && dialog.exec() != QDialog::Accepted) return false;
  const ImportPlacement placement = dialog.placement();
  const SessionSnapshot before = document_->snapshot();
  SessionSnapshot after = before;
  std::size_t trialIndex = 0;
  if (placement.trial < 0) {
    if (placement.newTrialName.isEmpty()) {
      showError(tr("Import recording"), tr("The new trial needs a name."));
      return false;
    }
    io::SessionTrial trial;
    trial.name = placement.newTrialName.toStdString();
    after.session.trials.push_back(trial);
    after.trials.emplace_back();
    trialIndex = after.session.trials.size() - 1;
  } else {
    trialIndex = static_cast<std::size_t>(placement.trial);
  }
  io::SessionTrial& trial = after.session.trials.at(trialIndex);
  const std::filesystem::path file = QFileInfo(path).absoluteFilePath().toStdString();
  if (std::holds_alternative<ImuRecording>(recording)) {
    trial.imuFiles[placement.sensor] = file;
  } else {
    trial.markerFile = file;
  }
  after.trials.at(trialIndex).stale = true;
  document_->restore(after);
  pushSessionEdit(tr("Import %1").arg(QFileInfo(path).fileName()), before);
  sessionPanel_->setCurrentTrial(static_cast<int>(trialIndex));
  log(tr("Imported %1 into %2").arg(path, QString::fromStdString(trial.name)));
  return true;
}

bool MainWindow::importStaticCapture(const QString& path) {
  try {
    (void)io::readMarkerFile(path.toStdString());  // refuse unreadable captures up front
  } catch (const std::exception& error) {
    showError(tr("Import static capture"), QString::fromLocal8Bit(error.what()));
    return false;
  }
  const SessionSnapshot before = document_->snapshot();
  SessionSnapshot after = before;
  after.session.staticCaptureFile = QFileInfo(path).absoluteFilePath().toStdString();
  document_->restore(after);
  pushSessionEdit(tr("Static capture %1").arg(QFileInfo(path).fileName()), before);
  modelPanel_->setStaticCapture(QFileInfo(path).absoluteFilePath());
  modelPanel_->calibrate();
  return true;
}

bool MainWindow::importPutterModel(const QString& path) {
  model::PutterModel model;
  try {
    model = model::loadPutterModel(path.toStdString()).model;
  } catch (const std::exception& error) {
    showError(tr("Import putter model"), QString::fromLocal8Bit(error.what()));
    return false;
  }
  const SessionSnapshot before = document_->snapshot();
  SessionSnapshot after = before;
  after.session.modelFile = QFileInfo(path).absoluteFilePath().toStdString();
  document_->restore(after);
  pushSessionEdit(tr("Putter model %1").arg(QFileInfo(path).fileName()), before);
  modelPanel_->setModel(model);  // the panel's modelChanged updates document and view
  return true;
}

QStringList MainWindow::checkedPipelines() const {
  QStringList names;
  for (QAction* action : pipelineActions_->actions()) {
    if (action->isChecked()) names << action->text();
  }
  return names;
}

void MainWindow::setCheckedPipelines(const QStringList& pipelines) {
  for (QAction* action : pipelineActions_->actions()) {
    action->setChecked(pipelines.contains(action->text()));
  }
}

void MainWindow::setShownPipeline(const QString& pipeline) {
  shownPipelineBox_->setCurrentText(pipeline);
}

bool MainWindow::isRunning() const {
  return runner_->isRunning();
}

void MainWindow::runSelectedTrial() {
  const int trial = sessionPanel_->currentTrial();
  if (trial < 0) {
    showError(tr("Run"), tr("Select a trial first."));
    return;
  }
  startRun({static_cast<std::size_t>(trial)});
}

void MainWindow::runAllTrials() {
  std::vector<std::size_t> trials(document_->trialCount());
  for (std::size_t t = 0; t < trials.size(); ++t) trials[t] = t;
  startRun(std::move(trials));
}

void MainWindow::startRun(std::vector<std::size_t> trials) {
  if (isRunning() || trials.empty()) return;
  if (!settingsPanel_->isValid()) {
    showError(tr("Run"), tr("The settings have a problem; see the settings panel."));
    return;
  }
  AnalysisJob job;
  job.session = document_->session();
  job.model = document_->model();
  job.settings = document_->settings();
  for (const QString& name : checkedPipelines()) job.pipelines.push_back(name.toStdString());
  if (job.pipelines.empty()) {
    showError(tr("Run"), tr("Check at least one pipeline in Run > Pipelines."));
    return;
  }
  job.trials = std::move(trials);
  runTotal_ = job.trials.size();
  runDone_ = 0;
  progressBar_->setVisible(true);
  progressBar_->setRange(0, static_cast<int>(runTotal_));
  progressBar_->setValue(0);
  progressLabel_->setText(tr("Starting…"));
  log(tr("Running %1 on %2 trial(s)")
          .arg(checkedPipelines().join(QStringLiteral(", ")))
          .arg(runTotal_));
  runner_->start(std::move(job));
  updateActions();
}

void MainWindow::cancelRun() {
  if (!isRunning() && !isExportingReport()) return;
  runner_->cancel();
  reportExporter_->cancel();
  progressLabel_->setText(tr("Cancelling…"));
}

bool MainWindow::isExportingReport() const {
  return reportExporter_->isRunning();
}

bool MainWindow::exportReport(const QString& pdfPath) {
  if (isExportingReport()) return false;
  ReportJob job;
  job.session = document_->session();
  job.sessionFile = document_->filePath().isEmpty() ? tr("(not saved)") : document_->filePath();
  job.model = document_->model();
  job.pdfPath = pdfPath;
  reportPath_ = pdfPath;
  for (const TrialState& state : document_->trials()) {
    if (state.analysis) job.trials.push_back(state.analysis);
  }
  if (job.trials.empty()) {
    showError(tr("Export report"), tr("No trial has results yet: run the pipelines first."));
    return false;
  }
  const std::size_t trials = job.trials.size();
  reportExporter_->start(std::move(job));
  progressBar_->setVisible(true);
  // A section per trial and the summary; not the busy indicator: it animates, which stalls.
  progressBar_->setRange(0, static_cast<int>(trials) + 1);
  progressBar_->setValue(0);
  progressLabel_->setText(tr("Writing the report of %1 trial(s)…").arg(trials));
  updateActions();
  return true;
}

bool MainWindow::exportResults(const QString& folder) {
  std::vector<analysis::TrialAnalysis> analysed;
  try {
    const std::filesystem::path out = folder.toStdString();
    for (const TrialState& state : document_->trials()) {
      if (!state.analysis) continue;
      io::writeTrialOutputs(out / state.analysis->trialName, *state.analysis);
      analysed.push_back(*state.analysis);
    }
    if (analysed.empty()) {
      showError(tr("Export results"), tr("No trial has results yet: run the pipelines first."));
      return false;
    }
    io::writeSessionTables(out, analysed);
    std::vector<analysis::TrialMetrics> metrics;
    for (const analysis::TrialAnalysis& trial : analysed) {
      metrics.push_back(analysis::computeTrialMetrics(trial));
    }
    io::writeMetricTables(out, metrics);
  } catch (const std::exception& error) {
    showError(tr("Export results"), QString::fromLocal8Bit(error.what()));
    return false;
  }
  log(tr("Exported %1 trial(s) to %2 (table.csv, runtimes.csv, metrics.csv, consistency.csv, "
         "per-trial folders)")
          .arg(analysed.size())
          .arg(folder));
  statusBar()->showMessage(tr("Exported to %1").arg(folder), 5000);
  return true;
}

bool MainWindow::export3dView(const QString& pngPath) {
  if (!putterView_->saveScreenshot(pngPath)) {
    showError(tr("Export 3D view"), tr("Could not write %1").arg(pngPath));
    return false;
  }
  log(tr("Saved the 3D view to %1").arg(pngPath));
  return true;
}

void MainWindow::onTrialSelected(int trial) {
  showTrial(trial);
  updateActions();
}

void MainWindow::showTrial(int trial) {
  shownTrial_ = trial;
  std::shared_ptr<const analysis::TrialAnalysis> analysis;
  estimation::PhaseOverride phases;
  if (trial >= 0 && static_cast<std::size_t>(trial) < document_->trialCount()) {
    analysis = document_->trials()[static_cast<std::size_t>(trial)].analysis;
    phases = document_->session().trials[static_cast<std::size_t>(trial)].phases;
  }
  // Plots and 3D scene of a trial cost 30-50 ms and one or two renders (0.1-0.3 s on
  // software OpenGL): while a run goes, a result for the trial on show waits for the run's
  // end rather than stall the window when it lands (the session panel shows it at once).
  if (isRunning() && trial == drawnTrial_) {
    redrawPending_ = true;
    return;
  }
  if (trial == drawnTrial_ && analysis == drawnAnalysis_) {
    // The same results: only the phase boundaries set by hand can have changed. Keeps the
    // plots' zoom and the camera where the user left them.
    if (analysis) trialPlots_->setPhaseOverride(phases);
    return;
  }
  drawnTrial_ = trial;
  drawnAnalysis_ = analysis;
  redrawPending_ = false;
  trialPlots_->setAnalysis(analysis, phases);
  PlaybackScene scene;
  if (analysis) {
    const QString shown = shownPipelineBox_->currentText();
    const bool validated = analysis->reference.has_value();
    for (std::size_t p = 0; p < analysis->pipelines.size(); ++p) {
      const estimation::PipelineResult& pipeline = analysis->pipelines[p];
      for (std::size_t s = 0; s < pipeline.sensors.size(); ++s) {
        const Trajectory& trajectory = io::outputTrajectory(*analysis, p, s);
        scene.paths.push_back(
            {QStringLiteral("%1 %2").arg(QString::fromStdString(pipeline.pipeline),
                                         QString::fromStdString(pipeline.sensors[s].sensor)),
             pipelineColour(QString::fromStdString(pipeline.pipeline), static_cast<int>(p))
                 .lighter(s == 0 ? 100 : 130),
             trajectory});
        if (s == 0 && QString::fromStdString(pipeline.pipeline) == shown)
          scene.poseFrom = trajectory;
      }
    }
    if (validated) {
      const auto& reference = analysis->reference->onImuClock;
      for (std::size_t s = 0; s < reference.size(); ++s) {
        scene.paths.push_back(
            {tr("reference %1").arg(QString::fromStdString(document_->model().sensors.at(s).name)),
             QColor(240, 240, 240), reference[s]});  // light on the dark background
      }
      if (!reference.empty()) scene.ghostFrom = reference[0];
    }
  }
  putterView_->setScene(scene);
  putterView_->resetView();
  const auto [begin_s, end_s] = putterView_->timeRange();
  playbackBar_->setRange(begin_s, end_s);
  if (analysis) {
    const double address_s = analysis->input.phases.staticBefore.end_s;
    playbackBar_->setTime(address_s);
    putterView_->setTime(address_s);
  }
}

bool MainWindow::setPhaseBoundary(int trial, estimation::PhaseBoundary boundary, double time_s) {
  const auto index = static_cast<std::size_t>(trial);
  if (trial < 0 || index >= document_->trialCount()) return false;
  const std::shared_ptr<const analysis::TrialAnalysis> analysis =
      document_->trials()[index].analysis;
  const QString what = QString::fromLatin1(estimation::toString(boundary));
  if (!analysis || analysis->input.imus.size() < 2) {
    showError(tr("Phase boundary"), tr("Run the trial once before moving its %1.").arg(what));
    return false;
  }
  estimation::PhaseOverride phases = document_->session().trials[index].phases;
  estimation::boundaryTime(phases, boundary) = time_s;
  try {
    // The boundaries as the next run will see them: detected with the current settings,
    // then moved by hand.
    const estimation::EstimationInput& input = analysis->input;
    estimation::applyPhaseOverride(
        estimation::segmentPhases(input.imus[0], input.imus[1],
                                  document_->settings().estimation.phases),
        phases, input.imus[0]);
  } catch (const std::exception& error) {
    showError(tr("Phase boundary"), QString::fromStdString(error.what()));
    trialPlots_->setPhaseOverride(document_->session().trials[index].phases);  // handles back
    return false;
  }
  const SessionSnapshot before = document_->snapshot();
  document_->setTrialPhases(index, phases);
  pushSessionEdit(tr("Move %1 to %2 s").arg(what).arg(time_s, 0, 'f', 3), before);
  log(tr("%1: %2 set by hand to %3 s (results stale)")
          .arg(QString::fromStdString(document_->session().trials[index].name), what)
          .arg(time_s, 0, 'f', 3));
  return true;
}

bool MainWindow::applyFusedMountCorrection() {
  const int trial = shownTrial_;
  // A stale result's corrections are relative to another model (applying them twice would
  // turn the mount twice).
  const analysis::TrialAnalysis* analysis = nullptr;
  if (trial >= 0 && static_cast<std::size_t>(trial) < document_->trialCount()) {
    const TrialState& state = document_->trials()[static_cast<std::size_t>(trial)];
    if (!state.stale) analysis = state.analysis.get();
  }
  const estimation::PipelineResult* fused = nullptr;
  if (analysis) {
    for (const estimation::PipelineResult& result : analysis->pipelines) {
      if (!result.mountCorrections.empty()) fused = &result;
    }
  }
  if (fused == nullptr) {
    showError(tr("Mount correction"),
              tr("Run the fused pipeline on the selected trial first (again, when its results "
                 "are stale): it estimates the mounts of the current model."));
    return false;
  }
  return replaceModelWithMountCorrections(
      fused->mountCorrections,
      tr("%1's fused estimate").arg(QString::fromStdString(analysis->trialName)));
}

bool MainWindow::applySessionMountCorrection() {
  std::vector<const analysis::TrialAnalysis*> analysed;
  for (const auto& trial : document_->trials()) {
    if (trial.analysis && !trial.stale) analysed.push_back(trial.analysis.get());
  }
  const analysis::SessionMountCorrection pooled = analysis::sessionMountCorrection(analysed);
  if (pooled.trials.empty()) {
    showError(tr("Mount correction"),
              tr("Run the fused pipeline on the session's trials first (again, when their "
                 "results are stale): the session's correction is the median over the trials "
                 "whose fused solve converged with the current model."));
    return false;
  }
  const QString origin =
      pooled.trials.size() == 1
          ? tr("%1's fused estimate").arg(QString::fromStdString(pooled.trials.front()))
          : tr("the median of %1 trials' fused estimates").arg(pooled.trials.size());
  return replaceModelWithMountCorrections(pooled.corrections, origin);
}

bool MainWindow::replaceModelWithMountCorrections(
    const std::vector<estimation::MountCorrection>& corrections, const QString& origin) {
  try {
    modelPanel_->replaceModel(estimation::applyMountCorrections(document_->model(), corrections),
                              tr("Mount correction from %1").arg(origin));
  } catch (const std::exception& error) {
    showError(tr("Mount correction"), QString::fromStdString(error.what()));
    return false;
  }
  for (const estimation::MountCorrection& mount : corrections) {
    log(tr("Model: %1 mount turned by %2 deg (from %3); every trial is stale")
            .arg(QString::fromStdString(mount.sensor))
            .arg(mount.rotation_deg.norm(), 0, 'f', 2)
            .arg(origin));
  }
  return true;
}

void MainWindow::resetPhaseBoundaries() {
  const int trial = shownTrial_;
  if (trial < 0 || static_cast<std::size_t>(trial) >= document_->trialCount() ||
      document_->session().trials[static_cast<std::size_t>(trial)].phases.empty()) {
    return;
  }
  const SessionSnapshot before = document_->snapshot();
  document_->setTrialPhases(static_cast<std::size_t>(trial), {});
  pushSessionEdit(tr("Reset phase boundaries"), before);
}

void MainWindow::refreshSessionPlots() {
  std::vector<std::shared_ptr<const analysis::TrialAnalysis>> trials;
  for (const TrialState& state : document_->trials()) {
    if (state.analysis) trials.push_back(state.analysis);
  }
  sessionPlots_->setTrials(std::move(trials));
}

void MainWindow::updateTitle() {
  // Qt shows "[*]" as the unsaved-changes mark when the window is modified.
  setWindowTitle(tr("%1[*] — Puttkin").arg(document_->displayName()));
  setWindowModified(document_->isModified());
}

void MainWindow::updateActions() {
  const bool running = isRunning();
  const bool haveTrials = document_->trialCount() > 0;
  runTrialAction_->setEnabled(!running && sessionPanel_->currentTrial() >= 0);
  runAllAction_->setEnabled(!running && haveTrials);
  cancelAction_->setEnabled(running || isExportingReport());
  exportReportAction_->setEnabled(!isExportingReport());
}

void MainWindow::addRecentSession(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value(kRecentKey).toStringList();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > kMaxRecentSessions) recent.removeLast();
  settings.setValue(kRecentKey, recent);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  recentMenu_->clear();
  const QStringList recent = QSettings().value(kRecentKey).toStringList();
  for (const QString& path : recent) {
    recentMenu_->addAction(path, this, [this, path] {
      if (maybeSave()) openSession(path);
    });
  }
  recentMenu_->setEnabled(!recent.isEmpty());
}

bool MainWindow::maybeSave() {
  if (!document_->isModified() || !interactive_) return true;
  const auto answer = QMessageBox::warning(
      this, tr("Unsaved changes"),
      tr("%1 has unsaved changes. Save them?").arg(document_->displayName()),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Save) return saveSession();
  return true;
}

void MainWindow::log(const QString& text) {
  logView_->appendPlainText(QDateTime::currentDateTime().toString(QStringLiteral("HH:mm:ss  ")) +
                            text);
}

void MainWindow::showError(const QString& title, const QString& text) {
  lastMessage_ = text;
  log(title + QStringLiteral(": ") + text);
  statusBar()->showMessage(text, 8000);
  if (interactive_) QMessageBox::critical(this, title, text);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!maybeSave()) {
    event->ignore();
    return;
  }
  if (isRunning()) runner_->cancel();
  saveLayout();
  event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  for (const QUrl& url : event->mimeData()->urls()) {
    const QString path = url.toLocalFile();
    if (path.isEmpty()) continue;
    // A session file opens; anything else is a recording to import.
    if (path.endsWith(QStringLiteral(".json"), Qt::CaseInsensitive)) {
      if (maybeSave()) openSession(path);
    } else {
      importRecording(path);
    }
  }
  event->acceptProposedAction();
}

}  // namespace puttkin::ui

#include "ui/mainwindow/main_window.h"

#include <QAction>
#include <QActionGroup>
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
#include <QScopedValueRollback>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>
#include <QUndoStack>
#include <QUrl>
#include <QVBoxLayout>

#include <exception>
#include <filesystem>
#include <optional>

#include "core/common/resources.h"
#include "core/estimation/pipeline.h"
#include "core/session/session_analysis.h"
#include "ui/mainwindow/trial_display.h"
#include "ui/model/model_panel.h"
#include "ui/plots/session_plots.h"
#include "ui/plots/trial_plots.h"
#include "ui/run/export_controller.h"
#include "ui/run/run_controller.h"
#include "ui/run/status_progress.h"
#include "ui/session/session_editor.h"
#include "ui/session/session_files.h"
#include "ui/session/session_panel.h"
#include "ui/settings/settings_panel.h"
#include "ui/view3d/playback_bar.h"
#include "ui/view3d/putter_view.h"

namespace puttkin::ui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName(QStringLiteral("mainWindow"));
  document_ = new SessionDocument(this);
  undoStack_ = new QUndoStack(this);
  sessionFiles_ = new SessionFiles(document_, undoStack_, this);
  sessionEditor_ = new SessionEditor(document_, undoStack_, this);
  statusProgress_ = new StatusProgress(statusBar());
  runController_ = new RunController(document_, statusProgress_, this);
  exportController_ = new ExportController(document_, statusProgress_, this);
  setAcceptDrops(true);
  setDockNestingEnabled(true);
  createPanels();
  trialDisplay_ = new TrialDisplay(trialPlots_, putterView_, playbackBar_, this);
  createActions();
  createMenusAndToolbar();
  connectDocument();
  connectPanels();
  connectControllers();
  connectEditor();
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

AnalysisRunner* MainWindow::runner() const {
  return runController_->runner();
}

void MainWindow::createCentre() {
  auto* centre = new QWidget(this);
  putterView_ = new PutterView(centre);
  playbackBar_ = new PlaybackBar(centre);
  auto* centreLayout = new QVBoxLayout(centre);
  centreLayout->setContentsMargins(0, 0, 0, 0);
  centreLayout->setSpacing(2);
  centreLayout->addWidget(putterView_, 1);
  centreLayout->addWidget(playbackBar_);
  setCentralWidget(centre);
}

void MainWindow::createPanels() {
  createCentre();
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
  QAction* open = addSessionActions(file);
  file->addSeparator();
  addImportActions(file);
  file->addSeparator();
  addExportActions(file);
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

  createRunMenu();
  createViewMenu();
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About Puttkin"), this, [this] {
    QMessageBox::about(this, tr("About Puttkin"),
                       tr("Puttkin %1\nPutting-stroke analysis from inertial sensors.")
                           .arg(QStringLiteral(PUTTKIN_VERSION)));
  });
  createToolbar(open, undo, redo);
}

QAction* MainWindow::addSessionActions(QMenu* file) {
  QAction* newAction = file->addAction(tr("&New session"), this, &MainWindow::newSession);
  newAction->setShortcut(QKeySequence::New);
  QAction* openAction = file->addAction(tr("&Open session…"), this, [this] {
    if (!sessionFiles_->maybeSave()) return;
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open session"), sessionFiles_->folderHint(), tr("Puttkin sessions (*.json)"));
    if (!path.isEmpty()) openSession(path);
  });
  openAction->setShortcut(QKeySequence::Open);
  QAction* sampleAction = file->addAction(tr("Open the &sample session"), this, [this] {
    if (sessionFiles_->maybeSave()) openSampleSession();
  });
  sampleAction->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
  sessionFiles_->setRecentMenu(file->addMenu(tr("Open &recent")));
  file->addSeparator();
  saveAction_ = file->addAction(tr("&Save session"), this, &MainWindow::saveSession);
  saveAction_->setShortcut(QKeySequence::Save);
  QAction* saveAsAction = file->addAction(tr("Save session &as…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Save session as"), sessionFiles_->folderHint(), tr("Puttkin sessions (*.json)"));
    if (!path.isEmpty()) saveSessionAs(path);
  });
  saveAsAction->setShortcut(QKeySequence::SaveAs);
  return openAction;
}

void MainWindow::addImportActions(QMenu* file) {
  QAction* importAction = file->addAction(tr("&Import recording (IMU or markers)…"), this, [this] {
    const QStringList paths =
        QFileDialog::getOpenFileNames(this, tr("Import recordings"), sessionFiles_->folderHint(),
                                      tr("Recordings (*.txt *.csv *.c3d *.tsv);;All files (*)"));
    for (const QString& path : paths) importRecording(path);
  });
  importAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_I));
  file->addAction(tr("Import static &capture…"), this, [this] {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Import static capture"), sessionFiles_->folderHint(),
                                     tr("Marker recordings (*.csv *.c3d)"));
    if (!path.isEmpty()) importStaticCapture(path);
  });
  file->addAction(tr("Import putter &model…"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Import putter model"), sessionFiles_->folderHint(), tr("Putter models (*.json)"));
    if (!path.isEmpty()) importPutterModel(path);
  });
}

void MainWindow::addExportActions(QMenu* file) {
  exportAction_ = file->addAction(tr("&Export results…"), this, [this] {
    const QString folder = QFileDialog::getExistingDirectory(this, tr("Export results to"),
                                                             sessionFiles_->folderHint());
    if (!folder.isEmpty()) exportResults(folder);
  });
  exportAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
  exportReportAction_ = file->addAction(tr("Export &report (PDF)…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export report"), sessionFiles_->folderHint(), tr("PDF documents (*.pdf)"));
    if (!path.isEmpty())
      exportReport(path.endsWith(QLatin1String(".pdf"), Qt::CaseInsensitive)
                       ? path
                       : path + QStringLiteral(".pdf"));
  });
  exportReportAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E));
  file->addAction(tr("Export 3D view as &PNG…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export 3D view"), sessionFiles_->folderHint(), tr("PNG images (*.png)"));
    if (!path.isEmpty()) export3dView(path);
  });
  file->addAction(tr("Export current p&lot…"), this, [this] {
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Export plot"), sessionFiles_->folderHint(),
                                     tr("PNG images (*.png);;SVG drawings (*.svg)"));
    if (path.isEmpty()) return;
    if (!trialPlots_->exportCurrentChart(path))
      showError(tr("Export plot"), tr("Could not write %1").arg(path));
  });
}

void MainWindow::createRunMenu() {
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
}

void MainWindow::createViewMenu() {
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
}

void MainWindow::createToolbar(QAction* open, QAction* undo, QAction* redo) {
  QToolBar* toolbar = addToolBar(tr("Main"));
  toolbar->setObjectName(QStringLiteral("mainToolbar"));
  toolbar->addAction(open);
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
  connect(document_, &SessionDocument::sessionReplaced, this, &MainWindow::onSessionReplaced);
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
}

void MainWindow::onSessionReplaced() {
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
  trialDisplay_->forgetDrawn();
  showTrial(sessionPanel_->currentTrial());
  refreshSessionPlots();
  updateTitle();
  updateActions();
}

void MainWindow::connectPanels() {
  connect(settingsPanel_, &SettingsPanel::settingsChanged, this,
          [this](const analysis::AnalysisSettings& settings) {
            if (syncingPanels_) return;
            document_->setSettings(settings);
            trialPlots_->setSettings(settings);
          });
  connect(modelPanel_, &ModelPanel::modelChanged, this, [this](const model::PutterModel& model) {
    if (syncingPanels_) return;
    document_->setModel(model);
    putterView_->setModel(model);
    trialDisplay_->forgetDrawn();  // the putter is posed anew along the same results
    showTrial(shownTrial_);
  });
  connect(modelPanel_, &ModelPanel::markerResidualsChanged, putterView_,
          &PutterView::setMarkerResiduals);
  connect(modelPanel_, &ModelPanel::message, this, &MainWindow::log);
  connect(sessionPanel_, &SessionPanel::currentTrialChanged, this, &MainWindow::onTrialSelected);

  connect(trialPlots_, &TrialPlots::phaseBoundaryMoved, this,
          [this](estimation::PhaseBoundary boundary, double time_s) {
            setPhaseBoundary(shownTrial_, boundary, time_s);
          });
}

void MainWindow::connectControllers() {
  connect(sessionFiles_, &SessionFiles::replacing, this, [this] {
    if (isRunning()) cancelRun();
  });
  connect(sessionFiles_, &SessionFiles::message, this, &MainWindow::log);
  connect(sessionFiles_, &SessionFiles::problem, this, &MainWindow::showError);
  connect(sessionFiles_, &SessionFiles::notice, statusBar(), &QStatusBar::showMessage);
  connect(runController_, &RunController::trialRunning, sessionPanel_, &SessionPanel::setRunning);
  connect(runController_, &RunController::message, this, &MainWindow::log);
  connect(runController_, &RunController::problem, this, &MainWindow::showError);
  connect(runController_, &RunController::finished, this, [this](bool cancelled) {
    refreshSessionPlots();
    updateActions();
    if (trialDisplay_->redrawPending()) showTrial(shownTrial_);
    emit runFinished(cancelled);
  });
  connect(exportController_, &ExportController::message, this, &MainWindow::log);
  connect(exportController_, &ExportController::problem, this, &MainWindow::showError);
  connect(exportController_, &ExportController::resultsFinished, this,
          [this](const QString& error) {
            updateActions();
            emit resultsExported(error);
          });
  connect(exportController_, &ExportController::reportFinished, this,
          [this](int pages, const QString& error) {
            updateActions();
            emit reportFinished(pages, error);
          });
}

void MainWindow::connectEditor() {
  connect(sessionEditor_, &SessionEditor::message, this, &MainWindow::log);
  connect(sessionEditor_, &SessionEditor::problem, this, &MainWindow::showError);
  connect(sessionEditor_, &SessionEditor::phasesRefused, this, [this](int trial) {
    trialPlots_->setPhaseOverride(  // the dragged handle goes back
        document_->session().trials.at(static_cast<std::size_t>(trial)).phases);
  });
  sessionEditor_->setModelReplacer([this](const model::PutterModel& model, const QString& text) {
    modelPanel_->replaceModel(model, text);
  });
}

void MainWindow::restoreLayout() {
  QSettings settings;
  restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
  restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
}

void MainWindow::saveLayout() {
  QSettings settings;
  settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
  settings.setValue(QStringLiteral("window/state"), saveState());
  sessionFiles_->saveFolderHint();
}

bool MainWindow::openSession(const QString& path) {
  return sessionFiles_->open(path);
}

bool MainWindow::openSampleSession() {
  return sessionFiles_->openSample();
}

void MainWindow::newSession() {
  sessionFiles_->newSession();
}

bool MainWindow::saveSession() {
  return sessionFiles_->save();
}

bool MainWindow::saveSessionAs(const QString& path) {
  return sessionFiles_->saveAs(path);
}

void MainWindow::setInteractive(bool interactive) {
  interactive_ = interactive;
  sessionFiles_->setInteractive(interactive);
}

bool MainWindow::importRecording(const QString& path, bool askUser) {
  const int trial =
      sessionEditor_->importRecording(path, askUser, sessionPanel_->currentTrial(), this);
  if (trial < 0) return false;
  sessionPanel_->setCurrentTrial(trial);
  log(tr("Imported %1 into %2")
          .arg(path, QString::fromStdString(
                         document_->session().trials.at(static_cast<std::size_t>(trial)).name)));
  return true;
}

bool MainWindow::importStaticCapture(const QString& path) {
  if (!sessionEditor_->importStaticCapture(path)) return false;
  modelPanel_->setStaticCapture(QFileInfo(path).absoluteFilePath());
  modelPanel_->calibrate();
  return true;
}

bool MainWindow::importPutterModel(const QString& path) {
  const std::optional<model::PutterModel> model = sessionEditor_->importPutterModel(path);
  if (!model) return false;
  modelPanel_->setModel(*model);  // the panel's modelChanged updates document and view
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
  return runController_->isRunning();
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
  if (runController_->start(std::move(trials), checkedPipelines())) updateActions();
}

void MainWindow::cancelRun() {
  if (!isRunning() && !isExportingReport()) return;
  runController_->cancel();
  exportController_->cancelReport();
  statusProgress_->setText(tr("Cancelling…"));
}

bool MainWindow::isExportingReport() const {
  return exportController_->isExportingReport();
}

bool MainWindow::exportReport(const QString& pdfPath) {
  if (!exportController_->exportReport(pdfPath)) return false;
  updateActions();
  return true;
}

bool MainWindow::exportResults(const QString& folder) {
  if (!exportController_->exportResults(folder)) return false;
  updateActions();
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
  // While a run goes, a result for the trial on show is drawn at the run's end (the session
  // panel shows it at once).
  trialDisplay_->show(trial, std::move(analysis), phases, shownPipelineBox_->currentText(),
                      document_->model(), isRunning());
}

bool MainWindow::setPhaseBoundary(int trial, estimation::PhaseBoundary boundary, double time_s) {
  return sessionEditor_->setPhaseBoundary(trial, boundary, time_s);
}

void MainWindow::resetPhaseBoundaries() {
  sessionEditor_->resetPhaseBoundaries(shownTrial_);
}

bool MainWindow::applyFusedMountCorrection() {
  return sessionEditor_->applyFusedMountCorrection(shownTrial_);
}

bool MainWindow::applySessionMountCorrection() {
  return sessionEditor_->applySessionMountCorrection();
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
  exportAction_->setEnabled(!exportController_->isExportingResults());
  exportReportAction_->setEnabled(!isExportingReport());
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
  if (!sessionFiles_->maybeSave()) {
    event->ignore();
    return;
  }
  if (isRunning()) runController_->cancel();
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
      if (sessionFiles_->maybeSave()) openSession(path);
    } else {
      importRecording(path);
    }
  }
  event->acceptProposedAction();
}

}  // namespace puttkin::ui

#pragma once
// The workstation's main window: assembles the panels (session, 3D view with playback,
// settings, putter model, plots, log) and the controllers (RunController: the pipelines in a
// worker; ExportController: results and report; SessionEditor: imports, phase boundaries,
// mount corrections) around one SessionDocument and one undo
// stack, and routes the user's actions to them. It computes nothing itself.
//
// Every user action is also a public method (menus and toolbar call them; the GUI tests drive
// them the same way). Errors are shown in a message box naming file, line and reason, logged,
// and leave the session as it was.

#include <QMainWindow>
#include <QString>
#include <QStringList>

#include <vector>

#include "ui/session/session_document.h"

class QAction;
class QActionGroup;
class QComboBox;
class QMenu;
class QPlainTextEdit;
class QUndoStack;

namespace puttkin::ui {

class AnalysisRunner;
class ExportController;
class ModelPanel;
class PlaybackBar;
class PutterView;
class RunController;
class SessionEditor;
class SessionFiles;
class SessionPanel;
class SessionPlots;
class SettingsPanel;
class StatusProgress;
class TrialDisplay;
class TrialPlots;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  /// Opens a session file; false (message shown, session unchanged) when it cannot be read.
  bool openSession(const QString& path);
  bool openSampleSession();
  void newSession();
  /// Saves to the session's file (asks for one when it has none). False when not saved.
  bool saveSession();
  bool saveSessionAs(const QString& path);
  /// Reads a recording, shows what it holds and where it would go, and adds it on accept
  /// (undoable). With `askUser` false the dialog's suggestion is taken as accepted (for
  /// drag-and-drop onto a selected trial, and tests). False when unreadable or declined.
  bool importRecording(const QString& path, bool askUser = true);
  /// Sets the session's static capture (after reading it) and recalibrates the model.
  bool importStaticCapture(const QString& path);
  /// Replaces the putter model by a model file (undoable).
  bool importPutterModel(const QString& path);

  /// Runs the checked pipelines on the selected trial / every trial, in the worker.
  void runSelectedTrial();
  void runAllTrials();
  void cancelRun();
  bool isRunning() const;

  /// Starts writing per-trial folders (summary.json, trajectory CSVs) and table.csv /
  /// runtimes.csv of every analysed trial, as `puttkin-cli batch` writes them, in a worker
  /// with progress in the status bar; resultsExported follows. False (message shown) when no
  /// trial has results, or when an export of results already runs.
  bool exportResults(const QString& folder);
  /// Writes the PDF report (docs/REPORT.md) of every analysed trial to `pdfPath` in a worker,
  /// with progress in the status bar and Cancel; reportFinished follows. False (message
  /// shown) when no trial has results or an export already runs.
  bool exportReport(const QString& pdfPath);
  bool isExportingReport() const;
  bool export3dView(const QString& pngPath);

  /// Moves phase boundary `boundary` of trial `trial` to time_s (IMU clock, s), as a drag
  /// on the plots does (undoable; the trial's results become stale). False, with the
  /// reason shown, when the trial has no results yet or the phases would be out of order.
  bool setPhaseBoundary(int trial, estimation::PhaseBoundary boundary, double time_s);
  /// The selected trial's phases back to the detected ones (undoable).
  void resetPhaseBoundaries();

  /// Replaces the putter model by the selected trial's with the fused smoother's mount
  /// corrections applied (undoable; every trial becomes stale), so that the other pipelines
  /// and the marker reference use the mounts the data show. False, with the reason shown,
  /// when the trial has no fused result or a stale one (from another model: applying it would
  /// turn the mounts twice).
  bool applyFusedMountCorrection();
  /// The same with the session's correction: the per-axis median over every trial whose fused
  /// solve converged and whose results are not stale (analysis::sessionMountCorrection).
  /// False, with the reason shown, when no trial has one.
  bool applySessionMountCorrection();

  /// The pipelines the Run actions run (checked in the Run menu).
  QStringList checkedPipelines() const;
  void setCheckedPipelines(const QStringList& pipelines);
  /// The pipeline the 3D view poses the putter with.
  void setShownPipeline(const QString& pipeline);

  SessionDocument* document() const { return document_; }
  QUndoStack* undoStack() const { return undoStack_; }
  AnalysisRunner* runner() const;
  PutterView* putterView() const { return putterView_; }
  PlaybackBar* playbackBar() const { return playbackBar_; }
  TrialPlots* trialPlots() const { return trialPlots_; }
  SessionPlots* sessionPlots() const { return sessionPlots_; }
  SettingsPanel* settingsPanel() const { return settingsPanel_; }
  ModelPanel* modelPanel() const { return modelPanel_; }
  SessionPanel* sessionPanel() const { return sessionPanel_; }
  /// The last error or notice shown to the user.
  QString lastMessage() const { return lastMessage_; }
  /// False: errors go to the log and lastMessage() only, no modal box (scripted use).
  void setInteractive(bool interactive);

 signals:
  void runFinished(bool cancelled);
  /// The results export ended: `error` empty when written, else why not (also shown).
  void resultsExported(const QString& error);
  /// pages > 0: written; 0 with `error` empty: cancelled; else why it failed.
  void reportFinished(int pages, const QString& error);

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void createPanels();
  void createCentre();  ///< the 3D view over its playback bar
  void createActions();
  void createMenusAndToolbar();
  /// The File menu's groups; addSessionActions returns the Open action (for the toolbar).
  QAction* addSessionActions(QMenu* file);
  void addImportActions(QMenu* file);
  void addExportActions(QMenu* file);
  void createRunMenu();
  void createViewMenu();
  /// The toolbar: open, save, undo, redo, the run actions and the 3D pipeline box.
  void createToolbar(QAction* open, QAction* undo, QAction* redo);
  void connectDocument();
  void connectPanels();
  void connectControllers();
  void connectEditor();
  void onSessionReplaced();
  void restoreLayout();
  void saveLayout();

  void startRun(std::vector<std::size_t> trials);
  void onTrialSelected(int trial);
  void showTrial(int trial);
  void refreshSessionPlots();
  void updateTitle();
  void updateActions();
  void log(const QString& text);
  void showError(const QString& title, const QString& text);

  SessionDocument* document_ = nullptr;
  QUndoStack* undoStack_ = nullptr;
  SessionFiles* sessionFiles_ = nullptr;
  SessionEditor* sessionEditor_ = nullptr;  ///< imports, phase boundaries, mount corrections
  StatusProgress* statusProgress_ = nullptr;
  RunController* runController_ = nullptr;
  ExportController* exportController_ = nullptr;
  TrialDisplay* trialDisplay_ = nullptr;

  PutterView* putterView_ = nullptr;
  PlaybackBar* playbackBar_ = nullptr;
  TrialPlots* trialPlots_ = nullptr;
  SessionPlots* sessionPlots_ = nullptr;
  SettingsPanel* settingsPanel_ = nullptr;
  ModelPanel* modelPanel_ = nullptr;
  SessionPanel* sessionPanel_ = nullptr;
  QPlainTextEdit* logView_ = nullptr;
  QComboBox* shownPipelineBox_ = nullptr;

  QAction* saveAction_ = nullptr;
  QAction* runTrialAction_ = nullptr;
  QAction* runAllAction_ = nullptr;
  QAction* cancelAction_ = nullptr;
  QAction* exportAction_ = nullptr;
  QAction* exportReportAction_ = nullptr;
  QActionGroup* pipelineActions_ = nullptr;
  QMenu* viewMenu_ = nullptr;

  QString lastMessage_;
  bool interactive_ = true;
  bool syncingPanels_ = false;  ///< the panels are being given the document's state
  int shownTrial_ = -1;
  QByteArray defaultState_;
};

}  // namespace puttkin::ui

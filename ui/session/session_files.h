#pragma once
// The open session's files as the user handles them: open (and the list of recent sessions),
// new, save, save as, and the question whether to save unsaved changes before the session is
// replaced or the window closes. A failure comes back through `problem` (the reader's file,
// line and reason) and leaves the session as it was. GUI thread only.

#include <QObject>
#include <QPointer>
#include <QString>

class QMenu;
class QUndoStack;
class QWidget;

namespace puttkin::ui {

class SessionDocument;

class SessionFiles : public QObject {
  Q_OBJECT
 public:
  /// `dialogParent` parents the file dialog of save() and the unsaved-changes question.
  SessionFiles(SessionDocument* document, QUndoStack* undoStack, QWidget* dialogParent);

  /// Opens a session file; false (problem emitted, session unchanged) when it cannot be read.
  bool open(const QString& path);
  bool openSample();
  /// After maybeSave(): an empty session with the bundled putter model.
  void newSession();
  /// Saves to the session's file (asks for one when it has none). False when not saved.
  bool save();
  bool saveAs(const QString& path);
  /// With unsaved changes, asks whether to save them. False when the user cancels (or the
  /// save fails); always true when not interactive.
  bool maybeSave();
  /// False: never asks (scripted use).
  void setInteractive(bool interactive) { interactive_ = interactive; }
  /// The menu that lists the recent sessions, rebuilt now and after every open or save.
  void setRecentMenu(QMenu* menu);
  /// Where the file dialogs start: the last session's folder (kept across runs).
  QString folderHint() const { return folderHint_; }
  void saveFolderHint() const;

 signals:
  /// The session is about to be replaced: work on it should stop.
  void replacing();
  /// A line for the log.
  void message(const QString& text);
  /// Why an action failed, for the user.
  void problem(const QString& title, const QString& text);
  /// A transient message for the status bar.
  void notice(const QString& text, int timeout_ms);

 private:
  void addRecent(const QString& path);
  void rebuildRecentMenu();

  SessionDocument* document_;
  QUndoStack* undoStack_;
  QWidget* dialogParent_;
  QPointer<QMenu> recentMenu_;
  QString folderHint_;
  bool interactive_ = true;
};

}  // namespace puttkin::ui

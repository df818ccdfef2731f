#include "ui/session/session_files.h"

#include <QApplication>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>
#include <QStringList>
#include <QUndoStack>

#include <exception>

#include "core/common/resources.h"
#include "ui/session/session_document.h"

namespace puttkin::ui {
namespace {
constexpr int kMaxRecentSessions = 8;
const QString kRecentKey = QStringLiteral("recentSessions");
const QString kFolderKey = QStringLiteral("lastFolder");
}  // namespace

SessionFiles::SessionFiles(SessionDocument* document, QUndoStack* undoStack, QWidget* dialogParent)
    : QObject(dialogParent),
      document_(document),
      undoStack_(undoStack),
      dialogParent_(dialogParent),
      folderHint_(QSettings().value(kFolderKey).toString()) {}

void SessionFiles::saveFolderHint() const {
  QSettings().setValue(kFolderKey, folderHint_);
}

bool SessionFiles::open(const QString& path) {
  emit replacing();
  QApplication::setOverrideCursor(Qt::WaitCursor);
  try {
    document_->open(path);
  } catch (const std::exception& error) {
    QApplication::restoreOverrideCursor();
    emit problem(tr("Open session"), QString::fromLocal8Bit(error.what()));
    return false;
  }
  QApplication::restoreOverrideCursor();
  folderHint_ = QFileInfo(path).absolutePath();
  addRecent(QFileInfo(path).absoluteFilePath());
  emit message(tr("Opened %1: %2 trials").arg(path).arg(document_->trialCount()));
  return true;
}

bool SessionFiles::openSample() {
  try {
    return open(QString::fromStdString(findSampleSession().string()));
  } catch (const std::exception& error) {
    emit problem(tr("Open the sample session"), QString::fromLocal8Bit(error.what()));
    return false;
  }
}

void SessionFiles::newSession() {
  if (!maybeSave()) return;
  emit replacing();
  try {
    document_->reset(QString::fromStdString(findResource("models/blade_putter.json").string()));
  } catch (const std::exception& error) {
    emit problem(tr("New session"), QString::fromLocal8Bit(error.what()));
  }
}

bool SessionFiles::save() {
  if (document_->filePath().isEmpty()) {
    const QString path = QFileDialog::getSaveFileName(dialogParent_, tr("Save session"),
                                                      folderHint_, tr("Puttkin sessions (*.json)"));
    return !path.isEmpty() && saveAs(path);
  }
  return saveAs(document_->filePath());
}

bool SessionFiles::saveAs(const QString& path) {
  try {
    document_->saveAs(path);
  } catch (const std::exception& error) {
    emit problem(tr("Save session"), QString::fromLocal8Bit(error.what()));
    return false;
  }
  undoStack_->setClean();
  addRecent(document_->filePath());
  emit notice(tr("Saved %1").arg(document_->filePath()), 5000);
  emit message(tr("Saved %1").arg(document_->filePath()));
  return true;
}

bool SessionFiles::maybeSave() {
  if (!document_->isModified() || !interactive_) return true;
  const auto answer = QMessageBox::warning(
      dialogParent_, tr("Unsaved changes"),
      tr("%1 has unsaved changes. Save them?").arg(document_->displayName()),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Save) return save();
  return true;
}

void SessionFiles::setRecentMenu(QMenu* menu) {
  recentMenu_ = menu;
  rebuildRecentMenu();
}

void SessionFiles::addRecent(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value(kRecentKey).toStringList();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > kMaxRecentSessions) recent.removeLast();
  settings.setValue(kRecentKey, recent);
  rebuildRecentMenu();
}

void SessionFiles::rebuildRecentMenu() {
  if (recentMenu_.isNull()) return;
  recentMenu_->clear();
  const QStringList recent = QSettings().value(kRecentKey).toStringList();
  for (const QString& path : recent) {
    recentMenu_->addAction(path, this, [this, path] {
      if (maybeSave()) open(path);
    });
  }
  recentMenu_->setEnabled(!recent.isEmpty());
}

}  // namespace puttkin::ui

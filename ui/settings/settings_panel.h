#pragma once
// The settings panel: every field of the analysis settings file (docs/SETTINGS.md) in
// collapsible groups inside a scroll area, sized for a dock about 360 px wide. Values are
// shown and typed in the file's own units. Every user edit, reset and load is one command on
// the main window's undo stack; a red line at the top says what is wrong with the current
// settings (io::findSettingsProblem: what saving would refuse) and the rows under its key
// path turn red, while the value stays as typed. The widgets come from the settings schema
// through the field table (settings_fields.h), with no per-field code.
//
// Threads: GUI thread only.

#include <QMetaType>
#include <QString>
#include <QWidget>

#include <cstddef>
#include <vector>

#include "core/session/settings_file.h"

class QLabel;
class QPushButton;
class QToolButton;
class QUndoStack;

namespace puttkin::ui {

class SettingsChangeCommand;
struct SettingsField;

class SettingsPanel : public QWidget {
  Q_OBJECT
 public:
  /// `undoStack` (owned by the caller, may be shared with other features) receives one
  /// command per change; its commands keep working, as no-ops, after the panel is gone. With
  /// a null stack changes apply at once and cannot be undone. Starts with the defaults.
  explicit SettingsPanel(QUndoStack* undoStack, QWidget* parent = nullptr);
  ~SettingsPanel() override;

  const analysis::AnalysisSettings& settings() const { return settings_; }

  /// Shows `settings` without an undo entry (a session being opened) and emits
  /// settingsChanged. The commands already on the stack still restore the states they hold;
  /// clear the stack if that is not wanted.
  void setSettings(const analysis::AnalysisSettings& settings);

  /// Sets a numeric field like a user edit (one undo command, merged with a directly
  /// preceding edit of the same field). `key` is the file's key path, e.g.
  /// "estimation.swing.height_m.upper". False, changing nothing, for an unknown key, a key
  /// that is not a number (a switch, an enum, a text), a value that is not finite, not whole
  /// for an integer field, or outside the range its editor accepts.
  bool setNumber(const QString& key, double value);

  /// Switches a constraint on or off like a user click. `key` names the constraint
  /// ("estimation.staticPhases.speed_m_s") or its switch ("...speed_m_s.enabled"). False for
  /// any other key.
  bool setEnabled(const QString& key, bool enabled);
  using QWidget::setEnabled;  // the widget's own setEnabled(bool) stays callable

  /// Sets a string of the file like a user edit: the text of a text field
  /// ("estimation.swing.sensor") or, for an enum, one of the file's names
  /// ("validation.reference.mode", "plate-only"). False for an unknown key, a key of another
  /// kind, or a name the enum does not have.
  bool setString(const QString& key, const QString& value);

  /// The editor of `key` (a switch's key ends in ".enabled"; the constraint's own key gives
  /// its switch too), or nullptr for an unknown key. For GUI tests: numbers and counts are
  /// QDoubleSpinBox (counts with 0 decimals), switches QCheckBox, enums QComboBox (item
  /// texts are the file's names), texts QLineEdit.
  QWidget* fieldWidget(const QString& key) const;

  /// False while the settings have a problem (problemText()); they are kept regardless.
  bool isValid() const { return problem_.isEmpty(); }
  /// The current problem as "key.path: reason", or empty.
  QString problemText() const { return problem_; }

  /// Reads a settings file and, on success, applies it as one undo command. On failure
  /// returns false with the reason (io::ReadError's "file: key: reason") in *error (when not
  /// null) and leaves the settings as they were.
  bool loadFromFile(const QString& path, QString* error);

  /// Writes the settings to `path` atomically (io::saveSettings). On failure (invalid
  /// settings, an unwritable file) returns false with the reason in *error (when not null);
  /// an existing file then stays as it was.
  bool saveToFile(const QString& path, QString* error);

  /// Every field back to its default (the thesis' values), as one undo command.
  void resetToDefaults();

 signals:
  /// After every change of settings(): edits, undo and redo, resets, loads, setSettings().
  void settingsChanged(const puttkin::analysis::AnalysisSettings& settings);

 private:
  friend class SettingsChangeCommand;

  /// The widgets of one field of the table, in table order.
  struct FieldRow {
    const SettingsField* field = nullptr;
    QWidget* editor = nullptr;
    QWidget* label = nullptr;  ///< the row label, or for a switch its checkbox
    int switchRow = -1;        ///< the row of the switch that greys this one, or -1
  };

  void buildWidgets();
  QWidget* createEditor(std::size_t row);
  void connectEditor(std::size_t row);

  /// Makes `settings` current: widgets, marks, problem, then settingsChanged. Pushes
  /// nothing: what the undo commands call.
  void applySettings(const analysis::AnalysisSettings& settings);
  /// Applies `after` through one undo command (none when nothing changes).
  void pushChange(const analysis::AnalysisSettings& after, const QString& text, int mergeId);
  void commitNumber(std::size_t row, double value);
  void commitText(std::size_t row, const QString& text);
  void resetGroup(std::size_t group);

  void refreshWidgets();
  void refreshRow(const FieldRow& row, bool hasProblem);
  void loadWithDialog();
  void saveWithDialog();

  QUndoStack* undoStack_ = nullptr;
  analysis::AnalysisSettings settings_;
  QString problem_;
  QString lastDirectory_;

  QLabel* problemLabel_ = nullptr;
  QPushButton* resetAllButton_ = nullptr;
  std::vector<FieldRow> rows_;
  std::vector<QToolButton*> groupResetButtons_;  ///< per group
};

}  // namespace puttkin::ui

// For QSignalSpy and queued connections of settingsChanged.
Q_DECLARE_METATYPE(puttkin::analysis::AnalysisSettings)

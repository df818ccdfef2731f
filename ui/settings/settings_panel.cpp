#include "ui/settings/settings_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontMetrics>
#include <QFrame>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QMessageBox>
#include <QPointer>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QToolButton>
#include <QUndoCommand>
#include <QUndoStack>
#include <QVBoxLayout>
#include <QWheelEvent>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <exception>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/io/atomic_file.h"
#include "core/io/read_error.h"
#include "ui/session/snapshot_command.h"
#include "ui/settings/settings_fields.h"

namespace puttkin::ui {
namespace {

using settings::FieldKind;

// Merge ids of the field edits: one per row, so that consecutive edits of one editor (arrow
// presses, wheel steps) become one undo step. Offset from 0 so as not to meet the small ids
// other features of a shared stack are likely to use.
constexpr int kMergeIdBase = 0x5e770000;
constexpr int kNoMerge = -1;

const QColor kProblemColour(0xb7, 0x1c, 0x1c);

// Narrow enough for a 360 px dock next to the longest label, wide enough for "-0.050 rad/s".
constexpr int kEditorMinimumWidth_px = 80;

QString fromStd(const std::string& text) {
  return QString::fromStdString(text);
}

/// A numeric editor that holds the exact double of the file and shows it in the field's
/// decimals when they show it exactly, else in the shortest exact form ("1e-07"); typing
/// accepts both. Why not QDoubleSpinBox as is: it rounds every value to its decimals, so a
/// value from a file (1e-5 in a 4-decimal box) would be changed just by showing it. Commits
/// (valueChanged) on Enter, focus loss, arrow and focused wheel steps, not per keystroke;
/// an unfocused wheel scrolls the panel instead of changing a value under the pointer.
class NumberSpinBox : public QDoubleSpinBox {
 public:
  NumberSpinBox(const NumberFormat& format, bool integerOnly, QWidget* parent)
      : QDoubleSpinBox(parent), format_(format), integerOnly_(integerOnly) {
    // QDoubleSpinBox rounds to its decimals with printf-style fixed notation; this many
    // digits keep every double exact (the smallest normal double has 308 leading zeros).
    setDecimals(DBL_MAX_10_EXP + DBL_DIG);
    setRange(format.minimum, format.maximum);
    setSingleStep(format.step);
    setKeyboardTracking(false);
    setFocusPolicy(Qt::StrongFocus);
    setAccelerated(true);
  }

  /// Shows `value`; a value outside the field's limits (from a file) widens them, so the
  /// editor never shows anything but the value held.
  void showValue(double value) {
    setRange(std::min(format_.minimum, value), std::max(format_.maximum, value));
    setValue(value);
  }

 protected:
  QString textFromValue(double value) const override {
    const QLocale locale = numberLocale();
    const QString fixed = locale.toString(value, 'f', integerOnly_ ? 0 : format_.decimals);
    bool ok = false;
    if (locale.toDouble(fixed, &ok) == value && ok) return fixed;
    return locale.toString(value, 'g', QLocale::FloatingPointShortest);
  }

  double valueFromText(const QString& text) const override {
    bool ok = false;
    const double value = numberLocale().toDouble(numberPart(text), &ok);
    if (!ok) return this->value();
    return value == 0.0 ? 0.0 : value;  // no "-0" in the file
  }

  QValidator::State validate(QString& text, int&) const override {
    const QString number = numberPart(text);
    if (number.isEmpty()) return QValidator::Intermediate;
    const QLocale locale = numberLocale();
    bool ok = false;
    const double value = locale.toDouble(number, &ok);
    if (ok && std::isfinite(value)) {
      const bool whole = !integerOnly_ || value == std::floor(value);
      const bool inRange = value >= minimum() && value <= maximum();
      return whole && inRange ? QValidator::Acceptable : QValidator::Intermediate;
    }
    // A number being typed ("1e", "-", "0.") may go on; any other character may not.
    for (const QChar c : number) {
      const bool numberCharacter = c.isDigit() || c == locale.decimalPoint() ||
                                   c == locale.negativeSign() || c == locale.positiveSign() ||
                                   c.toLower() == locale.exponential().toLower();
      if (!numberCharacter) return QValidator::Invalid;
    }
    return QValidator::Intermediate;
  }

  void fixup(QString&) const override {}  // an unfinished number reverts to the value held

  // Steps land on the grid of the shown decimals, so that 0.1 + 0.001 is 0.101 and not
  // 0.10100000000000001 (which would be shown, and written, in full).
  void stepBy(int steps) override {
    interpretText();  // a typed value first, as the base class does
    const double scale = std::pow(10.0, integerOnly_ ? 0 : format_.decimals);
    double target = std::round((value() + steps * singleStep()) * scale) / scale;
    if (target == 0.0) target = 0.0;
    setValue(target);
    selectAll();
  }

  void wheelEvent(QWheelEvent* event) override {
    if (!hasFocus()) {
      event->ignore();  // to the scroll area
      return;
    }
    QDoubleSpinBox::wheelEvent(event);
  }

 private:
  QLocale numberLocale() const {
    QLocale numbers = locale();
    numbers.setNumberOptions(numbers.numberOptions() | QLocale::OmitGroupSeparator);
    return numbers;
  }

  /// The typed text without the prefix and the unit suffix.
  QString numberPart(const QString& text) const {
    QString number = text;
    if (!suffix().isEmpty() && number.endsWith(suffix())) number.chop(suffix().size());
    if (!prefix().isEmpty() && number.startsWith(prefix())) number.remove(0, prefix().size());
    return number.trimmed();
  }

  NumberFormat format_;
  bool integerOnly_ = false;
};

/// A combo box that an unfocused wheel scrolls past, like NumberSpinBox.
class ChoiceBox : public QComboBox {
 public:
  using QComboBox::QComboBox;

 protected:
  void wheelEvent(QWheelEvent* event) override {
    if (!hasFocus()) {
      event->ignore();
      return;
    }
    QComboBox::wheelEvent(event);
  }
};

bool keyIsUnder(const std::string& key, const QString& path) {
  const QString fieldKey = fromStd(key);
  return !path.isEmpty() && (fieldKey == path || fieldKey.startsWith(path + QLatin1Char('.')));
}

QString unitSuffix(const SettingsField& field) {
  return field.unit.empty() ? QString() : QStringLiteral(" ") + fromStd(field.unit);
}

/// The field's value in `settings` as a person reads it: "0.1 rad/s", "on", "plate-only".
QString valueText(const SettingsField& field, const analysis::AnalysisSettings& settings) {
  switch (field.kind()) {
    case FieldKind::Number:
    case FieldKind::Integer:
    case FieldKind::Count:
      return fromStd(settings::shortestText(field.number(settings))) + unitSuffix(field);
    case FieldKind::Switch:
      return field.number(settings) != 0.0 ? QStringLiteral("on") : QStringLiteral("off");
    case FieldKind::Choice: {
      const char* name = field.descriptor->choiceName(static_cast<int>(field.number(settings)));
      return QString::fromUtf8(name == nullptr ? "?" : name);
    }
    case FieldKind::Text:
      return QLatin1Char('"') + fromStd(field.text(settings)) + QLatin1Char('"');
  }
  return {};
}

QString toolTipOf(const SettingsField& field) {
  static const analysis::AnalysisSettings defaults;
  return QStringLiteral("<b>%1</b><br>%2<br><i>Default: %3</i>")
      .arg(fromStd(field.key()).toHtmlEscaped(), fromStd(field.meaning()).toHtmlEscaped(),
           valueText(field, defaults).toHtmlEscaped());
}

/// The field's index in the table, which is also its row in the panel.
std::size_t rowOf(const SettingsField& field) {
  return static_cast<std::size_t>(&field - settingsFieldTable().fields.data());
}

std::filesystem::path toPath(const QString& path) {
  return std::filesystem::path(QFile::encodeName(path).toStdString());
}

void setError(QString* error, const char* what) {
  if (error != nullptr) *error = QString::fromUtf8(what);
}

/// A group's fold-out: a header with its title (click to fold) and a reset button, and a
/// body with a grid of rows.
struct Section {
  QWidget* widget = nullptr;
  QGridLayout* grid = nullptr;
  QToolButton* resetButton = nullptr;
};

Section createSection(const QString& title, QWidget* parent) {
  Section section;
  section.widget = new QWidget(parent);
  // Its own height and no more: a folded group must shrink to its header, not share out
  // the scroll area's spare height.
  section.widget->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
  auto* layout = new QVBoxLayout(section.widget);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);

  auto* header = new QHBoxLayout;
  auto* fold = new QToolButton(section.widget);
  fold->setText(title);
  fold->setArrowType(Qt::DownArrow);
  fold->setToolTip(QObject::tr("Show or hide %1").arg(title));
  fold->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  fold->setAutoRaise(true);
  // The whole header is the fold button (left-aligned text), and it may shrink below its
  // text so that a long title never makes the panel wider than its dock.
  fold->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  QFont titleFont = fold->font();
  titleFont.setBold(true);
  fold->setFont(titleFont);
  section.resetButton = new QToolButton(section.widget);
  section.resetButton->setText(QObject::tr("Reset"));
  section.resetButton->setAutoRaise(true);
  section.resetButton->setToolTip(QObject::tr("Reset %1 to the defaults").arg(title));
  header->addWidget(fold, 1);
  header->addWidget(section.resetButton);
  layout->addLayout(header);

  auto* body = new QWidget(section.widget);
  section.grid = new QGridLayout(body);
  section.grid->setContentsMargins(8, 0, 4, 6);
  section.grid->setHorizontalSpacing(8);
  section.grid->setVerticalSpacing(3);
  section.grid->setColumnStretch(1, 1);
  layout->addWidget(body);

  auto* line = new QFrame(section.widget);
  line->setFrameShape(QFrame::HLine);
  line->setFrameShadow(QFrame::Sunken);
  layout->addWidget(line);

  // Not a checkable button: a checked one looks pressed, which an open group is not.
  QObject::connect(fold, &QToolButton::clicked, body, [fold, body] {
    const bool expand = body->isHidden();
    body->setVisible(expand);
    fold->setArrowType(expand ? Qt::DownArrow : Qt::RightArrow);
  });
  return section;
}

}  // namespace

/// One change of the panel's settings: the whole settings before and after, so that undo
/// and redo need nothing else. Holds the panel weakly: once the panel is gone (the stack
/// outlives it), the command does nothing. Consecutive edits of one field merge.
class SettingsChangeCommand : public SnapshotCommand<analysis::AnalysisSettings> {
 public:
  SettingsChangeCommand(SettingsPanel* panel, analysis::AnalysisSettings before,
                        analysis::AnalysisSettings after, const QString& text, int mergeId)
      : SnapshotCommand(text, std::move(before), std::move(after), applierOf(panel), mergeId),
        panel_(panel) {}

  bool mergeWith(const QUndoCommand* other) override {
    // The id alone could be another feature's on a shared stack: check the type too.
    const auto* change = dynamic_cast<const SettingsChangeCommand*>(other);
    if (change == nullptr || change->id() != id() || change->panel_ != panel_) return false;
    setAfter(change->after());
    setText(change->text());
    setObsolete(sameSettings(before(), after()));  // edited back: the step vanishes
    return true;
  }

 private:
  static Apply applierOf(SettingsPanel* panel) {
    return [panel = QPointer<SettingsPanel>(panel)](const analysis::AnalysisSettings& settings) {
      if (panel != nullptr) panel->applySettings(settings);
    };
  }

  QPointer<SettingsPanel> panel_;
};

SettingsPanel::SettingsPanel(QUndoStack* undoStack, QWidget* parent)
    : QWidget(parent), undoStack_(undoStack) {
  qRegisterMetaType<analysis::AnalysisSettings>();
  buildWidgets();
  refreshWidgets();
}

SettingsPanel::~SettingsPanel() {
  // The editors are deleted after this object's members; a focused one must not commit into
  // a half-destroyed panel on its way out.
  for (const FieldRow& row : rows_) QObject::disconnect(row.editor, nullptr, this, nullptr);
}

void SettingsPanel::setSettings(const analysis::AnalysisSettings& settings) {
  applySettings(settings);
}

bool SettingsPanel::setNumber(const QString& key, double value) {
  const SettingsField* field = findSettingsField(key.toStdString());
  if (field == nullptr) return false;
  if (field->kind() != FieldKind::Number && !settings::isWhole(field->kind())) return false;
  const std::size_t row = rowOf(*field);
  const auto* editor = static_cast<const NumberSpinBox*>(rows_[row].editor);
  if (!std::isfinite(value) || value < editor->minimum() || value > editor->maximum()) {
    return false;
  }
  if (settings::isWhole(field->kind()) && value != std::floor(value)) return false;
  commitNumber(row, value);
  return true;
}

bool SettingsPanel::setEnabled(const QString& key, bool enabled) {
  const QString switchKey = key.endsWith(QLatin1String(".enabled")) ? key : key + ".enabled";
  const SettingsField* field = findSettingsField(switchKey.toStdString());
  if (field == nullptr || field->kind() != FieldKind::Switch) return false;
  commitNumber(rowOf(*field), enabled ? 1.0 : 0.0);
  return true;
}

bool SettingsPanel::setString(const QString& key, const QString& value) {
  const SettingsField* field = findSettingsField(key.toStdString());
  if (field == nullptr) return false;
  const std::size_t row = rowOf(*field);
  if (field->kind() == FieldKind::Text) {
    commitText(row, value);
    return true;
  }
  if (field->kind() != FieldKind::Choice) return false;
  for (const settings::ChoiceName& choice : field->choices()) {
    if (value == QLatin1String(choice.name)) {
      commitNumber(row, choice.value);
      return true;
    }
  }
  return false;
}

QWidget* SettingsPanel::fieldWidget(const QString& key) const {
  for (const QString& candidate : {key, key + ".enabled"}) {
    if (const SettingsField* field = findSettingsField(candidate.toStdString())) {
      return rows_[rowOf(*field)].editor;
    }
  }
  return nullptr;
}

bool SettingsPanel::loadFromFile(const QString& path, QString* error) {
  analysis::AnalysisSettings loaded;
  try {
    loaded = io::loadSettings(toPath(path));
  } catch (const io::ReadError& readError) {  // what loadSettings promises to throw
    setError(error, readError.what());
    return false;
  } catch (const std::exception& other) {  // e.g. std::bad_alloc
    setError(error, other.what());
    return false;
  }
  pushChange(loaded, tr("Load settings from %1").arg(QFileInfo(path).fileName()), kNoMerge);
  return true;
}

bool SettingsPanel::saveToFile(const QString& path, QString* error) {
  try {
    io::saveSettings(toPath(path), settings_);
  } catch (const io::WriteError& writeError) {
    setError(error, writeError.what());
    return false;
  } catch (const std::exception& other) {  // std::invalid_argument: settings with a problem
    setError(error, other.what());
    return false;
  }
  return true;
}

void SettingsPanel::resetToDefaults() {
  pushChange(analysis::AnalysisSettings{}, tr("Reset settings to defaults"), kNoMerge);
}

void SettingsPanel::resetGroup(std::size_t group) {
  const analysis::AnalysisSettings defaults;
  analysis::AnalysisSettings after = settings_;
  for (const SettingsField& field : settingsFieldTable().fields) {
    if (field.group == group) settings::copyValue(*field.descriptor, defaults, after);
  }
  const QString title = fromStd(settingsFieldTable().groups[group]);
  pushChange(after, tr("Reset %1 to defaults").arg(title), kNoMerge);
}

void SettingsPanel::buildWidgets() {
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(4, 4, 4, 4);
  outer->setSpacing(4);

  problemLabel_ = new QLabel(this);
  problemLabel_->setWordWrap(true);
  problemLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  problemLabel_->setStyleSheet(
      QStringLiteral("QLabel { color: #b71c1c; background: #fdecea; border: 1px solid #f1b0ab;"
                     " border-radius: 3px; padding: 4px; }"));
  problemLabel_->hide();
  outer->addWidget(problemLabel_);

  auto* buttons = new QHBoxLayout;
  auto* loadButton = new QPushButton(tr("Load\u2026"), this);
  loadButton->setToolTip(tr("Load a settings file (can be undone)"));
  auto* saveButton = new QPushButton(tr("Save\u2026"), this);
  saveButton->setToolTip(tr("Save every setting to a file"));
  resetAllButton_ = new QPushButton(tr("Reset to defaults"), this);
  resetAllButton_->setToolTip(tr("Every setting back to its default (the thesis' values)"));
  buttons->addWidget(loadButton);
  buttons->addWidget(saveButton);
  buttons->addStretch();
  buttons->addWidget(resetAllButton_);
  outer->addLayout(buttons);
  connect(loadButton, &QPushButton::clicked, this, &SettingsPanel::loadWithDialog);
  connect(saveButton, &QPushButton::clicked, this, &SettingsPanel::saveWithDialog);
  connect(resetAllButton_, &QPushButton::clicked, this, &SettingsPanel::resetToDefaults);

  auto* scrollArea = new QScrollArea(this);
  scrollArea->setWidgetResizable(true);
  scrollArea->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scrollArea->setFrameShape(QFrame::NoFrame);
  auto* content = new QWidget(scrollArea);
  auto* sections = new QVBoxLayout(content);
  sections->setContentsMargins(0, 0, 0, 0);
  sections->setSpacing(0);
  scrollArea->setWidget(content);
  outer->addWidget(scrollArea, 1);

  const SettingsFieldTable& table = settingsFieldTable();
  rows_.resize(table.fields.size());
  std::vector<Section> groupSections;
  for (std::size_t group = 0; group < table.groups.size(); ++group) {
    groupSections.push_back(createSection(fromStd(table.groups[group]), content));
    sections->addWidget(groupSections.back().widget);
    groupResetButtons_.push_back(groupSections.back().resetButton);
    connect(groupSections.back().resetButton, &QToolButton::clicked, this,
            [this, group] { resetGroup(group); });
  }
  sections->addStretch();

  QString caption;
  std::size_t previousGroup = table.groups.size();
  int switchRow = -1;
  for (std::size_t index = 0; index < table.fields.size(); ++index) {
    const SettingsField& field = table.fields[index];
    FieldRow& row = rows_[index];
    row.field = &field;
    QGridLayout* grid = groupSections[field.group].grid;
    const int gridRow = grid->rowCount();
    const QString fieldCaption = fromStd(field.caption());
    const bool newCaption = field.group != previousGroup || fieldCaption != caption;
    if (newCaption) switchRow = -1;
    previousGroup = field.group;
    caption = fieldCaption;

    row.editor = createEditor(index);
    row.editor->setToolTip(toolTipOf(field));
    if (field.kind() == FieldKind::Switch) {
      // The switch is the caption of its constraint's rows and greys them.
      row.label = row.editor;
      grid->addWidget(row.editor, gridRow, 0, 1, 2);
      switchRow = static_cast<int>(index);
    } else {
      if (newCaption && !caption.isEmpty()) {
        grid->addWidget(new QLabel(caption, grid->parentWidget()), grid->rowCount(), 0, 1, 2);
      }
      auto* label = new QLabel(fromStd(field.label()), grid->parentWidget());
      label->setIndent(caption.isEmpty() ? 0 : 14);
      label->setToolTip(row.editor->toolTip());
      label->setBuddy(row.editor);
      row.label = label;
      row.switchRow = switchRow;
      const int editorRow = grid->rowCount();
      grid->addWidget(label, editorRow, 0);
      grid->addWidget(row.editor, editorRow, 1);
    }
    connectEditor(index);
  }

  // One label column for all groups, wide enough for any label in bold (the changed mark),
  // so that the editors line up down the whole panel and do not move when a mark appears.
  int labelWidth_px = 0;
  for (const FieldRow& row : rows_) {
    const auto* label = qobject_cast<const QLabel*>(row.label);
    if (label == nullptr) continue;
    QFont bold = label->font();
    bold.setBold(true);
    labelWidth_px = std::max(labelWidth_px, QFontMetrics(bold).horizontalAdvance(label->text()) +
                                                label->indent() + 2 * label->margin());
  }
  for (const Section& section : groupSections)
    section.grid->setColumnMinimumWidth(0, labelWidth_px);
}

QWidget* SettingsPanel::createEditor(std::size_t row) {
  const SettingsField& field = *rows_[row].field;
  switch (field.kind()) {
    case FieldKind::Number:
    case FieldKind::Integer:
    case FieldKind::Count: {
      auto* spinBox = new NumberSpinBox(field.format, settings::isWhole(field.kind()), this);
      spinBox->setSuffix(unitSuffix(field));
      spinBox->setMinimumWidth(kEditorMinimumWidth_px);  // its size hint fits the widest value
      return spinBox;
    }
    case FieldKind::Switch: {
      return new QCheckBox(fromStd(field.caption().empty() ? field.label() : field.caption()),
                           this);
    }
    case FieldKind::Choice: {
      auto* comboBox = new ChoiceBox(this);
      comboBox->setFocusPolicy(Qt::StrongFocus);
      // "plate-then-whole-putter" alone would make the panel wider than its dock.
      comboBox->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
      comboBox->setMinimumContentsLength(8);
      for (const settings::ChoiceName& choice : field.choices()) {
        comboBox->addItem(QString::fromUtf8(choice.name), choice.value);
      }
      return comboBox;
    }
    case FieldKind::Text: return new QLineEdit(this);
  }
  return nullptr;
}

void SettingsPanel::connectEditor(std::size_t row) {
  // Only user actions commit: the refresh shows values with the editors' signals blocked.
  QWidget* editor = rows_[row].editor;
  switch (rows_[row].field->kind()) {
    case FieldKind::Number:
    case FieldKind::Integer:
    case FieldKind::Count:
      connect(static_cast<NumberSpinBox*>(editor),
              QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
              [this, row](double value) { commitNumber(row, value); });
      break;
    case FieldKind::Switch:
      connect(static_cast<QCheckBox*>(editor), &QCheckBox::clicked, this,
              [this, row](bool checked) { commitNumber(row, checked ? 1.0 : 0.0); });
      break;
    case FieldKind::Choice: {
      auto* comboBox = static_cast<QComboBox*>(editor);
      connect(comboBox, QOverload<int>::of(&QComboBox::activated), this,
              [this, row, comboBox](int index) {
                commitNumber(row, comboBox->itemData(index).toInt());
              });
      break;
    }
    case FieldKind::Text: {
      auto* lineEdit = static_cast<QLineEdit*>(editor);
      connect(lineEdit, &QLineEdit::editingFinished, this,
              [this, row, lineEdit] { commitText(row, lineEdit->text()); });
      break;
    }
  }
}

void SettingsPanel::commitNumber(std::size_t row, double value) {
  const SettingsField& field = *rows_[row].field;
  analysis::AnalysisSettings after = settings_;
  field.setNumber(after, value);
  const QString key = fromStd(field.key());
  QString text;
  int mergeId = kNoMerge;
  if (field.kind() == FieldKind::Switch) {
    const QString constraint = key.left(key.lastIndexOf(QLatin1Char('.')));  // less ".enabled"
    text = (value != 0.0 ? tr("Enable %1") : tr("Disable %1")).arg(constraint);
  } else {
    text = tr("Set %1 to %2").arg(key, valueText(field, after));
    // A choice is one decision per pick; typing and stepping a number is one edit.
    if (field.kind() != FieldKind::Choice) mergeId = kMergeIdBase + static_cast<int>(row);
  }
  pushChange(after, text, mergeId);
}

void SettingsPanel::commitText(std::size_t row, const QString& text) {
  const SettingsField& field = *rows_[row].field;
  analysis::AnalysisSettings after = settings_;
  field.setText(after, text.toStdString());
  pushChange(after, tr("Set %1 to %2").arg(fromStd(field.key()), valueText(field, after)),
             kMergeIdBase + static_cast<int>(row));
}

void SettingsPanel::pushChange(const analysis::AnalysisSettings& after, const QString& text,
                               int mergeId) {
  if (sameSettings(after, settings_)) {
    refreshWidgets();  // an editor may show a text that meant the same value
    return;
  }
  if (undoStack_ == nullptr) {
    applySettings(after);
    return;
  }
  undoStack_->push(new SettingsChangeCommand(this, settings_, after, text, mergeId));
}

void SettingsPanel::applySettings(const analysis::AnalysisSettings& settings) {
  settings_ = settings;
  refreshWidgets();
  emit settingsChanged(settings_);
}

void SettingsPanel::refreshWidgets() {
  // Exactly what saving would refuse; its key path marks the rows under it.
  const std::optional<settings::Problem> problem = io::findSettingsProblem(settings_);
  problem_ = problem ? fromStd(problem->text()) : QString();
  problemLabel_->setText(problem_);
  problemLabel_->setVisible(!problem_.isEmpty());
  const QString problemPath = problem ? fromStd(problem->keyPath) : QString();
  for (const FieldRow& row : rows_) refreshRow(row, keyIsUnder(row.field->key(), problemPath));

  const analysis::AnalysisSettings defaults;
  std::vector<bool> groupChanged(groupResetButtons_.size(), false);
  for (const FieldRow& row : rows_) {
    if (!settings::sameValue(*row.field->descriptor, settings_, defaults))
      groupChanged[row.field->group] = true;
  }
  bool anyChanged = false;
  for (std::size_t group = 0; group < groupResetButtons_.size(); ++group) {
    groupResetButtons_[group]->setEnabled(groupChanged[group]);
    anyChanged = anyChanged || groupChanged[group];
  }
  resetAllButton_->setEnabled(anyChanged);
}

void SettingsPanel::refreshRow(const FieldRow& row, bool hasProblem) {
  static const analysis::AnalysisSettings defaults;
  const SettingsField& field = *row.field;
  {
    const QSignalBlocker blocker(row.editor);
    switch (field.kind()) {
      case FieldKind::Number:
      case FieldKind::Integer:
      case FieldKind::Count:
        static_cast<NumberSpinBox*>(row.editor)->showValue(field.number(settings_));
        break;
      case FieldKind::Switch:
        static_cast<QCheckBox*>(row.editor)->setChecked(field.number(settings_) != 0.0);
        break;
      case FieldKind::Choice: {
        auto* comboBox = static_cast<QComboBox*>(row.editor);
        comboBox->setCurrentIndex(comboBox->findData(static_cast<int>(field.number(settings_))));
        break;
      }
      case FieldKind::Text: {
        auto* lineEdit = static_cast<QLineEdit*>(row.editor);
        const QString text = fromStd(field.text(settings_));
        if (lineEdit->text() != text) lineEdit->setText(text);
        break;
      }
    }
  }
  // Bold: differs from the default. Red: named by the current problem.
  QFont font = row.label->font();
  font.setBold(!settings::sameValue(*field.descriptor, settings_, defaults));
  row.label->setFont(font);
  // Only the active and inactive text turn red, so that a greyed (disabled) row stays grey;
  // an empty palette inherits the panel's again.
  QPalette palette;
  if (hasProblem) {
    palette.setColor(QPalette::Active, QPalette::WindowText, kProblemColour);
    palette.setColor(QPalette::Inactive, QPalette::WindowText, kProblemColour);
  }
  row.label->setPalette(palette);

  if (row.switchRow >= 0) {
    const FieldRow& switchRow = rows_[static_cast<std::size_t>(row.switchRow)];
    const bool on = switchRow.field->number(settings_) != 0.0;
    row.label->setEnabled(on);
    row.editor->setEnabled(on);
  }
}

void SettingsPanel::loadWithDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Load settings"), lastDirectory_,
                                                    tr("Puttkin settings (*.json)"));
  if (path.isEmpty()) return;
  lastDirectory_ = QFileInfo(path).absolutePath();
  QString error;
  if (!loadFromFile(path, &error)) QMessageBox::warning(this, tr("Load settings"), error);
}

void SettingsPanel::saveWithDialog() {
  QString path = QFileDialog::getSaveFileName(this, tr("Save settings"), lastDirectory_,
                                              tr("Puttkin settings (*.json)"));
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".json");
  lastDirectory_ = QFileInfo(path).absolutePath();
  QString error;
  if (!saveToFile(path, &error)) QMessageBox::warning(this, tr("Save settings"), error);
}

}  // namespace puttkin::ui

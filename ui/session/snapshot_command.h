#pragma once
// One undo step as two whole values of what it edits (a few kB: settings, a putter model, a
// session's content), before and after: undo applies the one, redo the other, so that neither
// needs to know what the edit was. GUI thread only.

#include <QString>
#include <QUndoCommand>

#include <functional>
#include <utility>

namespace puttkin::ui {

template <typename T>
class SnapshotCommand : public QUndoCommand {
 public:
  /// Makes `value` current (undo and redo call it). Holds its target weakly where the stack
  /// may outlive it.
  using Apply = std::function<void(const T&)>;

  /// A step from `beforeValue` to `afterValue`; pushing it applies `after`. `mergeId` is id() (-1:
  /// the step never merges).
  SnapshotCommand(const QString& text, T beforeValue, T afterValue, Apply apply, int mergeId = -1)
      : QUndoCommand(text),
        before_(std::move(beforeValue)),
        after_(std::move(afterValue)),
        apply_(std::move(apply)),
        mergeId_(mergeId) {}

  /// A step made by `edit` on the current state, which `capture` reads: the first redo (when
  /// pushed) captures before, runs `edit`, captures after; later ones apply after.
  SnapshotCommand(const QString& text, std::function<T()> capture, std::function<void()> edit,
                  Apply apply)
      : QUndoCommand(text),
        apply_(std::move(apply)),
        capture_(std::move(capture)),
        edit_(std::move(edit)) {}

  void undo() override { apply_(before_); }
  void redo() override {
    if (!edit_) {
      apply_(after_);
      return;
    }
    before_ = capture_();
    edit_();
    edit_ = nullptr;
    after_ = capture_();
  }
  int id() const override { return mergeId_; }

 protected:
  const T& before() const { return before_; }
  const T& after() const { return after_; }
  /// A merged step ends at `value`.
  void setAfter(T value) { after_ = std::move(value); }

 private:
  T before_;
  T after_;
  Apply apply_;
  std::function<T()> capture_;
  std::function<void()> edit_;  ///< null once applied (or for a step given both values)
  int mergeId_ = -1;
};

}  // namespace puttkin::ui

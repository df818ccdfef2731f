#include "ui/run/status_progress.h"

#include <QLabel>
#include <QProgressBar>
#include <QStatusBar>

#include <algorithm>

namespace puttkin::ui {
namespace {
constexpr int kLabelWidth_px = 600;
constexpr int kBarWidth_px = 260;
}  // namespace

StatusProgress::StatusProgress(QStatusBar* statusBar)
    : QObject(statusBar),
      statusBar_(statusBar),
      label_(new QLabel(statusBar)),
      bar_(new QProgressBar(statusBar)) {
  label_->setFixedSize(kLabelWidth_px, label_->sizeHint().height());
  label_->setTextFormat(Qt::PlainText);
  bar_->setMaximumWidth(kBarWidth_px);
  bar_->setVisible(false);
  statusBar_->addPermanentWidget(label_);
  statusBar_->addPermanentWidget(bar_);
}

void StatusProgress::begin(int steps, const QString& text) {
  ++running_;
  bar_->setVisible(true);
  bar_->setRange(0, steps);
  bar_->setValue(0);
  label_->setText(text);
}

void StatusProgress::setProgress(int done, int steps) {
  bar_->setRange(0, steps);  // a no-op when unchanged
  bar_->setValue(done);
}

void StatusProgress::setText(const QString& text) {
  label_->setText(text);
}

void StatusProgress::end(const QString& text) {
  running_ = std::max(running_ - 1, 0);
  if (running_ == 0) bar_->setVisible(false);
  label_->setText(text);
}

void StatusProgress::notify(const QString& text, int timeout_ms) {
  statusBar_->showMessage(text, timeout_ms);
}

}  // namespace puttkin::ui

#include "ui/view3d/playback_bar.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QTimer>
#include <QToolButton>

#include <algorithm>
#include <cmath>

namespace puttkin::ui {
namespace {

constexpr int kSliderSteps = 1000;
// About 30 frames a second: smooth enough for a stroke, light on a 2-core machine.
constexpr int kStepInterval_ms = 33;
constexpr double kSpeeds[] = {0.1, 0.25, 0.5, 1.0, 2.0};
constexpr int kDefaultSpeedIndex = 3;  // 1x

}  // namespace

PlaybackBar::PlaybackBar(QWidget* parent) : QWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);

  playButton_ = new QToolButton(this);
  playButton_->setAutoRaise(true);
  connect(playButton_, &QToolButton::clicked, this, &PlaybackBar::togglePlayback);

  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setRange(0, kSliderSteps);
  slider_->setPageStep(kSliderSteps / 20);
  slider_->setToolTip(tr("Time in the trial"));
  connect(slider_, &QSlider::valueChanged, this, &PlaybackBar::onSliderMoved);

  timeLabel_ = new QLabel(this);
  // Wide enough for long trials, so that the slider does not jump as the digits change.
  timeLabel_->setMinimumWidth(
      timeLabel_->fontMetrics().horizontalAdvance("0000.000 s / 0000.000 s"));
  timeLabel_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);

  speedBox_ = new QComboBox(this);
  for (double speed : kSpeeds) speedBox_->addItem(QStringLiteral("%1x").arg(speed), speed);
  speedBox_->setCurrentIndex(kDefaultSpeedIndex);
  speedBox_->setToolTip(tr("Playback speed"));

  timer_ = new QTimer(this);
  timer_->setTimerType(Qt::PreciseTimer);
  timer_->setInterval(kStepInterval_ms);
  connect(timer_, &QTimer::timeout, this, &PlaybackBar::advance);

  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 0, 4, 0);
  layout->addWidget(playButton_);
  layout->addWidget(slider_, 1);
  layout->addWidget(timeLabel_);
  layout->addWidget(speedBox_);

  setRange(0.0, 0.0);
  showPlayState();
}

PlaybackBar::~PlaybackBar() = default;

void PlaybackBar::setRange(double begin_s, double end_s) {
  pause();
  begin_s_ = std::isfinite(begin_s) ? begin_s : 0.0;
  end_s_ = std::isfinite(end_s) ? std::max(begin_s_, end_s) : begin_s_;
  const bool hasRange = end_s_ > begin_s_;
  slider_->setEnabled(hasRange);
  playButton_->setEnabled(hasRange);
  moveTo(time_s_, false);
}

void PlaybackBar::setTime(double time_s) {
  if (!std::isfinite(time_s)) return;
  moveTo(time_s, false);
}

bool PlaybackBar::isPlaying() const {
  return timer_->isActive();
}

double PlaybackBar::speed() const {
  return speedBox_->currentData().toDouble();
}

void PlaybackBar::play() {
  if (!(end_s_ > begin_s_)) return;
  if (time_s_ >= end_s_) moveTo(begin_s_, true);
  sinceLastStep_.start();
  timer_->start();
  showPlayState();
}

void PlaybackBar::pause() {
  timer_->stop();
  showPlayState();
}

void PlaybackBar::togglePlayback() {
  if (isPlaying()) {
    pause();
  } else {
    play();
  }
}

void PlaybackBar::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Space && event->modifiers() == Qt::NoModifier) {
    togglePlayback();
    event->accept();
    return;
  }
  QWidget::keyPressEvent(event);
}

void PlaybackBar::advance() {
  // Wall-clock time, not timer ticks: a late tick moves further, so the speed stays true.
  const double elapsed_s = static_cast<double>(sinceLastStep_.nsecsElapsed()) * 1e-9;
  sinceLastStep_.restart();
  const double next_s = time_s_ + elapsed_s * speed();
  if (next_s >= end_s_) {
    moveTo(end_s_, true);
    pause();
    return;
  }
  moveTo(next_s, true);
}

void PlaybackBar::onSliderMoved(int position) {
  const double fraction = static_cast<double>(position) / kSliderSteps;
  moveTo(begin_s_ + fraction * (end_s_ - begin_s_), true);
}

void PlaybackBar::moveTo(double time_s, bool notify) {
  const double clamped_s = std::clamp(time_s, begin_s_, end_s_);
  const bool changed = clamped_s != time_s_;
  time_s_ = clamped_s;
  showTime();
  if (notify && changed) emit timeChanged(time_s_);
}

void PlaybackBar::showTime() {
  const double span_s = end_s_ - begin_s_;
  const int position =
      span_s > 0.0 ? static_cast<int>(std::lround((time_s_ - begin_s_) / span_s * kSliderSteps))
                   : 0;
  {
    // The slider follows the time; its own signal would round the time to a step.
    const QSignalBlocker blocker(slider_);
    slider_->setValue(position);
  }
  timeLabel_->setText(QStringLiteral("%1 s / %2 s").arg(time_s_, 0, 'f', 3).arg(end_s_, 0, 'f', 3));
}

void PlaybackBar::showPlayState() {
  const bool playing = isPlaying();
  playButton_->setIcon(
      style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
  playButton_->setToolTip(playing ? tr("Pause (Space)") : tr("Play (Space)"));
  playButton_->setAccessibleName(playing ? tr("Pause") : tr("Play"));
}

}  // namespace puttkin::ui

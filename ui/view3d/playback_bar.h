#pragma once
// The playback controls under the 3D view: play/pause, a time slider, the time and a speed.
// Playback advances by the wall-clock time elapsed times the speed, about 30 times a second,
// and stops at the end of the range. Times in seconds. GUI thread only.

#include <QElapsedTimer>
#include <QWidget>

class QComboBox;
class QKeyEvent;
class QLabel;
class QSlider;
class QTimer;
class QToolButton;

namespace puttkin::ui {

class PlaybackBar : public QWidget {
  Q_OBJECT
 public:
  explicit PlaybackBar(QWidget* parent = nullptr);
  ~PlaybackBar() override;

  /// The times the slider spans (s); an end before the begin is taken as the begin. Pauses
  /// playback and clamps time() into the range (without emitting timeChanged).
  void setRange(double begin_s, double end_s);
  double begin() const { return begin_s_; }
  double end() const { return end_s_; }

  /// Moves to time_s (clamped to the range; non-finite times are ignored) without emitting
  /// timeChanged: the caller that sets the time tells the others itself.
  void setTime(double time_s);
  double time() const { return time_s_; }

  bool isPlaying() const;
  /// The playback speed, a factor on wall-clock time (0.1 to 2; 1 by default).
  double speed() const;

 public slots:
  /// Starts playback (from the begin when at the end). Does nothing for an empty range.
  void play();
  void pause();
  void togglePlayback();

 signals:
  /// The time changed by the user (slider) or by playback.
  void timeChanged(double time_s);

 protected:
  /// Space toggles playback when the bar (or a child that does not take Space) has focus.
  void keyPressEvent(QKeyEvent* event) override;

 private:
  void advance();
  void onSliderMoved(int position);
  /// Sets time_s_ (clamped) and shows it; emits timeChanged when `notify` and it changed.
  void moveTo(double time_s, bool notify);
  void showTime();
  void showPlayState();

  QToolButton* playButton_ = nullptr;
  QSlider* slider_ = nullptr;
  QLabel* timeLabel_ = nullptr;
  QComboBox* speedBox_ = nullptr;
  QTimer* timer_ = nullptr;
  QElapsedTimer sinceLastStep_;
  double begin_s_ = 0.0;
  double end_s_ = 0.0;
  double time_s_ = 0.0;
};

}  // namespace puttkin::ui

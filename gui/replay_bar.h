#pragma once
// The replay's controls (docs/gui.md 4.6 item 10), a tool bar under the map: pause/resume,
// one step, the speed, and a slider with the replay's position (steps and the log's time).
// Dragging or clicking the slider asks to seek there; the host runs forward to it, or
// replays from the log's start when it is behind (host::SessionHost::SeekReplay).
// Everything is disabled while no replay runs, except the speed, which the next replay
// takes, and the slider after a replay ended: a seek then replays the log again up to
// there. Its Pause pauses the replay only, never a live session (the window's Space does
// whichever runs).

#include <QToolBar>

#include "server/app/host/host_sink.h"
#include "server/app/host/replay_pacer.h"

class QAction;
class QComboBox;
class QLabel;
class QSlider;

namespace nxtmap::gui {

class ReplayBar : public QToolBar {
  Q_OBJECT

 public:
  explicit ReplayBar(QWidget* parent = nullptr);

  // A replay is running (true) or not; `seekable_after_end`: one ended and can be replayed
  // again to a seek's step.
  void SetActive(bool active, bool seekable_after_end = false);
  // The replay is paused: the Pause action says Resume.
  void SetPaused(bool paused);
  void SetProgress(const host::ReplayProgress& progress);

  // A multiple of the live pace, or host::kAsFastAsPossible; SetSpeed picks the nearest
  // choice.
  double speed() const;
  void SetSpeed(double speed);
  // One choice slower or faster.
  void Slower();
  void Faster();

  QAction* pause_action() const { return pause_; }
  QAction* step_action() const { return step_; }
  QAction* slower_action() const { return slower_; }
  QAction* faster_action() const { return faster_; }
  QSlider* slider() const { return slider_; }
  QLabel* position_label() const { return position_; }

 signals:
  void PauseRequested();  // pause or resume the replay
  void StepRequested();
  void SpeedChanged(double speed);
  void SeekRequested(int step);

 private:
  QAction* pause_ = nullptr;
  QAction* step_ = nullptr;
  QAction* slower_ = nullptr;
  QAction* faster_ = nullptr;
  QComboBox* speed_ = nullptr;
  QSlider* slider_ = nullptr;
  QLabel* position_ = nullptr;
  bool active_ = false;
  bool seekable_after_end_ = false;
};

}  // namespace nxtmap::gui

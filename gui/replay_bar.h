#pragma once
// The replay's controls (docs/gui.md 4.6 item 10), a tool bar under the map: pause/resume,
// one step, the speed, and a slider with the replay's position (steps and the log's time).
// Dragging or clicking the slider asks to seek there; the host runs forward to it, or
// replays from the log's start when it is behind (host::SessionHost::SeekReplay).
// Everything is disabled while no replay runs, except the speed, which the next replay
// takes.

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
  // `pause_resume` is the window's Pause/Resume action (it pauses sessions too).
  ReplayBar(QAction* pause_resume, QWidget* parent = nullptr);

  // A replay is running (true) or not.
  void SetActive(bool active);
  void SetProgress(const host::ReplayProgress& progress);

  // A multiple of the live pace, or host::kAsFastAsPossible; SetSpeed picks the nearest
  // choice.
  double speed() const;
  void SetSpeed(double speed);
  // One choice slower or faster.
  void Slower();
  void Faster();

  QAction* step_action() const { return step_; }
  QAction* slower_action() const { return slower_; }
  QAction* faster_action() const { return faster_; }
  QSlider* slider() const { return slider_; }
  QLabel* position_label() const { return position_; }

 signals:
  void StepRequested();
  void SpeedChanged(double speed);
  void SeekRequested(int step);

 private:
  QAction* step_ = nullptr;
  QAction* slower_ = nullptr;
  QAction* faster_ = nullptr;
  QComboBox* speed_ = nullptr;
  QSlider* slider_ = nullptr;
  QLabel* position_ = nullptr;
  bool active_ = false;
};

}  // namespace nxtmap::gui

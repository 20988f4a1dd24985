#include "gui/replay_bar.h"

#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QSlider>
#include <cmath>

namespace nxtmap::gui {
namespace {

struct SpeedChoice {
  const char* label;
  double speed;
};
constexpr SpeedChoice kSpeeds[] = {{"0.25x", 0.25}, {"0.5x", 0.5}, {"1x", 1.0},   {"2x", 2.0},
                                   {"4x", 4.0},     {"8x", 8.0}, {"16x", 16.0}, {"as fast as possible", host::kAsFastAsPossible}};

QString Clock(double s) {
  const int total = static_cast<int>(std::floor(std::max(0.0, s)));
  return QString("%1:%2").arg(total / 60).arg(total % 60, 2, 10, QChar('0'));
}

}  // namespace

ReplayBar::ReplayBar(QWidget* parent) : QToolBar(tr("Replay"), parent) {
  setObjectName("replay_toolbar");
  addWidget(new QLabel(tr(" Replay: "), this));
  pause_ = addAction(tr("Pause"));
  pause_->setObjectName("replay_pause");
  pause_->setToolTip(tr("Pause or resume the replay (a live session has the Session menu's Pause)"));
  connect(pause_, &QAction::triggered, this, &ReplayBar::PauseRequested);

  step_ = addAction(tr("Step"));
  step_->setObjectName("replay_step");
  step_->setShortcut(QKeySequence(Qt::Key_Period));
  step_->setToolTip(tr("Pause the replay and run exactly one session step: one robot request as the live session "
                       "made it (a move, a pose query or a whole sweep) (.)"));
  connect(step_, &QAction::triggered, this, &ReplayBar::StepRequested);

  addSeparator();
  addWidget(new QLabel(tr("Speed "), this));
  speed_ = new QComboBox(this);
  speed_->setObjectName("replay_speed");
  for (const SpeedChoice& c : kSpeeds) speed_->addItem(tr(c.label), c.speed);
  speed_->setToolTip(tr("Pace of the replay, a multiple of the live session's on the robot's clock as the session "
                        "log records it ([ slower, ] faster)"));
  SetSpeed(host::kAsFastAsPossible);
  addWidget(speed_);
  connect(speed_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this] { emit SpeedChanged(speed()); });
  slower_ = new QAction(tr("Slower replay"), this);
  slower_->setObjectName("replay_slower");
  slower_->setShortcut(QKeySequence(Qt::Key_BracketLeft));
  connect(slower_, &QAction::triggered, this, &ReplayBar::Slower);
  faster_ = new QAction(tr("Faster replay"), this);
  faster_->setObjectName("replay_faster");
  faster_->setShortcut(QKeySequence(Qt::Key_BracketRight));
  connect(faster_, &QAction::triggered, this, &ReplayBar::Faster);

  addSeparator();
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName("replay_position");
  slider_->setMinimumWidth(240);
  slider_->setToolTip(tr("The replay's position in session steps; drag or click to seek (seeking back replays "
                         "from the log's start, which gives the same maps)"));
  addWidget(slider_);
  connect(slider_, &QSlider::sliderReleased, this, [this] { emit SeekRequested(slider_->value()); });
  connect(slider_, &QSlider::actionTriggered, this, [this](int action) {
    // Clicks beside the handle and the keyboard; a drag seeks when it is released.
    if (action != QAbstractSlider::SliderMove && action != QAbstractSlider::SliderNoAction) {
      emit SeekRequested(slider_->sliderPosition());
    }
  });
  position_ = new QLabel(this);
  position_->setObjectName("replay_position_label");
  position_->setMinimumWidth(260);
  addWidget(position_);
  SetActive(false);
}

void ReplayBar::SetActive(bool active, bool seekable_after_end) {
  active_ = active;
  seekable_after_end_ = !active && seekable_after_end;
  pause_->setEnabled(active);
  step_->setEnabled(active);
  slider_->setEnabled(active || seekable_after_end_);
  if (active) return;
  SetPaused(false);
  position_->setText(seekable_after_end_ ? tr("replay ended at step %1 of %2: seek to replay it again")
                                               .arg(slider_->value())
                                               .arg(slider_->maximum())
                                         : tr("no replay (File > Open session log)"));
}

void ReplayBar::SetPaused(bool paused) { pause_->setText(paused ? tr("Resume") : tr("Pause")); }

void ReplayBar::SetProgress(const host::ReplayProgress& p) {
  if (!active_) return;
  slider_->setMaximum(std::max(0, p.steps));
  if (!slider_->isSliderDown()) slider_->setValue(p.step);
  const QString state = p.seeking ? tr(", seeking") : p.paused ? tr(", paused") : QString();
  position_->setText(tr("step %1 of %2, robot time %3 / %4%5")
                         .arg(p.step)
                         .arg(p.steps)
                         .arg(Clock(p.robot_time_s))
                         .arg(Clock(p.robot_end_s))
                         .arg(state));
}

double ReplayBar::speed() const { return speed_->currentData().toDouble(); }

void ReplayBar::SetSpeed(double speed) {
  int best = 0;
  for (int i = 0; i < speed_->count(); ++i) {
    const double s = speed_->itemData(i).toDouble();
    const double b = speed_->itemData(best).toDouble();
    const auto distance = [speed](double x) {
      if (speed <= 0.0 || x <= 0.0) return speed <= 0.0 && x <= 0.0 ? 0.0 : 1e9;
      return std::abs(std::log(x / speed));
    };
    if (distance(s) < distance(b)) best = i;
  }
  speed_->setCurrentIndex(best);
}

void ReplayBar::Slower() { speed_->setCurrentIndex(std::max(0, speed_->currentIndex() - 1)); }
void ReplayBar::Faster() { speed_->setCurrentIndex(std::min(speed_->count() - 1, speed_->currentIndex() + 1)); }

}  // namespace nxtmap::gui

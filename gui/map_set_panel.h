#pragma once
// The map set: previous / next / best map, and the index and weight of the map the view
// shows, with the set's effective sample size N_eff.

#include <QWidget>

class QLabel;
class QPushButton;

namespace nxtmap::gui {

class MapView;

class MapSetPanel : public QWidget {
  Q_OBJECT

 public:
  // Drives `view` (which must outlive the panel).
  explicit MapSetPanel(MapView& view, QWidget* parent = nullptr);

  // Refreshes the labels from the view's snapshot and shown map.
  void Refresh();

 private:
  MapView& view_;
  QPushButton* previous_;
  QPushButton* next_;
  QPushButton* best_;
  QLabel* index_;
  QLabel* weight_;
  QLabel* n_eff_;
};

}  // namespace nxtmap::gui

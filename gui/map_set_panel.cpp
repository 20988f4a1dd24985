#include "gui/map_set_panel.h"

#include <QGridLayout>
#include <QLabel>
#include <QPushButton>

#include "gui/map_view.h"

namespace nxtmap::gui {

MapSetPanel::MapSetPanel(MapView& view, QWidget* parent) : QWidget(parent), view_(view) {
  previous_ = new QPushButton(tr("< Previous"), this);
  previous_->setObjectName("previous_map");
  previous_->setShortcut(QKeySequence(Qt::Key_PageUp));
  next_ = new QPushButton(tr("Next >"), this);
  next_->setObjectName("next_map");
  next_->setShortcut(QKeySequence(Qt::Key_PageDown));
  best_ = new QPushButton(tr("Best"), this);
  best_->setObjectName("best_map");
  best_->setShortcut(QKeySequence(Qt::Key_B));
  index_ = new QLabel(this);
  index_->setObjectName("map_index");
  weight_ = new QLabel(this);
  weight_->setObjectName("map_weight");
  n_eff_ = new QLabel(this);
  n_eff_->setObjectName("map_n_eff");

  auto* layout = new QGridLayout(this);
  layout->addWidget(previous_, 0, 0);
  layout->addWidget(best_, 0, 1);
  layout->addWidget(next_, 0, 2);
  layout->addWidget(index_, 1, 0, 1, 3);
  layout->addWidget(weight_, 2, 0, 1, 3);
  layout->addWidget(n_eff_, 3, 0, 1, 3);

  const auto count = [this]() -> std::size_t { return view_.snapshot() ? view_.snapshot()->map_count() : 0; };
  connect(previous_, &QPushButton::clicked, this, [this, count] {
    if (count() > 0) view_.ShowMap((view_.shown_map() + count() - 1) % count());
  });
  connect(next_, &QPushButton::clicked, this, [this, count] {
    if (count() > 0) view_.ShowMap((view_.shown_map() + 1) % count());
  });
  connect(best_, &QPushButton::clicked, this, [this] {
    if (view_.snapshot()) view_.ShowMap(view_.snapshot()->session->best_index);
  });
  connect(&view_, &MapView::ShownMapChanged, this, &MapSetPanel::Refresh);
  Refresh();
}

void MapSetPanel::Refresh() {
  const auto& v = view_.snapshot();
  const bool any = v && v->map_count() > 0;
  previous_->setEnabled(any);
  next_->setEnabled(any);
  best_->setEnabled(any);
  if (!any) {
    index_->setText(tr("Map: none"));
    weight_->setText(tr("Weight: -"));
    n_eff_->setText(tr("N_eff: -"));
    return;
  }
  const std::size_t i = view_.shown_map();
  const bool is_best = i == v->session->best_index;
  index_->setText(tr("Map %1 of %2%3").arg(i + 1).arg(v->map_count()).arg(is_best ? tr(" (best)") : QString()));
  // Before the first weighted sweep every map weighs the same; "0" would read as a collapse.
  if (v->effective_sample_size <= 0.0) {
    weight_->setText(tr("Weight: even (not weighted yet)"));
    n_eff_->setText(tr("N_eff: - (no weighted sweep yet)"));
    return;
  }
  weight_->setText(tr("Weight: %1").arg(v->session->maps[i].weight, 0, 'g', 4));
  n_eff_->setText(tr("N_eff: %1 of %2").arg(v->effective_sample_size, 0, 'f', 1).arg(v->map_count()));
}

}  // namespace nxtmap::gui

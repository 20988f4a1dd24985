#include "server/app/run/session_outputs.h"

#include <algorithm>
#include <filesystem>

#include "server/app/formats/atomic_file.h"
#include "server/app/formats/map_picture.h"
#include "server/app/eval/map_scores.h"
#include "server/app/formats/png_writer.h"

namespace nxtmap::app {
namespace {

// map.png is the costliest output (encoding); rewriting it more often is of no use to a
// person watching the folder.
constexpr auto kPictureInterval = std::chrono::seconds(2);

}  // namespace

OutputPaths OutputPaths::In(const std::string& dir) {
  const auto at = [&](const char* name) { return (std::filesystem::path(dir) / name).string(); };
  OutputPaths p;
  p.dir = dir;
  p.map_yaml = at("map.yaml");
  p.map_pgm = at("map.pgm");
  p.map_png = at("map.png");
  p.odometry_map_yaml = at("odometry_map.yaml");
  p.trajectory_csv = at("trajectory.csv");
  p.session_log = at("session.log");
  p.metrics_json = at("metrics.json");
  return p;
}

RosMap ToRosMap(const OccupancyGrid& grid) {
  const GridGeometry& g = grid.geometry();
  return ClassifyProbabilities(g.width(), g.height(), g.resolution_m(), g.origin(),
                               [&](int x, int y) {
                                 return grid.Probability({x, y});
                               });
}

Result<std::unique_ptr<SessionOutputs>> SessionOutputs::Open(const OutputPaths& paths,
                                                             const world::World* world,
                                                             const OdometryRecorder& recorder) {
  Result<std::unique_ptr<TrajectoryWriter>> trajectory =
      TrajectoryWriter::Open(paths.trajectory_csv);
  if (!trajectory.ok()) return trajectory.error();
  return std::unique_ptr<SessionOutputs>(
      new SessionOutputs(paths, world, recorder, std::move(trajectory).value()));
}

SessionOutputs::SessionOutputs(OutputPaths paths, const world::World* world,
                               const OdometryRecorder& recorder,
                               std::unique_ptr<TrajectoryWriter> trajectory)
    : paths_(std::move(paths)),
      world_(world),
      recorder_(recorder),
      trajectory_(std::move(trajectory)) {}

void SessionOutputs::Keep(Status s) {
  if (!s.ok() && status_.ok()) status_ = std::move(s);
}

void SessionOutputs::OnSweepDone(const SweepDoneEvent& event) {
  if (!event.weighted || event.weights.empty()) return;
  double max = 0.0, sum = 0.0;
  int above = 0;
  for (double w : event.weights) {
    max = std::max(max, w);
    sum += w;
    above += w > kResampleThreshold ? 1 : 0;
  }
  filter_.push_back({{"node", event.node},
                     {"max_weight", max},
                     {"mean_weight", sum / static_cast<double>(event.weights.size())},
                     {"above_0_7", above},
                     {"effective_sample_size", event.effective_sample_size},
                     {"resampled", false}});
}

void SessionOutputs::OnResampled(const ResampledEvent& event) {
  if (!filter_.empty()) filter_.back()["resampled"] = event.result.resampled;
}

void SessionOutputs::OnSynchronised(const SynchronisedEvent& event) {
  // One row per sweep (docs/algorithms.md "Session flow": every sweep ends in a synchronisation):
  // the estimate is the pose the robot was set to, the odometry the path of odometry alone.
  TrajectoryRow row;
  row.estimate = event.set_pose;
  row.odometry = recorder_.dead_reckoned();
  if (pending_note_) {
    row.t_s = pending_note_->robot_time_s;
    row.truth = pending_note_->truth;
  }
  pending_note_.reset();
  rows_.push_back(row);
  Keep(trajectory_->Append(row));
  maps_due_ = true;
}

void SessionOutputs::OnSnapshot(const std::shared_ptr<const SessionSnapshot>& snapshot) {
  snapshot_ = snapshot;
  if (!maps_due_) return;
  maps_due_ = false;
  const auto now = std::chrono::steady_clock::now();
  const bool picture = now - last_picture_ >= kPictureInterval;
  if (picture) last_picture_ = now;
  WriteMaps(picture);
}

void SessionOutputs::WriteMaps(bool picture) {
  if (!snapshot_) return;
  Keep(WriteRosMap(ToRosMap(snapshot_->best_grid),
                   (std::filesystem::path(paths_.dir) / "map").string()));
  if (picture) {
    MapPictureInput in;
    in.grid = &snapshot_->best_grid;
    in.nodes = &snapshot_->nodes;
    in.current_node = snapshot_->current_node;
    in.estimated_path = snapshot_->estimated_path;
    in.odometry_path = snapshot_->odometry_path;
    in.world = world_;
    Keep(WritePng(DrawMapPicture(in), paths_.map_png));
  }
}

Status SessionOutputs::Finish() {
  WriteMaps(true);
  Keep(WriteRosMap(ToRosMap(recorder_.odometry_map()),
                   (std::filesystem::path(paths_.dir) / "odometry_map").string()));
  return status_;
}

nlohmann::json SessionOutputs::Scores() const {
  if (world_ == nullptr || !snapshot_) return nullptr;
  const std::vector<Vec2> viewpoints = Viewpoints(rows_);
  nlohmann::json j;
  j["tolerance_m"] = ScoreOptions{}.tolerance_m;
  j["filter"] = ToJson(ScoreMap(*world_, ToRosMap(snapshot_->best_grid), viewpoints));
  j["odometry_only"] = ToJson(ScoreMap(*world_, ToRosMap(recorder_.odometry_map()), viewpoints));
  if (const std::optional<PathScores> path = ScorePath(rows_)) {
    j["filter"]["path_rms_m"] = path->estimate_rms_m;
    j["filter"]["heading_rms_rad"] = path->estimate_heading_rms_rad;
    j["odometry_only"]["path_rms_m"] = path->odometry_rms_m;
    j["odometry_only"]["heading_rms_rad"] = path->odometry_heading_rms_rad;
    j["rows_with_truth"] = path->rows_with_truth;
  }
  return j;
}

Status WriteJson(const std::string& path, const nlohmann::json& metrics) {
  return WriteStringAtomically(path, metrics.dump(2) + "\n");
}

}  // namespace nxtmap::app

#pragma once
// Everything a session writes to its output folder (server/app/README.md, "Outputs"), as
// the session goes: after every sweep's synchronisation a trajectory.csv row (appended and
// flushed) and map.pgm + map.yaml (rewritten atomically), map.png at most every
// `picture_interval` of wall time, and at the end the final maps, pictures, the
// odometry-only map (odometry_map.pgm/.yaml) and metrics.json. A crash at any moment leaves
// every file complete as of the last sweep. Used by the live session and by the replay
// alike, so both write the same bytes for the same session.

#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/world/world.h"
#include "server/app/robot/odometry_recorder.h"
#include "server/app/formats/ros_map.h"
#include "server/app/formats/session_log.h"
#include "server/app/formats/trajectory_csv.h"
#include "server/session/session.h"

namespace nxtmap::app {

struct OutputPaths {
  std::string dir;
  std::string map_yaml, map_pgm, map_png, odometry_map_yaml, trajectory_csv, session_log,
      metrics_json;
  static OutputPaths In(const std::string& dir);
};

// Converts a grid to the trinary ROS map (ros_map.h thresholds), same frame.
RosMap ToRosMap(const OccupancyGrid& grid);

class SessionOutputs final : public SessionObserver {
 public:
  // Opens trajectory.csv in `paths.dir` (which must exist). `world` (may be null: a real
  // robot) and `recorder` must outlive the outputs.
  static Result<std::unique_ptr<SessionOutputs>> Open(const OutputPaths& paths,
                                                      const world::World* world,
                                                      const OdometryRecorder& recorder);

  // The sweep that just ended: its robot time and, in simulation, the true pose. Called by
  // the OdometryRecorder's hook, before the session's synchronisation event.
  void NoteSweep(const SweepNote& note) { pending_note_ = note; }

  void OnSweepDone(const SweepDoneEvent& event) override;
  void OnResampled(const ResampledEvent& event) override;
  void OnSynchronised(const SynchronisedEvent& event) override;
  void OnSnapshot(const std::shared_ptr<const SessionSnapshot>& snapshot) override;

  // Writes the final maps and picture (not metrics: see WriteMetrics).
  Status Finish();
  // Per weighted sweep: the maps' weights (max, mean, how many above the seed's
  // threshold), N_eff and whether maps were copied: what the filter did.
  nlohmann::json FilterDiagnostics() const { return filter_; }
  // The scores section of metrics.json (simulated runs): the best map's and the
  // odometry-only map's scores against the world, and the path errors. Null without world.
  nlohmann::json Scores() const;

  const std::shared_ptr<const SessionSnapshot>& last_snapshot() const { return snapshot_; }
  const std::vector<TrajectoryRow>& rows() const { return rows_; }
  double last_robot_time_s() const { return rows_.empty() ? 0.0 : rows_.back().t_s; }
  const Status& status() const { return status_; }
  const OutputPaths& paths() const { return paths_; }

 private:
  SessionOutputs(OutputPaths paths, const world::World* world, const OdometryRecorder& recorder,
                 std::unique_ptr<TrajectoryWriter> trajectory);
  void Keep(Status s);
  void WriteMaps(bool picture);

  OutputPaths paths_;
  const world::World* world_;
  const OdometryRecorder& recorder_;
  std::unique_ptr<TrajectoryWriter> trajectory_;
  std::optional<SweepNote> pending_note_;
  std::vector<TrajectoryRow> rows_;
  std::shared_ptr<const SessionSnapshot> snapshot_;
  bool maps_due_ = false;
  nlohmann::json filter_ = nlohmann::json::array();
  std::chrono::steady_clock::time_point last_picture_{};
  Status status_;
};

// Writes `metrics` to `path` atomically, pretty-printed.
Status WriteJson(const std::string& path, const nlohmann::json& metrics);

}  // namespace nxtmap::app

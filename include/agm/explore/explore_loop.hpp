#pragma once
// The part of an explorer that is not its map: the simulator's scans, the robot's trail and
// contacts, coverage samples, dwelling at goals, the first look round, retries of the goals
// given up, and the stop when none is left. An explorer supplies how it maps a scan, measures
// coverage, chooses a goal and checks the path it drives; agm::explore (the tree) and the
// flat-grid baseline in bench/ run in this one loop, so they differ only in those.

#include "agm/explore/explorer.hpp"
#include "agm/sensor/laser_scan.hpp"
#include "agm/sim/simulator.hpp"

#include <Eigen/Core>

#include <functional>
#include <optional>
#include <vector>

namespace agm::explore {

// The way from the robot at 'at' to path[next], the point the follower drives to, as the
// follower drives it: 'at', the nearest point to it of the leg from path[next - 1] (its end
// nearer, off the leg), then along the leg to path[next]. With a corner cut the follower
// turns onto a leg where its corner's arc begins, short of the corner, and the straight line
// from there to the leg's end cuts the corner by more than the arc does: checked as the way
// ahead, it made the explorer replan far more often (Willow Garage's own draw 1,100 times;
// 413 with this way at 5c9a0a3, 734 before the cut). Empty when next is past the path's end.
[[nodiscard]] std::vector<Eigen::Vector2d> wayAhead(const std::vector<Eigen::Vector2d>& path, std::size_t next,
                                                    const Eigen::Vector2d& at);

class ExploreLoop {
 public:
  struct Hooks {
    std::function<void(const ScanRecord&)> insert;  // Maps a scan at its true pose.
    std::function<double()> coverage;               // Share of the reachable space mapped free.
    // Chooses a goal from 'at' and drives to it (drive()); false when no reachable goal is left.
    std::function<bool(const Eigen::Vector2d& at)> choose;
    // Every half second while driving: replans (drive(), nextGoal()) when the map blocks the way.
    std::function<void(const Eigen::Vector2d& at)> check;
    // Optional, every scan while driving, given that scan: true when the way just ahead is
    // blocked, and check() runs at once rather than at its next half second.
    std::function<bool(const ScanRecord& record)> guard;
  };

  // Throws agm::Error for a world the simulator refuses, a follow_lookahead outside [0, 10000] m,
  // a follow_turn_in_place outside (0, pi], or a follow_speed_gain or follow_turn_gain outside
  // (0, 10000] 1/s.
  ExploreLoop(const sim::World& world, const ExploreOptions& options);

  // Drives 'path' (start first): its points after the first become the follower's waypoints.
  void drive(std::vector<Eigen::Vector2d> path);
  // Stands for 'seconds' (the goal and the path kept), then drives the rest of the path, after
  // the path check (Hooks::check) has had a chance to replan it.
  void pause(double seconds);
  [[nodiscard]] bool paused() const { return paused_until_ >= 0.0; }
  // Ends the current goal (spent when 'give_up') and chooses the next; the robot stands when
  // there is none, and the next scans look again.
  void nextGoal(const Eigen::Vector2d& at, bool give_up);

  [[nodiscard]] const std::optional<Eigen::Vector2d>& goal() const { return goal_; }
  void setGoal(const Eigen::Vector2d& goal) { goal_ = goal; }
  // The path being driven, start first; the index of the point the robot drives to next.
  [[nodiscard]] const std::vector<Eigen::Vector2d>& path() const { return path_; }
  [[nodiscard]] std::size_t nextPoint() const { return simulator_.currentWaypoint() + 1; }
  // explore::wayAhead of the path being driven, from the robot at 'at'.
  [[nodiscard]] std::vector<Eigen::Vector2d> wayAhead(const Eigen::Vector2d& at) const {
    return explore::wayAhead(path_, nextPoint(), at);
  }
  // Goals reached or given up (a goal within 0.5 m of one is not chosen again).
  [[nodiscard]] bool isSpent(const Eigen::Vector2d& p, double within = 0.5) const;
  void spend(const Eigen::Vector2d& p) { spent_.push_back(p); }
  // The result so far: explorers count their goals, replans and searches in it.
  [[nodiscard]] ExploreResult& result() { return result_; }

  // Runs until no reachable goal is left or options.max_time; 'progress' at every coverage
  // sample.
  ExploreResult run(const Hooks& hooks, const std::function<void(const ExploreProgress&)>& progress);

 private:
  const sim::World& world_;
  ExploreOptions options_;
  sim::Simulator simulator_;
  const Hooks* hooks_ = nullptr;
  ExploreResult result_;
  std::optional<Eigen::Vector2d> goal_;
  std::vector<Eigen::Vector2d> path_;
  std::vector<Eigen::Vector2d> spent_;
  std::size_t blocked_seen_ = 0;
  double next_check_ = 0.0;
  double arrived_at_ = -1.0;  // When the robot stopped driving; negative while it drives.
  double paused_until_ = -1.0;  // While pause()d: when to drive on; else negative.
  std::size_t paused_next_ = 0;  // The path point the robot drove to when it paused.
};

}  // namespace agm::explore

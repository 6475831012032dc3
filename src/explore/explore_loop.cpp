#include "agm/explore/explore_loop.hpp"

#include "agm/core/error.hpp"
#include "agm/planning/clearance.hpp"
#include "agm/sim/limits.hpp"

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <utility>

namespace agm::explore {

namespace {

// The world whose tours the follower drives as 'options' say (refused by the options' names,
// not as the world's trajectory fields, which the simulator would name).
sim::World withFollowing(sim::World world, const ExploreOptions& options) {
  if (!(options.follow_lookahead >= 0.0 && options.follow_lookahead <= sim::limits::kMaxLookahead)) {
    throw Error("ExploreOptions::follow_lookahead: expected a distance in [0, " +
                shortestNumber(sim::limits::kMaxLookahead) + "] m, got " + shortestNumber(options.follow_lookahead));
  }
  if (!(options.follow_turn_in_place > 0.0 && options.follow_turn_in_place <= sim::limits::kMaxTurnInPlace)) {
    throw Error("ExploreOptions::follow_turn_in_place: expected an angle in (0, pi] radians, got " +
                shortestNumber(options.follow_turn_in_place));
  }
  if (!(options.follow_corner_cut >= 0.0 && options.follow_corner_cut <= sim::limits::kMaxCornerCut)) {
    throw Error("ExploreOptions::follow_corner_cut: expected a distance in [0, " +
                shortestNumber(sim::limits::kMaxCornerCut) + "] m, got " + shortestNumber(options.follow_corner_cut));
  }
  for (const auto& [name, gain] : {std::pair{"follow_speed_gain", options.follow_speed_gain},
                                   std::pair{"follow_turn_gain", options.follow_turn_gain}}) {
    if (!sim::limits::isFollowerGain(gain)) {
      throw Error(std::string("ExploreOptions::") + name + ": expected a gain in (0, " +
                  shortestNumber(sim::limits::kMaxFollowerGain) + "] 1/s, got " + shortestNumber(gain));
    }
  }
  world.trajectory.lookahead = options.follow_lookahead;
  world.trajectory.turn_in_place = options.follow_turn_in_place;
  world.trajectory.speed_gain = options.follow_speed_gain;
  world.trajectory.turn_gain = options.follow_turn_gain;
  world.trajectory.corner_cut = options.follow_corner_cut;
  return world;
}

}  // namespace

std::vector<Eigen::Vector2d> wayAhead(const std::vector<Eigen::Vector2d>& path, std::size_t next,
                                      const Eigen::Vector2d& at) {
  if (next >= path.size()) return {};
  std::vector<Eigen::Vector2d> way{at};
  if (next >= 1) {
    const Eigen::Vector2d foot = planning::nearestOnSegment(at, path[next - 1], path[next]);
    if (foot != at && foot != path[next]) way.push_back(foot);
  }
  way.push_back(path[next]);
  return way;
}

ExploreLoop::ExploreLoop(const sim::World& world, const ExploreOptions& options)
    : world_(world), options_(options), simulator_(withFollowing(world, options)) {
  simulator_.keepRunning(true);
  simulator_.setWaypoints({});
}

void ExploreLoop::drive(std::vector<Eigen::Vector2d> path) {
  path_ = std::move(path);
  simulator_.setWaypoints(path_.empty() ? std::vector<Eigen::Vector2d>()
                                        : std::vector<Eigen::Vector2d>(path_.begin() + 1, path_.end()));
  blocked_seen_ = 0;  // The new tour's events start again.
  arrived_at_ = -1.0;
  next_check_ = simulator_.time() + 1.0;  // Let the robot set off before the path is checked.
}

void ExploreLoop::pause(double seconds) {
  paused_next_ = std::min(nextPoint(), path_.size());
  paused_until_ = simulator_.time() + seconds;
  simulator_.setWaypoints({});
}

void ExploreLoop::nextGoal(const Eigen::Vector2d& at, bool give_up) {
  if (give_up && goal_) spent_.push_back(*goal_);
  goal_.reset();
  if (hooks_ == nullptr || !hooks_->choose(at)) simulator_.setWaypoints({});
}

bool ExploreLoop::isSpent(const Eigen::Vector2d& p, double within) const {
  for (const Eigen::Vector2d& s : spent_) {
    if ((s - p).norm() < within) return true;
  }
  return false;
}

ExploreResult ExploreLoop::run(const Hooks& hooks, const std::function<void(const ExploreProgress&)>& progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double radius = world_.robot.diameter / 2.0;
  hooks_ = &hooks;
  bool in_contact = false;
  double next_sample = 0.0;
  int retries = 0;           // Times the given-up goals were tried again.
  double idle_since = -1.0;  // When the robot began to find no goal; negative while it finds one.
  while (const std::optional<ScanRecord> record = simulator_.next()) {
    ++result_.scans;
    hooks.insert(*record);
    const Eigen::Vector2d at = record->true_pose.position();
    if (result_.trail.empty() || (at - result_.trail.back()).norm() >= 0.1) result_.trail.push_back(at);
    const bool contact = inContact(world_, at, radius);
    if (contact && !in_contact) ++result_.collisions;
    in_contact = contact;
    if (record->time >= next_sample) {
      result_.coverage_over_time.emplace_back(record->time, hooks.coverage());
      next_sample += options_.coverage_period;
      if (progress) {
        progress({record->time, result_.coverage_over_time.back().second, result_.goals, record->true_pose, &result_.trail});
      }
    }
    if (record->time >= options_.max_time) break;
    if (paused_until_ >= 0.0) {
      if (record->time < paused_until_) continue;
      paused_until_ = -1.0;
      // On by the way ahead, so a corner the follower had turned for early is not dropped.
      std::vector<Eigen::Vector2d> rest = explore::wayAhead(path_, paused_next_, at);
      if (rest.empty()) {
        rest.push_back(at);  // The path was done.
      } else {
        rest.insert(rest.end(), path_.begin() + static_cast<std::ptrdiff_t>(paused_next_ + 1), path_.end());
      }
      drive(std::move(rest));
      next_check_ = record->time + 0.5;  // The check runs now, not after drive()'s set-off second.
      hooks.check(at);
      continue;
    }
    const auto& events = simulator_.tourEvents();
    bool blocked = false;
    for (std::size_t i = blocked_seen_; i < events.size(); ++i) {
      blocked = blocked || events[i].kind == sim::WaypointEvent::Kind::Blocked;
    }
    blocked_seen_ = events.size();
    if (!simulator_.driving() || blocked) {
      // At a goal the robot dwells a moment, so that what it sees from there is scanned often
      // enough to count as free.
      if (arrived_at_ < 0.0) arrived_at_ = record->time;
      if (!blocked && goal_ && record->time - arrived_at_ < options_.dwell) continue;
      if (goal_) spent_.push_back(*goal_);
      goal_.reset();
      // The first look round, and a pause wherever no goal is left: the robot stands and
      // scans (its lidar sees all round), since one scan leaves the cells it crosses only
      // probably free; it stops when 'settle' seconds of standing still show no frontier.
      if (record->time < options_.settle) continue;
      if (hooks.choose(at)) {
        idle_since = -1.0;
        continue;
      }
      if (idle_since < 0.0) idle_since = record->time;
      if (record->time - idle_since >= options_.settle) {
        // Goals given up (blocked, too many replans) may be reachable now that more of the map
        // is known: try them again, a bounded number of times, before stopping.
        if (retries < options_.retries && !spent_.empty()) {
          ++retries;
          spent_.clear();
          idle_since = -1.0;
          continue;
        }
        result_.finished = true;
        break;
      }
      continue;
    }
    if (record->time < next_check_ && !(hooks.guard && hooks.guard(*record))) continue;
    next_check_ = record->time + 0.5;
    hooks.check(at);
  }
  hooks_ = nullptr;
  const Eigen::Vector2d last = simulator_.truePose().position();
  if (result_.trail.empty() || result_.trail.back() != last) result_.trail.push_back(last);
  result_.sim_time_s = simulator_.time();
  result_.path_length_m = simulator_.distance();
  result_.coverage = hooks.coverage();
  result_.coverage_over_time.emplace_back(result_.sim_time_s, result_.coverage);
  result_.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result_;
}

}  // namespace agm::explore

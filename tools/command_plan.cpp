// agm plan MAP.agm --from X,Y --to X,Y: a path on a map's free space (planning::planPath), as
// the Python and C++ examples plan it, printed and optionally written as CSV.
#include "commands.hpp"

#include "agm/io/agm_file.hpp"
#include "agm/io/format.hpp"
#include "agm/planning/plan_path.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace agm::cli {

namespace {

// "X,Y" as two finite numbers (metres), or nothing.
std::optional<Eigen::Vector2d> parsePoint(const std::string& text) {
  const std::vector<double> numbers = finiteNumbers(text);
  if (numbers.size() != 2) return std::nullopt;
  return Eigen::Vector2d(numbers[0], numbers[1]);
}

// CLI11 names the flag in front of the message.
CLI::Validator pointOption() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        return parsePoint(text) ? std::string() : "expected 'X,Y' in metres, got '" + shownValue(text) + "'";
      },
      "X,Y");
}

}  // namespace

CommandRunner addPlanCommand(CLI::App& app) {
  struct State {
    std::string map, from, to, out;
    double radius = planning::PlanOptions().radius;
    bool unknown_blocks = false;
  };
  auto state = std::make_shared<State>();
  CLI::App* command = app.add_subcommand(
      "plan", "Plan a path on a map file from --from to --to (A* over the tree's free leaves, the robot's\n"
              "radius kept clear of occupied cells, smoothed by line of sight); prints the waypoints, and\n"
              "with -o writes them as CSV (x,y). No path (a blocked start or goal, unreachable, outside the\n"
              "map) is an error naming why.");
  command->add_option("map", state->map, "Map file (.agm)")->required()->check(CLI::ExistingFile);
  command->add_option("--from", state->from, "Start, metres")->required()->check(pointOption());
  command->add_option("--to", state->to, "Goal, metres")->required()->check(pointOption());
  command->add_option("--radius", state->radius,
                      "The robot's radius kept clear, metres (default " + shortestNumber(state->radius) + ")")
      ->check(finiteNumberWhere([](double value) { return value >= 0.0 && value <= 100.0; }, "a radius in [0, 100] m",
                                "METRES"));
  command->add_flag("--unknown-blocks", state->unknown_blocks, "Keep the radius clear of unknown cells too");
  command->add_option("-o,--out", state->out, "CSV file of the waypoints to write (x,y a line)");
  return [state](const Streams& streams) {
    if (!state->out.empty()) io::checkWritableOutput(state->out, {state->map});
    const Eigen::Vector2d from = *parsePoint(state->from), to = *parsePoint(state->to);
    const io::AnyAdaptiveGrid any = io::loadMap(state->map);
    std::visit(
        [&](const auto& grid) {
          planning::PlanOptions options;
          options.radius = state->radius;
          options.unknown_blocks = state->unknown_blocks;
          const planning::PlanResult plan = planning::planPath(grid, from, to, options);
          if (!plan.ok()) {
            throw Error(state->map + ": no path from " + Lattice::toString(from) + " to " + Lattice::toString(to) + " (" +
                        planning::toString(plan.status) + "): " + plan.message);
          }
          std::string csv = "x,y\n";
          for (const Eigen::Vector2d& p : plan.waypoints) csv += shortestNumber(p.x()) + "," + shortestNumber(p.y()) + "\n";
          streams.out << "a path of " << io::formatFixed(plan.length, 3) << " m through " << plan.waypoints.size()
                      << " waypoints (" << plan.expanded << " nodes expanded):\n";
          for (const Eigen::Vector2d& p : plan.waypoints) {
            streams.out << "  " << io::formatFixed(p.x(), 3) << ", " << io::formatFixed(p.y(), 3) << "\n";
          }
          if (!state->out.empty()) {
            makeParentFolder(state->out);
            io::writeFileAtomically(state->out, csv);
            streams.out << "wrote " << state->out << "\n";
          }
        },
        any);
  };
}

}  // namespace agm::cli

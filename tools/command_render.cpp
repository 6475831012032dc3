// agm render MAP.agm -o map.png: draw a map file.
#include "commands.hpp"
#include "progress_bar.hpp"

#include "agm/core/uniform_grid.hpp"
#include "agm/io/agm_file.hpp"
#include "agm/io/map_image.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>

namespace agm::cli {

namespace {

// The flat grid holding the tree's finest cells: the uniform map of the same data.
// The most cells the flat grid of --side-by-side may have (4096 x 4096; 64 MiB of values, and the pictures), checked
// before it is allocated or filled: a 146-byte tree of one leaf can stand for 3^36 cells.
constexpr double kMaxFlatCells = double(std::int64_t{1} << 24);

template <int N>
UniformGrid flatten(const AdaptiveGrid<N>& tree) {
  GridConfig config = tree.config();
  const double cols = std::ceil(config.size.x() / tree.resolution());
  const double rows = std::ceil(config.size.y() / tree.resolution());
  if (!(cols * rows <= kMaxFlatCells)) {
    throw Error("render --side-by-side: the uniform grid of this map would be " + shortestNumber(cols) +
                " x " + shortestNumber(rows) + " cells of " + shortestNumber(tree.resolution()) +
                " m, more than the 2^24 agm draws beside the tree; expected a smaller map");
  }
  config.max_nodes = std::max<std::size_t>(config.max_nodes, std::size_t{1} << 24);
  UniformGrid grid(config);
  // Each leaf's cells clipped to the grid's first: a leaf may stand for far more cells than the
  // grid holds (a root leaf at depth 18, 3^36 cells, in a 146-byte file).
  tree.forEachLeaf([&](const LeafInfo<N>& leaf) {
    if (leaf.value.isUnknown()) return;
    const std::int64_t x0 = std::max<std::int64_t>(leaf.min_key.x, 0), y0 = std::max<std::int64_t>(leaf.min_key.y, 0);
    const std::int64_t x1 = std::min<std::int64_t>(std::int64_t{leaf.min_key.x} + leaf.cells, grid.width());
    const std::int64_t y1 = std::min<std::int64_t>(std::int64_t{leaf.min_key.y} + leaf.cells, grid.height());
    for (std::int64_t y = y0; y < y1; ++y) {
      for (std::int64_t x = x0; x < x1; ++x) {
        grid.set(CellKey{static_cast<std::int32_t>(x), static_cast<std::int32_t>(y)}, leaf.value);
      }
    }
  });
  return grid;
}

}  // namespace

CommandRunner addRenderCommand(CLI::App& app) {
  struct State {
    std::string map, out;
    bool cells = false, side_by_side = false;
    double scale = 0.0;
  };
  auto state = std::make_shared<State>();
  CLI::App* command = app.add_subcommand(
      "render", "Draw a map: free white, occupied black, unknown grey; --cells outlines the leaves\n"
                "(the paper's Figure 5(b)); --side-by-side draws the uniform grid of the same data beside it");
  command->add_option("map", state->map, "Map file (.agm)")->required()->check(CLI::ExistingFile);
  command->add_option("-o,--out", state->out, "PNG file to write")->required();
  command->add_flag("--cells", state->cells, "Outline every leaf");
  command->add_flag("--side-by-side", state->side_by_side, "Uniform grid (Figure 5(a)) and tree (5(b))");
  command->add_option("--scale", state->scale, "Pixels per metre (default: one pixel per finest cell)")
      ->check(finiteNumber(false));
  return [state](const Streams& /*streams: render prints nothing*/) {
    io::checkWritableOutput(state->out, {state->map});
    const io::AnyAdaptiveGrid any = io::loadMap(state->map);
    std::visit(
        [&](const auto& grid) {
          io::RenderOptions options;
          options.draw_cells = state->cells || state->side_by_side;
          options.pixels_per_metre = state->scale;
          // One bar a picture drawn (--side-by-side draws two); PNG encoding shows none.
          ProgressBar bar("drawing", 1000);
          options.progress = [&bar](std::size_t done, std::size_t work) {
            if (work > 0) bar.update(1000 * done / work);
          };
          const cv::Mat image = state->side_by_side ? io::renderSideBySide(flatten(grid), grid, options)
                                                    : io::renderMap(grid, options);
          bar.finish();
          makeParentFolder(state->out);
          io::writePng(image, state->out);
        },
        any);
  };
}

}  // namespace agm::cli

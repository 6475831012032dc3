#pragma once
// Pictures of maps, as in the paper's Figure 5: (a) the uniform grid, (b) the adaptive tree
// with its leaves outlined. Free is white, occupied black, unknown grey (205, map_saver's
// value), north up: row 0 of an image is the map's maximum y.

#include "agm/core/adaptive_grid.hpp"
#include "agm/core/uniform_grid.hpp"

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace agm::io {

inline constexpr std::uint8_t kFreeGrey = 255;
inline constexpr std::uint8_t kOccupiedGrey = 0;
inline constexpr std::uint8_t kUnknownGrey = 205;
// The leaf outlines of draw_cells, BGR: a light blue that shows on white, grey and black.
inline const cv::Vec3b kCellLineBgr{235, 180, 120};
// Cells narrower than this many pixels are not outlined: they would be all line. Raise
// pixels_per_metre to see them.
inline constexpr int kMinOutlinedPixels = 3;

struct RenderOptions {
  // Pixels per metre; 0 draws one pixel per finest cell (1 / resolution).
  double pixels_per_metre = 0.0;
  // Outline each leaf (each cell, for a uniform grid) of at least kMinOutlinedPixels pixels
  // with a 1-pixel kCellLineBgr line, shared with its neighbours.
  bool draw_cells = false;
  // The part of the map to draw, metres. Empty: the map's a x b, from config().origin to
  // origin + size (not the whole root square). Area outside the map is drawn unknown.
  std::optional<Eigen::AlignedBox2d> region;
  // Called with (work done, work) as the picture is drawn (leaves, or rows of a uniform grid,
  // once per pass), for a progress bar; may be empty.
  std::function<void(std::size_t, std::size_t)> progress;
};

// A CV_8UC3 (BGR) picture of 'grid'. Throws agm::Error for a non-positive or non-finite
// pixels_per_metre, an empty region, or a picture of more than 2^28 pixels.
template <int N>
[[nodiscard]] cv::Mat renderMap(const AdaptiveGrid<N>& grid, const RenderOptions& options = {});

// The same for a uniform grid (its a x b by default).
[[nodiscard]] cv::Mat renderUniform(const UniformGrid& grid, const RenderOptions& options = {});

// The captions of renderSideBySide: "uniform grid: N cells, 4.00 MB" and "adaptive tree:
// N leaves, 268.3 kB", each map's memoryBytes() written by formatBytes (1 kB = 1000 B), as the
// terminal prints them.
template <int N>
[[nodiscard]] std::array<std::string, 2> sideBySideCaptions(const UniformGrid& uniform,
                                                            const AdaptiveGrid<N>& tree);

// Figure 5(a) and 5(b) side by side on white, captioned by sideBySideCaptions. 'options'
// apply to both pictures.
template <int N>
[[nodiscard]] cv::Mat renderSideBySide(const UniformGrid& uniform, const AdaptiveGrid<N>& tree,
                                       const RenderOptions& options = {});

// Writes 'image' as a PNG to 'path' atomically (encoded in memory, then a temporary file
// renamed into place). Throws agm::Error for an empty image, one PNG cannot hold, or a file
// that cannot be written.
void writePng(const cv::Mat& image, const std::string& path);
// The PNG bytes writePng writes, for a file written some other way (one of an AtomicFileSet);
// errors name 'path'.
[[nodiscard]] std::string encodePng(const cv::Mat& image, const std::string& path);

}  // namespace agm::io

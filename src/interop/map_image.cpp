#include "agm/io/map_image.hpp"

#include "agm/core/error.hpp"
#include "agm/io/atomic_file.hpp"
#include "agm/io/format.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string_view>
#include <vector>

namespace agm::io {
// Named, not anonymous: the templates instantiated below capture Canvas, and a lambda of an
// exported template may not hold a type with internal linkage (GCC -Wsubobject-linkage).
namespace render_detail {

constexpr double kMaxPixels = double(std::int64_t{1} << 28);

cv::Vec3b colourOf(Occupancy occupancy) {
  switch (occupancy) {
    case Occupancy::Free: return {kFreeGrey, kFreeGrey, kFreeGrey};
    case Occupancy::Occupied: return {kOccupiedGrey, kOccupiedGrey, kOccupiedGrey};
    default: return {kUnknownGrey, kUnknownGrey, kUnknownGrey};
  }
}

// The picture of a region of a lattice. Cell edges are placed by rounding the edge's metres
// to pixels, each edge computed once from its integer key, so neighbouring cells share an
// edge exactly and the cells tile the picture with no gaps or overlaps.
class Canvas {
 public:
  Canvas(const Lattice& lattice, const Eigen::AlignedBox2d& region, double pixels_per_metre,
         const char* caller)
      : origin_(lattice.origin()), resolution_(lattice.resolution()), region_(region) {
    ppm_ = pixels_per_metre == 0.0 ? 1.0 / resolution_ : pixels_per_metre;
    if (pixels_per_metre == 0.0 && !std::isfinite(ppm_)) {
      throw Error(std::string(caller) + ": the map's resolution " + shortestNumber(resolution_) +
                  " m is too fine to draw one pixel a cell; expected a resolution above 1e-300 m");
    }
    if (!(ppm_ > 0.0) || !std::isfinite(ppm_)) {
      throw Error(std::string(caller) + ": pixels_per_metre must be positive and finite (or 0 "
                  "for one pixel per cell), got " + shortestNumber(pixels_per_metre));
    }
    const Eigen::Vector2d sizes = region.sizes();
    if (region.isEmpty() || !(sizes.x() > 0.0) || !(sizes.y() > 0.0) || !sizes.allFinite()) {
      throw Error(std::string(caller) + ": the region to draw is empty or not finite");
    }
    const double cols = std::max(1.0, std::round(sizes.x() * ppm_));
    const double rows = std::max(1.0, std::round(sizes.y() * ppm_));
    if (cols * rows > kMaxPixels) {
      throw Error(std::string(caller) + ": a " + shortestNumber(cols) + " x " +
                  shortestNumber(rows) + " picture exceeds 2^28 pixels; expected a lower pixels_per_metre (agm render --scale)");
    }
    image_ = cv::Mat(static_cast<int>(rows), static_cast<int>(cols), CV_8UC3,
                     cv::Scalar(kUnknownGrey, kUnknownGrey, kUnknownGrey));
  }

  // The lattice keys of the cells the region overlaps (clamped to int32), [lo, hi).
  [[nodiscard]] std::pair<CellKey, CellKey> keyRange() const {
    auto key = [&](double metres, double origin) {
      const double k = std::floor((metres - origin) / resolution_);
      return static_cast<std::int32_t>(std::clamp(k, -2147483647.0, 2147483646.0));
    };
    return {CellKey{key(region_.min().x(), origin_.x()), key(region_.min().y(), origin_.y())},
            CellKey{key(region_.max().x(), origin_.x()) + 1, key(region_.max().y(), origin_.y()) + 1}};
  }

  // Fills the square of 'cells' x 'cells' finest cells whose minimum cell is 'min'.
  void fill(CellKey min, std::int64_t cells, cv::Vec3b colour) {
    const Box b = boxOf(min, cells);
    const int x0 = std::max(b.x0, 0), x1 = std::min(b.x1, image_.cols);
    const int y0 = std::max(b.y0, 0), y1 = std::min(b.y1, image_.rows);
    if (x0 < x1 && y0 < y1) image_(cv::Rect(x0, y0, x1 - x0, y1 - y0)).setTo(colour);
  }

  // Draws the square's edges that lie in the picture, as 1-pixel lines. The right (bottom)
  // edge goes on the neighbour's first column (row), where the neighbour draws its left (top)
  // edge too, so two cells never make a double line; at the picture's border it goes on the
  // last column (row).
  void outline(CellKey min, std::int64_t cells, cv::Vec3b colour) {
    const Box b = boxOf(min, cells);
    if (b.x1 - b.x0 < kMinOutlinedPixels || b.y1 - b.y0 < kMinOutlinedPixels) return;
    const int w = image_.cols, h = image_.rows;
    const int y0 = std::max(b.y0, 0), y1 = std::min(b.y1, h - 1);
    const int x0 = std::max(b.x0, 0), x1 = std::min(b.x1, w - 1);
    if (x0 > x1 || y0 > y1) return;
    auto column = [&](int x) { image_(cv::Rect(x, y0, 1, y1 - y0 + 1)).setTo(colour); };
    auto row = [&](int y) { image_(cv::Rect(x0, y, x1 - x0 + 1, 1)).setTo(colour); };
    if (b.x0 >= 0 && b.x0 < w) column(b.x0);
    if (b.x1 <= w) column(std::min(b.x1, w - 1));
    if (b.y0 >= 0 && b.y0 < h) row(b.y0);
    if (b.y1 <= h) row(std::min(b.y1, h - 1));
  }

  [[nodiscard]] const Eigen::AlignedBox2d& region() const { return region_; }
  [[nodiscard]] cv::Mat& image() { return image_; }

 private:
  struct Box {
    int x0, x1, y0, y1;  // Columns [x0, x1), rows [y0, y1); row 0 is the maximum y.
  };
  [[nodiscard]] int column(std::int64_t key) const {
    const double x = origin_.x() + resolution_ * static_cast<double>(key);
    return pixel((x - region_.min().x()) * ppm_);
  }
  [[nodiscard]] int rowOf(std::int64_t key) const {
    const double y = origin_.y() + resolution_ * static_cast<double>(key);
    return pixel((region_.max().y() - y) * ppm_);
  }
  // Rounded and kept within a margin of the picture, so far-away cells cannot overflow int.
  [[nodiscard]] static int pixel(double p) {
    return static_cast<int>(std::clamp(std::round(p), -1.0, kMaxPixels + 1.0));
  }
  [[nodiscard]] Box boxOf(CellKey min, std::int64_t cells) const {
    return {column(min.x), column(std::int64_t{min.x} + cells), rowOf(std::int64_t{min.y} + cells),
            rowOf(min.y)};
  }

  Eigen::Vector2d origin_;
  double resolution_;
  Eigen::AlignedBox2d region_;
  double ppm_ = 1.0;
  cv::Mat image_;
};

Eigen::AlignedBox2d mapBox(const GridConfig& config) {
  return {config.origin, config.origin + config.size};
}

// 'picture' with 'caption' below it, in a column at least as wide as the caption.
cv::Mat captioned(const cv::Mat& picture, const std::string& caption) {
  constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
  constexpr double kScale = 0.5;
  constexpr int kThickness = 1, kPad = 6;
  int baseline = 0;
  const cv::Size text = cv::getTextSize(caption, kFont, kScale, kThickness, &baseline);
  const int width = std::max(picture.cols, text.width + 2 * kPad);
  const int height = picture.rows + text.height + baseline + 2 * kPad;
  cv::Mat column(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  picture.copyTo(column(cv::Rect(0, 0, picture.cols, picture.rows)));
  cv::putText(column, caption, cv::Point(kPad, picture.rows + kPad + text.height), kFont, kScale,
              cv::Scalar(0, 0, 0), kThickness, cv::LINE_AA);
  return column;
}

}  // namespace render_detail
using namespace render_detail;

template <int N>
cv::Mat renderMap(const AdaptiveGrid<N>& grid, const RenderOptions& options) {
  Canvas canvas(grid.lattice(), options.region.value_or(mapBox(grid.config())),
                options.pixels_per_metre, "renderMap");
  // Progress every 4096 leaves of a pass (of at most leafCount() leaves each).
  const std::size_t passes = options.draw_cells ? 2 : 1, work = passes * grid.leafCount();
  std::size_t done = 0;
  auto step = [&] {
    if (options.progress && (++done & 4095) == 0) options.progress(done, work);
  };
  // The canvas starts unknown, so only observed leaves need painting.
  grid.forEachLeafIn(canvas.region(), [&](const LeafInfo<N>& leaf) {
    if (leaf.occupancy != Occupancy::Unknown) {
      canvas.fill(leaf.min_key, leaf.cells, colourOf(leaf.occupancy));
    }
    step();
  });
  if (options.draw_cells) {
    // A second pass, because a fill would paint over the right edge its left neighbour drew.
    done = grid.leafCount();
    grid.forEachLeafIn(canvas.region(), [&](const LeafInfo<N>& leaf) {
      canvas.outline(leaf.min_key, leaf.cells, kCellLineBgr);
      step();
    });
  }
  return canvas.image();
}

cv::Mat renderUniform(const UniformGrid& grid, const RenderOptions& options) {
  Canvas canvas(grid.lattice(), options.region.value_or(mapBox(grid.config())),
                options.pixels_per_metre, "renderUniform");
  const auto [lo, hi] = canvas.keyRange();
  const std::int32_t x0 = std::max(lo.x, 0), x1 = std::min(hi.x, grid.width());
  const std::int32_t y0 = std::max(lo.y, 0), y1 = std::min(hi.y, grid.height());
  const std::size_t rows = y1 > y0 ? static_cast<std::size_t>(y1 - y0) : 0;
  const std::size_t work = (options.draw_cells ? 2 : 1) * rows;
  std::size_t done = 0;
  for (std::int32_t y = y0; y < y1; ++y) {
    for (std::int32_t x = x0; x < x1; ++x) {
      const Occupancy occupancy = grid.occupancy(CellKey{x, y});
      if (occupancy != Occupancy::Unknown) canvas.fill(CellKey{x, y}, 1, colourOf(occupancy));
    }
    if (options.progress) options.progress(++done, work);
  }
  if (options.draw_cells) {
    for (std::int32_t y = y0; y < y1; ++y) {
      if (options.progress) options.progress(++done, work);
      for (std::int32_t x = x0; x < x1; ++x) canvas.outline(CellKey{x, y}, 1, kCellLineBgr);
    }
  }
  return canvas.image();
}

template <int N>
std::array<std::string, 2> sideBySideCaptions(const UniformGrid& uniform, const AdaptiveGrid<N>& tree) {
  return {"uniform grid: " + std::to_string(uniform.cellCount()) + " cells, " + formatBytes(uniform.memoryBytes()),
          "adaptive tree: " + std::to_string(tree.leafCount()) + " leaves, " + formatBytes(tree.memoryBytes())};
}

template <int N>
cv::Mat renderSideBySide(const UniformGrid& uniform, const AdaptiveGrid<N>& tree,
                         const RenderOptions& options) {
  const std::array<std::string, 2> captions = sideBySideCaptions(uniform, tree);
  const cv::Mat left = captioned(renderUniform(uniform, options), captions[0]);
  const cv::Mat right = captioned(renderMap(tree, options), captions[1]);
  constexpr int kMargin = 10;
  const int width = kMargin + left.cols + kMargin + right.cols + kMargin;
  const int height = kMargin + std::max(left.rows, right.rows) + kMargin;
  cv::Mat canvas(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  left.copyTo(canvas(cv::Rect(kMargin, kMargin, left.cols, left.rows)));
  right.copyTo(canvas(cv::Rect(2 * kMargin + left.cols, kMargin, right.cols, right.rows)));
  return canvas;
}

std::string encodePng(const cv::Mat& image, const std::string& path) {
  if (image.empty()) throw Error("writePng('" + path + "'): the image is empty");
  std::vector<std::uint8_t> png;
  bool encoded = false;
  try {
    encoded = cv::imencode(".png", image, png);
  } catch (const cv::Exception& e) {
    throw Error("writePng('" + path + "'): OpenCV cannot encode a " +
                std::to_string(image.channels()) + "-channel image of depth " +
                std::to_string(image.depth()) + " as PNG: " + e.what());
  }
  if (!encoded || png.empty()) throw Error("writePng('" + path + "'): PNG encoding failed");
  return std::string(png.begin(), png.end());
}

void writePng(const cv::Mat& image, const std::string& path) { writeFileAtomically(path, encodePng(image, path)); }

#define AGM_INSTANTIATE(N)                                                                   \
  template cv::Mat renderMap<N>(const AdaptiveGrid<N>&, const RenderOptions&);               \
  template cv::Mat renderSideBySide<N>(const UniformGrid&, const AdaptiveGrid<N>&,           \
                                       const RenderOptions&);                                \
  template std::array<std::string, 2> sideBySideCaptions<N>(const UniformGrid&, const AdaptiveGrid<N>&);
AGM_INSTANTIATE(4)
AGM_INSTANTIATE(9)
AGM_INSTANTIATE(16)
#undef AGM_INSTANTIATE

}  // namespace agm::io

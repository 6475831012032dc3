#pragma once
// The comparison table the CLI and the benchmarks print, laid out like the paper's Table 1
// with the paper's figures beside ours, and a plot of the same figures.

#include "agm/io/format.hpp"

#include <opencv2/core.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace agm::mapping {

// The paper's Table 1: a 50 m x 50 m simulated office.
struct PaperTable1 {
  static constexpr double kUniformMegabytes = 3.6;
  static constexpr double kAdaptiveMegabytes = 0.25;
  static constexpr double kUniformSeconds = 0.86;
  static constexpr double kAdaptiveSeconds = 2.08;
};

// One map's figures. The first row of a table is the baseline every ratio divides by.
struct MapFigures {
  std::string label;                       // e.g. "uniform grid", "adaptive N=9".
  std::size_t memory_bytes = 0;            // In memory.
  std::optional<std::size_t> file_bytes;   // Stored (lossless where the format has modes).
  std::optional<std::size_t> ml_file_bytes;  // Stored max-likelihood, if the format has it.
  std::optional<std::size_t> nodes;
  std::optional<std::size_t> leaves;
  std::optional<int> depth;
  double build_seconds = 0.0;              // Inserting every scan.
  std::optional<double> agreement;         // Fraction of the baseline's known cells agreeing.
};

// The title `agm map --compare` and `agm log --compare` give Table 1.
inline constexpr const char* kCliTable1Title =
    "Table 1 (trees compacted after mapping; memory = the map's own bytes)";

// The table: a header line with 'title', the paper's two rows and ratio, then 'rows' with each
// one's ratios to rows[0] (storage: formatSizeRatio, "x smaller" or "x larger"; time:
// row / baseline, "x time"). Bytes are formatted by formatBytes (SI: 1 kB = 1000 B).
[[nodiscard]] std::string formatTable1(const std::string& title, const std::vector<MapFigures>& rows);

// Bar charts of memory and build time per row (log scale for memory), for READMEs.
[[nodiscard]] cv::Mat plotFigures(const std::string& title, const std::vector<MapFigures>& rows);

// A small JSON writer for summaries: objects of numbers, strings and nested objects.
class JsonWriter {
 public:
  JsonWriter& begin(const std::string& key = "");  // Opens an object (named inside another).
  JsonWriter& end();
  JsonWriter& field(const std::string& key, double value);
  JsonWriter& field(const std::string& key, std::size_t value);
  // A JSON true or false (not an overload of field(): a string literal would convert to bool).
  JsonWriter& flag(const std::string& key, bool value);
  JsonWriter& field(const std::string& key, const std::string& value);
  JsonWriter& field(const std::string& key, const MapFigures& figures);
  [[nodiscard]] std::string str() const { return text_ + "\n"; }

 private:
  void key(const std::string& name);
  static std::string quote(const std::string& text);
  std::string text_;
  std::vector<bool> first_;  // Per open object: no field written yet.
};

}  // namespace agm::mapping

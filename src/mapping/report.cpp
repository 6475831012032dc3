#include "agm/mapping/report.hpp"

#include "agm/core/error.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace agm::mapping {
using io::formatBytes;
using io::formatFixed;
using io::formatSizeRatio;
namespace {

// 'millions' of bytes as a byte count, for the paper's figures given in MB.
std::size_t megabytes(double millions) { return static_cast<std::size_t>(std::llround(millions * 1e6)); }

std::string seconds(double value, int decimals) { return formatFixed(value, decimals) + " s"; }

// 'time' against 'baseline': "0.47x time".
std::string timeRatio(double baseline, double time) { return formatFixed(time / baseline, 2) + "x time"; }

std::string pad(const std::string& text, std::size_t width) {
  return text.size() >= width ? text + " " : text + std::string(width - text.size(), ' ');
}

}  // namespace

std::string formatTable1(const std::string& title, const std::vector<MapFigures>& rows) {
  std::ostringstream out;
  const std::size_t w = 15;
  // The first column fits the longest ratio label ("ratio: A / B"), at least 36 wide.
  std::size_t w0 = 36;
  for (const MapFigures& row : rows) w0 = std::max(w0, ("ratio: " + rows.front().label + " / " + row.label).size() + 1);
  out << title << "\n";
  out << pad("", w0) << pad("memory", w) << pad("file", w) << pad("file (ML)", w) << pad("build time", w)
      << pad("nodes", w) << pad("agreement", w) << "\n";
  out << pad("paper: uniform grid", w0) << pad(formatBytes(megabytes(PaperTable1::kUniformMegabytes)), w)
      << pad("-", w) << pad("-", w) << pad(seconds(PaperTable1::kUniformSeconds, 2), w) << "\n";
  out << pad("paper: adaptive grid", w0) << pad(formatBytes(megabytes(PaperTable1::kAdaptiveMegabytes)), w)
      << pad("-", w) << pad("-", w) << pad(seconds(PaperTable1::kAdaptiveSeconds, 2), w) << "\n";
  out << pad("paper: ratio", w0)
      << pad(formatSizeRatio(PaperTable1::kUniformMegabytes, PaperTable1::kAdaptiveMegabytes), w)
      << pad("-", w) << pad("-", w)
      << pad(timeRatio(PaperTable1::kUniformSeconds, PaperTable1::kAdaptiveSeconds), w) << "\n";
  if (rows.empty()) return out.str();
  const MapFigures& base = rows.front();
  for (const MapFigures& row : rows) {
    out << pad("agm: " + row.label, w0) << pad(formatBytes(row.memory_bytes), w)
        << pad(row.file_bytes ? formatBytes(*row.file_bytes) : "-", w)
        << pad(row.ml_file_bytes ? formatBytes(*row.ml_file_bytes) : "-", w)
        << pad(seconds(row.build_seconds, 3), w)
        << pad(row.nodes ? std::to_string(*row.nodes) : "-", w)
        << pad(row.agreement ? formatFixed(*row.agreement, 4) : "-", w) << "\n";
  }
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const MapFigures& row = rows[i];
    out << pad("ratio: " + base.label + " / " + row.label, w0)
        << pad(formatSizeRatio(static_cast<double>(base.memory_bytes), static_cast<double>(row.memory_bytes)), w);
    const std::size_t base_file = base.file_bytes.value_or(0);
    out << pad(row.file_bytes && base_file
                   ? formatSizeRatio(static_cast<double>(base_file), static_cast<double>(*row.file_bytes))
                   : "-", w)
        << pad(row.ml_file_bytes && base_file
                   ? formatSizeRatio(static_cast<double>(base_file), static_cast<double>(*row.ml_file_bytes))
                   : "-", w)
        << pad(base.build_seconds > 0 ? timeRatio(base.build_seconds, row.build_seconds) : "-", w)
        << "\n";
  }
  return out.str();
}

cv::Mat plotFigures(const std::string& title, const std::vector<MapFigures>& rows) {
  const int width = 900, height = 420, margin = 60, panel = (width - 3 * margin) / 2;
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(image, title, {margin, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.6, {0, 0, 0}, 1, cv::LINE_AA);
  const cv::Scalar colours[] = {{90, 90, 90}, {200, 120, 30}, {60, 160, 60}, {40, 40, 200}, {160, 60, 160}};
  auto chart = [&](int left, const std::string& name, auto value, bool log_scale, auto label) {
    double top = 0.0;
    for (const auto& row : rows) top = std::max(top, value(row));
    const int base_y = height - 90, chart_h = height - 170;
    cv::putText(image, name, {left, 60}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1, cv::LINE_AA);
    cv::line(image, {left, base_y}, {left + panel, base_y}, {0, 0, 0});
    const int bar = rows.empty() ? 0 : panel / static_cast<int>(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const double v = value(rows[i]);
      double fraction = top > 0 ? v / top : 0.0;
      if (log_scale && v > 0 && top > 0) fraction = std::log10(1.0 + 999.0 * v / top) / 3.0;
      const int h = static_cast<int>(fraction * chart_h);
      const int x = left + static_cast<int>(i) * bar + bar / 6;
      cv::rectangle(image, {x, base_y - h}, {x + bar * 2 / 3, base_y}, colours[i % 5], cv::FILLED);
      cv::putText(image, label(v), {x, base_y - h - 6}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 0, 0}, 1, cv::LINE_AA);
      cv::putText(image, rows[i].label, {x, base_y + 18 + 16 * static_cast<int>(i % 2)},
                  cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 0, 0}, 1, cv::LINE_AA);
    }
  };
  chart(margin, "memory (log scale)", [](const MapFigures& r) { return static_cast<double>(r.memory_bytes); },
        true, [](double v) { return formatBytes(static_cast<std::size_t>(v)); });
  chart(2 * margin + panel, "build time", [](const MapFigures& r) { return r.build_seconds; }, false,
        [](double v) { return seconds(v, 3); });
  return image;
}

JsonWriter& JsonWriter::begin(const std::string& name) {
  if (!first_.empty()) key(name);
  text_ += "{";
  first_.push_back(true);
  return *this;
}

JsonWriter& JsonWriter::end() {
  first_.pop_back();
  text_ += "}";
  return *this;
}

void JsonWriter::key(const std::string& name) {
  if (!first_.back()) text_ += ", ";
  first_.back() = false;
  text_ += quote(name) + ": ";
}

std::string JsonWriter::quote(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += escaped;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

JsonWriter& JsonWriter::field(const std::string& name, double value) {
  key(name);
  text_ += std::isfinite(value) ? shortestNumber(value) : "null";
  return *this;
}

JsonWriter& JsonWriter::flag(const std::string& name, bool value) {
  key(name);
  text_ += value ? "true" : "false";
  return *this;
}

JsonWriter& JsonWriter::field(const std::string& name, std::size_t value) {
  key(name);
  text_ += std::to_string(value);
  return *this;
}

JsonWriter& JsonWriter::field(const std::string& name, const std::string& value) {
  key(name);
  text_ += quote(value);
  return *this;
}

JsonWriter& JsonWriter::field(const std::string& name, const MapFigures& figures) {
  begin(name);
  field("label", figures.label);
  field("memory_bytes", figures.memory_bytes);
  if (figures.file_bytes) field("file_bytes", *figures.file_bytes);
  if (figures.ml_file_bytes) field("ml_file_bytes", *figures.ml_file_bytes);
  if (figures.nodes) field("nodes", *figures.nodes);
  if (figures.leaves) field("leaves", *figures.leaves);
  if (figures.depth) field("depth", static_cast<std::size_t>(*figures.depth));
  field("build_seconds", figures.build_seconds);
  if (figures.agreement) field("agreement", *figures.agreement);
  return end();
}

}  // namespace agm::mapping

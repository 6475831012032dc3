#pragma once
// The kinds of map agm builds from a run (the CLI's --tree, Table 1's rows), with the names a
// user types and the labels the tables print, so that code picks a map by its kind and never by
// comparing those strings.

#include <array>
#include <optional>
#include <string_view>

namespace agm::mapping {

enum class MapKind { Uniform, Tree9, Tree4 };

// Every kind, in Table 1's order: the flat grid, the paper's 9-ary tree, the quadtree.
inline constexpr std::array<MapKind, 3> kMapKinds{MapKind::Uniform, MapKind::Tree9, MapKind::Tree4};

// The name a user types (`agm map --tree NAME`): "uniform", "9", "4".
[[nodiscard]] constexpr std::string_view mapKindName(MapKind kind) {
  switch (kind) {
    case MapKind::Tree9: return "9";
    case MapKind::Tree4: return "4";
    case MapKind::Uniform: break;
  }
  return "uniform";
}

// The row label of Table 1 and summary.json: "uniform grid", "adaptive N=9", "quadtree N=4".
[[nodiscard]] constexpr std::string_view mapKindLabel(MapKind kind) {
  switch (kind) {
    case MapKind::Tree9: return "adaptive N=9";
    case MapKind::Tree4: return "quadtree N=4";
    case MapKind::Uniform: break;
  }
  return "uniform grid";
}

// The kind whose mapKindName is 'name', or nullopt.
[[nodiscard]] constexpr std::optional<MapKind> parseMapKind(std::string_view name) {
  for (const MapKind kind : kMapKinds) {
    if (mapKindName(kind) == name) return kind;
  }
  return std::nullopt;
}

// The k of the paper's cell-size rule (GridConfig::resolvedResolution): a cell splits into
// k x k children, 3 for the 9-ary tree, 2 for the quadtree; the flat grid takes the paper's 3.
[[nodiscard]] constexpr int splitSide(MapKind kind) { return kind == MapKind::Tree4 ? 2 : 3; }

}  // namespace agm::mapping

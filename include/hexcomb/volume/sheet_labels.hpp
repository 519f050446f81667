// The sheet each hex crosses in each of its three directions, from the face
// adjacency alone: a union-find over (hex, direction), 12 bytes a hex, where
// sheets() walks the 3-G-map with several words a dart.  For what needs the
// sheet ids and nothing else of Sheet_analysis (colouring, per-sheet
// quality) on meshes of millions of hexes.
#pragma once

#include "hexcomb/volume/hex_mesh.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace hexcomb {

struct Sheet_labels {
  // Per hex, per direction (reference_hex::edge_direction: the edges
  // parallel to 0-1, 1-2, 0-4), the sheet crossing it; sheets are numbered
  // as sheets() numbers them.
  Hex_map<std::array<std::uint32_t, 3>> of_hex;
  std::size_t count = 0;
  // The hexes each sheet crosses, increasing.
  std::vector<std::vector<Hex_index>> hexes_of_sheets() const;
};

Sheet_labels sheet_labels(const Hex_mesh& mesh);

}  // namespace hexcomb

#include "hexcomb/repair/complex_repair.hpp"

#include "hexcomb/kernel/handle_format.hpp"
#include "hexcomb/volume/complex_sheets.hpp"

#include <fmt/format.h>

namespace hexcomb {

namespace {

// Pillows until the complex is a mesh, then repairs the mesh.
Complex_repair_result as_mesh_then_repair(Hex_complex current, const Repair_options& options,
                                          std::size_t pillows_before) {
  Complex_repair_result out;
  out.complex_pillows = pillows_before;
  Hex_complex::Mesh_problem problem;
  std::optional<Hex_mesh> mesh;
  while (!(mesh = current.to_hex_mesh(&problem))) {
    if (out.complex_pillows >= options.max_pillows || current.hex_count() > options.max_hexes) {
      out.reason = fmt::format("still no mesh after {} pillows ({} hexes): hex {}: {}", out.complex_pillows,
                               current.hex_count(), problem.hex, problem.reason);
      out.repair.status = Repair_status::limit;
      return out;
    }
    const std::optional<Dart> loop = current.face_glued_to_own_hex();
    Layer_insertion step;
    if (loop) step = insert_layer(current, std::vector<Dart>{*loop}, Layer::pillow);
    if (!step.complex) {
      // Both hexes at the face: their corners inside the pillow get vertices
      // of their own, so the face no longer shares its vertex set with another.
      const Hex_index h = loop ? Hex_mesh::hex_of(*loop) : problem.hex;
      std::vector<Hex_index> set{h};
      if (!loop && problem.across != h) set.push_back(problem.across);
      step = pillow_hexes(current, set);
      if (!step.complex && set.size() > 1) step = pillow_hexes(current, std::vector<Hex_index>{h});
    }
    if (!step.complex) {
      out.reason = fmt::format("hex {} ({}) cannot be pillowed: {}", problem.hex, problem.reason, step.reason);
      out.repair.status = Repair_status::unrepairable;
      return out;
    }
    current = std::move(*step.complex);
    ++out.complex_pillows;
  }
  out.hexes_as_mesh = mesh->hex_count();
  out.repair = repair(*mesh, nullptr, options);
  return out;
}

}  // namespace

Complex_repair_result repair_complex(const Hex_complex& complex, const Repair_options& options) {
  Complex_repair_result first = as_mesh_then_repair(complex, options, 0);
  if (first.ok() || first.repair.status != Repair_status::stalled) return first;
  // Greedy pillowing stalled: give every hex a pillow of its own first, so
  // that no two of the complex's hexes touch, and try again.
  Hex_complex shelled = complex;
  for (Hex_index h : complex.hex_indices()) {
    Layer_insertion p = pillow_hexes(shelled, std::vector<Hex_index>{h});
    if (!p.complex) return first;
    shelled = std::move(*p.complex);
  }
  Complex_repair_result second = as_mesh_then_repair(std::move(shelled), options, complex.hex_count());
  second.every_hex_pillowed = true;
  return second.ok() ? second : first;
}

}  // namespace hexcomb

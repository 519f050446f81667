// hexcomb check MESH [--boundary SURFACE] [--boundary-ids auto|vertex|node]
// [--max-violations N] [--list-hexes] [--json]: the certificate of a hex mesh
// and the analysis a meshing person expects on it (sheets, hex chords,
// defects, edge valences), valid or not.
#include "command.hpp"
#include "report.hpp"
#include "quality_json.hpp"

#include "hexcomb/io/hex_io.hpp"
#include "hexcomb/io/input_error.hpp"
#include "hexcomb/io/surface_io.hpp"
#include "hexcomb/strategy/arrangement_claim.hpp"
#include "hexcomb/volume/certificate.hpp"
#include "hexcomb/volume/defects.hpp"
#include "hexcomb/volume/hex_chords.hpp"
#include "hexcomb/volume/sheets.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <iostream>
#include <map>
#include <optional>

namespace hexcomb::cli {
namespace {

struct Check_options {
  std::string mesh;
  std::string boundary;
  io::Surface_ids ids = io::Surface_ids::automatic;
  std::size_t max_violations = 100;
  bool list_hexes = false;
};

const char* to_string(io::Surface_ids ids) {
  switch (ids) {
    case io::Surface_ids::automatic: return "auto";
    case io::Surface_ids::vertex: return "vertex";
    case io::Surface_ids::node: return "node";
  }
  return "auto";
}

// Hex indices and vertex ids also in the file's own numbering.
struct Naming {
  const io::Hex_mesh_file& file;
  nlohmann::json elements(const std::vector<Hex_index>& hexes) const {
    nlohmann::json a = nlohmann::json::array();
    for (Hex_index h : hexes) a.push_back(file.element_ids[h.index()]);
    return a;
  }
  nlohmann::json nodes(const std::vector<Vertex_id>& vs) const {
    nlohmann::json a = nlohmann::json::array();
    // A vertex of the --boundary surface beyond the mesh's vertices has no node.
    for (Vertex_id v : vs)
      a.push_back(v.index() < file.node_ids.size() ? nlohmann::json(file.node_ids[v.index()]) : nlohmann::json());
    return a;
  }
};

nlohmann::json histogram(const std::map<std::size_t, std::size_t>& h) {
  nlohmann::json j = nlohmann::json::object();
  for (auto [k, n] : h) j[std::to_string(k)] = n;
  return j;
}

// Everything `hexcomb check` reports on one mesh, computed once by
// check_mesh and then printed as text or as JSON.
struct Check_report {
  Check_report(std::string mesh_path, io::Hex_mesh_file read) : path(std::move(mesh_path)), file(std::move(read)) {}
  std::string path;
  io::Hex_mesh_file file;
  std::string boundary_path;                                  // --boundary, empty when not given
  std::optional<Quad_soup> surface;                           // the boundary surface on the mesh's vertex ids
  io::Surface_ids boundary_ids = io::Surface_ids::automatic;  // the ids it was read with
  std::size_t boundary_quads = 0;
  Certificate certificate;
  std::size_t not_face_to_face_listed = 0;  // listed violations of the intersection rule
  Defects defects;
  Sheet_analysis sheets;
  std::size_t disks = 0, closed_sheets = 0, self_intersecting_sheets = 0, non_orientable_sheets = 0;
  Hex_chord_analysis chords;
  std::size_t closed_chords = 0, self_intersecting_chords = 0;
  std::map<std::size_t, std::size_t> chord_lengths;  // length -> chords
  // The paper's claim on the sheets bounded by one chord with two
  // self-intersecting points joined by a column; it needs a valid mesh (a
  // quad sphere boundary for the chord analysis).
  std::optional<Sheet_claim_report> claim;
  std::optional<Mesh_quality> quality;
  bool valid() const { return certificate.valid(); }
};

Check_report check_mesh(const Check_options& o) {
  Check_report r(o.mesh, io::read_hex_mesh(o.mesh));
  const Hex_mesh& mesh = r.file.mesh;
  r.boundary_path = o.boundary;
  r.boundary_ids = o.ids;
  if (!o.boundary.empty())
    r.surface = io::surface_in_mesh_ids(io::read_surface(o.boundary, 0), r.file, o.ids, &r.boundary_ids);

  r.certificate = certify(mesh, r.surface ? &*r.surface : nullptr, o.max_violations);
  for (const Hex_violation& v : r.certificate.violations) r.not_face_to_face_listed += v.rule == Hex_rule::intersection;
  r.defects = defects(mesh);
  r.sheets = sheets(mesh);
  for (const Sheet& s : r.sheets.sheets) {
    r.disks += s.is_disk();
    r.self_intersecting_sheets += s.self_intersecting();
    r.closed_sheets += s.closed;
    r.non_orientable_sheets += !s.orientable;
  }
  r.chords = hex_chords(mesh);
  for (const Hex_chord& c : r.chords.chords) {
    r.closed_chords += c.closed;
    r.self_intersecting_chords += !c.self_intersection_hexes.empty();
    ++r.chord_lengths[c.length];
  }
  if (r.valid()) r.claim = check_sheet_claim(mesh, r.sheets, r.chords);
  r.boundary_quads = mesh.boundary().quads.size();
  r.quality = mesh_quality(mesh, sheet_labels(mesh));
  return r;
}

nlohmann::json violations_json(const Check_report& r) {
  const Naming name{r.file};
  nlohmann::json vs = nlohmann::json::array();
  for (const Hex_violation& v : r.certificate.violations)
    vs.push_back({{"rule", to_string(v.rule)},
                  {"hexes", v.hexes},
                  {"elements", name.elements(v.hexes)},
                  {"vertices", v.vertices},
                  {"nodes", name.nodes(v.vertices)},
                  {"detail", v.detail}});
  return vs;
}

nlohmann::json sheets_json(const Check_report& r, bool list_hexes) {
  const Naming name{r.file};
  nlohmann::json sheets = nlohmann::json::array();
  for (std::size_t s = 0; s < r.sheets.sheets.size(); ++s) {
    const Sheet& sh = r.sheets.sheets[s];
    nlohmann::json x{{"id", s},
                     {"hex_count", sh.hexes.size()},
                     {"quads", sh.quads},
                     {"edges", sh.edges},
                     {"euler_characteristic", sh.euler_characteristic},
                     {"orientable", sh.orientable},
                     {"closed", sh.closed},
                     {"disk", sh.is_disk()},
                     {"boundary_chords", sh.boundary_chords},
                     {"self_intersecting", sh.self_intersecting()},
                     {"self_intersection_elements", name.elements(sh.self_intersection_hexes)},
                     {"self_intersection_hex_chords", sh.self_intersection_chords}};
    if (list_hexes) x["elements"] = name.elements(sh.hexes);
    sheets.push_back(x);
  }
  return sheets;
}

nlohmann::json to_json(const Sheet_claim_report& claim) {
  nlohmann::json cases = nlohmann::json::array();
  for (const Sheet_claim_case& c : claim.cases)
    cases.push_back({{"sheet", c.sheet},
                     {"type", to_string(c.type)},
                     {"orientable", c.orientable},
                     {"euler_characteristic", c.euler_characteristic},
                     {"triple_points", c.triple_points},
                     {"orientable_iff_identical", c.agrees()},
                     {"identical_iff_odd_euler_plus_triple_points", c.parity_agrees()}});
  return {{"in_scope", cases}, {"counterexamples", claim.counterexamples()}};
}

nlohmann::json hex_chords_json(const Check_report& r, bool list_hexes) {
  const Naming name{r.file};
  nlohmann::json chords{{"count", r.chords.chords.size()},
                        {"closed", r.closed_chords},
                        {"self_intersecting", r.self_intersecting_chords},
                        {"length_histogram", histogram(r.chord_lengths)}};
  if (list_hexes) {
    nlohmann::json list = nlohmann::json::array();
    for (const Hex_chord& c : r.chords.chords) {
      nlohmann::json ends = nlohmann::json::array();
      for (auto [h, f] : c.ends) ends.push_back({{"element", r.file.element_ids[h.index()]}, {"face", f}});
      list.push_back(
          {{"elements", name.elements(c.hexes)}, {"length", c.length}, {"closed", c.closed}, {"ends", ends}});
    }
    chords["chords"] = list;
  }
  return chords;
}

nlohmann::json defects_json(const Check_report& r) {
  const Naming name{r.file};
  const Defects& def = r.defects;
  nlohmann::json pairs = nlohmann::json::array();
  for (const Hex_pair_defect& p : def.hexes_sharing_faces)
    pairs.push_back({{"elements", name.elements({p.first, p.second})},
                     {"hexes", {p.first, p.second}},
                     {"shared_faces", p.shared_faces}});
  nlohmann::json face_pairs = nlohmann::json::array();
  for (const Face_pair_defect& p : def.faces_sharing_two_edges)
    face_pairs.push_back({{"element", r.file.element_ids[p.hex.index()]},
                          {"hex", p.hex},
                          {"faces", {p.first_face, p.second_face}},
                          {"shared_edges", p.shared_edges}});
  return {{"hex_pairs_sharing_faces", pairs},
          {"faces_sharing_two_edges", face_pairs},
          {"self_adjacent_elements", name.elements(def.self_adjacent_hexes)},
          {"dual_graph_simple", def.dual_graph_simple()},
          {"hex_pairs_not_face_to_face_listed", r.not_face_to_face_listed},
          {"singular_interior_edges", def.singular_interior_edges.size()},
          {"singular_boundary_edges", def.singular_boundary_edges.size()}};
}

// list_hexes: also the hexes of every sheet and hex chord.
nlohmann::json to_json(const Check_report& r, bool list_hexes) {
  const Hex_mesh& mesh = r.file.mesh;
  nlohmann::json j;
  j["file"] = r.path;
  j["format"] = r.file.format;
  j["valid"] = r.valid();
  j["hexes"] = mesh.hex_count();
  j["skipped_cells"] = r.file.skipped_cells;
  j["vertices"] = mesh.vertex_count();
  j["has_points"] = mesh.has_points();
  j["boundary_quads"] = r.boundary_quads;
  if (r.surface) {
    j["boundary"] = r.boundary_path;
    j["boundary_ids"] = to_string(r.boundary_ids);
  }
  j["violation_count"] = r.certificate.violation_count;
  j["violations"] = violations_json(r);
  j["violations_listed"] = r.certificate.violations.size();
  j["sheets"] = sheets_json(r, list_hexes);
  j["quality"] = to_json(r.quality);
  j["sheet_summary"] = {{"count", r.sheets.sheets.size()},
                        {"disks", r.disks},
                        {"closed", r.closed_sheets},
                        {"self_intersecting", r.self_intersecting_sheets},
                        {"non_orientable", r.non_orientable_sheets},
                        {"boundary_chords", r.sheets.boundary_chord_count}};
  if (r.claim) j["sheet_claim"] = to_json(*r.claim);
  j["hex_chords"] = hex_chords_json(r, list_hexes);
  j["defects"] = defects_json(r);
  j["edges"] = r.defects.edge_count;
  j["edge_valence"] = {{"interior", histogram(r.defects.interior_valence)},
                       {"boundary", histogram(r.defects.boundary_valence)}};
  return j;
}

void print_text(const Check_report& r) {
  const io::Hex_mesh_file& file = r.file;
  const Certificate& cert = r.certificate;
  fmt::print(
      "{}: {} hexes, {} vertices, {} boundary quads{}\n", r.path, file.mesh.hex_count(), file.mesh.vertex_count(),
      r.boundary_quads,
      r.surface ? fmt::format(" (boundary {} read with {} ids)", r.boundary_path, to_string(r.boundary_ids)) : "");
  if (file.skipped_cells > 0)
    fmt::print("  skipped: {} cells of dimension 0 to 2 in the file (faces, edges, points), not part of the mesh\n",
               file.skipped_cells);
  if (cert.valid())
    fmt::print("  valid: yes (combinatorial certificate); {}\n", geometry_verdict(r.quality));
  else
    fmt::print("  valid: no, {} violations; {}\n", cert.violation_count, geometry_verdict(r.quality));
  for (const Hex_violation& v : cert.violations) {
    std::vector<std::int64_t> elements;
    for (Hex_index h : v.hexes) elements.push_back(file.element_ids[h.index()]);
    fmt::print("  {}: {}{}\n", to_string(v.rule), v.detail,
               elements.empty() || file.format == "vtk" || file.format == "vtu"
                   ? ""
                   : fmt::format(" [elements {}]", fmt::join(elements, " ")));
  }
  if (cert.violations.size() < cert.violation_count)
    fmt::print("  ... and {} more (--max-violations)\n", cert.violation_count - cert.violations.size());
  fmt::print("  sheets: {} ({} disks, {} closed, {} self-intersecting, {} non-orientable), {} boundary chords\n",
             r.sheets.sheets.size(), r.disks, r.closed_sheets, r.self_intersecting_sheets, r.non_orientable_sheets,
             r.sheets.boundary_chord_count);
  fmt::print("  hex chords: {} ({} closed, {} self-intersecting)\n", r.chords.chords.size(), r.closed_chords,
             r.self_intersecting_chords);
  if (r.claim && !r.claim->cases.empty())
    fmt::print(
        "  paper's claim (one chord, two self-intersecting points joined by a column: orientable iff "
        "identical type): {} sheets in scope, {} counterexamples\n",
        r.claim->cases.size(), r.claim->counterexamples());
  std::vector<std::string> pairs;
  for (const Hex_pair_defect& p : r.defects.hexes_sharing_faces)
    pairs.push_back(fmt::format("({},{})", file.element_ids[p.first.index()], file.element_ids[p.second.index()]));
  fmt::print("  hex pairs sharing two or more faces: {}{}\n", pairs.size(),
             pairs.empty() ? "" : fmt::format(" {}", fmt::join(pairs, " ")));
  fmt::print("  dual face graph simple: {}\n", r.defects.dual_graph_simple() ? "yes" : "no");
  std::string interior, boundary;
  for (auto [k, n] : r.defects.interior_valence) interior += fmt::format(" {}:{}", k, n);
  for (auto [k, n] : r.defects.boundary_valence) boundary += fmt::format(" {}:{}", k, n);
  fmt::print("  edge valence ({} edges): interior{}; boundary{}\n", r.defects.edge_count, interior, boundary);
}

int run(const Check_options& o) {
  const Check_report r = check_mesh(o);
  if (common().json)
    print_json(to_json(r, o.list_hexes));
  else
    print_text(r);
  return r.valid() ? exit_ok : exit_check_failed;
}

const bool registered = register_command([](CLI::App& app, Action& action) {
  auto o = std::make_shared<Check_options>();
  CLI::App* cmd = app.add_subcommand("check", "Certify a hex mesh (exit 0 valid, 1 invalid) and analyse it");
  add_hex_mesh_argument(cmd, o->mesh);
  cmd->add_option("--boundary", o->boundary, "Quad surface the mesh boundary must equal vertex for vertex");
  cmd->add_option("--boundary-ids", o->ids,
                  "How the surface's vertex ids are read: vertex (the mesh's 0-based vertex ids), node (the file's "
                  "node ids), auto (node ids when only they match)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, io::Surface_ids>{{"auto", io::Surface_ids::automatic},
                                                                                 {"vertex", io::Surface_ids::vertex},
                                                                                 {"node", io::Surface_ids::node}}));
  cmd->add_option("--max-violations", o->max_violations, "Violations listed (all are counted)")->default_val(100)->check(non_negative());
  cmd->add_flag("--list-hexes", o->list_hexes, "List the hexes of every sheet and hex chord in the JSON");
  add_json_flag(cmd);
  cmd->callback([o, &action] { action = [o] { return run(*o); }; });
});

}  // namespace
}  // namespace hexcomb::cli

// hexcomb sheet collapse MESH --sheet K -o OUT [--json]
// hexcomb sheet insert MESH --hexes FILE [--along-boundary] -o OUT [--json]
// hexcomb sheet spanning SURFACE [--triple-points T] [--bare-curves K] [--json]
// hexcomb sheet columns MESH [--json]
//
// `columns` lists the columns along which each sheet meets itself, which of
// them collapse along which diagonal of their first end quad, and what
// taking them out one after another and putting them back gives
// (volume/complex_columns.hpp).  Nothing is written.
//
// `spanning` lists every interior surface spanning the single chord of a quad
// sphere with T triple points and K self-intersection curves without one
// (strategy/spanning_surfaces.hpp): orientability, Euler characteristic,
// columns, and the quads each bare curve joins.
//
// Sheet editing (volume/sheet_inflation.hpp): remove a sheet (contract every
// edge crossing it), or insert one along the interface of a set of hexes
// (inflate the cut that puts them on one side).  Sheets are numbered as
// `hexcomb check --json` lists them.  The result is written only when it
// certifies (no boundary is imposed: both operations change the boundary,
// collapsing or opening chords); exit 1 with the reason otherwise.
#include "command.hpp"
#include "output.hpp"
#include "report.hpp"
#include "surface_input.hpp"

#include "hexcomb/io/hex_io.hpp"
#include "hexcomb/io/input_error.hpp"
#include "hexcomb/io/line_reader.hpp"
#include "hexcomb/kernel/handle_format.hpp"
#include "hexcomb/strategy/spanning_surfaces.hpp"
#include "hexcomb/surface/chords.hpp"
#include "hexcomb/volume/certificate.hpp"
#include "hexcomb/volume/complex_columns.hpp"
#include "hexcomb/volume/hex_chords.hpp"
#include "hexcomb/volume/sheet_inflation.hpp"
#include "hexcomb/volume/sheets.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <array>
#include <chrono>
#include <iostream>
#include <string_view>
#include <utility>

namespace hexcomb::cli {
namespace {

struct Sheet_cli_options {
  std::string mesh_path;
  Hex_output output;
  std::size_t sheet = 0;
  std::string hexes_path;
  bool along_boundary = false;
};


// The hexes on the used vertices only, renumbered in increasing order, with
// their points: a collapse leaves the ids of the contracted vertices unused.
Hex_mesh compacted(std::vector<Hex> hexes, std::size_t vertex_count, const Vertex_map<Point>& points) {
  Vertex_map<bool> used(vertex_count, false);
  for (const Hex& h : hexes)
    for (Vertex_id v : h) used[v] = true;
  Vertex_map<Vertex_id> id(vertex_count, no_vertex);
  std::uint32_t next = 0;
  Vertex_map<Point> kept;
  for (Vertex_id v : used.keys()) {
    if (!used[v]) continue;
    id[v] = vertex_at(next++);
    if (!points.empty()) kept.push_back(points[v]);
  }
  for (Hex& h : hexes)
    for (Vertex_id& v : h) v = id[v];
  return Hex_mesh::from_hexes(std::move(hexes), next, std::move(kept));
}

// Certifies and writes, or fails with exit 1 and the first violation.
Certificate certified_write(const Hex_mesh& m, const Hex_output& output, const std::string& what) {
  Certificate c = certify(m, nullptr, 1);
  if (!c.valid())
    throw Failure{exit_check_failed,
                  fmt::format("{}: the result is not a valid hex mesh ({} violations; first: {}), nothing written", what,
                              c.violation_count, c.violations.front().detail)};
  write_hex_output(output, m);
  return c;
}

nlohmann::json sheet_json(const Sheet& s) {
  return {{"hexes", s.hexes.size()},
          {"closed", s.closed},
          {"boundary_chords", s.boundary_chords.size()},
          {"orientable", s.orientable},
          {"euler_characteristic", s.euler_characteristic},
          {"self_intersection_columns", s.self_intersection_chords.size()}};
}

struct Collapse_report {
  std::size_t hexes_before = 0;
  nlohmann::json collapsed;  // the sheet taken out, as sheet_json gives it
  Hex_mesh mesh;             // compacted
};

Collapse_report collapse(const Sheet_cli_options& o) {
  const io::Hex_mesh_file file = io::read_hex_mesh(o.mesh_path);
  const Sheet_analysis a = sheets(file.mesh);
  if (o.sheet >= a.sheets.size())
    throw Failure{exit_usage, fmt::format("--sheet {}: {} has {} sheets (numbered from 0 as `hexcomb check --json` lists them)",
                                          o.sheet, o.mesh_path, a.sheets.size())};
  const std::optional<Collapsed_sheet> c = collapse_sheet(file.mesh, o.sheet);
  if (!c)
    throw Failure{exit_check_failed,
                  fmt::format("{}: collapsing sheet {} would give a hex two equal vertices, nothing written", o.mesh_path, o.sheet)};
  if (c->hexes.empty())
    throw Failure{exit_check_failed, fmt::format("{}: sheet {} crosses every hex, nothing is left", o.mesh_path, o.sheet)};
  return {file.mesh.hex_count(), sheet_json(a.sheets[o.sheet]),
          compacted(c->hexes, c->vertex_count, file.mesh.points())};
}

nlohmann::json to_json(const Collapse_report& r, const Sheet_cli_options& o) {
  return {{"input", o.mesh_path},        {"sheet", o.sheet},
          {"collapsed", r.collapsed},    {"hexes_before", r.hexes_before},
          {"hexes", r.mesh.hex_count()}, {"boundary_quads", r.mesh.boundary().quads.size()},
          {"certified", true},           {"output", o.output.path}};
}

void print_text(const Collapse_report& r, const Sheet_cli_options& o) {
  fmt::print("{}: sheet {} collapsed, {} hexes -> {}, certified; written to {}\n", o.mesh_path, o.sheet, r.hexes_before,
             r.mesh.hex_count(), o.output.path);
}

// A sheet command's end: its mesh certified and written, then its report
// printed as text or JSON.
template <class Report>
int write_and_report(const Report& r, const Sheet_cli_options& o) {
  certified_write(r.mesh, o.output, o.mesh_path);
  if (common().json)
    print_json(to_json(r, o));
  else
    print_text(r, o);
  return exit_ok;
}

int run_collapse(const Sheet_cli_options& o) {
  check_hex_output(o.output, {o.mesh_path});
  return write_and_report(collapse(o), o);
}

// Hex indices (0-based), separated by blanks or commas, '#' to the end of a line.
std::vector<Hex_index> read_hex_set(const std::string& path, std::size_t hex_count) {
  io::Line_reader in(path);
  std::vector<Hex_index> out;
  std::string line;
  while (in.next(line)) {
    const std::string_view text = std::string_view(line).substr(0, line.find('#'));
    for (std::string_view token : io::tokens(text, true)) {
      const std::int64_t h = io::to_integer(in, token, "a hex index");
      if (h < 0 || static_cast<std::size_t>(h) >= hex_count)
        in.fail("hex index", fmt::format("hex {} is not in the mesh ({} hexes)", h, hex_count));
      out.push_back(hex_at(static_cast<std::size_t>(h)));
    }
  }
  return out;
}

// What `sheet insert` made, computed by insert_sheet and printed, once the
// mesh is certified and written, as text or as JSON.
struct Insert_report {
  std::size_t hexes_before = 0;
  std::size_t sheet_hexes = 0, column_hexes = 0, triple_hexes = 0;  // as in Inflated_sheet
  Hex_mesh mesh;                                                    // compacted
};

Insert_report insert_sheet(const Sheet_cli_options& o) {
  const io::Hex_mesh_file file = io::read_hex_mesh(o.mesh_path);
  const std::vector<Hex_index> set = read_hex_set(o.hexes_path, file.mesh.hex_count());
  const Sheet_cut cut(file.mesh);
  std::vector<std::int8_t> side(file.mesh.hex_count(), 0);
  for (Hex_index h : set) side[h.index()] = 1;
  // Along the boundary the outside is on side 0, so the new sheet also runs
  // under the boundary quads of the set; else it ends on the boundary.
  if (o.along_boundary) side.resize(file.mesh.hex_count() + cut.boundary_face_count(), 0);
  const Sheet_inflation r = inflate_sheet(cut, side);
  if (!r.sheet)
    throw Failure{exit_check_failed,
                  fmt::format("{}: the interface of the {} hexes is not an immersed surface: {}; nothing written",
                              o.hexes_path, set.size(), r.reason)};
  if (r.sheet->sheet_hexes == 0)
    throw Failure{exit_check_failed, fmt::format("{}: the {} hexes have no interface to inflate", o.hexes_path, set.size())};
  return {file.mesh.hex_count(), r.sheet->sheet_hexes, r.sheet->column_hexes, r.sheet->triple_hexes,
          compacted(r.sheet->hexes, r.sheet->vertex_count, r.sheet->points)};
}

nlohmann::json to_json(const Insert_report& r, const Sheet_cli_options& o) {
  // The new sheets are found here: the text does not list them.
  const Sheet_analysis a = sheets(r.mesh);
  nlohmann::json added = nlohmann::json::array();
  for (std::uint32_t id : inflated_sheets(a, r.hexes_before, r.sheet_hexes)) added.push_back(sheet_json(a.sheets[id]));
  return {{"input", o.mesh_path},
          {"hexes_before", r.hexes_before},
          {"sheet_hexes", r.sheet_hexes},
          {"column_hexes", r.column_hexes},
          {"triple_hexes", r.triple_hexes},
          {"hexes", r.mesh.hex_count()},
          {"boundary_quads", r.mesh.boundary().quads.size()},
          {"new_sheets", added},
          {"certified", true},
          {"output", o.output.path}};
}

void print_text(const Insert_report& r, const Sheet_cli_options& o) {
  fmt::print(
      "{}: sheet inserted, {} hexes -> {} (+{} along it, +{} in self-intersection columns, +{} at triple "
      "points), certified; written to {}\n",
      o.mesh_path, r.hexes_before, r.mesh.hex_count(), r.sheet_hexes, r.column_hexes, r.triple_hexes, o.output.path);
}

int run_insert(const Sheet_cli_options& o) {
  check_hex_output(o.output, {o.mesh_path, o.hexes_path});
  return write_and_report(insert_sheet(o), o);
}

struct Spanning_cli_options {
  std::string surface_path;
  std::size_t mesh = 0;
  Spanning_options spanning;
};

// What `sheet spanning` found, computed by spanning_report and printed as
// text or as JSON.
struct Spanning_report {
  Spanning_result result;
  double seconds = 0;
};

Spanning_report spanning_report(Spanning_cli_options& o) {
  const Quad_surface s = load_surface(o.surface_path, o.mesh);
  const std::size_t chords = Chords(s).size();
  if (chords != 1)
    throw Failure{exit_check_failed,
                  fmt::format("{}: {} chords; spanning surfaces are enumerated for a surface of one chord "
                              "(collapse the others first)", o.surface_path, chords)};
  const bool tty = stderr_is_terminal();
  if (tty) o.spanning.progress = [](std::size_t n) { fmt::print(stderr, "\r{} gluings tried", n); };
  const auto t0 = std::chrono::steady_clock::now();
  auto r = spanning_surfaces(s, o.spanning);
  if (tty) fmt::print(stderr, "\n");
  if (!r)
    throw Failure{exit_check_failed, fmt::format("{}: {} quads cannot hold {} triple points and {} bare curves",
                                                 o.surface_path, s.quad_count(), o.spanning.triple_points,
                                                 o.spanning.bare_curves)};
  return {std::move(*r), seconds_since(t0)};
}

nlohmann::json to_json(const Spanning_report& r, const Spanning_cli_options& o) {
  nlohmann::json list = nlohmann::json::array();
  for (const Spanning_surface& x : r.result.surfaces) {
    nlohmann::json bare = nlohmann::json::array();
    for (const auto& b : x.bare_curves) bare.push_back({b[0], b[1]});
    list.push_back({{"orientable", x.orientable},
                    {"euler_characteristic", x.euler_characteristic},
                    {"self_intersection_columns", x.self_intersection_columns},
                    {"bare_curves", bare}});
  }
  return {{"surface", o.surface_path},
          {"triple_points", o.spanning.triple_points},
          {"bare_curves", o.spanning.bare_curves},
          {"gluings_tried", r.result.gluings_tried},
          {"complexes_found", r.result.complexes_found},
          {"surfaces", list},
          {"seconds", r.seconds}};
}

void print_text(const Spanning_report& r, const Spanning_cli_options& o) {
  fmt::print("{}: {} surfaces spanning its chord with {} triple points and {} bare curves ({} gluings, {:.1f} s)\n",
             o.surface_path, r.result.surfaces.size(), o.spanning.triple_points, o.spanning.bare_curves,
             r.result.gluings_tried, r.seconds);
  for (std::size_t i = 0; i < r.result.surfaces.size(); ++i) {
    const Spanning_surface& x = r.result.surfaces[i];
    fmt::print("  {}: {}, Euler characteristic {}, {} columns", i, x.orientable ? "orientable" : "non-orientable",
               x.euler_characteristic, x.self_intersection_columns);
    for (const auto& b : x.bare_curves) fmt::print(", bare curve between quads {} and {}", b[0], b[1]);
    fmt::print("\n");
  }
}

int run_spanning(Spanning_cli_options& o) {
  const Spanning_report r = spanning_report(o);
  if (common().json)
    print_json(to_json(r, o));
  else
    print_text(r, o);
  return exit_ok;
}

// A column along which a sheet meets itself, in the file's node ids, and
// whether it collapses.
struct Self_intersection_column {
  std::size_t hexes = 0;
  bool closed = false;
  std::vector<std::array<std::int64_t, 4>> end_quads;                   // none when closed
  std::vector<std::pair<std::int64_t, std::int64_t>> collapses_gluing;  // per diagonal of the first end that collapses
  std::string reason;                                                   // why the last diagonal tried does not collapse
};

struct Self_intersecting_sheet {
  std::size_t id = 0;
  bool orientable = true;
  long euler_characteristic = 0;
  std::size_t boundary_chords = 0;
  std::vector<Self_intersection_column> columns;
};

// What `sheet columns` reports, computed by sheet_columns and printed as text
// or as JSON.
struct Columns_report {
  std::size_t hexes = 0;
  std::size_t sheets = 0;
  std::vector<Self_intersecting_sheet> self_intersecting;
  std::size_t columns = 0;  // over every self-intersecting sheet
  // Taking the columns out one after another, then putting them back.
  std::size_t columns_taken_out = 0, hexes_left = 0, columns_left = 0;
  bool recomposed = false;  // isomorphic to the input
};

Columns_report sheet_columns(const io::Hex_mesh_file& file) {
  const Hex_mesh& m = file.mesh;
  const Hex_complex k(m);
  const Sheet_analysis sa = sheets(m);
  const Hex_chord_analysis ca = hex_chords(m);
  const auto node = [&](Vertex_id v) {
    return v.index() < file.node_ids.size() ? file.node_ids[v.index()] : static_cast<std::int64_t>(v.index());
  };
  Columns_report r;
  r.hexes = m.hex_count();
  r.sheets = sa.sheets.size();
  for (std::size_t i = 0; i < sa.sheets.size(); ++i) {
    const Sheet& sheet = sa.sheets[i];
    if (sheet.self_intersection_chords.empty()) continue;
    Self_intersecting_sheet& out = r.self_intersecting.emplace_back();
    out = {i, sheet.orientable, sheet.euler_characteristic, sheet.boundary_chords.size(), {}};
    for (std::size_t c : sheet.self_intersection_chords) {
      const Hex_chord& chord = ca.chords[c];
      Self_intersection_column& col = out.columns.emplace_back();
      col.hexes = chord.hexes.size();
      col.closed = chord.closed;
      ++r.columns;
      if (chord.closed) continue;
      for (auto [h, f] : chord.ends) {
        const Quad q = m.face(h, f);
        col.end_quads.push_back({node(q[0]), node(q[1]), node(q[2]), node(q[3])});
      }
      // Each diagonal of the first end quad, from the dart at each corner.
      const auto [h, f] = chord.ends[0];
      const Quad q = m.face(h, f);
      for (std::size_t corner = 0; corner < 2; ++corner)
        for (int j = 0; j < 8; ++j) {
          const Dart d = Hex_complex::dart(h, 8 * f + j);
          if (m.vertex(d) != q[corner] || !collapse_column(k, d, &col.reason)) continue;
          col.collapses_gluing.emplace_back(node(q[corner]), node(q[corner + 2]));
          break;
        }
    }
  }
  const Column_decomposition d = decompose_columns(k);
  r.columns_taken_out = d.ladders.size();
  r.hexes_left = d.stages.back().hex_count();
  for (const Sheet& x : sheets(d.stages.back().map()).sheets) r.columns_left += x.self_intersection_chords.size();
  const std::optional<Hex_complex> back = recompose_columns(d);
  r.recomposed = back && isomorphic(*back, k);
  return r;
}

nlohmann::json to_json(const Self_intersection_column& c) {
  nlohmann::json glued = nlohmann::json::array();
  for (auto [a, b] : c.collapses_gluing) glued.push_back({a, b});
  nlohmann::json j{{"hexes", c.hexes}, {"closed", c.closed}, {"end_quads", c.end_quads}, {"collapses_gluing", glued}};
  if (!c.closed && c.collapses_gluing.empty()) j["why_not"] = c.reason;
  return j;
}

nlohmann::json to_json(const Columns_report& r, const std::string& path) {
  nlohmann::json list = nlohmann::json::array();
  for (const Self_intersecting_sheet& s : r.self_intersecting) {
    nlohmann::json cols = nlohmann::json::array();
    for (const Self_intersection_column& c : s.columns) cols.push_back(to_json(c));
    list.push_back({{"sheet", s.id},
                    {"orientable", s.orientable},
                    {"euler_characteristic", s.euler_characteristic},
                    {"boundary_chords", s.boundary_chords},
                    {"columns", cols}});
  }
  return {{"input", path},
          {"hexes", r.hexes},
          {"sheets", r.sheets},
          {"self_intersecting_sheets", list},
          {"decomposition",
           {{"columns_taken_out", r.columns_taken_out},
            {"hexes_left", r.hexes_left},
            {"columns_left", r.columns_left},
            {"recomposed", r.recomposed}}}};
}

void print_text(const Columns_report& r, const std::string& path) {
  fmt::print("{}: {} hexes, {} sheets, {} meeting themselves along {} columns\n", path, r.hexes, r.sheets,
             r.self_intersecting.size(), r.columns);
  for (const Self_intersecting_sheet& s : r.self_intersecting) {
    fmt::print("sheet {}: {}, Euler characteristic {}, {} boundary chords, meets itself along {} columns\n", s.id,
               s.orientable ? "orientable" : "non-orientable", s.euler_characteristic, s.boundary_chords,
               s.columns.size());
    for (const Self_intersection_column& c : s.columns) {
      std::string line = fmt::format("  column of {} hexes", c.hexes);
      if (c.closed) {
        line += ", closed";
      } else {
        line += fmt::format(", from quad {} to quad {}", json_text(c.end_quads[0], -1), json_text(c.end_quads[1], -1));
        for (auto [a, b] : c.collapses_gluing) line += fmt::format(", collapses gluing {} and {}", a, b);
        if (c.collapses_gluing.empty()) line += ", collapses along neither diagonal: " + c.reason;
      }
      fmt::print("{}\n", line);
    }
  }
  fmt::print("columns taken out one after another: {}, leaving {} hexes and {} columns; put back: {}\n",
             r.columns_taken_out, r.hexes_left, r.columns_left, r.recomposed ? "the same mesh" : "NOT the same mesh");
}

int run_columns(const Sheet_cli_options& o) {
  const Columns_report r = sheet_columns(io::read_hex_mesh(o.mesh_path));
  if (common().json)
    print_json(to_json(r, o.mesh_path));
  else
    print_text(r, o.mesh_path);
  return r.recomposed ? exit_ok : exit_check_failed;
}

const bool registered = register_command([](CLI::App& app, Action& action) {
  auto* group = app.add_subcommand(
      "sheet", "Edit sheets: collapse one, insert one along the interface of a set of hexes; list spanning surfaces "
               "and self-intersection columns");
  group->require_subcommand(1);
  {
    auto o = std::make_shared<Sheet_cli_options>();
    auto* sub = group->add_subcommand("collapse", "Remove a sheet (contract every edge crossing it); written only if it certifies");
    add_hex_mesh_argument(sub, o->mesh_path);
    sub->add_option("--sheet", o->sheet, "Sheet index, as `hexcomb check --json` lists them")->required()->check(non_negative());
    add_hex_output(sub, o->output, "Output hex mesh");
    add_json_flag(sub);
    sub->callback([o, &action] { action = [o] { return run_collapse(*o); }; });
  }
  {
    auto o = std::make_shared<Sheet_cli_options>();
    auto* sub = group->add_subcommand(
        "insert", "Insert a sheet along the interface of a set of hexes (self-intersecting where it crosses itself)");
    add_hex_mesh_argument(sub, o->mesh_path);
    sub->add_option("--hexes", o->hexes_path, "File of hex indices (0-based) on one side of the new sheet")->required();
    sub->add_flag("--along-boundary", o->along_boundary,
                  "Let the sheet run under the set's boundary quads too (a pillow there) instead of ending on the boundary");
    add_hex_output(sub, o->output, "Output hex mesh");
    add_json_flag(sub);
    sub->callback([o, &action] { action = [o] { return run_insert(*o); }; });
  }
  {
    auto o = std::make_shared<Spanning_cli_options>();
    auto* sub = group->add_subcommand(
        "spanning", "List the interior surfaces spanning the single chord of a quad sphere (as hex complexes with a collar)");
    add_surface_argument(sub, o->surface_path);
    add_mesh_option(sub, o->mesh);
    sub->add_option("--triple-points", o->spanning.triple_points, "Triple points of the surface (1 or 2)")
        ->capture_default_str()->check(CLI::Range(1, 2));
    sub->add_option("--bare-curves", o->spanning.bare_curves, "Self-intersection curves without a triple point")
        ->capture_default_str()->check(non_negative());
    add_json_flag(sub);
    sub->callback([o, &action] { action = [o] { return run_spanning(*o); }; });
  }
  {
    auto o = std::make_shared<Sheet_cli_options>();
    auto* sub = group->add_subcommand(
        "columns", "List the columns along which sheets meet themselves; take them out one after another and put them back");
    add_hex_mesh_argument(sub, o->mesh_path);
    add_json_flag(sub);
    sub->callback([o, &action] { action = [o] { return run_columns(*o); }; });
  }
});

}  // namespace
}  // namespace hexcomb::cli

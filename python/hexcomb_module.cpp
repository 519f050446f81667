// The Python module `hexcomb`: quad surfaces and hex meshes as numpy arrays,
// the library's analyses as dicts with the keys and values of the CLI's JSON
// (`hexcomb info`, `chords`, `check`, `mesh --json`), meshing with the GIL
// released, and meshio interop.  Failures raise one exception class per CLI
// exit code, carrying the rule and message the CLI would print.
//
// It sits where the CLI sits, above every layer, and calls the same library
// functions the CLI's commands call; it includes nothing of src/cli/.
#include "hexcomb/io/atomic_file.hpp"
#include "hexcomb/io/hex_io.hpp"
#include "hexcomb/io/input_error.hpp"
#include "hexcomb/io/surface_io.hpp"
#include "hexcomb/mesher/mesher.hpp"
#include "hexcomb/surface/chord_analysis.hpp"
#include "hexcomb/surface/quad_surface.hpp"
#include "hexcomb/surface/surface_summary.hpp"
#include "hexcomb/volume/certificate.hpp"
#include "hexcomb/volume/sheets.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>
#include <optional>
#include <string>
#include <vector>

namespace py = pybind11;

// A handle (a vertex id in the dicts of chords(), check(), ...) is a Python
// int, as in the CLI's JSON.
template <typename Tag>
struct pybind11::detail::type_caster<hexcomb::Handle<Tag>> {
  PYBIND11_TYPE_CASTER(hexcomb::Handle<Tag>, const_name("int"));
  bool load(handle source, bool convert) {
    type_caster<std::uint32_t> index;
    if (!index.load(source, convert)) return false;
    value = hexcomb::Handle<Tag>(static_cast<std::uint32_t>(index));
    return true;
  }
  static handle cast(hexcomb::Handle<Tag> h, return_value_policy, handle) { return PyLong_FromUnsignedLong(h.index()); }
};

namespace hexcomb::python {
namespace {

// ---- Exceptions: one class per CLI exit code --------------------------------

// The CLI's exit codes (docs/ARCHITECTURE.md, "CLI contract").
enum Exit : int { check_failed = 1, usage = 2, bad_input = 3, no_mesh = 4, limit = 5, output = 6 };

struct Error_types {
  PyObject* base = nullptr;
  PyObject* check_failed = nullptr;
  PyObject* usage = nullptr;
  PyObject* bad_input = nullptr;
  PyObject* no_mesh = nullptr;
  PyObject* limit = nullptr;
  PyObject* output = nullptr;
  PyObject* of(int code) const {
    switch (code) {
      case Exit::check_failed: return check_failed;
      case Exit::usage: return usage;
      case Exit::bad_input: return bad_input;
      case Exit::no_mesh: return no_mesh;
      case Exit::limit: return limit;
      case Exit::output: return output;
    }
    return base;
  }
};
Error_types errors;

// A failure as the CLI reports it (its JSON error object's fields).
struct Failure {
  int exit_code;
  std::string rule;
  std::string message;
  std::optional<std::string> file = {};
  std::optional<std::size_t> line = {};
  std::optional<std::string> where = {};
  std::string detail = {};
};

// The rule of a failure that names none: its exit code's meaning, in the
// CLI's words.
std::string rule_of(int code) {
  switch (code) {
    case Exit::usage: return "usage";
    case Exit::bad_input: return "malformed input";
    case Exit::no_mesh: return "no mesh";
    case Exit::limit: return "limit";
    case Exit::output: return "cannot write";
  }
  return "check failed";
}

void set_error(const Failure& f) {
  PyObject* type = errors.of(f.exit_code);
  py::object e = py::reinterpret_borrow<py::object>(type)(f.message);
  e.attr("exit_code") = f.exit_code;
  e.attr("rule") = f.rule;
  e.attr("message") = f.message;
  e.attr("file") = f.file ? py::object(py::str(*f.file)) : py::none();
  e.attr("line") = f.line ? py::object(py::int_(*f.line)) : py::none();
  e.attr("where") = f.where ? py::object(py::str(*f.where)) : py::none();
  e.attr("detail") = f.detail;
  PyErr_SetObject(type, e.ptr());
}

// Thrown by the bindings for their own checks; translated like the library's.
struct Binding_error : std::runtime_error {
  explicit Binding_error(Failure f) : std::runtime_error(f.message), failure(std::move(f)) {}
  Failure failure;
};

[[noreturn]] void fail(int code, const std::string& rule, const std::string& message) {
  throw Binding_error(Failure{code, rule, message});
}

void translate(std::exception_ptr thrown) {
  try {
    if (thrown) std::rethrow_exception(thrown);
  } catch (const Binding_error& e) {
    set_error(e.failure);
  } catch (const Mesh_failure& f) {
    const int code = f.kind() == Mesh_failure::Kind::no_mesh         ? Exit::no_mesh
                     : f.kind() == Mesh_failure::Kind::limit         ? Exit::limit
                     : f.kind() == Mesh_failure::Kind::failed_check  ? Exit::check_failed
                                                                      : Exit::usage;
    set_error({code, f.rule().empty() ? rule_of(code) : f.rule(), f.what()});
  } catch (const io::Output_error& e) {
    set_error({Exit::output, "cannot write", e.what(), e.path(), {}, {}, e.detail()});
  } catch (const io::Input_error& e) {
    set_error({Exit::bad_input,
               e.rule(),
               e.what(),
               e.file(),
               e.line() ? std::optional(e.line()) : std::nullopt,
               {},
               e.detail()});
  } catch (const Surface_error& e) {
    const Surface_problem& p = e.problem();
    set_error({means_no_mesh(p.rule) ? Exit::no_mesh : Exit::bad_input,
               to_string(p.rule),
               e.what(),
               {},
               {},
               p.where.empty() ? std::nullopt : std::optional(p.where),
               p.detail});
  } catch (const std::bad_alloc&) {
    set_error({Exit::limit, "memory limit", "out of memory"});
  }
}

PyObject* new_error(py::module_& m, const char* name, PyObject* base, int code, const char* doc) {
  const std::string qualified = std::string("hexcomb.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, base, nullptr);
  if (!type) throw py::error_already_set();
  py::handle h(type);
  h.attr("exit_code") = code;
  m.add_object(name, h);
  return type;
}

// ---- numpy <-> library ------------------------------------------------------

// A 2-d array of n columns whose rows are ids (any integer dtype), each
// checked against [0, limit).
std::vector<std::array<Vertex_id, 8>> id_rows(const py::array& a, std::size_t n, const char* what) {
  if (a.ndim() != 2 || static_cast<std::size_t>(a.shape(1)) != n)
    fail(Exit::usage, "usage", fmt::format("{}: an array of shape (N, {}) is needed", what, n));
  const char kind = a.dtype().kind();
  if (kind != 'i' && kind != 'u') fail(Exit::usage, "usage", fmt::format("{}: an integer array is needed", what));
  const auto ids = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!ids) throw py::error_already_set();
  const auto r = ids.unchecked<2>();
  std::vector<std::array<Vertex_id, 8>> rows(static_cast<std::size_t>(r.shape(0)));
  for (py::ssize_t i = 0; i < r.shape(0); ++i)
    for (py::ssize_t k = 0; k < static_cast<py::ssize_t>(n); ++k) {
      const std::int64_t v = r(i, k);
      if (v < 0 || v >= std::int64_t{no_vertex.index()})
        fail(Exit::bad_input, to_string(Surface_rule::index_out_of_range),
             fmt::format("{}[{}, {}] is {}, not a vertex id", what, i, k, v));
      rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)] = vertex_at(v);
    }
  return rows;
}

// None, or a (V, 3) array of finite coordinates.
Vertex_map<Point> points_of(const py::object& o) {
  Vertex_map<Point> points;
  if (o.is_none()) return points;
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(o);
  if (!a || a.ndim() != 2 || a.shape(1) != 3) fail(Exit::usage, "usage", "points: an array of shape (V, 3) is needed");
  const auto r = a.unchecked<2>();
  points.resize(static_cast<std::size_t>(r.shape(0)));
  for (py::ssize_t i = 0; i < r.shape(0); ++i)
    for (py::ssize_t k = 0; k < 3; ++k) {
      const double x = r(i, k);
      // The readers' rule for the same fault in a file (io/line_reader.hpp).
      if (!std::isfinite(x))
        fail(Exit::bad_input, "non-finite coordinate", fmt::format("points[{}, {}] is {}", i, k, x));
      points[vertex_at(i)][static_cast<std::size_t>(k)] = x;
    }
  return points;
}

// Rows of vertex ids (quads or hexes) in order, as an n x N array.
template <typename Rows>
py::array_t<std::int64_t> ids_array(const Rows& rows) {
  constexpr std::size_t N = std::tuple_size_v<std::decay_t<decltype(*rows.begin())>>;
  py::array_t<std::int64_t> a({static_cast<py::ssize_t>(rows.size()), static_cast<py::ssize_t>(N)});
  auto w = a.template mutable_unchecked<2>();
  py::ssize_t i = 0;
  for (const auto& row : rows) {
    for (std::size_t k = 0; k < N; ++k) w(i, static_cast<py::ssize_t>(k)) = row[k].index();
    ++i;
  }
  return a;
}

py::object points_array(const Vertex_map<Point>& points) {
  if (points.empty()) return py::none();
  py::array_t<double> a({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}});
  auto w = a.mutable_unchecked<2>();
  for (Vertex_id v : points.keys())
    for (std::size_t k = 0; k < 3; ++k)
      w(static_cast<py::ssize_t>(v.index()), static_cast<py::ssize_t>(k)) = points[v][k];
  return a;
}

template <typename Range>
py::list list_of(const Range& r) {
  py::list l;
  for (const auto& x : r) l.append(x);
  return l;
}

template <typename Map>
py::dict histogram(const Map& h) {
  py::dict d;
  for (const auto& [k, n] : h) d[py::str(std::to_string(k))] = n;
  return d;
}

// ---- Surfaces ---------------------------------------------------------------

Quad_surface surface_from_arrays(const py::array& quads, const py::object& points, const std::string& name) {
  const auto rows = id_rows(quads, 4, "quads");
  Quad_soup soup;
  soup.name = name;
  soup.points = points_of(points);
  soup.quads.reserve(rows.size());
  std::size_t largest = 0;
  for (const auto& r : rows) {
    soup.quads.push_back({r[0], r[1], r[2], r[3]});
    for (int k = 0; k < 4; ++k) largest = std::max<std::size_t>(largest, r[static_cast<std::size_t>(k)].index());
  }
  soup.vertex_count = soup.points.empty() ? (rows.empty() ? 0 : largest + 1) : soup.points.size();
  py::gil_scoped_release unlocked;
  return Quad_surface::from_soup(soup);
}

Quad_soup soup_of(const Quad_surface& s) {
  Quad_soup soup;
  soup.name = s.name();
  soup.vertex_count = s.vertex_count();
  soup.quads = s.quads();
  soup.points = s.points();
  return soup;
}

py::dict problem_dict(const Surface_problem& p) {
  py::dict d;
  d["rule"] = to_string(p.rule);
  d["detail"] = p.detail;
  d["message"] = p.message();
  return d;
}

// The fields of `hexcomb info --json` for one surface.
py::dict info_dict(const Quad_surface& surface) {
  const Surface_summary s = [&] {
    py::gil_scoped_release unlocked;
    return summarize(surface);
  }();
  py::dict d;
  d["name"] = surface.name();
  d["vertices"] = s.vertices;
  d["edges"] = s.edges;
  d["quads"] = s.quads;
  d["euler_characteristic"] = s.euler_characteristic;
  d["genus"] = s.genus;
  d["orientable"] = s.orientable;
  d["components"] = s.components;
  d["even"] = s.even;
  d["three_connected"] = s.three_connected ? py::object(py::bool_(*s.three_connected)) : py::none();
  d["min_degree"] = s.min_degree;
  d["max_degree"] = s.max_degree;
  d["degree_histogram"] = histogram(s.degree_histogram);
  d["has_points"] = s.has_points;
  d["hexable"] = s.hexable();
  if (!s.hexable()) {
    d["reason"] = s.problems.front().message();
    py::list all;
    for (const Surface_problem& p : s.problems) all.append(problem_dict(p));
    d["reasons"] = all;
  }
  return d;
}

// ---- Chords (the fields of `hexcomb chords --json`) -------------------------

py::dict circuit_dict(const Circuit& c) {
  py::dict d;
  d["base"] = c.base;
  d["steps"] = list_of(c.visits);
  d["crossings"] = list_of(c.crossings);
  return d;
}

py::dict triple_dict(const Triple_circuit& t) {
  py::dict d;
  d["base_points"] = py::make_tuple(t.p, t.q);
  d["type"] = to_string(t.type);
  d["orientable"] = t.orientable();
  d["left"] = circuit_dict(t.left);
  d["right"] = circuit_dict(t.right);
  d["middle_steps"] = list_of(t.middle);
  d["middle_is_circuit"] = t.middle_is_circuit;
  d["crossings"] = list_of(t.crossings);
  return d;
}

// As `hexcomb chords --json` gives it (pairing_json, cmd_chords.cpp).
py::dict pairing_dict(const Self_intersection_pairing& p) {
  py::list pairs;
  for (const Point_pair& x : p.pairs) {
    py::dict d;
    d["kind"] = to_string(x.kind);
    d["points"] = py::make_tuple(x.p, x.q);
    d["type"] = to_string(x.type);
    d["pieces"] = py::make_tuple(x.piece_a, x.piece_b);
    pairs.append(d);
  }
  py::dict d;
  d["pairs"] = pairs;
  d["pieces"] = p.pieces;
  d["rounds"] = p.rounds;
  d["unpaired"] = p.unpaired ? py::cast(*p.unpaired) : py::object(py::none());
  return d;
}

py::dict decomposition_dict(const Circuit_report& r) {
  py::dict d;
  d["self_intersections"] = r.curve.minimum_order.size();
  d["decomposed"] = r.decomposed;
  if (!r.decomposed) return d;
  py::list circuits, triples, decompositions;
  for (const Circuit& c : r.circuits) circuits.append(circuit_dict(c));
  for (const Triple_circuit& t : r.triple_circuits) triples.append(triple_dict(t));
  for (const Decomposition& dec : r.decompositions) {
    py::list pairs;
    for (const Triple_circuit& t : dec.triples) {
      py::dict p;
      p["base_points"] = py::make_tuple(t.p, t.q);
      p["type"] = to_string(t.type);
      p["orientable"] = t.orientable();
      pairs.append(p);
    }
    py::dict x;
    x["triple_circuits"] = pairs;
    x["orientable"] = dec.orientable_count() == dec.triples.size();
    x["unpaired"] = list_of(dec.unpaired);
    decompositions.append(x);
  }
  d["circuits"] = circuits;
  d["triple_circuits"] = triples;
  d["decompositions"] = decompositions;
  return d;
}

py::dict chords_dict(const Quad_surface& s, std::optional<std::size_t> window, int corner, std::size_t max_points,
                     std::optional<std::size_t> max_decompositions) {
  if (window && *window >= s.quad_count())
    fail(Exit::usage, "usage", fmt::format("window {}: the surface has quads 0..{}", *window, s.quad_count() - 1));
  if (corner < 0 || corner > 3) fail(Exit::usage, "usage", fmt::format("window_corner {}: a corner is 0..3", corner));
  Chord_analysis_options options;
  options.max_points = max_points;
  if (max_decompositions) options.decomposition.max_decompositions = *max_decompositions;
  const Chord_analysis a = [&] {
    py::gil_scoped_release unlocked;
    return analyze_chords(s, window ? std::optional<Quad_index>(quad_at(*window)) : std::nullopt, corner, options);
  }();
  py::list chords;
  for (std::size_t c = 0; c < a.chords.size(); ++c) {
    py::list quads, edges;
    for (std::size_t k = 0; k < a.chords.length(c); ++k) {
      quads.append(a.chords.quad(c, k));
      edges.append(a.chords.entry_edge(c, k));
    }
    py::dict j;
    j["index"] = c;
    j["length"] = a.chords.length(c);
    j["self_intersections"] = list_of(a.chords.self_intersections(c));
    j["quads"] = quads;
    j["entry_edges"] = edges;
    if (a.window) {
      const Chord_report& r = a.reports[c];
      py::list points;
      for (const auto& p : r.points) {
        py::dict x;
        x["quad"] = p.quad;
        x["steps"] = list_of(p.steps);
        x["orders"] = list_of(p.orders);
        x["minimum_order"] = p.minimum_order;
        points.append(x);
      }
      j["points"] = points;
      if (r.points.size() == 2) j["pair_type"] = to_string(point_type(r.points[0], r.points[1]));
      j["surface_class"] = to_string(r.surface_class);
      if (r.points.size() >= 2) j["decomposition"] = decomposition_dict(r.circuits);
      if (!r.points.empty()) j["pairing"] = pairing_dict(r.pairing);
    }
    chords.append(j);
  }
  py::list crossings;
  for (const auto& x : a.chords.pairwise_crossings()) {
    py::dict d;
    d["chords"] = py::make_tuple(x.first, x.second);
    d["quads"] = list_of(x.quads);
    crossings.append(d);
  }
  py::dict out;
  out["name"] = s.name();
  out["quads"] = s.quad_count();
  out["chord_count"] = a.chords.size();
  out["chords"] = chords;
  out["crossings"] = crossings;
  if (a.window) {
    py::dict w;
    w["quad"] = a.window->window_quad();
    w["infinity_corner"] = a.window->infinity_corner();
    w["infinity_vertex"] = a.window->infinity_vertex();
    out["window"] = w;
    py::list pairs;
    for (const auto& cc : a.connected) {
      py::dict j;
      j["chords"] = py::make_tuple(cc.cycle.first, cc.cycle.second);
      j["orientation"] = cc.cycle.orientation;
      j["band_vertex"] = cc.cycle.band_vertex;
      j["surface_class"] = to_string(cc.surface_class);
      if (cc.pair_type) j["pair_type"] = to_string(*cc.pair_type);
      if (cc.circuits.curve.minimum_order.size() >= 2) j["decomposition"] = decomposition_dict(cc.circuits);
      pairs.append(j);
    }
    out["connected_cycles"] = pairs;
  } else {
    out["window"] = py::none();
    out["note"] = "window orders and point types need a sphere";
  }
  return out;
}

// ---- Hex meshes -------------------------------------------------------------

// A hex mesh, with the numbering of the file it was read from when it was.
struct Py_hex_mesh {
  Hex_mesh mesh;
  std::optional<io::Hex_mesh_file> file;  // node and element ids, format
};

Py_hex_mesh hex_mesh_from_arrays(const py::array& hexes, const py::object& points,
                                 std::optional<std::size_t> vertex_count) {
  const auto rows = id_rows(hexes, 8, "hexes");
  Vertex_map<Point> p = points_of(points);
  std::size_t largest = 0;
  for (const auto& r : rows)
    for (Vertex_id v : r) largest = std::max<std::size_t>(largest, v.index() + std::size_t{1});
  const std::size_t n = vertex_count ? *vertex_count : p.empty() ? largest : p.size();
  if (largest > n)
    fail(Exit::bad_input, to_string(Surface_rule::index_out_of_range),
         fmt::format("hexes: vertex id {} is past the {} vertices", largest - 1, n));
  if (!p.empty() && p.size() != n)
    fail(Exit::usage, "usage", fmt::format("points: {} rows for {} vertices", p.size(), n));
  py::gil_scoped_release unlocked;
  return {Hex_mesh::from_hexes(rows, n, std::move(p)), std::nullopt};
}

Py_hex_mesh read_hex_mesh(const std::string& path) {
  py::gil_scoped_release unlocked;
  io::Hex_mesh_file file = io::read_hex_mesh(path);
  Hex_mesh mesh = file.mesh;
  return {std::move(mesh), std::move(file)};
}

template <typename Ids, typename V>
py::list file_ids(const Ids& ids, const std::vector<V>& indices) {
  py::list l;
  for (V i : indices) l.append(ids[i.index()]);
  return l;
}

// The certificate's fields of `hexcomb check --json`: the verdict and the
// violations, with the file's element and node ids when read from a file.
py::dict check_dict(const Py_hex_mesh& m, const py::object& boundary, std::size_t max_violations) {
  std::optional<Quad_soup> surface;
  if (py::isinstance<Quad_surface>(boundary)) {
    surface = soup_of(boundary.cast<const Quad_surface&>());
  } else if (py::isinstance<py::str>(boundary)) {
    const std::string path = boundary.cast<std::string>();
    py::gil_scoped_release unlocked;
    Quad_soup soup = io::read_surface(path, 0);
    surface = m.file ? io::surface_in_mesh_ids(std::move(soup), *m.file, io::Surface_ids::automatic) : std::move(soup);
  } else if (!boundary.is_none()) {
    fail(Exit::usage, "usage", "boundary: a Surface or the path of a surface file is needed");
  }
  const Certificate cert = [&] {
    py::gil_scoped_release unlocked;
    return certify(m.mesh, surface ? &*surface : nullptr, max_violations);
  }();
  py::dict d;
  if (m.file) {
    d["format"] = m.file->format;
    d["skipped_cells"] = m.file->skipped_cells;
  }
  d["valid"] = cert.valid();
  d["hexes"] = m.mesh.hex_count();
  d["vertices"] = m.mesh.vertex_count();
  d["has_points"] = m.mesh.has_points();
  d["boundary_quads"] = m.mesh.boundary().quads.size();
  d["violation_count"] = cert.violation_count;
  py::list vs;
  for (const Hex_violation& v : cert.violations) {
    py::dict x;
    x["rule"] = to_string(v.rule);
    x["hexes"] = list_of(v.hexes);
    x["vertices"] = list_of(v.vertices);
    if (m.file) {
      x["elements"] = file_ids(m.file->element_ids, v.hexes);
      x["nodes"] = file_ids(m.file->node_ids, v.vertices);
    }
    x["detail"] = v.detail;
    vs.append(x);
  }
  d["violations"] = vs;
  d["violations_listed"] = cert.violations.size();
  return d;
}

// The sheets as `hexcomb check --json` lists them, in hex indices of the mesh.
py::list sheets_list(const Hex_mesh& mesh) {
  const Sheet_analysis sa = [&] {
    py::gil_scoped_release unlocked;
    return sheets(mesh);
  }();
  py::list out;
  for (std::size_t s = 0; s < sa.sheets.size(); ++s) {
    const Sheet& sh = sa.sheets[s];
    py::dict x;
    x["id"] = s;
    x["hex_count"] = sh.hexes.size();
    x["quads"] = sh.quads;
    x["edges"] = sh.edges;
    x["euler_characteristic"] = sh.euler_characteristic;
    x["orientable"] = sh.orientable;
    x["closed"] = sh.closed;
    x["disk"] = sh.is_disk();
    x["boundary_chords"] = list_of(sh.boundary_chords);
    x["self_intersecting"] = sh.self_intersecting();
    x["self_intersection_hexes"] = list_of(sh.self_intersection_hexes);
    x["self_intersection_hex_chords"] = list_of(sh.self_intersection_chords);
    x["hexes"] = list_of(sh.hexes);
    out.append(x);
  }
  return out;
}

// ---- Meshing ----------------------------------------------------------------

struct Py_mesh_result {
  Mesh_result result;
  Py_hex_mesh mesh;
};

py::dict placement_dict(const geometry::Placement_report& p) {
  py::dict d;
  d["boundary_on_sphere"] = p.boundary_on_sphere;
  d["min_scaled_jacobian"] = p.final.min;
  d["inverted_hexes"] = p.final.inverted;
  d["undone"] = p.undone;
  d["seconds"] = p.seconds;
  return d;
}

// The interior surfaces of an arrangement mesh, as `hexcomb mesh --json` lists them.
py::list insertions_list(const std::vector<Surface_insertion>& insertions) {
  py::list l;
  for (const Surface_insertion& i : insertions) {
    py::dict d;
    d["kind"] = to_string(i.kind);
    d["into_quads"] = i.quads;
    d["chord_length"] = i.chord_length;
    d["chord_self_intersections"] = i.chord_self_intersections;
    d["sheet_hexes"] = i.layer_hexes;
    d["column_hexes"] = i.column_hexes;
    d["inner_hexes"] = i.inner_hexes;
    d["cylinder_hexes"] = i.cylinder_hexes;
    d["triple_hexes"] = i.triple_hexes;
    d["orientable"] = i.orientable;
    d["euler_characteristic"] = i.euler_characteristic;
    d["self_intersection_columns"] = i.self_intersection_columns;
    d["closed_sheets"] = i.closed_sheets;
    d["recovery_pillows"] = i.recovery_pillows;
    d["recovery_hexes"] = i.recovery_hexes;
    d["stored_hexes"] = i.stored_hexes;
    l.append(d);
  }
  return l;
}

// How often a progress callback and the interpreter's signal handlers
// (Ctrl-C) are given the GIL during a search.
constexpr double progress_interval_seconds = 0.1;

Py_mesh_result mesh(const Quad_surface& surface, const std::string& strategy, double time_limit, std::size_t max_hexes,
                    std::uint64_t node_limit, double improve, std::uint64_t improve_nodes, bool fewest_hexes,
                    double arrangement_time_limit, double column_search, bool composition, bool geometry,
                    std::size_t max_placement_hexes, const py::object& progress) {
  Mesh_options o;
  try {
    o.strategy = strategy_from_string(strategy);
  } catch (const std::invalid_argument& e) {
    fail(Exit::usage, "usage", e.what());
  }
  o.search.time_limit_seconds = time_limit;
  o.search.max_hexes = max_hexes;
  o.search.node_limit = node_limit;
  o.search.improve_seconds = improve;
  o.search.improve_nodes = improve_nodes;
  o.search.fewest_hexes = fewest_hexes;
  o.arrangement.time_limit_seconds = arrangement_time_limit;
  // As `hexcomb mesh --arrangement-time-limit`: it bounds composition too.
  o.arrangement.composition.time_limit_seconds = arrangement_time_limit;
  o.arrangement.composition.column_search_seconds = column_search;
  o.arrangement.compose = composition;
  o.place_vertices = geometry;
  o.max_placement_hexes = max_placement_hexes;
  double last_call = 0;
  o.search.on_progress = [&progress, &last_call](std::uint64_t nodes, std::size_t budget, double seconds) {
    if (seconds < last_call + progress_interval_seconds) return;
    last_call = seconds;
    py::gil_scoped_acquire locked;
    // An exception here (KeyboardInterrupt, or the callback's own) ends the
    // search and reaches the caller.
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (!progress.is_none()) progress(nodes, budget, seconds);
  };
  Mesh_result r = [&] {
    py::gil_scoped_release unlocked;
    return mesh_surface(surface, o);
  }();
  Hex_mesh m = r.mesh;
  return {std::move(r), {std::move(m), std::nullopt}};
}

// ---- meshio -----------------------------------------------------------------

py::object meshio_mesh(const Vertex_map<Point>& points, const char* cell_type, py::object cells) {
  if (points.empty())
    fail(Exit::usage, "usage", "to_meshio: the mesh has no points (meshio needs coordinates; mesh with geometry=True)");
  py::module_ meshio = py::module_::import("meshio");
  py::list blocks;
  blocks.append(py::make_tuple(cell_type, std::move(cells)));
  return meshio.attr("Mesh")(points_array(points), blocks);
}

// The cells of one type of a meshio mesh, concatenated.
py::object meshio_cells(const py::object& m, const char* type) {
  py::list blocks;
  for (const py::handle block : m.attr("cells"))
    if (block.attr("type").cast<std::string>() == type) blocks.append(block.attr("data"));
  if (blocks.empty()) return py::none();
  return py::module_::import("numpy").attr("concatenate")(blocks);
}

py::object from_meshio(const py::object& m, const std::string& name) {
  const py::object points = m.attr("points");
  if (py::object hexes = meshio_cells(m, "hexahedron"); !hexes.is_none())
    return py::cast(hex_mesh_from_arrays(hexes, points, std::nullopt));
  if (py::object quads = meshio_cells(m, "quad"); !quads.is_none()) {
    const auto rows = id_rows(quads, 4, "quads");
    Quad_soup soup;
    soup.name = name;
    soup.points = points_of(points);
    soup.vertex_count = soup.points.size();
    Vertex_map<bool> used(soup.vertex_count);
    for (const auto& r : rows) {
      soup.quads.push_back({r[0], r[1], r[2], r[3]});
      for (int k = 0; k < 4; ++k)
        if (used.contains(r[static_cast<std::size_t>(k)])) used[r[static_cast<std::size_t>(k)]] = true;
    }
    // A surface among more points (a volume mesh's boundary, say) keeps only
    // the points its quads use, renumbered in order of first use; one that
    // uses every point keeps its ids.
    const bool every_point_used = std::find(used.begin(), used.end(), false) == used.end();
    Quad_surface surface = [&] {
      py::gil_scoped_release unlocked;
      return Quad_surface::from_soup(every_point_used ? soup : compacted(soup));
    }();
    return py::cast(std::move(surface));
  }
  fail(Exit::bad_input, "no hexes or quads", "from_meshio: the mesh has no hexahedron and no quad cells");
}

}  // namespace
}  // namespace hexcomb::python

PYBIND11_MODULE(hexcomb, m) {
  using namespace hexcomb;
  using namespace hexcomb::python;
  m.doc() = "hexcomb: all-hexahedral meshing of quad surfaces by pure combinatorics";

  errors.base = PyErr_NewExceptionWithDoc(
      "hexcomb.Error",
      "A hexcomb failure: exit_code (the CLI's), rule, message, file, line, where, detail as in `--json` errors.",
      PyExc_Exception, nullptr);
  if (!errors.base) throw py::error_already_set();
  m.add_object("Error", py::handle(errors.base));
  errors.check_failed =
      new_error(m, "CheckFailedError", errors.base, Exit::check_failed, "A result failed its check (CLI exit 1).");
  const py::tuple usage_bases = py::make_tuple(py::handle(errors.base), py::handle(PyExc_ValueError));
  errors.usage =
      new_error(m, "UsageError", usage_bases.ptr(), Exit::usage, "An argument the call cannot take (CLI exit 2).");
  errors.bad_input = new_error(m, "InputError", errors.base, Exit::bad_input,
                               "Malformed or invalid input: the rule names the fault (CLI exit 3).");
  errors.no_mesh =
      new_error(m, "NoMeshError", errors.base, Exit::no_mesh,
                "Valid input for which no hex mesh exists: odd, not a sphere, not 3-connected (CLI exit 4).");
  errors.limit = new_error(m, "LimitError", errors.base, Exit::limit,
                           "A search or resource limit was reached without a result (CLI exit 5).");
  errors.output =
      new_error(m, "OutputError", errors.base, Exit::output, "The output could not be written (CLI exit 6).");
  py::register_exception_translator(&translate);

  py::class_<Quad_surface>(m, "Surface", "A closed quad surface, validated (closed, manifold, oriented, connected)")
      .def(py::init(&surface_from_arrays), py::arg("quads"), py::arg("points") = py::none(),
           py::arg("name") = "surface",
           "From quads (F, 4) of vertex ids, counter-clockwise seen from outside, and optional points (V, 3).")
      .def_static(
          "read",
          [](const std::string& path, std::size_t mesh) {
            py::gil_scoped_release unlocked;
            return Quad_surface::from_soup(io::read_surface(path, mesh));
          },
          py::arg("path"), py::arg("mesh") = 0, "The mesh-th surface of a file (.txt .obj .off .vtk .msh, .gz)")
      .def_property_readonly("name", &Quad_surface::name)
      .def_property_readonly("quads", [](const Quad_surface& s) { return ids_array(s.quads()); })
      .def_property_readonly("points", [](const Quad_surface& s) { return points_array(s.points()); })
      .def_property_readonly("vertex_count", &Quad_surface::vertex_count)
      .def_property_readonly("quad_count", &Quad_surface::quad_count)
      .def("info", &info_dict, "The fields of `hexcomb info --json`: topology and whether a hex mesh can exist")
      .def("chords", &chords_dict, py::arg("window") = py::none(), py::arg("window_corner") = 0,
           py::arg("max_points") = Chord_analysis_options{}.max_points, py::arg("max_decompositions") = py::none(),
           "The fields of `hexcomb chords --json`: chords, self-intersections, point types, circuits")
      .def("mesh", &mesh, py::arg("strategy") = "auto", py::arg("time_limit") = Search_options{}.time_limit_seconds,
           py::arg("max_hexes") = Search_options{}.max_hexes, py::arg("node_limit") = Search_options{}.node_limit,
           py::arg("improve") = 0.0, py::arg("improve_nodes") = 0, py::arg("fewest_hexes") = false,
           py::arg("arrangement_time_limit") = Arrangement_options{}.time_limit_seconds,
           py::arg("column_search") = Composition_options{}.column_search_seconds, py::arg("composition") = true,
           py::arg("geometry") = true, py::arg("max_placement_hexes") = Mesh_options{}.max_placement_hexes,
           py::arg("progress") = py::none(),
           "A certified hex mesh bounded by the surface, as `hexcomb mesh` makes it (the GIL released); "
           "progress(nodes, hex_budget, seconds) is called during a search")
      .def(
          "write",
          [](const Quad_surface& s, const std::string& path) {
            const Quad_soup soup = soup_of(s);
            py::gil_scoped_release unlocked;
            io::write_surface(path, soup);
          },
          py::arg("path"), "Writes .txt, .obj or .off (nothing on failure)")
      .def("to_meshio", [](const Quad_surface& s) { return meshio_mesh(s.points(), "quad", ids_array(s.quads())); })
      .def("__repr__", [](const Quad_surface& s) {
        return fmt::format("<hexcomb.Surface '{}': {} quads, {} vertices>", s.name(), s.quad_count(), s.vertex_count());
      });

  py::class_<Py_hex_mesh>(m, "HexMesh", "A hex mesh (combinatorial, optionally with points), not necessarily valid")
      .def(py::init(&hex_mesh_from_arrays), py::arg("hexes"), py::arg("points") = py::none(),
           py::arg("vertex_count") = py::none(),
           "From hexes (H, 8) in VTK order (bottom 0-1-2-3, top 4-5-6-7, 4 above 0) and optional points (V, 3)")
      .def_static("read", &read_hex_mesh, py::arg("path"), "A hex mesh file (.vtk .msh .nas .bdf .dat .mesh, .gz)")
      .def_property_readonly("hexes", [](const Py_hex_mesh& h) { return ids_array(h.mesh.hexes()); })
      .def_property_readonly("points", [](const Py_hex_mesh& h) { return points_array(h.mesh.points()); })
      .def_property_readonly("vertex_count", [](const Py_hex_mesh& h) { return h.mesh.vertex_count(); })
      .def_property_readonly("hex_count", [](const Py_hex_mesh& h) { return h.mesh.hex_count(); })
      .def_property_readonly(
          "format", [](const Py_hex_mesh& h) { return h.file ? py::object(py::str(h.file->format)) : py::none(); })
      .def("check", &check_dict, py::arg("boundary") = py::none(), py::arg("max_violations") = 100,
           "The certificate, as the fields of `hexcomb check --json` (valid, violation_count, violations, ...)")
      .def(
          "sheets", [](const Py_hex_mesh& h) { return sheets_list(h.mesh); },
          "The sheets (interior surfaces) as `hexcomb check --json` lists them, with their hexes")
      .def(
          "write",
          [](const Py_hex_mesh& h, const std::string& path) {
            py::gil_scoped_release unlocked;
            io::write_hex_mesh(path, h.mesh);
          },
          py::arg("path"), "Writes .vtk, .msh, .nas, .bdf, .dat or .mesh (nothing on failure)")
      .def("to_meshio",
           [](const Py_hex_mesh& h) { return meshio_mesh(h.mesh.points(), "hexahedron", ids_array(h.mesh.hexes())); })
      .def("__repr__", [](const Py_hex_mesh& h) {
        return fmt::format("<hexcomb.HexMesh: {} hexes, {} vertices>", h.mesh.hex_count(), h.mesh.vertex_count());
      });

  py::class_<Py_mesh_result>(m, "MeshResult",
                             "A certified mesh and how it was made (the fields of `hexcomb mesh --json`)")
      .def_property_readonly("mesh", [](const Py_mesh_result& r) { return r.mesh; })
      .def_property_readonly("hexes", [](const Py_mesh_result& r) { return ids_array(r.result.mesh.hexes()); })
      .def_property_readonly("points", [](const Py_mesh_result& r) { return points_array(r.result.mesh.points()); })
      .def_property_readonly("strategy", [](const Py_mesh_result& r) { return r.result.strategy; })
      .def_property_readonly("source", [](const Py_mesh_result& r) { return source_of(r.result); })
      .def_property_readonly("hex_count", [](const Py_mesh_result& r) { return r.result.mesh.hex_count(); })
      .def_property_readonly("stored_hexes", [](const Py_mesh_result& r) { return r.result.stored_hexes; })
      .def_property_readonly("vertex_count", [](const Py_mesh_result& r) { return r.result.mesh.vertex_count(); })
      .def_property_readonly("interior_vertices", [](const Py_mesh_result& r) { return r.result.interior_vertices; })
      .def_property_readonly("seconds", [](const Py_mesh_result& r) { return r.result.seconds; })
      .def_property_readonly("nodes_explored", [](const Py_mesh_result& r) { return r.result.nodes_explored; })
      .def_property_readonly("certified", [](const Py_mesh_result& r) { return r.result.certificate.valid(); })
      .def_property_readonly("placement",
                             [](const Py_mesh_result& r) {
                               return r.result.placement ? py::object(placement_dict(*r.result.placement)) : py::none();
                             })
      .def_property_readonly("surfaces", [](const Py_mesh_result& r) { return insertions_list(r.result.insertions); })
      .def("to_meshio",
           [](const Py_mesh_result& r) {
             return meshio_mesh(r.result.mesh.points(), "hexahedron", ids_array(r.result.mesh.hexes()));
           })
      .def("__repr__", [](const Py_mesh_result& r) {
        return fmt::format("<hexcomb.MeshResult: {} hexes by {}, certified>", r.result.mesh.hex_count(),
                           source_of(r.result));
      });

  m.def(
      "read_surface",
      [](const std::string& path, std::size_t mesh) {
        py::gil_scoped_release unlocked;
        return Quad_surface::from_soup(io::read_surface(path, mesh));
      },
      py::arg("path"), py::arg("mesh") = 0, "Surface.read(path, mesh)");
  m.def("read_hex_mesh", &read_hex_mesh, py::arg("path"), "HexMesh.read(path)");
  m.def("mesh", &mesh, py::arg("surface"), py::arg("strategy") = "auto",
        py::arg("time_limit") = Search_options{}.time_limit_seconds, py::arg("max_hexes") = Search_options{}.max_hexes,
        py::arg("node_limit") = Search_options{}.node_limit, py::arg("improve") = 0.0, py::arg("improve_nodes") = 0,
        py::arg("fewest_hexes") = false, py::arg("arrangement_time_limit") = Arrangement_options{}.time_limit_seconds,
        py::arg("column_search") = Composition_options{}.column_search_seconds, py::arg("composition") = true,
        py::arg("geometry") = true, py::arg("max_placement_hexes") = Mesh_options{}.max_placement_hexes,
        py::arg("progress") = py::none(), "surface.mesh(...)");
  m.def(
      "check",
      [](const py::object& mesh, const py::object& boundary, std::size_t max_violations) {
        if (py::isinstance<py::str>(mesh))
          return check_dict(read_hex_mesh(mesh.cast<std::string>()), boundary, max_violations);
        if (py::isinstance<Py_mesh_result>(mesh))
          return check_dict(mesh.cast<const Py_mesh_result&>().mesh, boundary, max_violations);
        return check_dict(mesh.cast<const Py_hex_mesh&>(), boundary, max_violations);
      },
      py::arg("mesh"), py::arg("boundary") = py::none(), py::arg("max_violations") = 100,
      "The certificate of a HexMesh, a MeshResult or a hex mesh file (`hexcomb check --json`'s fields)");
  m.def("from_meshio", &from_meshio, py::arg("mesh"), py::arg("name") = "surface",
        "A HexMesh from a meshio mesh's hexahedron cells, else a Surface from its quad cells");
}

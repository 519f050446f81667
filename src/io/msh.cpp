#include "hexcomb/io/msh.hpp"

#include "hexcomb/io/line_reader.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <unordered_map>

namespace hexcomb::io {

namespace {

// Number of nodes of the Gmsh element types hexcomb may meet in surface and
// volume files (first and second order); 0 for unknown types.
int nodes_of_type(int type) {
  switch (type) {
    case 1: return 2;    // line
    case 2: return 3;    // triangle
    case 3: return 4;    // quad
    case 4: return 4;    // tetrahedron
    case 5: return 8;    // hexahedron
    case 6: return 6;    // prism
    case 7: return 5;    // pyramid
    case 8: return 3;    // second-order line
    case 9: return 6;    // second-order triangle
    case 10: return 9;   // second-order quad
    case 11: return 10;  // second-order tetrahedron
    case 12: return 27;  // second-order hexahedron
    case 15: return 1;   // point
    case 16: return 8;   // serendipity quad
    case 17: return 20;  // serendipity hexahedron
    default: return 0;
  }
}

std::size_t as_count(const Line_reader& r, std::string_view tok, const char* what) {
  const auto n = to_integer(r, tok, what);
  if (n < 0 || n > (std::int64_t{1} << 32)) r.fail("bad count", fmt::format("{} is {}", what, n));
  return static_cast<std::size_t>(n);
}

std::vector<std::string_view> expect_line(Line_reader& r, std::string& line, const char* what) {
  if (!r.next(line)) r.fail("truncated", fmt::format("end of file while reading {}", what));
  return tokens(line);
}

// The first token of a line that must have one (a blank line is malformed).
std::string_view first_token(const Line_reader& r, const std::vector<std::string_view>& t, const char* what) {
  if (t.empty()) r.fail("bad line", fmt::format("blank line where the {} was expected", what));
  return t[0];
}

}  // namespace

Msh_data read_msh(const std::string& path, const Read_options& options) {
  Line_reader r(path, options);
  Msh_data data;
  std::string line;
  std::unordered_map<std::size_t, std::uint32_t> vertex_of_tag;
  bool have_format = false;
  auto add_node = [&](std::size_t tag, Point p) {
    if (!vertex_of_tag.emplace(tag, static_cast<std::uint32_t>(data.points.size())).second)
      r.fail("duplicated node", fmt::format("node tag {} appears twice", tag));
    data.points.push_back(p);
    data.node_tags.push_back(tag);
  };
  auto vertex = [&](std::string_view tok) {
    const auto tag = as_count(r, tok, "node tag");
    auto it = vertex_of_tag.find(tag);
    if (it == vertex_of_tag.end()) r.fail("index out of range", fmt::format("element uses unknown node {}", tag));
    return it->second;
  };
  while (r.next(line)) {
    const auto head = tokens(line);
    if (head.empty()) continue;
    if (head[0] == "$MeshFormat") {
      auto t = expect_line(r, line, "$MeshFormat");
      if (t.size() < 3) r.fail("bad header", "expected 'version file-type data-size'");
      data.version = to_real(r, t[0], "version");
      if (t[1] != "0") r.fail("unsupported", "binary MSH files are not supported; save as ASCII");
      if (data.version != 2.2 && data.version != 4.1 && data.version != 2.0 && data.version != 2.1)
        r.fail("unsupported", fmt::format("MSH version {} (supported: 2.2 and 4.1)", data.version));
      have_format = true;
    } else if (head[0] == "$Nodes") {
      if (!have_format) r.fail("bad header", "$Nodes before $MeshFormat");
      auto t = expect_line(r, line, "$Nodes");
      if (data.version < 4) {
        const std::size_t n = as_count(r, first_token(r, t, "node count"), "node count");
        for (std::size_t k = 0; k < n; ++k) {
          t = expect_line(r, line, "node");
          if (t.size() < 4) r.fail("bad node", "expected 'tag x y z'");
          add_node(as_count(r, t[0], "node tag"),
                   {to_coordinate(r, t[1], "x"), to_coordinate(r, t[2], "y"), to_coordinate(r, t[3], "z")});
        }
      } else {
        if (t.size() < 4) r.fail("bad header", "expected 'blocks nodes min-tag max-tag'");
        const std::size_t blocks = as_count(r, t[0], "block count");
        for (std::size_t b = 0; b < blocks; ++b) {
          t = expect_line(r, line, "node block");
          if (t.size() < 4) r.fail("bad node block", "expected 'dim entity parametric count'");
          const bool parametric = t[2] != "0";
          const std::size_t n = as_count(r, t[3], "nodes in block");
          // Grown as read, not sized by the announced count: a file cannot
          // make the reader allocate more than it holds.
          std::vector<std::size_t> tags;
          for (std::size_t k = 0; k < n; ++k) {
            t = expect_line(r, line, "node tag");
            tags.push_back(as_count(r, first_token(r, t, "node tag"), "node tag"));
          }
          for (std::size_t k = 0; k < n; ++k) {
            t = expect_line(r, line, "node coordinates");
            if (t.size() < 3 || (parametric && t.size() < 4)) r.fail("bad node", "expected x y z");
            add_node(tags[k], {to_coordinate(r, t[0], "x"), to_coordinate(r, t[1], "y"), to_coordinate(r, t[2], "z")});
          }
        }
      }
    } else if (head[0] == "$Elements") {
      if (!have_format) r.fail("bad header", "$Elements before $MeshFormat");
      auto t = expect_line(r, line, "$Elements");
      auto element = [&](int type, std::size_t tag, const std::vector<std::string_view>& nodes) {
        const int expected = nodes_of_type(type);
        if (expected == 0) r.fail("unsupported", fmt::format("element type {}", type));
        if (static_cast<int>(nodes.size()) != expected)
          r.fail("bad element", fmt::format("element {} of type {} has {} nodes, expected {}", tag, type, nodes.size(),
                                            expected));
        Msh_element e{type, tag, {}, r.line_number()};
        for (auto tok : nodes) e.nodes.push_back(vertex(tok));
        data.elements.push_back(std::move(e));
      };
      if (data.version < 4) {
        const std::size_t n = as_count(r, first_token(r, t, "element count"), "element count");
        for (std::size_t k = 0; k < n; ++k) {
          t = expect_line(r, line, "element");
          if (t.size() < 3) r.fail("bad element", "expected 'tag type tag-count ...'");
          const auto tag = as_count(r, t[0], "element tag");
          const int type = static_cast<int>(to_integer(r, t[1], "element type"));
          const std::size_t ntags = as_count(r, t[2], "tag count");
          if (t.size() < 3 + ntags) r.fail("bad element", "fewer tags than announced");
          element(type, tag, {t.begin() + 3 + static_cast<std::ptrdiff_t>(ntags), t.end()});
        }
      } else {
        if (t.size() < 4) r.fail("bad header", "expected 'blocks elements min-tag max-tag'");
        const std::size_t blocks = as_count(r, t[0], "block count");
        for (std::size_t b = 0; b < blocks; ++b) {
          t = expect_line(r, line, "element block");
          if (t.size() < 4) r.fail("bad element block", "expected 'dim entity type count'");
          const int type = static_cast<int>(to_integer(r, t[2], "element type"));
          const std::size_t n = as_count(r, t[3], "elements in block");
          for (std::size_t k = 0; k < n; ++k) {
            t = expect_line(r, line, "element");
            if (t.empty()) r.fail("bad element", "empty element line");
            element(type, as_count(r, t[0], "element tag"), {t.begin() + 1, t.end()});
          }
        }
      }
    }
    // Other sections ($Entities, $PhysicalNames, $NodeData, ...) are skipped
    // line by line: none of their lines starts with $Nodes or $Elements.
  }
  if (!have_format) r.fail("bad header", "no $MeshFormat section; not a Gmsh MSH file");
  return data;
}

Quad_soup read_msh_surface(const std::string& path, const Read_options& options) {
  Msh_data data = read_msh(path, options);
  Quad_soup soup;
  soup.source = path;
  soup.name = std::filesystem::path(path).stem().string();
  // Only nodes used by quads become vertices, in the order of the node
  // section, so geometry-only nodes do not count as unused vertices; messages
  // name vertices by their node tags.
  std::vector<std::uint32_t> used(data.points.size(), 0);
  for (const auto& e : data.elements)
    if (e.type == 3)
      for (auto v : e.nodes) used[v] = 1;
  std::vector<std::uint32_t> remap(data.points.size(), 0);
  for (std::size_t v = 0; v < data.points.size(); ++v)
    if (used[v]) {
      remap[v] = static_cast<std::uint32_t>(soup.points.size());
      soup.points.push_back(data.points[v]);
      soup.vertex_labels.push_back(data.node_tags[v]);
    }
  soup.vertex_count = soup.points.size();
  for (const auto& e : data.elements) {
    if (e.type == 15 || e.type == 1 || e.type == 8) continue;  // points and edges carry no surface
    if (e.type != 3)
      throw Input_error(path, e.line, "not a quad",
                        fmt::format("element {} has type {}; hexcomb needs quads (type 3)", e.tag, e.type));
    soup.quads.push_back({remap[e.nodes[0]], remap[e.nodes[1]], remap[e.nodes[2]], remap[e.nodes[3]]});
    soup.quad_line.push_back(e.line);
  }
  return soup;
}

}  // namespace hexcomb::io

#include "hexcomb/io/corpus_text.hpp"

#include "hexcomb/io/line_reader.hpp"
#include "hexcomb/kernel/handle_format.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <filesystem>

namespace hexcomb::io {

namespace {

// "# name V=<v> F=<f>": fills name, vertex count and the announced quad count.
void parse_header(const Line_reader& r, std::string_view line, Quad_soup& soup, std::size_t& announced) {
  auto t = tokens(line.substr(1));
  announced = static_cast<std::size_t>(-1);
  bool have_v = false;
  for (auto tok : t) {
    if (tok.rfind("V=", 0) == 0) {
      const auto v = to_integer(r, tok.substr(2), "V");
      if (v < 0) r.fail("bad header", "V is negative");
      soup.vertex_count = static_cast<std::size_t>(v);
      have_v = true;
    } else if (tok.rfind("F=", 0) == 0) {
      const auto f = to_integer(r, tok.substr(2), "F");
      if (f < 0) r.fail("bad header", "F is negative");
      announced = static_cast<std::size_t>(f);
    } else if (soup.name.empty()) {
      soup.name = std::string(tok);
    }
  }
  if (!have_v) soup.vertex_count = 0;  // derived from the quads
}

}  // namespace

std::vector<Quad_soup> read_corpus_text(const std::string& path, const Read_options& options) {
  Line_reader r(path, options);
  std::vector<Quad_soup> meshes;
  std::string line;
  Quad_soup* current = nullptr;
  std::vector<std::size_t> announced;
  std::vector<bool> derive_vertices;
  auto start_mesh = [&]() {
    meshes.emplace_back();
    current = &meshes.back();
    current->source = path;
    announced.push_back(static_cast<std::size_t>(-1));
    derive_vertices.push_back(true);
  };
  while (r.next(line)) {
    const auto t = tokens(line);
    if (t.empty()) {
      current = nullptr;  // a blank line ends a block
      continue;
    }
    if (t[0][0] == '#') {
      if (current && !current->quads.empty()) current = nullptr;
      if (!current) start_mesh();
      parse_header(r, line, *current, announced.back());
      derive_vertices.back() = current->vertex_count == 0;
      continue;
    }
    if (!current) start_mesh();
    if (t.size() != 4)
      r.fail("not a quad", fmt::format("expected 4 vertex ids, found {} values", t.size()));
    Quad q;
    for (int i = 0; i < 4; ++i) {
      const auto v = to_integer(r, t[static_cast<std::size_t>(i)], "vertex id");
      if (v < 0 || v > 0xfffffffe) r.fail("index out of range", fmt::format("vertex id {}", v));
      q[static_cast<std::size_t>(i)] = vertex_at(v);
    }
    current->quads.push_back(q);
    current->quad_line.push_back(r.line_number());
  }
  const std::string stem = std::filesystem::path(path).stem().string();
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    Quad_soup& s = meshes[m];
    if (announced[m] != static_cast<std::size_t>(-1) && announced[m] != s.quads.size())
      throw Input_error(path, s.quad_line.empty() ? 0 : s.quad_line.values().back(), "wrong quad count",
                        fmt::format("header of mesh {} says F={}, but {} quads follow", quote_token(s.name),
                                    announced[m], s.quads.size()));
    if (derive_vertices[m])
      for (const Quad& q : s.quads)
        for (Vertex_id v : q) s.vertex_count = std::max<std::size_t>(s.vertex_count, v.index() + 1);
    if (s.name.empty()) s.name = meshes.size() == 1 ? stem : fmt::format("{}#{}", stem, m);
  }
  // An empty file (or only comments) holds no mesh, which callers report.
  meshes.erase(std::remove_if(meshes.begin(), meshes.end(),
                              [](const Quad_soup& s) { return s.quads.empty() && s.vertex_count == 0; }),
               meshes.end());
  return meshes;
}

void write_corpus_text(std::ostream& out, const Quad_soup& soup) {
  fmt::print(out, "# {} V={} F={}\n", soup.name.empty() ? "mesh" : soup.name, soup.vertex_count,
             soup.quads.size());
  for (const Quad& q : soup.quads) fmt::print(out, "{} {} {} {}\n", q[0], q[1], q[2], q[3]);
}

}  // namespace hexcomb::io

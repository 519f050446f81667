#include "hexcomb/io/nastran.hpp"

#include "hexcomb/io/line_reader.hpp"
#include "text_out.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <unordered_map>

namespace hexcomb::io {

namespace {

// One logical card: its keyword and data fields (continuations appended).
struct Card {
  std::string keyword;
  std::vector<std::string> fields;
  std::size_t line;
  bool large;  // its first line is large field (GRID*)
};

std::string trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return std::string(s);
}
std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return s;
}
std::string column(std::string_view line, std::size_t from, std::size_t width) {
  if (from >= line.size()) return {};
  return trim(line.substr(from, width));
}

// The fields of one physical line: the first (keyword or continuation
// marker) and the data fields.  Free field: commas; small field: 8 columns;
// large field: 8 + 4 x 16 columns, for a keyword ending in '*' (GRID*), a
// continuation marker starting with one ("*", "*G1"), and a blank marker
// continuing a large-field card (in_large_card).  The continuation field
// (columns 73-80, or a trailing '+...' in free field) is dropped.
std::pair<std::string, std::vector<std::string>> split(std::string_view line, bool in_large_card) {
  std::vector<std::string> f;
  if (line.find(',') != std::string_view::npos) {
    std::size_t start = 0;
    for (;;) {
      const std::size_t comma = line.find(',', start);
      f.push_back(trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    while (f.size() > 1 && (f.back().empty() || f.back()[0] == '+' || f.back()[0] == '*')) f.pop_back();
    std::string head = f.front();
    f.erase(f.begin());
    return {head, f};
  }
  std::string head = column(line, 0, 8);
  const bool large = head.empty() ? in_large_card : head.front() == '*' || head.back() == '*';
  if (large)
    for (std::size_t k = 0; k < 4; ++k) f.push_back(column(line, 8 + 16 * k, 16));
  else
    for (std::size_t k = 0; k < 8; ++k) f.push_back(column(line, 8 + 8 * k, 8));
  return {head, f};
}

bool is_continuation(std::string_view line) {
  if (line.empty()) return false;
  if (line[0] == '+' || line[0] == '*' || line[0] == ',') return true;
  // A blank first field continues the previous card, in its field size.
  return std::all_of(line.begin(), line.begin() + static_cast<std::ptrdiff_t>(std::min<std::size_t>(8, line.size())),
                     [](char c) { return c == ' '; }) &&
         line.find_first_not_of(' ') != std::string_view::npos;
}

std::vector<Card> read_cards(Line_reader& r) {
  std::vector<Card> cards;
  std::string line;
  while (r.next(line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (const auto dollar = line.find('$'); dollar != std::string::npos) line.erase(dollar);
    for (char& c : line)
      if (c == '\t') c = ' ';  // tabs in fixed-field files are not portable; read them as one blank
    if (line.find_first_not_of(' ') == std::string::npos) continue;
    const std::string head = upper(trim(std::string_view(line).substr(0, std::min<std::size_t>(line.size(), 12))));
    if (head.rfind("BEGIN", 0) == 0 && upper(line).find("BULK") != std::string::npos) {
      cards.clear();  // what came before is executive and case control
      continue;
    }
    if (head.rfind("ENDDATA", 0) == 0) break;
    if (is_continuation(line)) {
      if (cards.empty()) r.fail("bad continuation", "a continuation line before any card");
      const auto fields = split(line, cards.back().large).second;
      auto& into = cards.back().fields;
      into.insert(into.end(), fields.begin(), fields.end());
      continue;
    }
    auto [keyword, fields] = split(line, false);
    keyword = upper(keyword);
    const bool large = !keyword.empty() && keyword.back() == '*';
    if (large) keyword.pop_back();
    cards.push_back({keyword, std::move(fields), r.line_number(), large});
  }
  return cards;
}

[[noreturn]] void fail_at(const std::string& path, std::size_t line, const std::string& rule, const std::string& detail) {
  throw Input_error(path, line, rule, detail);
}

std::int64_t integer_field(const std::string& path, const Card& c, std::size_t k, const char* what) {
  if (k >= c.fields.size() || c.fields[k].empty())
    fail_at(path, c.line, "bad card", fmt::format("{} card without {}", c.keyword, what));
  return to_integer(Location{path, c.line}, c.fields[k], fmt::format("{} of {}", what, c.keyword));
}

// NASTRAN reals may drop the E of the exponent ("1.5-3") or use D.
double coordinate_field(const std::string& path, const Card& c, std::size_t k, const char* what) {
  std::string s = k < c.fields.size() ? c.fields[k] : std::string();
  if (s.empty()) return 0.0;  // a blank coordinate is zero
  for (char& ch : s)
    if (ch == 'D' || ch == 'd') ch = 'E';
  for (std::size_t i = 1; i < s.size(); ++i)
    if ((s[i] == '+' || s[i] == '-') && s[i - 1] != 'E' && s[i - 1] != 'e') {
      s.insert(i, 1, 'E');
      break;
    }
  return to_coordinate(Location{path, c.line}, s, fmt::format("{} of {}", what, c.keyword));
}

// The solid elements of MSC and NX Nastran other than CHEXA.  Shell, beam,
// rigid and mass elements are skipped, as the other hex readers skip cells
// of dimension 0 to 2.
bool is_other_solid(const std::string& keyword) {
  static const std::array<std::string_view, 9> solids{"CTETRA", "CPENTA", "CPYRAM", "CHEXCZ", "CPENTCZ",
                                                      "CHACAB", "CHACBR", "CIFHEX", "CIFPENT"};
  return std::find(solids.begin(), solids.end(), keyword) != solids.end();
}

// The shell and line elements: cells of dimension 1 and 2, skipped and counted.
bool is_shell_or_line(const std::string& keyword) {
  static const std::array<std::string_view, 13> cells{"CQUAD4", "CQUAD8", "CQUADR", "CQUAD",  "CTRIA3", "CTRIA6", "CTRIAR",
                                                      "CSHEAR", "CBAR",   "CBEAM",  "CROD",   "CONROD", "CTUBE"};
  return std::find(cells.begin(), cells.end(), keyword) != cells.end();
}

}  // namespace

Hex_list read_nastran(const std::string& path, const Read_options& options) {
  Line_reader r(path, options);
  const std::vector<Card> cards = read_cards(r);
  Hex_list out;
  out.source = path;
  std::unordered_map<std::int64_t, Vertex_id> vertex_of;
  auto add_vertex = [&](std::int64_t id) {
    const auto [it, fresh] = vertex_of.emplace(id, vertex_at(out.node_ids.size()));
    if (fresh) out.node_ids.push_back(id);
    return std::pair{it->second, fresh};
  };
  bool have_grid = false;
  for (const Card& c : cards) {
    if (c.keyword != "GRID") continue;
    have_grid = true;
    const std::int64_t id = integer_field(path, c, 0, "an id");
    if (c.fields.size() > 1 && !c.fields[1].empty() && integer_field(path, c, 1, "CP") != 0)
      fail_at(path, c.line, "unsupported", fmt::format("GRID {} in coordinate system {}", id, quote_token(c.fields[1])));
    if (!add_vertex(id).second) fail_at(path, c.line, "duplicated node", fmt::format("GRID {} appears twice", id));
    out.points.push_back({coordinate_field(path, c, 2, "X1"), coordinate_field(path, c, 3, "X2"), coordinate_field(path, c, 4, "X3")});
  }
  if (!have_grid) {
    // Without coordinates the node ids are all there is: number them in
    // increasing order, so that vertex v of a mesh written here is node v + 1.
    std::vector<std::int64_t> used;
    for (const Card& c : cards)
      if (c.keyword == "CHEXA")
        for (std::size_t k = 2; k < c.fields.size(); ++k)
          if (!c.fields[k].empty()) used.push_back(integer_field(path, c, k, "a grid id"));
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    for (std::int64_t id : used) add_vertex(id);
  }
  for (const Card& c : cards) {
    if (is_other_solid(c.keyword))
      fail_at(path, c.line, "not a hex", fmt::format("{} element; hex meshes need CHEXA", c.keyword));
    if (is_shell_or_line(c.keyword)) ++out.skipped_cells;
    if (c.keyword != "CHEXA") continue;
    const std::int64_t eid = integer_field(path, c, 0, "an element id");
    std::size_t grids = 0;
    for (std::size_t k = 2; k < c.fields.size(); ++k) grids += !c.fields[k].empty();
    if (grids != 8)
      fail_at(path, c.line, grids > 8 ? "not a linear hex" : "bad card",
              fmt::format("CHEXA {} has {} grid points; hexcomb reads 8-node CHEXA", eid, grids));
    Hex h;
    for (std::size_t k = 0; k < 8; ++k) {
      const std::int64_t g = integer_field(path, c, 2 + k, "a grid id");
      const auto [v, fresh] = add_vertex(g);
      if (fresh && have_grid)
        fail_at(path, c.line, "index out of range", fmt::format("CHEXA {} uses node {}, which has no GRID card", eid, g));
      h[k] = v;
    }
    out.hexes.push_back(h);
    out.element_ids.push_back(eid);
    out.element_lines.push_back(c.line);
  }
  out.vertex_count = out.node_ids.size();
  return out;
}

void write_nastran(std::ostream& out, const Hex_mesh& mesh) {
  detail::Text_out t(out);
  t.print("$ hexcomb hex mesh: {} GRID, {} CHEXA (free field)\nBEGIN BULK\n", mesh.has_points() ? mesh.vertex_count() : 0,
          mesh.hex_count());
  if (mesh.has_points())
    for (Vertex_id v : mesh.vertices()) {
      const Point& p = mesh.points()[v];
      t.print("GRID,{},,{},{},{}\n", v.index() + 1, p[0], p[1], p[2]);
    }
  for (Hex_index c : mesh.hex_indices()) {
    const Hex& h = mesh.hexes()[c];
    t.print("CHEXA,{},1,{},{},{},{},{},{},+\n+,{},{}\n", c.index() + 1, h[0].index() + 1, h[1].index() + 1,
            h[2].index() + 1, h[3].index() + 1, h[4].index() + 1, h[5].index() + 1, h[6].index() + 1, h[7].index() + 1);
  }
  t.print("ENDDATA\n");
}

}  // namespace hexcomb::io

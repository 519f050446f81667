#include "hexcomb/geometry/render.hpp"

#include "hex_frames.hpp"
#include "hexcomb/volume/reference_hex.hpp"

#include <fmt/format.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hexcomb::geometry {

namespace {

using namespace detail;
using Rgb = std::array<double, 3>;  // 0..1
struct Vec2 {
  double x, y;
};

// A drawn face: screen corners, shaded colour, depth towards the viewer.
struct Face {
  std::array<Vec2, 4> corners;
  Rgb fill;
  double depth;
};

// A qualitative palette for group indices (distinct hues, light enough for
// dark outlines to show).
constexpr Rgb group_palette[] = {{0.122, 0.467, 0.706}, {1.000, 0.498, 0.055}, {0.173, 0.627, 0.173},
                                 {0.839, 0.153, 0.157}, {0.580, 0.404, 0.741}, {0.549, 0.337, 0.294},
                                 {0.890, 0.467, 0.761}, {0.498, 0.498, 0.498}, {0.737, 0.741, 0.133},
                                 {0.090, 0.745, 0.812}, {0.682, 0.780, 0.910}, {1.000, 0.733, 0.471}};

// Scaled Jacobian: dark magenta when not positive, then red (0) through
// orange and yellow (0.5) to green and teal (1).
Rgb quality_color(double sj) {
  if (!(sj > 0)) return {0.55, 0.0, 0.35};
  constexpr Rgb stops[] = {{0.84, 0.19, 0.15}, {0.99, 0.55, 0.24}, {1.00, 0.88, 0.45},
                           {0.65, 0.85, 0.42}, {0.20, 0.60, 0.75}};
  const double t = std::min(sj, 1.0) * 4;
  const int i = std::min(int(t), 3);
  const double f = t - i;
  Rgb c;
  for (int k = 0; k < 3; ++k) c[k] = stops[i][k] * (1 - f) + stops[i + 1][k] * f;
  return c;
}

Rgb hex_color(const Hex_colors& colors, Hex_index h) {
  const double v = colors.values.at(h);
  if (colors.coloring == Render_coloring::quality) return quality_color(v);
  if (v < 0) return {0.86, 0.86, 0.84};  // not in any group shown
  const auto n = std::size(group_palette);
  const auto i = static_cast<std::size_t>(std::llround(std::abs(v))) % n;
  return group_palette[i];
}

std::vector<Face> scene(const Hex_mesh& mesh, const Hex_colors& colors, const Render_options& o) {
  if (!mesh.has_points()) throw std::invalid_argument("render: the mesh has no coordinates");
  if (colors.values.size() != mesh.hex_count()) throw std::invalid_argument("render: one colour value per hex needed");
  const auto& points = mesh.points();
  Vec lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const Hex& h : mesh.hexes())
    for (Vertex_id v : h)
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], points[v][k]), hi[k] = std::max(hi[k], points[v][k]);
  const Vec centre = scale(add(lo, hi), 0.5);
  const double az = o.azimuth_degrees * M_PI / 180, el = o.elevation_degrees * M_PI / 180;
  const Vec towards_viewer{std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
  const Vec right{-std::sin(az), std::cos(az), 0};
  const Vec up = cross(towards_viewer, right);
  // Light from the upper left, slightly in front.
  Vec light = add(add(scale(towards_viewer, 1.0), scale(up, 0.8)), scale(right, -0.5));
  light = scale(light, 1 / norm(light));

  std::vector<Face> faces;
  for (Hex_index h : mesh.hex_indices()) {
    std::array<Vec, 8> p;
    Vec c{0, 0, 0};
    for (int i = 0; i < 8; ++i) p[i] = points[mesh.hexes()[h][i]], c = add(c, scale(p[i], 0.125));
    const Vec rel = sub(c, centre);
    // The quarter facing the viewer is cut away over the whole height (the
    // middle layers with it), which opens two cut planes to the view.
    const double tol = 0.02 * norm(sub(hi, lo));
    if (o.view == Render_view::cutaway && rel[0] * towards_viewer[0] > -tol && rel[1] * towards_viewer[1] > -tol)
      continue;
    const Vec moved = o.view == Render_view::exploded ? add(centre, scale(rel, 1 + o.explode)) : c;
    for (Vec& q : p) q = add(moved, scale(sub(q, c), o.shrink));
    const Rgb base = hex_color(colors, h);
    for (const auto& f : reference_hex::faces) {
      // Newell's normal copes with non-planar faces.
      Vec n{0, 0, 0}, m{0, 0, 0};
      for (int i = 0; i < 4; ++i) {
        const Vec& a = p[f[i]];
        const Vec& b = p[f[(i + 1) % 4]];
        n = add(n, cross(a, b));
        m = add(m, scale(a, 0.25));
      }
      const double len = norm(n);
      const double shade = len > 0 ? 0.42 + 0.58 * std::abs(dot(n, light)) / len : 0.42;
      Face face;
      for (int i = 0; i < 4; ++i) {
        const Vec q = sub(p[f[i]], centre);
        face.corners[i] = {dot(q, right), dot(q, up)};
      }
      for (int k = 0; k < 3; ++k) face.fill[k] = std::min(1.0, base[k] * shade + 0.08);
      face.depth = dot(sub(m, centre), towards_viewer);
      faces.push_back(face);
    }
  }
  std::sort(faces.begin(), faces.end(), [](const Face& a, const Face& b) { return a.depth < b.depth; });

  // Fit the drawing into the image with a margin, y pointing down.
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const Face& f : faces)
    for (const Vec2& q : f.corners) x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), y0 = std::min(y0, q.y), y1 = std::max(y1, q.y);
  const double margin = 0.05 * std::min(o.width, o.height);
  const double top = o.title.empty() ? margin : margin + 24;
  const double s = std::min((o.width - 2 * margin) / std::max(x1 - x0, 1e-12), (o.height - margin - top) / std::max(y1 - y0, 1e-12));
  const double ox = (o.width - s * (x1 - x0)) / 2, oy = top + (o.height - margin - top - s * (y1 - y0)) / 2;
  for (Face& f : faces)
    for (Vec2& q : f.corners) q = {ox + s * (q.x - x0), oy + s * (y1 - q.y)};
  return faces;
}

std::string hex_rgb(const Rgb& c) {
  auto byte = [](double v) { return int(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
  return fmt::format("#{:02x}{:02x}{:02x}", byte(c[0]), byte(c[1]), byte(c[2]));
}

// Rasterising with painter's order on a supersampled canvas, reduced by box
// filtering for antialiased edges.
class Canvas {
 public:
  Canvas(int w, int h, int ss) : w_(w * ss), h_(h * ss), ss_(ss), rgb_(std::size_t(w_) * h_ * 3, 1.0f) {}

  void triangle(Vec2 a, Vec2 b, Vec2 c, const Rgb& color) {
    a = up(a), b = up(b), c = up(c);
    double area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (area == 0) return;
    if (area < 0) std::swap(b, c), area = -area;
    const int xa = std::max(0, int(std::floor(std::min({a.x, b.x, c.x}))));
    const int xb = std::min(w_ - 1, int(std::ceil(std::max({a.x, b.x, c.x}))));
    const int ya = std::max(0, int(std::floor(std::min({a.y, b.y, c.y}))));
    const int yb = std::min(h_ - 1, int(std::ceil(std::max({a.y, b.y, c.y}))));
    auto edge = [](Vec2 p, Vec2 q, double x, double y) { return (q.x - p.x) * (y - p.y) - (q.y - p.y) * (x - p.x); };
    for (int y = ya; y <= yb; ++y)
      for (int x = xa; x <= xb; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        if (edge(a, b, px, py) >= 0 && edge(b, c, px, py) >= 0 && edge(c, a, px, py) >= 0) {
          float* d = &rgb_[(std::size_t(y) * w_ + x) * 3];
          for (int k = 0; k < 3; ++k) d[k] = float(color[k]);
        }
      }
  }
  void quad(const std::array<Vec2, 4>& q, const Rgb& color) {
    triangle(q[0], q[1], q[2], color);
    triangle(q[0], q[2], q[3], color);
  }
  // A segment as a thin rectangle, width in output pixels.
  void line(Vec2 a, Vec2 b, double width, const Rgb& color) {
    const double dx = b.x - a.x, dy = b.y - a.y, len = std::hypot(dx, dy);
    if (len == 0) return;
    const double nx = -dy / len * width / 2, ny = dx / len * width / 2;
    const double ex = dx / len * width / 2, ey = dy / len * width / 2;  // square caps close the corners
    quad({Vec2{a.x + nx - ex, a.y + ny - ey}, Vec2{b.x + nx + ex, b.y + ny + ey}, Vec2{b.x - nx + ex, b.y - ny + ey},
          Vec2{a.x - nx - ex, a.y - ny - ey}},
         color);
  }
  Image reduce() const {
    Image img{w_ / ss_, h_ / ss_, {}};
    img.rgb.resize(std::size_t(img.width) * img.height * 3);
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x)
        for (int k = 0; k < 3; ++k) {
          double sum = 0;
          for (int j = 0; j < ss_; ++j)
            for (int i = 0; i < ss_; ++i) sum += rgb_[((std::size_t(y) * ss_ + j) * w_ + x * ss_ + i) * 3 + k];
          img.rgb[(std::size_t(y) * img.width + x) * 3 + k] = std::uint8_t(std::lround(255 * sum / (ss_ * ss_)));
        }
    return img;
  }

 private:
  Vec2 up(Vec2 p) const { return {p.x * ss_, p.y * ss_}; }
  int w_, h_, ss_;
  std::vector<float> rgb_;
};

constexpr Rgb outline{0.13, 0.13, 0.15};

std::string xml_escaped(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '&') out += "&amp;";
    else if (ch == '<') out += "&lt;";
    else if (ch == '>') out += "&gt;";
    else if (ch == '"') out += "&quot;";
    else out += ch;
  }
  return out;
}

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(std::uint8_t(v >> s));
}
void put_chunk(std::vector<std::uint8_t>& out, const char* type, const std::vector<std::uint8_t>& data) {
  put_u32(out, std::uint32_t(data.size()));
  const std::size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  const uLong crc = crc32(0L, out.data() + start, uInt(out.size() - start));
  put_u32(out, std::uint32_t(crc));
}

}  // namespace

std::string render_svg(const Hex_mesh& mesh, const Hex_colors& colors, const Render_options& options) {
  const std::vector<Face> faces = scene(mesh, colors, options);
  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n",
      options.width, options.height);
  if (!options.title.empty())
    svg += fmt::format("<text x=\"{}\" y=\"28\" font-family=\"sans-serif\" font-size=\"18\" text-anchor=\"middle\" "
                       "fill=\"#222\">{}</text>\n",
                       options.width / 2, xml_escaped(options.title));
  svg += "<g stroke=\"#212126\" stroke-width=\"0.9\" stroke-linejoin=\"round\">\n";
  for (const Face& f : faces) {
    svg += "<polygon points=\"";
    for (const Vec2& q : f.corners) svg += fmt::format("{:.2f},{:.2f} ", q.x, q.y);
    svg.back() = '"';
    svg += fmt::format(" fill=\"{}\"/>\n", hex_rgb(f.fill));
  }
  svg += "</g>\n</svg>\n";
  return svg;
}

Image render_image(const Hex_mesh& mesh, const Hex_colors& colors, const Render_options& options) {
  const std::vector<Face> faces = scene(mesh, colors, options);
  Canvas canvas(options.width, options.height, 3);
  const double width = std::max(0.6, std::min(options.width, options.height) / 900.0 * 1.1);
  for (const Face& f : faces) {
    canvas.quad(f.corners, f.fill);
    for (int i = 0; i < 4; ++i) canvas.line(f.corners[i], f.corners[(i + 1) % 4], width, outline);
  }
  return canvas.reduce();
}

std::vector<std::uint8_t> encode_png(const Image& image) {
  std::vector<std::uint8_t> out{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<std::uint8_t> header;
  put_u32(header, std::uint32_t(image.width));
  put_u32(header, std::uint32_t(image.height));
  header.insert(header.end(), {8, 2, 0, 0, 0});  // 8-bit RGB, deflate, no filter, no interlace
  put_chunk(out, "IHDR", header);
  // Each row starts with its filter type (0, none).
  std::vector<std::uint8_t> raw;
  const std::size_t row = std::size_t(image.width) * 3;
  raw.reserve((row + 1) * std::size_t(image.height));
  for (int y = 0; y < image.height; ++y) {
    raw.push_back(0);
    raw.insert(raw.end(), image.rgb.begin() + std::ptrdiff_t(y * row), image.rgb.begin() + std::ptrdiff_t((y + 1) * row));
  }
  uLongf size = compressBound(uLong(raw.size()));
  std::vector<std::uint8_t> packed(size);
  if (compress2(packed.data(), &size, raw.data(), uLong(raw.size()), 9) != Z_OK)
    throw std::runtime_error("encode_png: zlib failed");
  packed.resize(size);
  put_chunk(out, "IDAT", packed);
  put_chunk(out, "IEND", {});
  return out;
}

}  // namespace hexcomb::geometry

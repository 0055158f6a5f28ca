// parse_svg(): the closed outlines of an SVG drawing, through tinyxml2 (no
// DTD, no entity expansion, bounded nesting), in millimetres with y up.
#include <versor/error.h>
#include <versor/outline.h>

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <numbers>

#include "io/io_util.h"
#include "io/outline_util.h"

namespace versor {
namespace {

// x' = a x + c y + e, y' = b x + d y + f (SVG's matrix(a b c d e f)).
struct Affine2 {
  double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
  Vec2 operator()(Vec2 p) const { return {a * p.x + c * p.y + e, b * p.x + d * p.y + f}; }
  Affine2 operator*(const Affine2& o) const {  // this after o
    return {a * o.a + c * o.b, b * o.a + d * o.b,     a * o.c + c * o.d,
            b * o.c + d * o.d, a * o.e + c * o.f + e, b * o.e + d * o.f + f};
  }
  double scale() const { return std::sqrt(std::fabs(a * d - b * c)); }
};

constexpr std::size_t kMaxDepth = 200;

class Reader {
 public:
  Reader(const OutlineRead& o, const std::string& name) : name_(name), options_(o) {}

  std::vector<Polygon2> read(std::string_view text) {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
      fail(ErrorCode::Format, name_ + ": line " + std::to_string(doc.ErrorLineNum()) +
                                  ": not well-formed XML (" + doc.ErrorName() + ")");
    }
    const tinyxml2::XMLElement* root = doc.RootElement();
    if (!root || local(root->Name()) != "svg")
      fail(ErrorCode::Format, name_ + ": no <svg> root element");
    // User units to mm: the root's size over its viewBox; px (96 to the inch) without.
    constexpr double px = 25.4 / 96;
    double vb[4] = {0, 0, 0, 0};
    bool has_vb = false;
    if (const char* v = root->Attribute("viewBox")) {
      std::string_view s(v);
      has_vb = numbers(s, vb, 4) && vb[2] > 0 && vb[3] > 0;
      if (!has_vb) error(root, "viewBox must be four numbers with a positive width and height");
    }
    const double w = length(root, "width"), h = length(root, "height");
    double sx = px, sy = px;
    if (has_vb) {
      sx = w > 0 ? w / vb[2] : h > 0 ? h / vb[3] : px;
      sy = h > 0 ? h / vb[3] : sx;
      if (!(w > 0)) sx = sy;
    }
    // The page's bottom edge in user units, flipped to y = 0.
    const double bottom = has_vb ? vb[1] + vb[3] : h > 0 ? h / px : 0;
    const double left = has_vb ? vb[0] : 0;
    Affine2 page{sx, 0, 0, -sy, -left * sx, bottom * sy};
    walk(root, page, 0);
    return std::move(out_);
  }

 private:
  static std::string_view local(const char* tag) {
    std::string_view t(tag ? tag : "");
    const auto colon = t.find(':');
    return colon == std::string_view::npos ? t : t.substr(colon + 1);
  }

  [[noreturn]] void error(const tinyxml2::XMLElement* e, const std::string& what) const {
    fail(ErrorCode::Format, name_ + ": line " + std::to_string(e->GetLineNum()) + ": <" +
                                std::string(local(e->Name())) + ">: " + what);
  }

  // Skips separators (spaces, commas).
  static void skip(std::string_view& s) {
    while (!s.empty() && (std::isspace(static_cast<unsigned char>(s.front())) || s.front() == ','))
      s.remove_prefix(1);
  }
  static bool number(std::string_view& s, double& out) {
    skip(s);
    if (s.empty()) return false;
    const char* begin = s.data();
    if (*begin == '+') ++begin;
    const auto [end, ec] = std::from_chars(begin, s.data() + s.size(), out);
    if (ec != std::errc() || !std::isfinite(out) || std::fabs(out) > 1e9) return false;
    s.remove_prefix(static_cast<std::size_t>(end - s.data()));
    return true;
  }
  static bool numbers(std::string_view& s, double* out, int n) {
    for (int i = 0; i < n; ++i)
      if (!number(s, out[i])) return false;
    return true;
  }
  // An arc flag: one '0' or '1', separators optional.
  static bool flag(std::string_view& s, bool& out) {
    skip(s);
    if (s.empty() || (s.front() != '0' && s.front() != '1')) return false;
    out = s.front() == '1';
    s.remove_prefix(1);
    return true;
  }

  // A length attribute in mm (px, mm, cm, in, pt, pc; none: px); 0 when absent or a %.
  double length(const tinyxml2::XMLElement* e, const char* attr) const {
    const char* v = e->Attribute(attr);
    if (!v) return 0;
    std::string_view s(v);
    double x = 0;
    if (!number(s, x)) error(e, std::string(attr) + " is not a length: " + io_detail::quote(v));
    skip(s);
    const std::string unit(s);
    if (unit == "%") return 0;
    const double k = unit.empty() || unit == "px" ? 25.4 / 96
                     : unit == "mm"               ? 1
                     : unit == "cm"               ? 10
                     : unit == "in"               ? 25.4
                     : unit == "pt"               ? 25.4 / 72
                     : unit == "pc"               ? 25.4 / 6
                                                  : -1;
    if (k < 0) error(e, std::string(attr) + " has an unknown unit " + io_detail::quote(unit));
    return x * k;
  }
  double attr(const tinyxml2::XMLElement* e, const char* name, double fallback = 0) const {
    const char* v = e->Attribute(name);
    if (!v) return fallback;
    std::string_view s(v);
    double x = 0;
    if (!number(s, x)) error(e, std::string(name) + " is not a number: " + io_detail::quote(v));
    return x;
  }

  Affine2 transform(const tinyxml2::XMLElement* e) const {
    Affine2 m;
    const char* v = e->Attribute("transform");
    if (!v) return m;
    std::string_view s(v);
    for (skip(s); !s.empty(); skip(s)) {
      std::size_t n = 0;
      while (n < s.size() && std::isalpha(static_cast<unsigned char>(s[n]))) ++n;
      const std::string op(s.substr(0, n));
      s.remove_prefix(n);
      skip(s);
      if (s.empty() || s.front() != '(') error(e, "bad transform " + io_detail::quote(v));
      s.remove_prefix(1);
      double a[6] = {0, 0, 0, 0, 0, 0};
      int count = 0;
      for (skip(s); !s.empty() && s.front() != ')' && count < 6; skip(s)) {
        if (!number(s, a[count++])) error(e, "bad transform " + io_detail::quote(v));
      }
      skip(s);
      if (s.empty() || s.front() != ')') error(e, "bad transform " + io_detail::quote(v));
      s.remove_prefix(1);
      const double rad = a[0] * std::numbers::pi / 180;
      Affine2 t;
      if (op == "matrix" && count == 6) {
        t = {a[0], a[1], a[2], a[3], a[4], a[5]};
      } else if (op == "translate" && (count == 1 || count == 2)) {
        t = {1, 0, 0, 1, a[0], count == 2 ? a[1] : 0};
      } else if (op == "scale" && (count == 1 || count == 2)) {
        t = {a[0], 0, 0, count == 2 ? a[1] : a[0], 0, 0};
      } else if (op == "rotate" && (count == 1 || count == 3)) {
        const Affine2 r{std::cos(rad), std::sin(rad), -std::sin(rad), std::cos(rad), 0, 0};
        t = count == 3 ? Affine2{1, 0, 0, 1, a[1], a[2]} * r * Affine2{1, 0, 0, 1, -a[1], -a[2]}
                       : r;
      } else if (op == "skewX" && count == 1) {
        t = {1, 0, std::tan(rad), 1, 0, 0};
      } else if (op == "skewY" && count == 1) {
        t = {1, std::tan(rad), 0, 1, 0, 0};
      } else {
        error(e, "bad transform " + io_detail::quote(v));
      }
      m = m * t;
    }
    return m;
  }

  void walk(const tinyxml2::XMLElement* e, const Affine2& parent, std::size_t depth) {
    if (depth > kMaxDepth) error(e, "nested deeper than 200 elements");
    const std::string_view tag = local(e->Name());
    static const char* skipped[] = {"defs",     "clipPath", "mask", "symbol", "marker", "pattern",
                                    "metadata", "title",    "desc", "style",  "text",   "image"};
    for (const char* s : skipped)
      if (tag == s) return;
    const Affine2 m = depth == 0 ? parent : parent * transform(e);
    if (tag == "rect") {
      const double x = attr(e, "x"), y = attr(e, "y"), w = attr(e, "width"), h = attr(e, "height");
      double rx = attr(e, "rx", -1), ry = attr(e, "ry", -1);
      if (rx < 0) rx = std::max(ry, 0.0);
      if (ry < 0) ry = rx;
      rx = std::min(rx, w / 2);
      ry = std::min(ry, h / 2);
      if (w > 0 && h > 0) {
        std::vector<Vec2> pts;
        if (rx > 0 && ry > 0) {
          const Vec2 corners[4] = {{x + w - rx, y + ry},
                                   {x + w - rx, y + h - ry},
                                   {x + rx, y + h - ry},
                                   {x + rx, y + ry}};
          for (int k = 0; k < 4; ++k) {
            const auto a =
                ellipse_points({corners[k].x, corners[k].y}, rx, ry, -90 + 90 * k, 90 * k, m);
            pts.insert(pts.end(), a.begin(), a.end());
          }
        } else {
          for (Vec2 p : {Vec2{x, y}, Vec2{x + w, y}, Vec2{x + w, y + h}, Vec2{x, y + h}})
            pts.push_back(m(p));
        }
        shape({std::move(pts)}, e);
      }
    } else if (tag == "circle" || tag == "ellipse") {
      const double cx = attr(e, "cx"), cy = attr(e, "cy");
      const double rx = tag == "circle" ? attr(e, "r") : attr(e, "rx");
      const double ry = tag == "circle" ? rx : attr(e, "ry");
      if (rx > 0 && ry > 0) {
        auto pts = ellipse_points({cx, cy}, rx, ry, 0, 360, m);
        pts.pop_back();
        shape({std::move(pts)}, e);
      }
    } else if (tag == "polygon" || tag == "polyline") {
      const char* v = e->Attribute("points");
      std::string_view s(v ? v : "");
      std::vector<Vec2> pts;
      double xy[2];
      for (skip(s); !s.empty(); skip(s)) {
        if (!numbers(s, xy, 2)) error(e, "points must be pairs of numbers");
        pts.push_back(m({xy[0], xy[1]}));
        budget(1);
      }
      shape({std::move(pts)}, e);
    } else if (tag == "path") {
      const char* d = e->Attribute("d");
      if (d) shape(path(e, d, m), e);
    }
    for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
      walk(c, m, depth + 1);
  }

  void budget(std::size_t n) {
    points_ += n;
    if (points_ > outline_detail::kMaxOutlinePoints)
      fail(ErrorCode::Limit, name_ + ": more than 20 million outline points");
  }

  // One element's rings (even-odd among themselves), an operand of the union.
  void shape(std::vector<std::vector<Vec2>> rings, const tinyxml2::XMLElement* e) {
    outline_detail::Rings r(name_, options_.resolution);
    for (auto& ring : rings) r.ring(std::move(ring), static_cast<std::size_t>(e->GetLineNum()));
    Polygon2 p = r.finish();
    if (!p.rings.empty()) out_.push_back(std::move(p));
  }
  int segments_for(double r_mm, double sweep_deg) const {
    const int around = circle_segments(std::max(r_mm, 1e-9), options_.resolution);
    return std::max(1, static_cast<int>(std::ceil(around * std::fabs(sweep_deg) / 360 - 1e-9)));
  }

  // Points of the ellipse arc from a0 to a1 degrees (user units), mapped.
  std::vector<Vec2> ellipse_points(Vec2 c, double rx, double ry, double a0, double a1,
                                   const Affine2& m, double phi = 0) {
    const int n = segments_for(std::max(rx, ry) * m.scale(), a1 - a0);
    budget(static_cast<std::size_t>(n) + 1);
    std::vector<Vec2> out;
    const double cp = std::cos(phi), sp = std::sin(phi);
    for (int i = 0; i <= n; ++i) {
      const double a = (a0 + (a1 - a0) * i / n) * std::numbers::pi / 180;
      const double x = rx * std::cos(a), y = ry * std::sin(a);
      out.push_back(m({c.x + cp * x - sp * y, c.y + sp * x + cp * y}));
    }
    return out;
  }

  // Segments of a Bézier whose control polygon is `len` mm long: those of the
  // circle whose half is that long, halved (a curve rarely turns further).
  int bezier_segments(double len) const {
    return std::max(1, segments_for(len / std::numbers::pi, 180));
  }

  std::vector<std::vector<Vec2>> path(const tinyxml2::XMLElement* e, const char* d,
                                      const Affine2& m) {
    std::vector<std::vector<Vec2>> rings;
    std::vector<Vec2> cur;  // in user units; mapped at the end
    std::string_view s(d);
    Vec2 pen, start, last_ctrl;
    char last = 0;
    auto finish = [&] {
      if (cur.size() >= 3) {
        std::vector<Vec2> mapped;
        mapped.reserve(cur.size());
        for (Vec2 p : cur) mapped.push_back(m(p));
        rings.push_back(std::move(mapped));
      }
      cur.clear();
    };
    auto add = [&](Vec2 p) {
      budget(1);
      if (cur.empty()) cur.push_back(pen);
      cur.push_back(p);
      pen = p;
    };
    char cmd = 0;
    for (skip(s); !s.empty(); skip(s)) {
      if (std::isalpha(static_cast<unsigned char>(s.front()))) {
        cmd = s.front();
        s.remove_prefix(1);
        if (cmd == 'Z' || cmd == 'z') {
          pen = start;
          finish();
          last = cmd;
          continue;
        }
      } else if (cmd == 0 || cmd == 'Z' || cmd == 'z') {
        error(e, "path data must start with a command: " + io_detail::quote(d));
      }
      const bool rel = std::islower(static_cast<unsigned char>(cmd)) != 0;
      const Vec2 base = rel ? pen : Vec2{};
      auto pt = [&](const double* v) { return Vec2{base.x + v[0], base.y + v[1]}; };
      double v[7];
      auto need = [&](int n) {
        if (!numbers(s, v, n)) error(e, "bad path data near " + io_detail::quote(s));
      };
      const double k = m.scale();
      switch (std::toupper(static_cast<unsigned char>(cmd))) {
        case 'M':
          need(2);
          finish();
          pen = start = pt(v);
          cmd = rel ? 'l' : 'L';  // further pairs are lines
          break;
        case 'L':
          need(2);
          add(pt(v));
          break;
        case 'H':
          need(1);
          add({rel ? pen.x + v[0] : v[0], pen.y});
          break;
        case 'V':
          need(1);
          add({pen.x, rel ? pen.y + v[0] : v[0]});
          break;
        case 'C':
        case 'S': {
          Vec2 c1, c2, to;
          if (std::toupper(static_cast<unsigned char>(cmd)) == 'C') {
            need(6);
            c1 = pt(v), c2 = pt(v + 2), to = pt(v + 4);
          } else {
            need(4);
            const bool smooth = std::strchr("CcSs", last) != nullptr;
            c1 = smooth ? Vec2{2 * pen.x - last_ctrl.x, 2 * pen.y - last_ctrl.y} : pen;
            c2 = pt(v), to = pt(v + 2);
          }
          const Vec2 p0 = pen;
          const double len = (dist(p0, c1) + dist(c1, c2) + dist(c2, to)) * k;
          const int n = bezier_segments(len);
          for (int i = 1; i <= n; ++i) {
            const double t = static_cast<double>(i) / n, u = 1 - t;
            add({u * u * u * p0.x + 3 * u * u * t * c1.x + 3 * u * t * t * c2.x + t * t * t * to.x,
                 u * u * u * p0.y + 3 * u * u * t * c1.y + 3 * u * t * t * c2.y +
                     t * t * t * to.y});
          }
          last_ctrl = c2;
          break;
        }
        case 'Q':
        case 'T': {
          Vec2 c, to;
          if (std::toupper(static_cast<unsigned char>(cmd)) == 'Q') {
            need(4);
            c = pt(v), to = pt(v + 2);
          } else {
            need(2);
            const bool smooth = std::strchr("QqTt", last) != nullptr;
            c = smooth ? Vec2{2 * pen.x - last_ctrl.x, 2 * pen.y - last_ctrl.y} : pen;
            to = pt(v);
          }
          const Vec2 p0 = pen;
          const int n = bezier_segments((dist(p0, c) + dist(c, to)) * k);
          for (int i = 1; i <= n; ++i) {
            const double t = static_cast<double>(i) / n, u = 1 - t;
            add({u * u * p0.x + 2 * u * t * c.x + t * t * to.x,
                 u * u * p0.y + 2 * u * t * c.y + t * t * to.y});
          }
          last_ctrl = c;
          break;
        }
        case 'A': {
          need(3);
          bool large = false, sweep = false;
          if (!flag(s, large) || !flag(s, sweep)) error(e, "bad arc flags in path data");
          double xy[2];
          if (!numbers(s, xy, 2)) error(e, "bad path data near " + io_detail::quote(s));
          arc(pen, std::fabs(v[0]), std::fabs(v[1]), v[2], large, sweep, pt(xy), m, add);
          break;
        }
        default:
          error(e, std::string("unknown path command '") + cmd + "'");
      }
      last = cmd;
    }
    finish();
    return rings;
  }

  static double dist(Vec2 a, Vec2 b) { return std::hypot(b.x - a.x, b.y - a.y); }

  // SVG's endpoint arc, through its centre form (SVG 1.1, F.6.5 and F.6.6).
  template <class Add>
  void arc(Vec2 from, double rx, double ry, double phi_deg, bool large, bool sweep, Vec2 to,
           const Affine2& m, Add& add) {
    if (rx == 0 || ry == 0 || from == to) {
      add(to);
      return;
    }
    const double phi = phi_deg * std::numbers::pi / 180, cp = std::cos(phi), sp = std::sin(phi);
    const double dx = (from.x - to.x) / 2, dy = (from.y - to.y) / 2;
    const double x1 = cp * dx + sp * dy, y1 = -sp * dx + cp * dy;
    const double lambda = x1 * x1 / (rx * rx) + y1 * y1 / (ry * ry);
    if (lambda > 1) {
      rx *= std::sqrt(lambda);
      ry *= std::sqrt(lambda);
    }
    const double num = rx * rx * ry * ry - rx * rx * y1 * y1 - ry * ry * x1 * x1;
    const double den = rx * rx * y1 * y1 + ry * ry * x1 * x1;
    double co = den > 0 ? std::sqrt(std::max(0.0, num / den)) : 0;
    if (large == sweep) co = -co;
    const double cx1 = co * rx * y1 / ry, cy1 = -co * ry * x1 / rx;
    const Vec2 c{cp * cx1 - sp * cy1 + (from.x + to.x) / 2,
                 sp * cx1 + cp * cy1 + (from.y + to.y) / 2};
    auto angle = [](double ux, double uy, double vx, double vy) {
      return std::atan2(ux * vy - uy * vx, ux * vx + uy * vy);
    };
    const double t1 = angle(1, 0, (x1 - cx1) / rx, (y1 - cy1) / ry);
    double dt = angle((x1 - cx1) / rx, (y1 - cy1) / ry, (-x1 - cx1) / rx, (-y1 - cy1) / ry);
    if (!sweep && dt > 0) dt -= 2 * std::numbers::pi;
    if (sweep && dt < 0) dt += 2 * std::numbers::pi;
    const int n = segments_for(std::max(rx, ry) * m.scale(), dt * 180 / std::numbers::pi);
    for (int i = 1; i < n; ++i) {
      const double t = t1 + dt * i / n;
      const double x = rx * std::cos(t), y = ry * std::sin(t);
      add({c.x + cp * x - sp * y, c.y + sp * x + cp * y});
    }
    add(to);
  }
  std::string name_;
  OutlineRead options_;
  std::vector<Polygon2> out_;
  std::size_t points_ = 0;
};

}  // namespace

std::vector<Polygon2> parse_svg(std::string_view text, const OutlineRead& options,
                                const std::string& name) {
  return Reader(options, name).read(text);
}

}  // namespace versor

// text_outlines(): fontconfig chooses the font, HarfBuzz shapes the text,
// FreeType gives each glyph's outline in font units, flattened here.
#include <versor/error.h>
#include <versor/text.h>

#include <fontconfig/fontconfig.h>
#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H
#include <hb-ft.h>
#include <hb.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <memory>
#include <mutex>
#include <set>

namespace versor {
namespace {

// fontconfig's configuration and FreeType's faces are shared state: one
// text at a time (versor test runs scripts on several threads).
std::mutex& font_mutex() {
  static std::mutex m;
  return m;
}

FcConfig* font_config() {
  static FcConfig* config = FcInitLoadConfigAndFonts();
  if (!config) fail(ErrorCode::Io, "text: fontconfig could not load its configuration");
  return config;
}

// The most points one text may have: past it, an error rather than a hang.
constexpr std::size_t kMaxTextPoints = 5'000'000;
constexpr std::size_t kMaxTextBytes = 100'000;

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string family_of(FcPattern* p, int index) {
  FcChar8* s = nullptr;
  if (FcPatternGetString(p, FC_FAMILY, index, &s) != FcResultMatch || !s) return {};
  return reinterpret_cast<const char*>(s);
}

struct PatternFree {
  void operator()(FcPattern* p) const { FcPatternDestroy(p); }
};
using Pattern = std::unique_ptr<FcPattern, PatternFree>;

struct Chosen {
  std::string file;
  int index = 0;
  std::string family;
};

// The font fontconfig matches to `request`. A family asked for by name must
// be the one found: fontconfig always finds some font, and silently drawing
// another one would surprise; generic names (sans-serif, serif, monospace)
// take what fontconfig says.
Chosen choose_font(const std::string& request) {
  const std::string asked = request.empty() ? "Liberation Sans" : request;
  Pattern pattern(FcNameParse(reinterpret_cast<const FcChar8*>(asked.c_str())));
  if (!pattern) {
    fail(ErrorCode::InvalidArgument, "text: cannot read the font name '" + asked +
                                         "' (fontconfig's form: \"Liberation Sans:style=Bold\")");
  }
  const std::string wanted = family_of(pattern.get(), 0);
  FcConfigSubstitute(font_config(), pattern.get(), FcMatchPattern);
  FcDefaultSubstitute(pattern.get());
  FcResult result = FcResultNoMatch;
  Pattern match(FcFontMatch(font_config(), pattern.get(), &result));
  if (!match)
    fail(ErrorCode::Io, "text: fontconfig finds no fonts at all (install fonts-liberation)");
  Chosen c;
  FcChar8* file = nullptr;
  if (FcPatternGetString(match.get(), FC_FILE, 0, &file) != FcResultMatch || !file)
    fail(ErrorCode::Io, "text: fontconfig matched '" + asked + "' to a font without a file");
  c.file = reinterpret_cast<const char*>(file);
  FcPatternGetInteger(match.get(), FC_INDEX, 0, &c.index);
  c.family = family_of(match.get(), 0);
  static const std::set<std::string> generic = {"sans-serif", "sans", "serif",
                                                "monospace",  "mono", "system-ui"};
  if (request.empty() || wanted.empty() || generic.contains(lower(wanted))) return c;
  for (int i = 0;; ++i) {
    const std::string f = family_of(match.get(), i);
    if (f.empty()) break;
    if (lower(f) == lower(wanted)) return c;
  }
  fail(ErrorCode::InvalidArgument,
       "text: font '" + wanted + "' not found (fontconfig would fall back to '" + c.family +
           "'; font_list() gives the families installed, or install the font)");
}

hb_script_t script_from(const std::string& name) {
  static const std::pair<const char*, const char*> names[] = {
      {"latin", "Latn"},    {"arabic", "Arab"}, {"hebrew", "Hebr"},     {"greek", "Grek"},
      {"cyrillic", "Cyrl"}, {"han", "Hani"},    {"devanagari", "Deva"}, {"thai", "Thai"}};
  std::string tag = name;
  for (const auto& [full, four] : names)
    if (lower(name) == full) tag = four;
  const hb_script_t s = hb_script_from_string(tag.c_str(), static_cast<int>(tag.size()));
  if (s == HB_SCRIPT_INVALID || s == HB_SCRIPT_UNKNOWN)
    fail(ErrorCode::InvalidArgument,
         "text: unknown script '" + name + "' (e.g. \"latin\", \"arab\")");
  return s;
}

hb_direction_t direction_from(const std::string& d) {
  if (d == "ltr") return HB_DIRECTION_LTR;
  if (d == "rtl") return HB_DIRECTION_RTL;
  if (d == "ttb") return HB_DIRECTION_TTB;
  if (d == "btt") return HB_DIRECTION_BTT;
  fail(ErrorCode::InvalidArgument,
       "text: direction must be \"ltr\", \"rtl\", \"ttb\" or \"btt\", got \"" + d + "\"");
}

// Collects one glyph's contours as rings, flattening its curves.
struct Flattener {
  double unit = 1;  // mm per font unit
  Vec2 origin;      // the glyph's origin, mm
  int fixed = 0;    // segments per curve (fn/fa/fs), or 0: by tol
  double tol = 0;   // mm
  std::size_t* budget = nullptr;
  Polygon2 out;

  Vec2 at(const FT_Vector* v) const {
    return {origin.x + unit * static_cast<double>(v->x),
            origin.y + unit * static_cast<double>(v->y)};
  }
  void add(Vec2 p) {
    auto& ring = out.rings.back();
    if (!ring.empty() && ring.back() == p) return;
    if (++*budget > kMaxTextPoints)
      fail(ErrorCode::InvalidArgument,
           "text: more than 5 million outline points (lower fn or raise tol)");
    ring.push_back(p);
  }
  Vec2 last() const { return out.rings.back().back(); }
  int segments(double bend, double factor) const {
    if (fixed > 0) return fixed;
    // Chord error of n uniform steps is at most factor·bend / n².
    const double n = std::ceil(std::sqrt(factor * bend / tol));
    return static_cast<int>(std::clamp(n, 1.0, 1000.0));
  }
};

double length(Vec2 v) {
  return std::hypot(v.x, v.y);
}

Vec2 lerp(Vec2 a, Vec2 b, double t) {
  return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t};
}

int move_to(const FT_Vector* to, void* user) {
  auto& f = *static_cast<Flattener*>(user);
  f.out.rings.emplace_back();
  f.add(f.at(to));
  return 0;
}

int line_to(const FT_Vector* to, void* user) {
  auto& f = *static_cast<Flattener*>(user);
  f.add(f.at(to));
  return 0;
}

int conic_to(const FT_Vector* control, const FT_Vector* to, void* user) {
  auto& f = *static_cast<Flattener*>(user);
  const Vec2 p0 = f.last(), p1 = f.at(control), p2 = f.at(to);
  const int n = f.segments(length(p0 - 2 * p1 + p2), 0.25);
  for (int i = 1; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    f.add(lerp(lerp(p0, p1, t), lerp(p1, p2, t), t));
  }
  return 0;
}

int cubic_to(const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* user) {
  auto& f = *static_cast<Flattener*>(user);
  const Vec2 p0 = f.last(), p1 = f.at(c1), p2 = f.at(c2), p3 = f.at(to);
  const double bend = std::max(length(p0 - 2 * p1 + p2), length(p1 - 2 * p2 + p3));
  const int n = f.segments(bend, 0.75);
  for (int i = 1; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    const Vec2 a = lerp(p0, p1, t), b = lerp(p1, p2, t), c = lerp(p2, p3, t);
    f.add(lerp(lerp(a, b, t), lerp(b, c, t), t));
  }
  return 0;
}

struct FreeType {
  FT_Library lib = nullptr;
  FT_Face face = nullptr;
  hb_font_t* font = nullptr;
  hb_buffer_t* buffer = nullptr;
  ~FreeType() {
    if (buffer) hb_buffer_destroy(buffer);
    if (font) hb_font_destroy(font);
    if (face) FT_Done_Face(face);
    if (lib) FT_Done_FreeType(lib);
  }
};

// Closed rings with at least 3 points and some area.
void close_rings(Polygon2& p) {
  for (auto& ring : p.rings)
    if (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
  std::erase_if(p.rings,
                [](const std::vector<Vec2>& r) { return r.size() < 3 || signed_area(r) == 0; });
}

}  // namespace

TextOutlines text_outlines(const TextLayout& t) {
  if (!std::isfinite(t.size) || !(t.size > 0))
    fail(ErrorCode::InvalidArgument, "text: size must be positive, got " + format_number(t.size));
  if (!std::isfinite(t.spacing) || !(t.spacing > 0))
    fail(ErrorCode::InvalidArgument,
         "text: spacing must be positive, got " + format_number(t.spacing));
  if (t.text.size() > kMaxTextBytes)
    fail(ErrorCode::InvalidArgument, "text: longer than 100000 bytes");
  static const std::set<std::string> haligns = {"left", "center", "right"};
  static const std::set<std::string> valigns = {"baseline", "top", "center", "bottom"};
  if (!haligns.contains(t.halign)) {
    fail(ErrorCode::InvalidArgument,
         "text: halign must be \"left\", \"center\" or \"right\", got \"" + t.halign + "\"");
  }
  if (!valigns.contains(t.valign)) {
    fail(ErrorCode::InvalidArgument,
         "text: valign must be \"baseline\", \"top\", \"center\" or \"bottom\", got \"" + t.valign +
             "\"");
  }
  // No direction: HarfBuzz takes it from the script (Hebrew and Arabic right to left).
  const hb_direction_t asked =
      t.direction.empty() ? HB_DIRECTION_INVALID : direction_from(t.direction);
  const int around = circle_segments(t.size, t.resolution);  // validates fn/fa/fs/tol
  const bool by_tol = t.resolution.fn <= 0 && t.resolution.tol > 0;

  const std::lock_guard lock(font_mutex());
  const Chosen chosen = choose_font(t.font);
  FreeType ft;
  if (FT_Init_FreeType(&ft.lib) != 0) fail(ErrorCode::Io, "text: FreeType failed to start");
  if (FT_New_Face(ft.lib, chosen.file.c_str(), chosen.index, &ft.face) != 0 ||
      !(ft.face->face_flags & FT_FACE_FLAG_SCALABLE) || ft.face->units_per_EM == 0) {
    fail(ErrorCode::Io, "text: cannot read the font file " + chosen.file + " (for '" +
                            chosen.family + "') as a scalable font");
  }
  const int upem = ft.face->units_per_EM;
  hb_face_t* hb_face = hb_ft_face_create_referenced(ft.face);
  ft.font = hb_font_create(hb_face);
  hb_face_destroy(hb_face);
  hb_font_set_scale(ft.font, upem, upem);
  ft.buffer = hb_buffer_create();
  hb_buffer_add_utf8(ft.buffer, t.text.data(), static_cast<int>(t.text.size()), 0,
                     static_cast<int>(t.text.size()));
  if (asked != HB_DIRECTION_INVALID) hb_buffer_set_direction(ft.buffer, asked);
  if (!t.script.empty()) hb_buffer_set_script(ft.buffer, script_from(t.script));
  hb_buffer_set_language(ft.buffer, hb_language_from_string(t.language.c_str(), -1));
  hb_buffer_guess_segment_properties(ft.buffer);
  const hb_direction_t direction = hb_buffer_get_direction(ft.buffer);
  hb_shape(ft.font, ft.buffer, nullptr, 0);

  unsigned count = 0;
  const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(ft.buffer, &count);
  const hb_glyph_position_t* pos = hb_buffer_get_glyph_positions(ft.buffer, &count);
  const double unit = t.size / 0.72 / upem;  // mm per font unit

  FT_Outline_Funcs funcs{};
  funcs.move_to = move_to;
  funcs.line_to = line_to;
  funcs.conic_to = conic_to;
  funcs.cubic_to = cubic_to;

  TextOutlines out;
  out.font_file = chosen.file;
  out.family = chosen.family;
  std::size_t points = 0;
  double pen_x = 0, pen_y = 0;
  for (unsigned i = 0; i < count; ++i) {
    if (FT_Load_Glyph(ft.face, info[i].codepoint,
                      FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP) != 0) {
      fail(ErrorCode::Io, "text: the font " + chosen.file + " has a glyph FreeType cannot load");
    }
    Flattener f;
    f.unit = unit;
    f.origin = {(pen_x + pos[i].x_offset) * unit, (pen_y + pos[i].y_offset) * unit};
    f.fixed = by_tol ? 0 : std::max(1, static_cast<int>(std::ceil(around / 8.0)));
    f.tol = t.resolution.tol;
    f.budget = &points;
    if (ft.face->glyph->format == FT_GLYPH_FORMAT_OUTLINE) {
      if (FT_Outline_Decompose(&ft.face->glyph->outline, &funcs, &f) != 0)
        fail(ErrorCode::Io,
             "text: the font " + chosen.file + " has a glyph outline FreeType cannot read");
      close_rings(f.out);
      if (!f.out.rings.empty()) out.glyphs.push_back(std::move(f.out));
    }
    pen_x += pos[i].x_advance * t.spacing;
    pen_y += pos[i].y_advance * t.spacing;
  }

  // Alignment: along the line by the advance, across it by the outlines.
  Box2 ink;
  for (const Polygon2& g : out.glyphs) {
    const Box2 b = bounds(g);
    if (b.empty) continue;
    if (ink.empty) {
      ink = b;
    } else {
      ink.min = {std::min(ink.min.x, b.min.x), std::min(ink.min.y, b.min.y)};
      ink.max = {std::max(ink.max.x, b.max.x), std::max(ink.max.y, b.max.y)};
    }
  }
  const bool vertical = HB_DIRECTION_IS_VERTICAL(direction);
  Vec2 shift;
  const double advance_x = pen_x * unit, advance_y = pen_y * unit;
  if (!vertical) {
    shift.x = t.halign == "center" ? -advance_x / 2 : t.halign == "right" ? -advance_x : 0;
    if (!ink.empty) {
      shift.y = t.valign == "top"      ? -ink.max.y
                : t.valign == "center" ? -(ink.min.y + ink.max.y) / 2
                : t.valign == "bottom" ? -ink.min.y
                                       : 0;
    }
  } else {
    if (!ink.empty) {
      shift.x = t.halign == "center"  ? -(ink.min.x + ink.max.x) / 2
                : t.halign == "right" ? -ink.max.x
                : t.halign == "left"  ? -ink.min.x
                                      : 0;
    }
    // advance_y is negative going down (ttb): top puts the first glyph's top at 0.
    shift.y = t.valign == "center" ? -advance_y / 2 : t.valign == "bottom" ? -advance_y : 0;
  }
  for (Polygon2& g : out.glyphs)
    for (auto& ring : g.rings)
      for (Vec2& p : ring) p = {p.x + shift.x, p.y + shift.y};
  return out;
}

std::vector<std::string> font_families() {
  const std::lock_guard lock(font_mutex());
  std::set<std::string> names;
  Pattern pattern(FcPatternCreate());
  FcObjectSet* fields = FcObjectSetBuild(FC_FAMILY, nullptr);
  FcFontSet* fonts = FcFontList(font_config(), pattern.get(), fields);
  FcObjectSetDestroy(fields);
  if (fonts) {
    for (int i = 0; i < fonts->nfont; ++i) {
      for (int k = 0;; ++k) {
        const std::string f = family_of(fonts->fonts[i], k);
        if (f.empty()) break;
        names.insert(f);
      }
    }
    FcFontSetDestroy(fonts);
  }
  return {names.begin(), names.end()};
}

}  // namespace versor

// 3MF: the package written with libzip (the model XML by Versor, so the
// coordinates keep every digit), read back through lib3mf. The only
// translation unit that sees lib3mf's or libzip's headers.
#include <versor/error.h>
#include <versor/io.h>

#include <Model/COM/NMR_DLLInterfaces.h>
#include <zip.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "io/io_util.h"

namespace versor {
namespace {

// ---- writing ----------------------------------------------------------------------

constexpr const char* kContentTypes =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    "<Types xmlns=\"http://schemas.openxmlformats.org/package/2006/content-types\">"
    "<Default Extension=\"rels\" "
    "ContentType=\"application/vnd.openxmlformats-package.relationships+xml\"/>"
    "<Default Extension=\"model\" "
    "ContentType=\"application/vnd.ms-package.3dmanufacturing-3dmodel+xml\"/>"
    "</Types>\n";

constexpr const char* kRelationships =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    "<Relationships xmlns=\"http://schemas.openxmlformats.org/package/2006/relationships\">"
    "<Relationship Target=\"/3D/3dmodel.model\" Id=\"rel0\" "
    "Type=\"http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel\"/>"
    "</Relationships>\n";

std::string model_xml(const std::vector<Part>& parts) {
  std::string x;
  x += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += "<model unit=\"millimeter\" xml:lang=\"en-US\" "
       "xmlns=\"http://schemas.microsoft.com/3dmanufacturing/core/2015/02\">\n";
  x += " <metadata name=\"Application\">Versor</metadata>\n";
  x += " <resources>\n";
  // Resource ids: 1 for the material group (when any part is coloured),
  // then the objects in order.
  const bool coloured =
      std::any_of(parts.begin(), parts.end(), [](const Part& p) { return p.color.has_value(); });
  std::vector<std::size_t> material(parts.size(), 0);
  if (coloured) {
    x += "  <basematerials id=\"1\">\n";
    std::size_t next = 0;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      if (!parts[i].color) continue;
      material[i] = next++;
      const std::string name =
          parts[i].name.empty() ? "part " + std::to_string(i + 1) : parts[i].name;
      x += "   <base name=\"" + xml_escaped(name) + "\" displaycolor=\"" +
           to_hex(*parts[i].color, {.upper = true, .alpha = true}) + "\"/>\n";
    }
    x += "  </basematerials>\n";
  }
  const std::size_t first_object = coloured ? 2 : 1;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const Part& p = parts[i];
    x += "  <object id=\"" + std::to_string(first_object + i) + "\" type=\"model\"";
    if (!p.name.empty()) x += " name=\"" + xml_escaped(p.name) + "\"";
    if (p.color) x += " pid=\"1\" pindex=\"" + std::to_string(material[i]) + "\"";
    x += ">\n   <mesh>\n    <vertices>\n";
    for (const Vec3& v : p.mesh.vertices) {
      x += "     <vertex x=\"";
      io_detail::append_exact(x, v.x);
      x += "\" y=\"";
      io_detail::append_exact(x, v.y);
      x += "\" z=\"";
      io_detail::append_exact(x, v.z);
      x += "\"/>\n";
    }
    x += "    </vertices>\n    <triangles>\n";
    for (const Triangle& t : p.mesh.triangles) {
      x += "     <triangle v1=\"";
      io_detail::append_integer(x, t[0]);
      x += "\" v2=\"";
      io_detail::append_integer(x, t[1]);
      x += "\" v3=\"";
      io_detail::append_integer(x, t[2]);
      x += "\"/>\n";
    }
    x += "    </triangles>\n   </mesh>\n  </object>\n";
  }
  x += " </resources>\n <build>\n";
  for (std::size_t i = 0; i < parts.size(); ++i) {
    x += "  <item objectid=\"" + std::to_string(first_object + i) + "\"/>\n";
  }
  x += " </build>\n</model>\n";
  return x;
}

[[noreturn]] void zip_failure(const std::string& what, zip_error_t* error) {
  const std::string message = what + ": " + zip_error_strerror(error);
  zip_error_fini(error);
  fail(ErrorCode::Io, "writing 3MF: " + message);
}

// The package as zip bytes, made in memory by libzip: entries deflated,
// dated at the zip epoch so the bytes depend on nothing but the parts.
std::string package(const std::vector<std::pair<const char*, std::string>>& entries) {
  zip_error_t error;
  zip_error_init(&error);
  zip_source_t* buffer = zip_source_buffer_create(nullptr, 0, 0, &error);
  if (!buffer) zip_failure("cannot make a buffer", &error);
  zip_source_keep(buffer);
  zip_t* archive = zip_open_from_source(buffer, ZIP_TRUNCATE, &error);
  if (!archive) {
    zip_source_free(buffer);
    zip_failure("cannot start the archive", &error);
  }
  auto abandon = [&](const std::string& what) {
    const std::string message = what + ": " + zip_strerror(archive);
    zip_discard(archive);
    zip_source_free(buffer);
    fail(ErrorCode::Io, "writing 3MF: " + message);
  };
  for (const auto& [name, data] : entries) {
    zip_source_t* source = zip_source_buffer(archive, data.data(), data.size(), 0);
    if (!source) abandon(name);
    const zip_int64_t index = zip_file_add(archive, name, source, ZIP_FL_ENC_UTF_8);
    if (index < 0) {
      zip_source_free(source);
      abandon(name);
    }
    const auto i = static_cast<zip_uint64_t>(index);
    // DOS date 1980-01-01 (day 1, month 1, year 0), time 00:00:00.
    if (zip_file_set_dostime(archive, i, 0, (1 << 5) | 1, 0) < 0 ||
        zip_set_file_compression(archive, i, ZIP_CM_DEFLATE, 9) < 0) {
      abandon(name);
    }
  }
  if (zip_close(archive) < 0) abandon("cannot finish the archive");
  std::string bytes;
  zip_stat_t st;
  zip_stat_init(&st);
  if (zip_source_stat(buffer, &st) < 0 || zip_source_open(buffer) < 0) {
    zip_source_free(buffer);
    fail(ErrorCode::Io, "writing 3MF: cannot read the archive back");
  }
  bytes.resize(static_cast<std::size_t>(st.size));
  const zip_int64_t got = zip_source_read(buffer, bytes.data(), st.size);
  zip_source_close(buffer);
  zip_source_free(buffer);
  if (got != static_cast<zip_int64_t>(st.size)) {
    fail(ErrorCode::Io, "writing 3MF: cannot read the archive back");
  }
  return bytes;
}

// ---- reading ------------------------------------------------------------------------

// Owns one lib3mf instance (lib3mf 1.x hands out PLib3MFBase* handles).
struct Lib3mfRelease {
  void operator()(NMR::PLib3MFBase* p) const { NMR::lib3mf_release(p); }
};
using Handle = std::unique_ptr<NMR::PLib3MFBase, Lib3mfRelease>;

// ---- placements counted before lib3mf reads --------------------------------
//
// lib3mf's reader walks every component placement of each build item while
// it parses (exponentially, for objects that each place the next twice), so
// the count must be known before the package reaches it: the model parts are
// scanned for their objects, components and build items.

// The value of attribute `name` in the tag text, or "" (either quote).
std::string_view attribute(std::string_view tag, std::string_view name) {
  for (std::size_t at = tag.find(name); at != std::string_view::npos; at = tag.find(name, at + 1)) {
    const bool starts = at > 0 && (tag[at - 1] == ' ' || tag[at - 1] == '\t' ||
                                   tag[at - 1] == '\n' || tag[at - 1] == '\r');
    std::size_t k = at + name.size();
    while (k < tag.size() && (tag[k] == ' ' || tag[k] == '\t' || tag[k] == '\n')) ++k;
    if (!starts || k >= tag.size() || tag[k] != '=') continue;
    ++k;
    while (k < tag.size() && (tag[k] == ' ' || tag[k] == '\t' || tag[k] == '\n')) ++k;
    if (k >= tag.size() || (tag[k] != '"' && tag[k] != '\'')) continue;
    const std::size_t end = tag.find(tag[k], k + 1);
    if (end == std::string_view::npos) return {};
    return tag.substr(k + 1, end - k - 1);
  }
  return {};
}

// Objects placed by the build of one model part's XML, saturating at
// `limit` + 1; a component cycle counts as over the limit too.
std::size_t placements(std::string_view xml, std::size_t limit) {
  struct Object {
    std::vector<std::string> children;
  };
  std::map<std::string, Object> objects;
  std::vector<std::string> items;
  Object* current = nullptr;
  for (std::size_t at = xml.find('<'); at != std::string_view::npos; at = xml.find('<', at + 1)) {
    const std::size_t end = xml.find('>', at);
    if (end == std::string_view::npos) break;
    std::string_view tag = xml.substr(at + 1, end - at - 1);
    const bool closing = !tag.empty() && tag.front() == '/';
    if (closing) tag.remove_prefix(1);
    std::size_t name_end = 0;
    while (name_end < tag.size() && tag[name_end] != ' ' && tag[name_end] != '\t' &&
           tag[name_end] != '\n' && tag[name_end] != '\r' && tag[name_end] != '/')
      ++name_end;
    std::string_view name = tag.substr(0, name_end);
    if (const std::size_t colon = name.find(':'); colon != std::string_view::npos)
      name.remove_prefix(colon + 1);
    if (name == "object") {
      current = closing ? nullptr : &objects[std::string(attribute(tag, "id"))];
      if (!closing && !tag.empty() && tag.back() == '/') current = nullptr;
    } else if (name == "component" && !closing && current) {
      current->children.emplace_back(attribute(tag, "objectid"));
    } else if (name == "item" && !closing) {
      items.emplace_back(attribute(tag, "objectid"));
    }
  }
  // Placements of each object, memoized; 0 marks one being counted.
  std::map<std::string, std::size_t> count;
  const std::size_t over = limit + 1;
  std::function<std::size_t(const std::string&)> of = [&](const std::string& id) -> std::size_t {
    const auto known = count.find(id);
    if (known != count.end()) return known->second == 0 ? over : known->second;
    const auto o = objects.find(id);
    if (o == objects.end() || o->second.children.empty()) return count[id] = 1;
    count[id] = 0;
    std::size_t n = 1;  // the object itself
    for (const std::string& child : o->second.children) n = std::min(over, n + of(child));
    return count[id] = n;
  };
  std::size_t total = 0;
  for (const std::string& item : items) total = std::min(over, total + of(item));
  return total;
}

// Fails when the package's build places more than limits.max_objects
// objects (every model part counted; unreadable packages are left to lib3mf).
void check_placements(const std::string& bytes, const std::string& name, const ReadLimits& limits) {
  zip_error_t error;
  zip_error_init(&error);
  zip_source_t* source = zip_source_buffer_create(bytes.data(), bytes.size(), 0, &error);
  if (!source) {
    zip_error_fini(&error);
    return;
  }
  zip_t* archive = zip_open_from_source(source, ZIP_RDONLY, &error);
  zip_error_fini(&error);
  if (!archive) {
    zip_source_free(source);
    return;
  }
  std::size_t total = 0;
  const zip_int64_t entries = zip_get_num_entries(archive, 0);
  for (zip_int64_t i = 0; i < entries && total <= limits.max_objects; ++i) {
    const auto index = static_cast<zip_uint64_t>(i);
    const char* entry = zip_get_name(archive, index, 0);
    zip_stat_t st;
    if (!entry || zip_stat_index(archive, index, 0, &st) != 0) continue;
    const std::string_view n(entry);
    if (n.size() < 6 || n.substr(n.size() - 6) != ".model") continue;
    if (!(st.valid & ZIP_STAT_SIZE) || st.size > limits.max_bytes) {
      // (the message first: the entry's name belongs to the archive)
      const std::string message = name + ": its part " + io_detail::quote(n) +
                                  " unpacks to more than the limit of " +
                                  std::to_string(limits.max_bytes) + " bytes";
      zip_close(archive);
      fail(ErrorCode::Limit, message);
    }
    // Read as it unpacks, not by the size the entry claims: a 900-byte file
    // that claims 1.5 GB would otherwise have that much allocated at once.
    std::string xml;
    zip_file_t* f = zip_fopen_index(archive, index, 0);
    if (!f) continue;
    char chunk[1 << 16];
    zip_int64_t got = 0;
    while (xml.size() < st.size && (got = zip_fread(f, chunk, sizeof chunk)) > 0)
      xml.append(chunk, static_cast<std::size_t>(got));
    zip_fclose(f);
    if (got < 0) continue;
    total = std::min(limits.max_objects + 1, total + placements(xml, limits.max_objects));
  }
  zip_close(archive);
  if (total > limits.max_objects) {
    fail(ErrorCode::Limit, name + ": its components place more than the limit of " +
                               std::to_string(limits.max_objects) +
                               " objects (nested components that repeat objects over and over)");
  }
}

class Reader {
 public:
  Reader(std::string name, const ReadLimits& limits) : name_(std::move(name)), limits_(limits) {}

  std::vector<Part> read(std::string& bytes) {
    NMR::PLib3MFModel* model = nullptr;
    check(NMR::lib3mf_createmodel(&model), nullptr, "cannot create a model");
    model_.reset(model);
    NMR::PLib3MFModelReader* reader = nullptr;
    check(NMR::lib3mf_model_queryreader(model, "3mf", &reader), model, "no 3MF reader");
    const Handle reader_handle(reader);
    check(NMR::lib3mf_reader_setstrictmodeactive(reader, true), reader, "strict mode");
    check_placements(bytes, name_, limits_);
    check(NMR::lib3mf_reader_readfrombuffer(reader, reinterpret_cast<BYTE*>(bytes.data()),
                                            bytes.size()),
          reader, "");
    DWORD warnings = 0;
    check(NMR::lib3mf_reader_getwarningcount(reader, &warnings), reader, "warnings");
    if (warnings > 0) {
      DWORD code = 0;
      ULONG needed = 0;
      std::array<wchar_t, 512> text{};
      NMR::lib3mf_reader_getwarning(reader, 0, &code, text.data(), text.size(), &needed);
      std::string narrow;
      for (wchar_t c : text) {
        if (c == 0) break;
        narrow += c < 128 ? static_cast<char>(c) : '?';
      }
      fail(ErrorCode::Format,
           name_ + ": lib3mf warns: " + narrow + " (code " + std::to_string(code) + ")");
    }
    DWORD unit = 1;
    check(NMR::lib3mf_model_getunit(model, &unit), model, "unit");
    static constexpr double kMillimetres[] = {0.001, 1, 10, 25.4, 304.8, 1000};
    scale_ = unit < 6 ? kMillimetres[unit] : 1;

    NMR::PLib3MFModelBuildItemIterator* items = nullptr;
    check(NMR::lib3mf_model_getbuilditems(model, &items), model, "build items");
    const Handle items_handle(items);
    std::vector<Part> parts;
    for (;;) {
      BOOL more = false;
      check(NMR::lib3mf_builditemiterator_movenext(items, &more), items, "build items");
      if (!more) break;
      NMR::PLib3MFModelBuildItem* item = nullptr;
      check(NMR::lib3mf_builditemiterator_getcurrent(items, &item), items, "build item");
      const Handle item_handle(item);
      NMR::PLib3MFModelObjectResource* object = nullptr;
      check(NMR::lib3mf_builditem_getobjectresource(item, &object), item, "build item object");
      const Handle object_handle(object);
      BOOL has = false;
      Affine3 place = identity();
      check(NMR::lib3mf_builditem_hasobjecttransform(item, &has), item, "transform");
      if (has) {
        NMR::MODELTRANSFORM t;
        check(NMR::lib3mf_builditem_getobjecttransform(item, &t), item, "transform");
        place = from(t);
      }
      Part part;
      part.name = object_name(object);
      part.color = object_color(object);
      add_object(object, place, part.mesh, 0);
      // An item with nothing to print (an empty mesh) is no part.
      if (!part.mesh.triangles.empty()) parts.push_back(std::move(part));
    }
    if (parts.empty()) {
      fail(ErrorCode::Format, name_ + ": the 3MF file builds no object with triangles");
    }
    return parts;
  }

 private:
  using Affine3 = std::array<std::array<double, 4>, 3>;  // rows; column 3 translates

  static Affine3 identity() { return {{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}}}; }
  // lib3mf's fields are rows of the 3×4 matrix that maps column vectors.
  static Affine3 from(const NMR::MODELTRANSFORM& t) {
    Affine3 a{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 4; ++j) a[i][j] = t.m_fFields[i][j];
    return a;
  }
  static Affine3 compose(const Affine3& outer, const Affine3& inner) {
    Affine3 r{};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 4; ++j) {
        double s = j == 3 ? outer[i][3] : 0;
        for (int k = 0; k < 3; ++k) s += outer[i][k] * inner[k][j];
        r[i][j] = s;
      }
    }
    return r;
  }

  void check(LIB3MFRESULT result, NMR::PLib3MFBase* instance, const std::string& what) const {
    if (result == LIB3MF_OK) return;
    std::string message = what;
    if (instance) {
      DWORD code = 0;
      LPCSTR text = nullptr;
      if (NMR::lib3mf_getlasterror(instance, &code, &text) == LIB3MF_OK && text) {
        message += (message.empty() ? "" : ": ") + std::string(text);
      }
    }
    if (message.empty()) message = "lib3mf error " + std::to_string(result);
    fail(ErrorCode::Format, name_ + ": " + message);
  }

  std::string object_name(NMR::PLib3MFModelObjectResource* object) const {
    ULONG needed = 0;
    check(NMR::lib3mf_object_getnameutf8(object, nullptr, 0, &needed), object, "object name");
    std::string name(needed + 1, '\0');
    check(NMR::lib3mf_object_getnameutf8(object, name.data(), needed + 1, &needed), object,
          "object name");
    name.resize(std::strlen(name.c_str()));
    return name;
  }

  std::optional<Color> object_color(NMR::PLib3MFModelObjectResource* object) const {
    NMR::PLib3MFDefaultPropertyHandler* handler = nullptr;
    if (NMR::lib3mf_object_createdefaultpropertyhandler(object, &handler) != LIB3MF_OK) {
      return std::nullopt;
    }
    const Handle handler_handle(handler);
    NMR::eModelPropertyType type = NMR::MODELPROPERTYTYPE_NONE;
    check(NMR::lib3mf_defaultpropertyhandler_getpropertytype(handler, &type), handler,
          "object property");
    auto fraction = [](BYTE b) { return b / 255.0; };
    if (type == NMR::MODELPROPERTYTYPE_BASEMATERIALS) {
      DWORD group = 0, index = 0;
      check(NMR::lib3mf_defaultpropertyhandler_getbasematerial(handler, &group, &index), handler,
            "object material");
      NMR::PLib3MFModelBaseMaterial* materials = nullptr;
      check(NMR::lib3mf_model_getbasematerialbyid(model_.get(), group, &materials), model_.get(),
            "base materials");
      const Handle materials_handle(materials);
      BYTE r = 0, g = 0, b = 0, a = 0;
      check(NMR::lib3mf_basematerial_getdisplaycolor(materials, index, &r, &g, &b, &a), materials,
            "display colour");
      return Color{fraction(r), fraction(g), fraction(b), fraction(a)};
    }
    if (type == NMR::MODELPROPERTYTYPE_COLOR) {
      NMR::MODELMESHCOLOR_SRGB c{};
      check(NMR::lib3mf_defaultpropertyhandler_getcolor(handler, 0, &c), handler, "colour");
      return Color{fraction(c.m_Red), fraction(c.m_Green), fraction(c.m_Blue), fraction(c.m_Alpha)};
    }
    return std::nullopt;
  }

  // Appends the object's triangles (a mesh, or its components') to `out`.
  void add_object(NMR::PLib3MFModelObjectResource* object, const Affine3& place, Mesh& out,
                  int depth) {
    if (depth > 32) fail(ErrorCode::Format, name_ + ": components nest more than 32 deep");
    limits_.budget.check();  // a million objects may be placed
    if (++objects_ > limits_.max_objects) {
      fail(ErrorCode::Limit, name_ + ": its components place more than the limit of " +
                                 std::to_string(limits_.max_objects) +
                                 " objects (nested components that repeat objects over and over)");
    }
    BOOL is_mesh = false, is_components = false;
    check(NMR::lib3mf_object_ismeshobject(object, &is_mesh), object, "object");
    check(NMR::lib3mf_object_iscomponentsobject(object, &is_components), object, "object");
    if (is_mesh) {
      DWORD nv = 0, nt = 0;
      check(NMR::lib3mf_meshobject_getvertexcount(object, &nv), object, "vertices");
      check(NMR::lib3mf_meshobject_gettrianglecount(object, &nt), object, "triangles");
      total_triangles_ += nt;
      total_vertices_ += nv;
      if (total_triangles_ > limits_.max_triangles || total_vertices_ > limits_.max_triangles) {
        fail(ErrorCode::Limit, name_ + ": more than the limit of " +
                                   std::to_string(limits_.max_triangles) + " triangles");
      }
      std::vector<NMR::MODELMESHVERTEX> vertices(nv);
      std::vector<NMR::MODELMESHTRIANGLE> triangles(nt);
      if (nv > 0) {
        check(NMR::lib3mf_meshobject_getvertices(object, vertices.data(), nv, nullptr), object,
              "vertices");
      }
      if (nt > 0) {
        check(NMR::lib3mf_meshobject_gettriangleindices(object, triangles.data(), nt, nullptr),
              object, "triangles");
      }
      const auto base = static_cast<std::uint32_t>(out.vertices.size());
      std::size_t done = 0;
      for (const auto& v : vertices) {
        if ((++done & 4095) == 0) limits_.budget.check();
        const double p[3] = {v.m_fPosition[0], v.m_fPosition[1], v.m_fPosition[2]};
        Vec3 q;
        for (int i = 0; i < 3; ++i) {
          q[i] =
              scale_ * (place[i][0] * p[0] + place[i][1] * p[1] + place[i][2] * p[2] + place[i][3]);
        }
        if (!is_finite(q)) {
          fail(ErrorCode::Format, name_ + ": a vertex of object '" + object_name(object) +
                                      "' is not finite: " + to_string(q));
        }
        out.vertices.push_back(q);
      }
      for (const auto& t : triangles) {
        if ((++done & 4095) == 0) limits_.budget.check();
        for (DWORD i : t.m_nIndices) {
          if (i >= nv) fail(ErrorCode::Format, name_ + ": a triangle index is out of range");
        }
        out.triangles.push_back(
            {base + t.m_nIndices[0], base + t.m_nIndices[1], base + t.m_nIndices[2]});
      }
      return;
    }
    if (!is_components) return;
    DWORD count = 0;
    check(NMR::lib3mf_componentsobject_getcomponentcount(object, &count), object, "components");
    for (DWORD c = 0; c < count; ++c) {
      NMR::PLib3MFModelComponent* component = nullptr;
      check(NMR::lib3mf_componentsobject_getcomponent(object, c, &component), object, "component");
      const Handle component_handle(component);
      NMR::MODELTRANSFORM t;
      check(NMR::lib3mf_component_gettransform(component, &t), component, "component transform");
      NMR::PLib3MFModelObjectResource* child = nullptr;
      check(NMR::lib3mf_component_getobjectresource(component, &child), component,
            "component object");
      const Handle child_handle(child);
      add_object(child, compose(place, from(t)), out, depth + 1);
    }
  }

  std::string name_;
  ReadLimits limits_;
  Handle model_;
  double scale_ = 1;
  std::size_t total_triangles_ = 0;
  std::size_t total_vertices_ = 0;  // held to the triangle limit too
  std::size_t objects_ = 0;         // objects placed, components included
};

}  // namespace

std::string xml_escaped(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      case '\n':
        out += "&#10;";
        break;
      case '\r':
        out += "&#13;";
        break;
      case '\t':
        out += "&#9;";
        break;
      default:
        // Other control characters are not allowed in XML 1.0 at all.
        if (static_cast<unsigned char>(c) >= 0x20) out += c;
    }
  }
  return out;
}

void write_3mf(std::ostream& out, const std::vector<Part>& parts) {
  if (parts.empty()) fail(ErrorCode::InvalidArgument, "a 3MF file needs at least one part");
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (parts[i].mesh.triangles.empty()) {
      fail(ErrorCode::InvalidArgument,
           "3MF part " + std::to_string(i + 1) +
               (parts[i].name.empty() ? "" : " ('" + parts[i].name + "')") + " has no triangles");
    }
  }
  const std::string bytes = package({{"[Content_Types].xml", kContentTypes},
                                     {"_rels/.rels", kRelationships},
                                     {"3D/3dmodel.model", model_xml(parts)}});
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

void write_3mf(const std::filesystem::path& path, const std::vector<Part>& parts) {
  write_file_atomically(path, [&](std::ostream& out) { write_3mf(out, parts); });
}

std::string io_detail::package_3mf(const std::string& model) {
  return package({{"[Content_Types].xml", kContentTypes},
                  {"_rels/.rels", kRelationships},
                  {"3D/3dmodel.model", model}});
}

std::vector<Part> read_3mf(std::istream& in, const std::string& name, const ReadLimits& limits) {
  std::string bytes = io_detail::read_all(in, name, limits);
  if (bytes.empty()) fail(ErrorCode::Format, name + ": the file is empty");
  return Reader(name, limits).read(bytes);
}

std::vector<Part> read_3mf(const std::filesystem::path& path, const ReadLimits& limits) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(ErrorCode::Io, path.string() + ": cannot open");
  return read_3mf(in, path.string(), limits);
}

}  // namespace versor

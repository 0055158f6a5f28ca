// Mesh files. Streams first, paths on top; one explicit function per format.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <istream>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include <versor/budget.h>
#include <versor/color.h>
#include <versor/mesh.h>

namespace versor {

// Binary STL: an 80-byte header that never starts with "solid", the triangle
// count, then per triangle its unit normal (from the counter-clockwise
// winding, computed in double) and three float corners. Little-endian.
void write_stl_binary(std::ostream& out, const Mesh& m);

// ASCII STL ("solid versor" ... "endsolid versor"): each coordinate is the
// float a binary STL would store, printed with 9 significant digits, which
// reads back to the same float.
void write_stl_ascii(std::ostream& out, const Mesh& m);

// OFF: "OFF", counts, vertices with %.17g (exact round trip), triangles.
void write_off(std::ostream& out, const Mesh& m);
// OBJ: "v x y z" with %.17g, "f a b c" with 1-based indices.
void write_obj(std::ostream& out, const Mesh& m);

// ---- reading ------------------------------------------------------------------
//
// Readers treat every file as hostile: counts are checked against the bytes
// actually present before anything is allocated, indices are range-checked,
// NaN and infinite coordinates are rejected, and any problem throws
// Error(ErrorCode::Format) with a one-line message naming the file and the
// line (text formats) or byte offset (binary STL): "part.off: line 7: ...".
// They never crash, whatever the input.
//
// Also common to all readers:
// - `name` is used only in messages; read_mesh_file passes the path as given.
// - Passing a ReadLimits bound throws Error(ErrorCode::Limit) (same message
//   form); a stream that fails to read throws Error(Io).
// - The input is read into memory whole (at most max_bytes), then parsed.
// - A file that holds no triangle at all (empty, only comments, an OBJ
//   without "f" lines, a count of 0) is refused: it is no mesh.
// - Topology is not judged: open, non-manifold or inconsistently oriented
//   meshes read fine; check_manifold() is the caller's.
// - Polygons (OFF, OBJ) of more than 3 corners are triangulated in the plane
//   of their Newell normal with versor::triangulate, so concave faces come
//   out right, every triangle winding as the face does. A polygon that uses
//   a vertex twice, has no area, or is not simple in that plane (crosses or
//   touches itself) is refused.

struct ReadLimits {
  std::size_t max_bytes = std::size_t{1} << 31;  // 2 GiB; bytes of input
  std::size_t max_triangles = 50'000'000;        // after triangulating polygons
  // Objects a 3MF's build expands to, every component placement counted: a
  // small file nesting objects that each place the next twice would expand
  // exponentially.
  std::size_t max_objects = 1'000'000;
  // The run's time limit: checked every few thousand records (bytes read,
  // facets, vertices, faces, lines, 3MF objects) and inside a large
  // polygon's triangulation (Error(Limit) with the budget's message).
  Budget budget;
};

// Binary or ASCII STL, told apart by content (a binary file whose header
// starts with "solid" is still read as binary when its size matches
// 84 + 50·count). Corners with bit-identical float coordinates are welded
// into one vertex, so a closed solid comes back as a closed mesh.
// Detection: a file of exactly 84 + 50·count bytes (count: the uint32 at
// byte 80) is binary; otherwise one that starts with "solid" (after white
// space, followed by white space) is ASCII; anything else is reported as a
// binary file whose size does not match. Welding treats -0 and +0 as the same
// coordinate; vertices come in the order first seen (deterministic). A facet
// whose corners weld into fewer than 3 vertices is kept as it is
// (check_manifold() counts it). Normals and attribute bytes are ignored.
// ASCII: keywords in any case, several solid ... endsolid blocks, and
// "endsolid" required (a file cut short is an error, not a smaller mesh);
// numbers are read as the nearest float.
Mesh read_stl(std::istream& in, const std::string& name, const ReadLimits& limits = {});
// OFF and COFF (colours read and ignored for now), '#' comments, polygons
// triangulated.
// The header line is "OFF" or "COFF"; the counts "V F [E]" follow on it or on
// the next line (E is ignored). Then one vertex a line ("x y z", extra numbers
// ignored) and one face a line ("n i1 .. in", indices from 0, extra numbers
// ignored). Counts are refused before anything is reserved when the bytes
// left could not hold them (6 a vertex, 8 a face at the least); anything but
// comments after the last face is an error.
Mesh read_off(std::istream& in, const std::string& name, const ReadLimits& limits = {});
// OBJ: "v" and "f" lines (polygons triangulated, "a/b/c" forms, negative
// relative indices); other statements are ignored.
// "v x y z [w]" (numbers after z ignored); "f" corners i, i/t, i//n, i/t/n
// with i from 1, or negative counting back from the last vertex so far. A
// face may only use vertices defined above it; t and n must be integers but
// are not used. vt, vn, o, g, s, usemtl, mtllib, l and unknown statements are
// skipped.
Mesh read_obj(std::istream& in, const std::string& name, const ReadLimits& limits = {});

enum class MeshFormat { Stl, Off, Obj, ThreeMf };
// By extension, case-insensitive: .stl .off .obj .3mf; std::nullopt otherwise.
std::optional<MeshFormat> format_from_extension(const std::filesystem::path& path);
// ".stl", ".off", ".obj", ".3mf".
const char* extension_of(MeshFormat format);
// Whether files of the format are made for several named, coloured parts
// (3MF objects) rather than one solid.
constexpr bool holds_parts(MeshFormat format) {
  return format == MeshFormat::ThreeMf;
}
// Whether the format stores floats (STL; 3MF as every slicer reads it)
// rather than doubles (OFF, OBJ: %.17g).
constexpr bool stores_floats(MeshFormat format) {
  return format == MeshFormat::Stl || format == MeshFormat::ThreeMf;
}
// Opens `path` and dispatches on its extension (a 3MF's parts come back as
// one mesh; read_3mf keeps them apart). Error(Io) when it cannot be opened,
// Error(Format) for an unknown extension or bad content.
// A regular file larger than limits.max_bytes is refused from its size,
// before it is read (Error(Limit)). Messages start with path.string().
Mesh read_mesh_file(const std::filesystem::path& path, const ReadLimits& limits = {});

// ---- parts: named, coloured meshes (multi-part files) ---------------------------

// Colours (versor/color.h) are stored with 8 bits a channel in 3MF
// (displaycolor "#RRGGBBAA") and as decimal fractions in OFF and MTL.

// One object of a file: its name ("" for none), its colour if it has one,
// and its mesh.
struct Part {
  std::string name;
  std::optional<Color> color;
  Mesh mesh;
};

// 3MF (3D Manufacturing Format, core specification 1.2): an OPC package
// (zip, written by libzip) holding [Content_Types].xml, _rels/.rels and
// 3D/3dmodel.model, with unit="millimeter", one <object type="model"> per
// part (its name; its colour as an entry of one <basematerials> group, the
// object's pid/pindex) and one build <item> each, in order. Vertices are
// written with 17 significant digits, the exact double, so no precision is
// lost in the file; readers that hold floats (slicers, read_3mf) round them
// to the nearest float. Deterministic: the same parts give the same bytes
// (entries are dated 1980-01-01 00:00, the zip epoch). Channels are stored
// with 8 bits (round(255·c), clamped to 0..255). The meshes are written as
// given: the export contract (check_printable) is the caller's.
// Throws Error(InvalidArgument) for no parts or a part without triangles.
void write_3mf(std::ostream& out, const std::vector<Part>& parts);
// Text for an XML attribute value or element (3MF, JUnit reports): & < > " '
// escaped, tab and line breaks as character references, other control
// characters (which XML 1.0 does not allow at all) dropped.
std::string xml_escaped(std::string_view text);
// write_3mf into `path` through write_file_atomically.
void write_3mf(const std::filesystem::path& path, const std::vector<Part>& parts);

// 3MF through lib3mf 1.8 in strict mode (its validation: a file it warns
// about is refused). Every build item becomes one part: its object's mesh,
// or its components' meshes merged, under the item's and the components'
// transforms, in millimetres (the model's unit converted), named after the
// object, coloured by the object's base material or colour if it has one.
// Items without triangles are left out; a file with none at all, or with a
// coordinate that is not finite, is refused.
// lib3mf holds coordinates as floats: a file with double coordinates
// reads back rounded to float. Error(Format) names the file and lib3mf's
// message; ReadLimits bound the file's size and the total triangles.
std::vector<Part> read_3mf(std::istream& in, const std::string& name,
                           const ReadLimits& limits = {});
std::vector<Part> read_3mf(const std::filesystem::path& path, const ReadLimits& limits = {});

// OFF of several parts, their vertices and triangles one after another
// (parts share no vertex). When any part has a colour the file is COFF:
// each vertex line carries its part's colour "r g b a" as fractions
// (%.17g), parts without one white (1 1 1 1). Otherwise plain OFF, as
// write_off(Mesh).
void write_off(std::ostream& out, const std::vector<Part>& parts);
// OBJ of several parts: "mtllib <mtl_name>" (when any part has a colour),
// then per part "o <name>" (or "o part<N>", N from 1), "usemtl <material>"
// for a coloured part, and its faces; vertex indices run over the whole
// file. The MTL text goes to `mtl`: per coloured part "newmtl <material>",
// "Kd r g b" and "d a" (%.17g); the material is the part's name, or
// part<N>, with white space and '#' replaced by '_'.
void write_obj(std::ostream& obj, std::ostream& mtl, const std::string& mtl_name,
               const std::vector<Part>& parts);
// The OBJ at `path` and its MTL beside it (same stem, ".mtl"), both atomic.
void write_obj(const std::filesystem::path& path, const std::vector<Part>& parts);

// Files replaced as one set. stage() runs `write` on a temporary file
// beside `path`, ".NAME.tmp-XXXXXX", and flushes it; commit() renames every
// staged file over its path, in order. Until then no path is touched: a set
// destroyed before commit(), or a stage() that throws, removes its
// temporaries. So several outputs are written all together or not at all
// (only a rename failing in commit(), which a target turned folder since
// stage() can cause, leaves the ones renamed before it replaced).
// stage() first removes the temporaries of `path` that no process is
// writing (each writer holds an flock on its temporary): the remains of a
// run that was killed. Throws Error(Io) naming the file.
class StagedFiles {
 public:
  StagedFiles() = default;
  ~StagedFiles();
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;

  void stage(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);
  void commit();

 private:
  struct Staged {
    std::filesystem::path path;
    std::string temp;
    int fd = -1;    // holds the lock; -1 once renamed
    int slot = -1;  // in the table the signal handler reads
  };
  std::vector<Staged> staged_;
};

// One file through a StagedFiles: staged, then committed.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write);

// For programs: handlers for SIGINT, SIGTERM and SIGHUP that remove the
// temporaries of every StagedFiles alive in the process (up to 64 at once;
// async-signal-safe), then raise the signal again under the handler that
// was there before, so the process ends as that signal says (a signal the
// process ignored stays ignored). Installed once; later calls do nothing.
void remove_temporaries_on_signal();
// For a watchdog about to end the process: removes the temporary files being
// written at this moment (those the signal handlers' table lists) and holds
// back every rename from then on: a StagedFiles::commit() renames its whole
// set before this, or none of it. Does not return the lock: the caller ends
// the process next.
void abandon_atomic_writes() noexcept;

}  // namespace versor

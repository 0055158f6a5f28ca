// Reading a mesh file by path: size checked first, then one reader by extension.
#include <versor/error.h>
#include <versor/io.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>

namespace versor {

std::optional<MeshFormat> format_from_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  if (ext == ".stl") return MeshFormat::Stl;
  if (ext == ".off") return MeshFormat::Off;
  if (ext == ".obj") return MeshFormat::Obj;
  if (ext == ".3mf") return MeshFormat::ThreeMf;
  return std::nullopt;
}

const char* extension_of(MeshFormat format) {
  switch (format) {
    case MeshFormat::Stl:
      return ".stl";
    case MeshFormat::Off:
      return ".off";
    case MeshFormat::Obj:
      return ".obj";
    case MeshFormat::ThreeMf:
      break;
  }
  return ".3mf";
}

Mesh read_mesh_file(const std::filesystem::path& path, const ReadLimits& limits) {
  const std::string name = path.string();
  const std::optional<MeshFormat> format = format_from_extension(path);
  if (!format) {
    fail(ErrorCode::Format, name + ": unknown mesh format '" + path.extension().string() +
                                "' (expected .stl, .off, .obj or .3mf)");
  }
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (ec) fail(ErrorCode::Io, name + ": cannot open: " + ec.message());
  if (std::filesystem::is_directory(status))
    fail(ErrorCode::Io, name + ": cannot open: it is a folder");
  if (std::filesystem::is_regular_file(status)) {
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec) fail(ErrorCode::Io, name + ": cannot open: " + ec.message());
    if (size > limits.max_bytes) {
      fail(ErrorCode::Limit, name + ": byte " + std::to_string(limits.max_bytes) +
                                 ": the file has " + std::to_string(size) +
                                 " bytes, more than the limit of " +
                                 std::to_string(limits.max_bytes));
    }
  }
  // Anything else (a pipe) is read up to limits.max_bytes by the reader.
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    fail(ErrorCode::Io,
         name + ": cannot open: " + (errno != 0 ? std::strerror(errno) : "unknown error"));
  }
  switch (*format) {
    case MeshFormat::Stl:
      return read_stl(in, name, limits);
    case MeshFormat::Off:
      return read_off(in, name, limits);
    case MeshFormat::Obj:
      return read_obj(in, name, limits);
    case MeshFormat::ThreeMf: {
      Mesh all;
      for (const Part& p : read_3mf(in, name, limits)) append(all, p.mesh);
      return all;
    }
  }
  fail(ErrorCode::Format, name + ": unknown mesh format");
}

}  // namespace versor

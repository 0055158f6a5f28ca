#include <versor/error.h>

#include <cctype>
#include <string_view>

namespace versor {
namespace {

// "file.lua:12" split into its file and line ("" when it has no line).
std::pair<std::string_view, std::string_view> file_and_line(std::string_view place) {
  const std::size_t colon = place.rfind(':');
  if (colon == std::string_view::npos || colon + 1 == place.size()) return {place, {}};
  const std::string_view line = place.substr(colon + 1);
  for (const char c : line)
    if (!std::isdigit(static_cast<unsigned char>(c))) return {place, {}};
  return {place.substr(0, colon), line};
}

// Whether two file names from Lua name the same file: equal, or one is
// Lua's shortened form ("...tail", for names longer than LUA_IDSIZE) of
// the other.
bool same_file(std::string_view a, std::string_view b) {
  if (a == b) return true;
  auto shortened = [](std::string_view s, std::string_view full) {
    return s.size() > 3 && s.substr(0, 3) == "..." && full.ends_with(s.substr(3));
  };
  return shortened(a, b) || shortened(b, a);
}

}  // namespace

std::string located(const Error& e, const std::string& where) {
  const std::string message = e.what();
  if (e.site().empty()) return where.empty() ? message : where + ": " + message;
  if (where.empty()) return e.site() + ": " + message;
  const auto [file, line] = file_and_line(where);
  const auto [site_file, site_line] = file_and_line(e.site());
  if (!same_file(file, site_file))
    return where + ": " + message + " (in the shape made at " + e.site() + ")";
  if (site_line.empty()) return where + ": " + message;
  if (line.empty()) return std::string(file) + ":" + std::string(site_line) + ": " + message;
  return where + ": " + message + " (in the shape made at line " + std::string(site_line) + ")";
}

}  // namespace versor

// string.find, string.match, string.gmatch and string.gsub with Lua 5.4's
// patterns (manual §6.4.1), matched by a backtracking matcher of our own
// that counts its steps and polls the run's time limit (poll_time_limit).
// Lua's own matcher is one C call the count hook never sees: a pattern such
// as ("a?"):rep(30) .. ("a"):rep(30) on 30 a's backtracks 2^30 times, and no
// limit could stop it; in `versor test`, where scripts run inside one
// process, not even a watchdog could. The behaviour, results and error
// messages are Lua's (tests/patterns_test.cpp compares them on a corpus).
#include <lua.hpp>

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <cstring>
#include <string>
#include <string_view>

#include "bindings.h"

namespace versor::lua {
namespace {

constexpr char kEsc = '%';
constexpr int kMaxCaptures = 32;  // LUA_MAXCAPTURES
constexpr int kMaxDepth = 200;    // MAXCCALLS: "pattern too complex"
constexpr std::ptrdiff_t kUnfinished = -1;
constexpr std::ptrdiff_t kPosition = -2;
// Steps between two looks at the clock.
constexpr unsigned kPollEvery = 1 << 14;

// One match of a pattern against a subject; positions are offsets.
class Matcher {
 public:
  Matcher(lua_State* L, std::string_view subject, std::string_view pattern)
      : L_(L), s_(subject), p_(pattern) {}

  // Restarts for another attempt (captures cleared).
  void reset() {
    level_ = 0;
    depth_ = kMaxDepth;
  }
  // The end of a match of pattern[p..] at subject[s..], or npos.
  std::size_t match(std::size_t s, std::size_t p);

  int level() const { return level_; }
  // Pushes capture i (or the whole match s..e when there are none and i is 0).
  void push_capture(int i, std::size_t s, std::size_t e) const;
  // Pushes all captures (the whole match when there are none and `whole`);
  // returns how many.
  int push_captures(std::size_t s, std::size_t e, bool whole) const;
  // Capture i as text (or its position), for a replacement string.
  std::string capture_text(int i, std::size_t s, std::size_t e) const;

 private:
  static constexpr std::size_t npos = std::string_view::npos;

  char pat(std::size_t p) const { return p < p_.size() ? p_[p] : '\0'; }
  void step() {
    if (++steps_ % kPollEvery == 0) poll_time_limit(L_);
  }
  std::size_t class_end(std::size_t p) const;
  bool single(std::size_t s, std::size_t p, std::size_t ep) const;
  bool in_set(unsigned char c, std::size_t p, std::size_t ec) const;
  std::size_t max_expand(std::size_t s, std::size_t p, std::size_t ep);
  std::size_t min_expand(std::size_t s, std::size_t p, std::size_t ep);
  std::size_t start_capture(std::size_t s, std::size_t p, std::ptrdiff_t what);
  std::size_t end_capture(std::size_t s, std::size_t p);
  std::size_t balance(std::size_t s, std::size_t p) const;
  std::size_t back_reference(std::size_t s, char l) const;
  int checked_capture(char l) const;

  lua_State* L_;
  std::string_view s_, p_;
  int level_ = 0;
  int depth_ = kMaxDepth;
  unsigned steps_ = 0;
  struct Capture {
    std::size_t init;
    std::ptrdiff_t len;
  } capture_[kMaxCaptures];
};

bool class_matches(unsigned char c, unsigned char cl) {
  bool r;
  switch (std::tolower(cl)) {
    case 'a':
      r = std::isalpha(c);
      break;
    case 'c':
      r = std::iscntrl(c);
      break;
    case 'd':
      r = std::isdigit(c);
      break;
    case 'g':
      r = std::isgraph(c);
      break;
    case 'l':
      r = std::islower(c);
      break;
    case 'p':
      r = std::ispunct(c);
      break;
    case 's':
      r = std::isspace(c);
      break;
    case 'u':
      r = std::isupper(c);
      break;
    case 'w':
      r = std::isalnum(c);
      break;
    case 'x':
      r = std::isxdigit(c);
      break;
    case 'z':
      r = c == 0;
      break;  // deprecated, still Lua's
    default:
      return cl == c;  // an escaped character stands for itself
  }
  return std::isupper(cl) ? !r : r;
}

std::size_t Matcher::class_end(std::size_t p) const {
  const char c = pat(p++);
  if (c == kEsc) {
    if (p >= p_.size()) luaL_error(L_, "malformed pattern (ends with '%%')");
    return p + 1;
  }
  if (c == '[') {
    if (pat(p) == '^') ++p;
    do {  // the first character of a set belongs to it, even ']'
      if (p >= p_.size()) luaL_error(L_, "malformed pattern (missing ']')");
      if (p_[p++] == kEsc && p < p_.size()) ++p;
    } while (pat(p) != ']');
    return p + 1;
  }
  return p;
}

// Whether c is in the set pattern[p..ec] ('[' at p, ']' at ec).
bool Matcher::in_set(unsigned char c, std::size_t p, std::size_t ec) const {
  bool yes = true;
  if (pat(p + 1) == '^') {
    yes = false;
    ++p;
  }
  while (++p < ec) {
    if (p_[p] == kEsc) {
      ++p;
      if (class_matches(c, static_cast<unsigned char>(pat(p)))) return yes;
    } else if (pat(p + 1) == '-' && p + 2 < ec) {
      p += 2;
      if (static_cast<unsigned char>(p_[p - 2]) <= c && c <= static_cast<unsigned char>(p_[p]))
        return yes;
    } else if (static_cast<unsigned char>(p_[p]) == c) {
      return yes;
    }
  }
  return !yes;
}

// Whether subject[s] matches the single-character class pattern[p..ep).
bool Matcher::single(std::size_t s, std::size_t p, std::size_t ep) const {
  if (s >= s_.size()) return false;
  const auto c = static_cast<unsigned char>(s_[s]);
  switch (p_[p]) {
    case '.':
      return true;
    case kEsc:
      return class_matches(c, static_cast<unsigned char>(pat(p + 1)));
    case '[':
      return in_set(c, p, ep - 1);
    default:
      return static_cast<unsigned char>(p_[p]) == c;
  }
}

std::size_t Matcher::max_expand(std::size_t s, std::size_t p, std::size_t ep) {
  std::size_t i = 0;
  while (single(s + i, p, ep)) {
    step();
    ++i;
  }
  for (;;) {  // the longest run first, then shorter ones
    const std::size_t r = match(s + i, ep + 1);
    if (r != npos) return r;
    if (i == 0) return npos;
    --i;
  }
}

std::size_t Matcher::min_expand(std::size_t s, std::size_t p, std::size_t ep) {
  for (;;) {
    const std::size_t r = match(s, ep + 1);
    if (r != npos) return r;
    if (!single(s, p, ep)) return npos;
    ++s;
  }
}

std::size_t Matcher::start_capture(std::size_t s, std::size_t p, std::ptrdiff_t what) {
  if (level_ >= kMaxCaptures) luaL_error(L_, "too many captures");
  capture_[level_] = {s, what};
  ++level_;
  const std::size_t r = match(s, p);
  if (r == npos) --level_;
  return r;
}

std::size_t Matcher::end_capture(std::size_t s, std::size_t p) {
  int l = level_ - 1;
  while (l >= 0 && capture_[l].len != kUnfinished) --l;
  if (l < 0) luaL_error(L_, "invalid pattern capture");
  capture_[l].len = static_cast<std::ptrdiff_t>(s - capture_[l].init);
  const std::size_t r = match(s, p);
  if (r == npos) capture_[l].len = kUnfinished;
  return r;
}

std::size_t Matcher::balance(std::size_t s, std::size_t p) const {
  if (p + 1 >= p_.size()) luaL_error(L_, "malformed pattern (missing arguments to '%%b')");
  if (s >= s_.size() || s_[s] != p_[p]) return npos;
  const char open = p_[p], close = p_[p + 1];
  int depth = 1;
  while (++s < s_.size()) {
    if (s_[s] == close) {
      if (--depth == 0) return s + 1;
    } else if (s_[s] == open) {
      ++depth;
    }
  }
  return npos;
}

int Matcher::checked_capture(char l) const {
  const int i = l - '1';
  if (i < 0 || i >= level_ || capture_[i].len == kUnfinished)
    luaL_error(L_, "invalid capture index %%%d", i + 1);
  return i;
}

std::size_t Matcher::back_reference(std::size_t s, char l) const {
  const int i = checked_capture(l);
  const auto len = static_cast<std::size_t>(capture_[i].len);
  if (s_.size() - s >= len && s_.compare(s, len, s_.substr(capture_[i].init, len)) == 0)
    return s + len;
  return npos;
}

std::size_t Matcher::match(std::size_t s, std::size_t p) {
  if (depth_-- == 0) luaL_error(L_, "pattern too complex");
  step();
  while (p < p_.size()) {
    step();
    const char c = p_[p];
    if (c == '(') {
      s = pat(p + 1) == ')' ? start_capture(s, p + 2, kPosition)
                            : start_capture(s, p + 1, kUnfinished);
      break;
    }
    if (c == ')') {
      s = end_capture(s, p + 1);
      break;
    }
    if (c == '$' && p + 1 == p_.size()) {
      if (s != s_.size()) s = npos;
      break;
    }
    if (c == kEsc && pat(p + 1) == 'b') {
      s = balance(s, p + 2);
      if (s == npos) break;
      p += 4;
      continue;
    }
    if (c == kEsc && pat(p + 1) == 'f') {
      p += 2;
      if (pat(p) != '[') luaL_error(L_, "missing '[' after '%%f' in pattern");
      const std::size_t ep = class_end(p);
      const auto before = static_cast<unsigned char>(s == 0 ? '\0' : s_[s - 1]);
      const auto here = static_cast<unsigned char>(s < s_.size() ? s_[s] : '\0');
      if (!in_set(before, p, ep - 1) && in_set(here, p, ep - 1)) {
        p = ep;
        continue;
      }
      s = npos;
      break;
    }
    if (c == kEsc && std::isdigit(static_cast<unsigned char>(pat(p + 1)))) {
      s = back_reference(s, p_[p + 1]);
      if (s == npos) break;
      p += 2;
      continue;
    }
    // A single-character class, perhaps with a quantifier after it.
    const std::size_t ep = class_end(p);
    const char q = pat(ep);
    if (!single(s, p, ep)) {
      if (q == '*' || q == '?' || q == '-') {  // accepts none
        p = ep + 1;
        continue;
      }
      s = npos;
      break;
    }
    if (q == '?') {
      const std::size_t r = match(s + 1, ep + 1);
      if (r != npos) {
        s = r;
        break;
      }
      p = ep + 1;
      continue;
    }
    if (q == '+') {
      s = max_expand(s + 1, p, ep);
      break;
    }
    if (q == '*') {
      s = max_expand(s, p, ep);
      break;
    }
    if (q == '-') {
      s = min_expand(s, p, ep);
      break;
    }
    ++s;
    p = ep;
  }
  ++depth_;
  return s;
}

void Matcher::push_capture(int i, std::size_t s, std::size_t e) const {
  if (i >= level_) {
    if (i != 0) luaL_error(L_, "invalid capture index %%%d", i + 1);
    lua_pushlstring(L_, s_.data() + s, e - s);
    return;
  }
  const Capture& c = capture_[i];
  if (c.len == kUnfinished) luaL_error(L_, "unfinished capture");
  if (c.len == kPosition) {
    lua_pushinteger(L_, static_cast<lua_Integer>(c.init) + 1);
  } else {
    lua_pushlstring(L_, s_.data() + c.init, static_cast<std::size_t>(c.len));
  }
}

int Matcher::push_captures(std::size_t s, std::size_t e, bool whole) const {
  const int n = level_ == 0 && whole ? 1 : level_;
  luaL_checkstack(L_, n, "too many captures");
  for (int i = 0; i < n; ++i) push_capture(i, s, e);
  return n;
}

std::string Matcher::capture_text(int i, std::size_t s, std::size_t e) const {
  push_capture(i, s, e);
  std::size_t len = 0;
  const char* text = lua_tolstring(L_, -1, &len);  // a position becomes its digits
  std::string out(text, len);
  lua_pop(L_, 1);
  return out;
}

std::string_view check_view(lua_State* L, int arg) {
  std::size_t len = 0;
  const char* s = luaL_checklstring(L, arg, &len);
  return {s, len};
}

// A 1-based, possibly negative start as Lua's posrelatI: 1 ... len + 1 or more.
std::size_t start_at(lua_Integer pos, std::size_t len) {
  if (pos > 0) return static_cast<std::size_t>(pos);
  if (pos == 0) return 1;
  if (pos < -static_cast<lua_Integer>(len)) return 1;
  return len + static_cast<std::size_t>(pos) + 1;  // pos + len + 1, in size_t
}

bool has_specials(std::string_view p) {
  return p.find_first_of(std::string_view("^$*+?.([%-", 10)) != std::string_view::npos;
}

// s.find(p, from), in runs of start positions short enough that each costs
// about 2^20 comparisons (a plain search is O(|s|·|p|) at worst), polling
// the time limit between them.
std::size_t plain_find(lua_State* L, std::string_view s, std::string_view p, std::size_t from) {
  if (p.empty() || p.size() > s.size()) return s.find(p, from);
  const std::size_t run = std::max<std::size_t>(1, (std::size_t{1} << 20) / p.size());
  for (std::size_t at = from; at + p.size() <= s.size(); at += run) {
    const std::size_t end = std::min(s.size(), at + run - 1 + p.size());
    const std::size_t r = s.substr(at, end - at).find(p);
    if (r != std::string_view::npos) return at + r;
    poll_time_limit(L);
  }
  return std::string_view::npos;
}

int find_or_match(lua_State* L, bool find) {
  const std::string_view s = check_view(L, 1), p = check_view(L, 2);
  const std::size_t init = start_at(luaL_optinteger(L, 3, 1), s.size());
  if (init > s.size() + 1) {
    luaL_pushfail(L);
    return 1;
  }
  if (find && (lua_toboolean(L, 4) || !has_specials(p))) {
    const std::size_t at = plain_find(L, s, p, init - 1);
    if (at != std::string_view::npos) {
      lua_pushinteger(L, static_cast<lua_Integer>(at) + 1);
      lua_pushinteger(L, static_cast<lua_Integer>(at + p.size()));
      return 2;
    }
    luaL_pushfail(L);
    return 1;
  }
  const bool anchor = !p.empty() && p[0] == '^';
  Matcher m(L, s, anchor ? p.substr(1) : p);
  for (std::size_t s1 = init - 1;; ++s1) {
    m.reset();
    const std::size_t e = m.match(s1, 0);
    if (e != std::string_view::npos) {
      if (!find) return m.push_captures(s1, e, true);
      lua_pushinteger(L, static_cast<lua_Integer>(s1) + 1);
      lua_pushinteger(L, static_cast<lua_Integer>(e));
      return m.push_captures(s1, e, false) + 2;
    }
    if (anchor || s1 >= s.size()) break;
  }
  luaL_pushfail(L);
  return 1;
}

int str_find(lua_State* L) {
  return find_or_match(L, true);
}
int str_match(lua_State* L) {
  return find_or_match(L, false);
}

// The iterator of gmatch; upvalues: subject, pattern, next start, end of the
// last match (-1: none).
int gmatch_step(lua_State* L) {
  std::size_t sl = 0, pl = 0;
  const char* s = lua_tolstring(L, lua_upvalueindex(1), &sl);
  const char* p = lua_tolstring(L, lua_upvalueindex(2), &pl);
  auto src = static_cast<std::size_t>(lua_tointeger(L, lua_upvalueindex(3)));
  const lua_Integer last = lua_tointeger(L, lua_upvalueindex(4));
  Matcher m(L, {s, sl}, {p, pl});
  for (; src <= sl; ++src) {
    m.reset();
    const std::size_t e = m.match(src, 0);
    if (e != std::string_view::npos && static_cast<lua_Integer>(e) != last) {
      lua_pushinteger(L, static_cast<lua_Integer>(e));
      lua_copy(L, -1, lua_upvalueindex(3));
      lua_replace(L, lua_upvalueindex(4));
      return m.push_captures(src, e, true);
    }
  }
  lua_pushinteger(L, static_cast<lua_Integer>(src));
  lua_replace(L, lua_upvalueindex(3));
  return 0;
}

int str_gmatch(lua_State* L) {
  const std::string_view s = check_view(L, 1);
  check_view(L, 2);
  std::size_t init = start_at(luaL_optinteger(L, 3, 1), s.size()) - 1;
  if (init > s.size()) init = s.size() + 1;  // starts after the end: no match
  lua_settop(L, 2);
  lua_pushinteger(L, static_cast<lua_Integer>(init));
  lua_pushinteger(L, -1);
  lua_pushcclosure(L, gmatch_step, 4);
  return 1;
}

// Appends the replacement of the match s..e to `out`; whether it changed
// the text.
bool replace(lua_State* L, const Matcher& m, std::string_view subject, std::size_t s, std::size_t e,
             std::string& out) {
  const int type = lua_type(L, 3);
  if (type == LUA_TSTRING || type == LUA_TNUMBER) {
    std::size_t len = 0;
    const char* r = lua_tolstring(L, 3, &len);
    for (std::size_t i = 0; i < len; ++i) {
      if (r[i] != kEsc) {
        out += r[i];
        continue;
      }
      const char c = ++i < len ? r[i] : '\0';
      if (c == kEsc) {
        out += c;
      } else if (c == '0') {
        out.append(subject.substr(s, e - s));
      } else if (std::isdigit(static_cast<unsigned char>(c))) {
        out += m.capture_text(c - '1', s, e);
      } else {
        luaL_error(L, "invalid use of '%c' in replacement string", kEsc);
      }
    }
    return true;
  }
  if (type == LUA_TFUNCTION) {
    lua_pushvalue(L, 3);
    const int n = m.push_captures(s, e, true);
    lua_call(L, n, 1);
  } else {  // a table
    m.push_capture(0, s, e);
    lua_gettable(L, 3);
  }
  if (!lua_toboolean(L, -1)) {  // nil or false: the match stays as it was
    lua_pop(L, 1);
    out.append(subject.substr(s, e - s));
    return false;
  }
  if (!lua_isstring(L, -1)) luaL_error(L, "invalid replacement value (a %s)", luaL_typename(L, -1));
  std::size_t len = 0;
  const char* text = lua_tolstring(L, -1, &len);
  out.append(text, len);
  lua_pop(L, 1);
  return true;
}

int str_gsub(lua_State* L) {
  const std::string_view s = check_view(L, 1);
  std::string_view p = check_view(L, 2);
  const int type = lua_type(L, 3);
  const lua_Integer most = luaL_optinteger(L, 4, static_cast<lua_Integer>(s.size()) + 1);
  luaL_argexpected(
      L, type == LUA_TNUMBER || type == LUA_TSTRING || type == LUA_TFUNCTION || type == LUA_TTABLE,
      3, "string/function/table");
  const bool anchor = !p.empty() && p[0] == '^';
  if (anchor) p.remove_prefix(1);
  Matcher m(L, s, p);
  std::string out;
  std::size_t src = 0, last = std::string_view::npos;
  lua_Integer n = 0;
  bool changed = false;
  while (n < most) {
    m.reset();
    const std::size_t e = m.match(src, 0);
    if (e != std::string_view::npos && e != last) {
      ++n;
      changed = replace(L, m, s, src, e, out) || changed;
      src = last = e;
    } else if (src < s.size()) {
      out += s[src++];
    } else {
      break;
    }
    if (anchor) break;
  }
  if (!changed) {
    lua_pushvalue(L, 1);
  } else {
    out.append(s.substr(src));
    lua_pushlstring(L, out.data(), out.size());
  }
  lua_pushinteger(L, n);
  return 2;
}

}  // namespace

void open_patterns(lua_State* L) {
  const luaL_Reg functions[] = {{"find", str_find},
                                {"match", str_match},
                                {"gmatch", str_gmatch},
                                {"gsub", str_gsub},
                                {nullptr, nullptr}};
  lua_getglobal(L, "string");  // also the strings' metatable's __index
  luaL_setfuncs(L, functions, 0);
  lua_pop(L, 1);
}

}  // namespace versor::lua

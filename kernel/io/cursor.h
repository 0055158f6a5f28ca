// Text cursors for the mesh readers (private to io/): lines cut at a
// comment character, and white-space separated tokens across lines, both
// with line numbers for messages.
#pragma once

#include <algorithm>
#include <cstddef>
#include <string_view>

namespace versor::io_detail {

// Blank other than a line break ('\r' counts as blank).
inline bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

// The lines of a text, numbered from 1, each cut at `comment` (if not '\0');
// '\r' counts as white space, so CRLF files read the same.
class Lines {
 public:
  explicit Lines(std::string_view text, char comment = '\0') : text_(text), comment_(comment) {}

  // Advances to the next line; false (and number() stays at the last line)
  // at the end of the text.
  bool next() {
    if (pos_ > text_.size() || (pos_ == text_.size() && number_ > 0)) return false;
    const std::size_t eol = std::min(text_.find('\n', pos_), text_.size());
    line_ = text_.substr(pos_, eol - pos_);
    if (comment_ != '\0') line_ = line_.substr(0, std::min(line_.find(comment_), line_.size()));
    pos_ = eol + 1;
    ++number_;
    return true;
  }
  // Advances to the next line that holds a token; false at the end.
  bool next_nonblank() {
    while (next()) {
      if (!blank()) return true;
    }
    return false;
  }
  // The next white-space separated token of the current line; false when
  // the line has no more.
  bool token(std::string_view& out) {
    std::size_t i = 0;
    while (i < line_.size() && is_space(line_[i])) ++i;
    std::size_t j = i;
    while (j < line_.size() && !is_space(line_[j])) ++j;
    out = line_.substr(i, j - i);
    line_.remove_prefix(j);
    return !out.empty();
  }
  bool blank() const {
    return std::all_of(line_.begin(), line_.end(), [](char c) { return is_space(c); });
  }
  std::size_t number() const { return number_ == 0 ? 1 : number_; }
  // Bytes of the text after the current line.
  std::size_t remaining() const { return pos_ >= text_.size() ? 0 : text_.size() - pos_; }

 private:
  std::string_view text_;
  char comment_;
  std::string_view line_;
  std::size_t pos_ = 0;
  std::size_t number_ = 0;
};

// White-space separated tokens across lines, each with its line number.
class Tokens {
 public:
  explicit Tokens(std::string_view text) : text_(text) {}

  // The next token; false at the end of the text.
  bool next(std::string_view& out) {
    while (pos_ < text_.size() && (is_space(text_[pos_]) || text_[pos_] == '\n')) {
      if (text_[pos_] == '\n') ++current_;
      ++pos_;
    }
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_]) && text_[pos_] != '\n') ++pos_;
    out = text_.substr(start, pos_ - start);
    if (out.empty()) return false;
    line_ = current_;
    return true;
  }
  // Skips what is left of the current line (a name after "solid").
  void skip_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }
  // The line of the last token returned (at the end of the text: of the last
  // token there was).
  std::size_t line() const { return line_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t current_ = 1;
  std::size_t line_ = 1;
};

}  // namespace versor::io_detail

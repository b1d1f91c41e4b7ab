#pragma once
// Plumbing shared by the surface readers: whole-file loading, a fast tokenizer over that buffer that
// knows line numbers (std::from_chars, no iostreams: 30k faces must parse in milliseconds), and the
// checks every reader applies to what it built.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/input_error.h"
#include "core/mesh/tri_mesh.h"

namespace advol {

// The file's bytes. InputError if it cannot be opened or read.
std::string read_whole_file(const std::string& path);

// Tokens are runs of non-blank bytes; '#' at the start of a token begins a comment to the end of the
// line. Every failure is an InputError "path: line N: message".
class TextCursor {
 public:
  // Refuses text that holds NUL bytes (a binary file under a text extension). `first_line` is the
  // line number of the first byte of `text` (for a body that follows a header).
  TextCursor(const std::string& path, std::string_view text, int first_line = 1);

  // Skips blanks, line ends and comments; false at the end of the text.
  bool more();
  // The next token, wherever it is; fails at the end of the text, saying `what` was expected.
  std::string_view token(const char* what);
  double number(const char* what) { return to_double(token(what), what); }
  long long integer(const char* what) { return to_integer(token(what), what); }
  // A count that must be >= 0 and no larger than the bytes left could possibly describe.
  long long count(const char* what);

  // Line mode: the next token on the current line only (false at a line end, comment or the end).
  bool token_on_line(std::string_view* tok);
  // Moves past the end of the current line; false if there is no next line.
  bool skip_line();

  // Finite double / integer in range of long long; the whole token must be the number.
  double to_double(std::string_view tok, const char* what) const;
  long long to_integer(std::string_view tok, const char* what) const;

  int line() const { return line_; }
  size_t bytes_left() const { return static_cast<size_t>(end_ - p_); }
  const std::string& path() const { return path_; }
  [[noreturn]] void fail(const std::string& message) const;

 private:
  void skip_blanks() {
    while (p_ < end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\r' || *p_ == '\f' || *p_ == '\v')) ++p_;
  }
  std::string path_;
  const char* p_;
  const char* end_;
  int line_;
};

// A token made safe to quote in a one-line message (shortened, control bytes escaped).
std::string quoted(std::string_view tok);
// Case-insensitive ASCII comparison.
bool iequals(std::string_view a, std::string_view b);

// Appends the fan triangulation (c0,ck,ck+1) of a polygon with n >= 3 corners.
void add_polygon_fan(std::vector<Tri>& faces, const int* corners, int n);

// Merges exactly equal coordinates (-0.0 == 0.0) of a triangle soup, 3 corners per triangle, into
// shared vertices in first-seen order: STL stores every triangle on its own.
TriMesh weld_triangle_soup(const std::vector<Vec3>& corners);

// The checks every reader ends with: at least one face, finite coordinates, indices in range.
void check_read_surface(const std::string& path, const TriMesh& mesh);

// Little-endian loads from raw bytes, independent of the host's byte order.
inline std::uint32_t load_u32_le(const unsigned char* b) {
  return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 | std::uint32_t(b[3]) << 24;
}
float load_f32_le(const unsigned char* b);

}  // namespace advol

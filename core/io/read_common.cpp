#include "core/io/read_common.h"

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <unordered_map>

namespace advol {

std::string read_whole_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw file_error(path, "is a folder, not a file");
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) throw file_error(path, std::string("cannot open (") + std::strerror(errno) + ")");
  std::string data;
  if (std::fseek(f.get(), 0, SEEK_END) == 0) {
    const long size = std::ftell(f.get());
    if (size > 0) data.reserve(static_cast<size_t>(size));
    std::fseek(f.get(), 0, SEEK_SET);
  }
  char buffer[1 << 16];
  size_t got;
  while ((got = std::fread(buffer, 1, sizeof buffer, f.get())) > 0) data.append(buffer, got);
  if (std::ferror(f.get())) throw file_error(path, std::string("read error (") + std::strerror(errno) + ")");
  return data;
}

TextCursor::TextCursor(const std::string& path, std::string_view text, int first_line)
    : path_(path), p_(text.data()), end_(text.data() + text.size()), line_(first_line) {
  if (const void* nul = std::memchr(text.data(), 0, text.size())) {
    const char* at = static_cast<const char*>(nul);
    for (const char* q = p_; q < at; ++q) line_ += *q == '\n';
    fail("binary data (NUL byte) in a text file");
  }
}

bool TextCursor::more() {
  while (p_ < end_) {
    skip_blanks();
    if (p_ == end_) break;
    if (*p_ == '\n') { ++line_; ++p_; continue; }
    if (*p_ == '#') { while (p_ < end_ && *p_ != '\n') ++p_; continue; }
    return true;
  }
  return false;
}

std::string_view TextCursor::token(const char* what) {
  if (!more()) fail(std::string("unexpected end of file (truncated?): expected ") + what);
  const char* start = p_;
  while (p_ < end_ && !std::isspace(static_cast<unsigned char>(*p_))) ++p_;
  return std::string_view(start, static_cast<size_t>(p_ - start));
}

long long TextCursor::count(const char* what) {
  const long long n = integer(what);
  if (n < 0) fail(std::string("negative ") + what + " " + std::to_string(n));
  if (static_cast<unsigned long long>(n) > bytes_left())
    fail(std::string(what) + " " + std::to_string(n) + " is more than the rest of the file can hold (truncated?)");
  return n;
}

bool TextCursor::token_on_line(std::string_view* tok) {
  skip_blanks();
  if (p_ == end_ || *p_ == '\n' || *p_ == '#') return false;
  const char* start = p_;
  while (p_ < end_ && !std::isspace(static_cast<unsigned char>(*p_))) ++p_;
  *tok = std::string_view(start, static_cast<size_t>(p_ - start));
  return true;
}

bool TextCursor::skip_line() {
  const void* nl = std::memchr(p_, '\n', static_cast<size_t>(end_ - p_));
  if (!nl) { p_ = end_; return false; }
  p_ = static_cast<const char*>(nl) + 1;
  ++line_;
  return p_ < end_;
}

double TextCursor::to_double(std::string_view tok, const char* what) const {
  const char* first = tok.data();
  const char* last = tok.data() + tok.size();
  if (first < last && *first == '+') ++first;  // from_chars refuses a leading '+'
  double value = 0;
  const auto result = std::from_chars(first, last, value);
  if (result.ec == std::errc::result_out_of_range)
    fail(std::string(what) + " " + quoted(tok) + " is out of the range of a double");
  if (result.ec != std::errc() || result.ptr != last || first == last)
    fail(std::string("expected ") + what + ", found " + quoted(tok));
  if (!std::isfinite(value)) fail(std::string("non-finite ") + what + " " + quoted(tok));
  return value;
}

long long TextCursor::to_integer(std::string_view tok, const char* what) const {
  const char* first = tok.data();
  const char* last = tok.data() + tok.size();
  if (first < last && *first == '+') ++first;
  long long value = 0;
  const auto result = std::from_chars(first, last, value);
  if (result.ec == std::errc::result_out_of_range) fail(std::string(what) + " " + quoted(tok) + " is too large");
  if (result.ec != std::errc() || result.ptr != last || first == last)
    fail(std::string("expected ") + what + " (an integer), found " + quoted(tok));
  return value;
}

void TextCursor::fail(const std::string& message) const {
  throw file_error(path_, "line " + std::to_string(line_) + ": " + message);
}

std::string quoted(std::string_view tok) {
  constexpr size_t kMax = 24;
  std::string out = "'";
  for (size_t i = 0; i < tok.size() && i < kMax; ++i) {
    const unsigned char c = static_cast<unsigned char>(tok[i]);
    if (c >= 32 && c < 127) {
      out += static_cast<char>(c);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    }
  }
  if (tok.size() > kMax) out += "...";
  return out + "'";
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

void add_polygon_fan(std::vector<Tri>& faces, const int* corners, int n) {
  for (int k = 1; k + 1 < n; ++k) faces.push_back({corners[0], corners[k], corners[k + 1]});
}

namespace {

struct ExactPointHash {
  size_t operator()(const Vec3& p) const {
    size_t h = 1469598103934665603ull;
    for (int i = 0; i < 3; ++i) {
      const double c = p[i] == 0.0 ? 0.0 : p[i];  // -0.0 and 0.0 are one point
      std::uint64_t bits;
      std::memcpy(&bits, &c, sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
      h ^= h >> 29;
    }
    return h;
  }
};
struct ExactPointEqual {
  bool operator()(const Vec3& a, const Vec3& b) const { return a.x() == b.x() && a.y() == b.y() && a.z() == b.z(); }
};

}  // namespace

TriMesh weld_triangle_soup(const std::vector<Vec3>& corners) {
  TriMesh mesh;
  std::unordered_map<Vec3, int, ExactPointHash, ExactPointEqual> index;
  index.reserve(corners.size() / 2 + 1);
  mesh.faces.reserve(corners.size() / 3);
  for (size_t t = 0; t + 2 < corners.size(); t += 3) {
    Tri face;
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = corners[t + k];
      auto [it, inserted] = index.emplace(p, static_cast<int>(mesh.vertices.size()));
      if (inserted) mesh.vertices.push_back(p);
      face[k] = it->second;
    }
    mesh.faces.push_back(face);
  }
  return mesh;
}

void check_read_surface(const std::string& path, const TriMesh& mesh) {
  if (mesh.faces.empty()) throw file_error(path, "no faces (empty mesh)");
  const long long nv = static_cast<long long>(mesh.vertices.size());
  for (size_t i = 0; i < mesh.vertices.size(); ++i)
    if (!mesh.vertices[i].allFinite())
      throw file_error(path, "vertex " + std::to_string(i + 1) + " has a non-finite coordinate");
  for (size_t f = 0; f < mesh.faces.size(); ++f)
    for (int v : mesh.faces[f])
      if (v < 0 || v >= nv)
        throw file_error(path, "face " + std::to_string(f + 1) + " refers to vertex " + std::to_string(v + 1) +
                                   ", but there are " + std::to_string(nv) + " vertices");
}

float load_f32_le(const unsigned char* b) {
  const std::uint32_t bits = load_u32_le(b);
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

}  // namespace advol

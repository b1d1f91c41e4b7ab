// VTK XML UnstructuredGrid (.vtu) reader, ASCII data only: enough XML to find the Piece, its
// Points, Cells, PointData and CellData, and the numbers inside each DataArray.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/io/input_error.h"
#include "core/io/read_common.h"
#include "core/io/tet_mesh_reader_detail.h"
#include "core/io/write_common.h"

namespace advol::detail {
namespace {

constexpr long long kVtkTetra = 10;

struct Element {
  std::map<std::string, std::string> attributes;
  size_t content_begin = 0;  // just after the opening tag
  size_t content_end = 0;    // at the closing tag (== content_begin for <x/>)
  size_t after = 0;          // just after the closing tag
};

class VtuText {
 public:
  VtuText(const std::string& path, std::string text) : path_(path), text_(std::move(text)) {}

  [[noreturn]] void fail(size_t at, const std::string& message) const {
    const long line = 1 + std::count(text_.begin(), text_.begin() + std::min(at, text_.size()), '\n');
    throw file_error(path_, "line " + std::to_string(line) + ": " + message);
  }

  // The first element <name ...> starting in [from, to); false if there is none.
  bool find(const std::string& name, size_t from, size_t to, Element* e) const {
    const std::string open = "<" + name;
    size_t at = from;
    while (true) {
      at = text_.find(open, at);
      if (at == std::string::npos || at >= to) return false;
      const char next = at + open.size() < text_.size() ? text_[at + open.size()] : '\0';
      if (next == ' ' || next == '>' || next == '/' || next == '\t' || next == '\n' || next == '\r') break;
      at += open.size();
    }
    const size_t tag_end = text_.find('>', at);
    if (tag_end == std::string::npos) fail(at, "unterminated <" + name + "> tag");
    const bool self_closing = text_[tag_end - 1] == '/';
    e->attributes = parse_attributes(at, at + open.size(), self_closing ? tag_end - 1 : tag_end);
    e->content_begin = tag_end + 1;
    if (self_closing) {
      e->content_end = e->after = tag_end + 1;
      return true;
    }
    const std::string close = "</" + name + ">";
    const size_t close_at = text_.find(close, e->content_begin);
    if (close_at == std::string::npos || close_at > to) fail(at, "<" + name + "> is never closed");
    e->content_end = close_at;
    e->after = close_at + close.size();
    return true;
  }

  Element require(const std::string& name, size_t from, size_t to) const {
    Element e;
    if (!find(name, from, to, &e)) fail(from, "no <" + name + "> element");
    return e;
  }

  std::vector<Element> all(const std::string& name, const Element& parent) const {
    std::vector<Element> out;
    Element e;
    size_t at = parent.content_begin;
    while (find(name, at, parent.content_end, &e)) {
      out.push_back(e);
      at = e.after;
    }
    return out;
  }

  // Exactly `expected` numbers inside a DataArray (ASCII only). Fields may hold nan and inf
  // (advol writes them as such); geometry and connectivity may not.
  std::vector<double> numbers(const Element& array, size_t expected, const std::string& what,
                              bool allow_non_finite = false) const {
    const auto format = array.attributes.find("format");
    if (format != array.attributes.end() && format->second != "ascii")
      fail(array.content_begin, "DataArray '" + what + "' is in " + format->second +
                                    " format; only ASCII .vtu files are supported");
    const int first_line =
        1 + static_cast<int>(std::count(text_.begin(), text_.begin() + array.content_begin, '\n'));
    TextCursor cursor(path_, std::string_view(text_).substr(array.content_begin, array.content_end - array.content_begin),
                      first_line);
    std::vector<double> values;
    values.reserve(expected);
    const std::string label = "value of " + what;
    while (values.size() < expected) {
      const std::string_view tok = cursor.token(label.c_str());
      values.push_back(allow_non_finite ? non_finite_or(cursor, tok, label) : cursor.to_double(tok, label.c_str()));
    }
    if (cursor.more()) cursor.fail("DataArray '" + what + "' has more than the " + std::to_string(expected) + " values expected");
    return values;
  }

  long long integer_attribute(const Element& e, const std::string& key, size_t at) const {
    const auto it = e.attributes.find(key);
    if (it == e.attributes.end()) fail(at, "missing attribute " + key);
    TextCursor cursor(path_, it->second);
    const long long n = cursor.to_integer(it->second, key.c_str());
    if (n < 0 || static_cast<size_t>(n) > text_.size()) fail(at, key + " " + quoted(it->second) + " is impossible for this file");
    return n;
  }

  const std::string& text() const { return text_; }

 private:
  static double non_finite_or(const TextCursor& cursor, std::string_view tok, const std::string& label) {
    std::string_view t = tok;
    const bool negative = !t.empty() && t[0] == '-';
    if (negative || (!t.empty() && t[0] == '+')) t.remove_prefix(1);
    if (iequals(t, "nan")) return std::numeric_limits<double>::quiet_NaN();
    if (iequals(t, "inf") || iequals(t, "infinity"))
      return negative ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
    return cursor.to_double(tok, label.c_str());
  }

  std::map<std::string, std::string> parse_attributes(size_t tag_start, size_t from, size_t to) const {
    std::map<std::string, std::string> out;
    size_t i = from;
    auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
    while (true) {
      while (i < to && blank(text_[i])) ++i;
      if (i >= to) break;
      const size_t eq = text_.find('=', i);
      if (eq == std::string::npos || eq >= to) fail(tag_start, "malformed attribute in a tag");
      std::string key = text_.substr(i, eq - i);
      while (!key.empty() && blank(key.back())) key.pop_back();
      size_t q = eq + 1;
      while (q < to && blank(text_[q])) ++q;
      if (q >= to || (text_[q] != '"' && text_[q] != '\'')) fail(tag_start, "attribute " + key + " has no quoted value");
      const size_t close = text_.find(text_[q], q + 1);
      if (close == std::string::npos || close >= to) fail(tag_start, "attribute " + key + " is not closed");
      out[key] = unescape(text_.substr(q + 1, close - q - 1));
      i = close + 1;
    }
    return out;
  }

  static std::string unescape(const std::string& s) {
    static const std::pair<const char*, char> entities[] = {
        {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
    std::string out;
    for (size_t i = 0; i < s.size(); ++i) {
      bool replaced = false;
      if (s[i] == '&')
        for (const auto& [entity, c] : entities)
          if (s.compare(i, std::char_traits<char>::length(entity), entity) == 0) {
            out += c;
            i += std::char_traits<char>::length(entity) - 1;
            replaced = true;
            break;
          }
      if (!replaced) out += s[i];
    }
    return out;
  }

  std::string path_;
  std::string text_;
};

std::string attribute_or(const Element& e, const std::string& key, const std::string& fallback) {
  const auto it = e.attributes.find(key);
  return it == e.attributes.end() ? fallback : it->second;
}

int components_of(const VtuText& vtu, const Element& e) {
  return e.attributes.count("NumberOfComponents")
             ? static_cast<int>(vtu.integer_attribute(e, "NumberOfComponents", e.content_begin))
             : 1;
}

// True for a whole number in [0, limit]: only then may a double read from the file be cast to an
// integer (a cast of an out-of-range double is undefined behaviour).
bool whole_number_in(double x, double limit) { return x >= 0 && x <= limit && x == std::floor(x); }

// Cell types that carry no volume and are skipped: vertex, poly-vertex, line, poly-line,
// triangle, triangle strip, polygon, pixel, quad.
bool is_lower_dimensional(long long type) { return type >= 1 && type <= 9; }

}  // namespace

RawTetMesh read_vtu_raw(const std::string& path, std::string whole_text) {
  const VtuText vtu(path, std::move(whole_text));
  const std::string& text = vtu.text();
  const Element file = vtu.require("VTKFile", 0, text.size());
  if (attribute_or(file, "type", "") != "UnstructuredGrid")
    vtu.fail(0, "not a VTK UnstructuredGrid file (type=\"" + attribute_or(file, "type", "") + "\")");
  if (text.find("<AppendedData") != std::string::npos)
    vtu.fail(text.find("<AppendedData"), "appended binary data is not supported; write the .vtu as ASCII");
  const Element grid = vtu.require("UnstructuredGrid", file.content_begin, file.content_end);
  const Element piece = vtu.require("Piece", grid.content_begin, grid.content_end);
  Element second_piece;
  if (vtu.find("Piece", piece.after, grid.content_end, &second_piece))
    vtu.fail(piece.after, "files with more than one <Piece> are not supported");
  const size_t np = static_cast<size_t>(vtu.integer_attribute(piece, "NumberOfPoints", piece.content_begin));
  const size_t nc = static_cast<size_t>(vtu.integer_attribute(piece, "NumberOfCells", piece.content_begin));

  RawTetMesh raw;
  const Element points = vtu.require("Points", piece.content_begin, piece.content_end);
  const Element coords = vtu.require("DataArray", points.content_begin, points.content_end);
  if (components_of(vtu, coords) != 3) vtu.fail(coords.content_begin, "Points must have 3 components");
  const std::vector<double> xyz = vtu.numbers(coords, 3 * np, "Points");
  raw.vertices.resize(np);
  for (size_t i = 0; i < np; ++i) raw.vertices[i] = Vec3(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);

  const Element cells = vtu.require("Cells", piece.content_begin, piece.content_end);
  std::map<std::string, Element> cell_arrays;
  for (const Element& e : vtu.all("DataArray", cells)) cell_arrays[attribute_or(e, "Name", "")] = e;
  for (const char* name : {"connectivity", "offsets", "types"})
    if (!cell_arrays.count(name)) vtu.fail(cells.content_begin, std::string("<Cells> has no '") + name + "' array");
  const std::vector<double> offsets = vtu.numbers(cell_arrays["offsets"], nc, "offsets");
  const std::vector<double> types = vtu.numbers(cell_arrays["types"], nc, "types");
  const double total = nc ? offsets.back() : 0.0;
  if (!whole_number_in(total, static_cast<double>(text.size())))
    vtu.fail(cell_arrays["offsets"].content_begin, "the last offset is impossible for this file");
  const std::vector<double> connectivity = vtu.numbers(cell_arrays["connectivity"], static_cast<size_t>(total), "connectivity");

  std::vector<size_t> kept_cells;
  double begin = 0;
  for (size_t c = 0; c < nc; ++c) {
    const double end = offsets[c];
    // Every offset is checked before it indexes `connectivity`, which holds `total` values.
    if (end < begin || !whole_number_in(end, total))
      vtu.fail(cell_arrays["offsets"].content_begin,
               "offsets are not increasing integers up to the last one (cell " + std::to_string(c) + ")");
    if (!whole_number_in(types[c], 255))  // VTK cell types are bytes
      vtu.fail(cell_arrays["types"].content_begin,
               "cell " + std::to_string(c) + " has type " + format_double(types[c]) + ", not a VTK cell type");
    const long long type = static_cast<long long>(types[c]);
    if (type == kVtkTetra) {
      if (end - begin != 4)
        vtu.fail(cell_arrays["offsets"].content_begin, "tetrahedron " + std::to_string(c) + " does not have 4 points");
      std::array<int, 4> tet;
      for (int k = 0; k < 4; ++k) {
        const double id = connectivity[static_cast<size_t>(begin) + k];
        if (id < 0 || id >= static_cast<double>(np) || id != static_cast<double>(static_cast<long long>(id)))
          vtu.fail(cell_arrays["connectivity"].content_begin,
                   "cell " + std::to_string(c) + " refers to point " + format_double(id) + " of " + std::to_string(np));
        tet[k] = static_cast<int>(id);
      }
      raw.tets.push_back(tet);
      kept_cells.push_back(c);
    } else if (!is_lower_dimensional(type)) {
      vtu.fail(cell_arrays["types"].content_begin,
               "cell " + std::to_string(c) + " has VTK type " + std::to_string(type) + "; only tetrahedra (10) are supported");
    }
    begin = end;
  }

  // Scalar fields; vectors and tensors are skipped.
  Element point_data, cell_data;
  if (vtu.find("PointData", piece.content_begin, piece.content_end, &point_data))
    for (const Element& e : vtu.all("DataArray", point_data)) {
      if (components_of(vtu, e) != 1) continue;
      const std::string name = attribute_or(e, "Name", "");
      raw.vertex_fields.emplace_back(name, vtu.numbers(e, np, name, true));
    }
  if (vtu.find("CellData", piece.content_begin, piece.content_end, &cell_data))
    for (const Element& e : vtu.all("DataArray", cell_data)) {
      if (components_of(vtu, e) != 1) continue;
      const std::string name = attribute_or(e, "Name", "");
      const std::vector<double> all = vtu.numbers(e, nc, name, true);
      std::vector<double> values(kept_cells.size());
      for (size_t i = 0; i < kept_cells.size(); ++i) values[i] = all[kept_cells[i]];
      raw.tet_fields.emplace_back(name, std::move(values));
    }
  return raw;
}

}  // namespace advol::detail

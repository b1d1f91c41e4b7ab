#include "experiments/tables/text_table.h"

#include <cmath>
#include <cstdio>

namespace advol {
namespace {

std::string markdown_cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::string to_markdown(const std::vector<TextTable>& tables) {
  std::string out;
  for (const auto& t : tables) {
    if (!out.empty()) out += "\n";
    if (!t.title.empty()) out += "### " + t.title + "\n\n";
    auto line = [&](const std::vector<std::string>& cells) {
      out += "|";
      for (const auto& c : cells) out += " " + markdown_cell(c) + " |";
      out += "\n";
    };
    line(t.header);
    out += "|";
    for (size_t i = 0; i < t.header.size(); ++i) out += i < t.text_columns ? "---|" : "---:|";
    out += "\n";
    for (const auto& r : t.rows) line(r);
    if (!t.notes.empty()) {
      out += "\n";
      for (const auto& n : t.notes) out += n + "\n";
    }
  }
  return out;
}

std::string to_csv(const TextTable& table) {
  std::string out;
  auto line = [&](const std::vector<std::string>& cells) {
    for (size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + csv_cell(cells[i]);
    out += "\n";
  };
  line(table.header);
  for (const auto& r : table.rows) line(r);
  return out;
}

TextTable merge_columns(const std::vector<TextTable>& tables, size_t shared_columns) {
  TextTable merged;
  for (size_t k = 0; k < tables.size(); ++k) {
    const size_t skip = k == 0 ? 0 : shared_columns;
    const auto& t = tables[k];
    merged.header.insert(merged.header.end(), t.header.begin() + std::min(skip, t.header.size()), t.header.end());
    for (size_t r = 0; r < t.rows.size(); ++r) {
      if (merged.rows.size() <= r) merged.rows.emplace_back();
      const auto& row = t.rows[r];
      merged.rows[r].insert(merged.rows[r].end(), row.begin() + std::min(skip, row.size()), row.end());
    }
  }
  return merged;
}

std::string format_fixed(double value, int decimals) {
  if (!std::isfinite(value)) return kMissing;
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

std::string format_general(double value, int significant) {
  if (!std::isfinite(value)) return kMissing;
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", significant, value);
  return buffer;
}

}  // namespace advol

#pragma once
// A table of text cells rendered as GitHub Markdown or CSV (RFC 4180 quoting).
#include <string>
#include <vector>

namespace advol {

struct TextTable {
  std::string title;                          // a heading in Markdown; not in CSV
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> notes;             // lines under the table in Markdown
  size_t text_columns = 1;                    // the first columns are left-aligned text, the rest numbers
};

std::string to_markdown(const std::vector<TextTable>& tables);
std::string to_csv(const TextTable& table);

// The tables side by side (same rows, in the same order); the first `shared_columns` columns of the
// second and later tables are dropped (they repeat the first table's).
TextTable merge_columns(const std::vector<TextTable>& tables, size_t shared_columns);

// Number formats for the tables: "-" for a missing value.
std::string format_fixed(double value, int decimals);
std::string format_general(double value, int significant = 3);
inline constexpr const char* kMissing = "-";

}  // namespace advol

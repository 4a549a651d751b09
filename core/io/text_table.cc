#include "core/io/text_table.h"

#include <algorithm>

#include "core/common/names.h"

namespace suspopt {
namespace {

// Code points (the columns a terminal gives text without wide characters).
std::size_t Width(const std::string& text) {
  std::size_t width = 0;
  for (const char c : text) width += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  return width;
}

std::string Cell(const std::vector<std::string>& row, std::size_t k) {
  return k < row.size() ? Printable(row[k], 200) : std::string();
}

}  // namespace

std::string TextTable::Aligned() const {
  std::vector<std::size_t> widths(header_.size(), 0);
  const auto measure = [&](const std::vector<std::string>& row) {
    for (std::size_t k = 0; k < widths.size(); ++k) {
      widths[k] = std::max(widths[k], Width(Cell(row, k)));
    }
  };
  measure(header_);
  for (const auto& row : rows_) measure(row);
  std::string out;
  const auto line = [&](const std::vector<std::string>& row) {
    std::string text;
    for (std::size_t k = 0; k < widths.size(); ++k) {
      const std::string cell = Cell(row, k);
      text += cell;
      if (k + 1 < widths.size()) text += std::string(widths[k] - Width(cell) + 2, ' ');
    }
    text.erase(text.find_last_not_of(' ') + 1);
    out += text + "\n";
  };
  line(header_);
  for (const auto& row : rows_) line(row);
  return out;
}

std::string TextTable::Markdown() const {
  const auto line = [&](const std::vector<std::string>& row) {
    std::string text = "|";
    for (std::size_t k = 0; k < header_.size(); ++k) {
      std::string cell;
      for (const char c : Cell(row, k)) {
        if (c == '|' || c == '\\') cell += '\\';
        cell += c;
      }
      text += " " + cell + " |";
    }
    return text + "\n";
  };
  std::string out = line(header_) + "|";
  for (std::size_t k = 0; k < header_.size(); ++k) out += " --- |";
  out += "\n";
  for (const auto& row : rows_) out += line(row);
  return out;
}

}  // namespace suspopt

// A table of text cells, rendered for a terminal (aligned columns) or for a Markdown file (a pipe
// table with the characters that would break it escaped): one table, two audiences, no Markdown
// escapes on the terminal.
#pragma once

#include <string>
#include <vector>

namespace suspopt {

class TextTable {
 public:
  explicit TextTable(std::vector<std::string> header) : header_(std::move(header)) {}
  // A row of at most as many cells as the header has (missing cells are empty).
  void AddRow(std::vector<std::string> cells) { rows_.push_back(std::move(cells)); }
  std::size_t rows() const { return rows_.size(); }

  // Columns padded to their widest cell (counted in UTF-8 code points), two spaces apart; every
  // cell on one line (core/common/names.h Printable).
  std::string Aligned() const;
  // "| a | b |" rows under a "| --- |" rule, with '|' and '\' escaped in the cells.
  std::string Markdown() const;

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace suspopt

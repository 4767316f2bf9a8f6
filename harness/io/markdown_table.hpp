#pragma once
// One Markdown table writer for every table the harness prints (report.md, pairwise.md,
// time_offset.md, ...): a header row, the alignment rule, then the rows, so each table states what its
// columns are once and the pipes and rules are written in one place. The Python side has its twin,
// scripts/markdown.py.
#include <string>
#include <vector>

namespace rgbd {

class MarkdownTable {
 public:
  /// align: one character per column, 'l' (left: ---) or 'r' (right: ---:).
  MarkdownTable(std::vector<std::string> header, std::string align);

  /// Cells as given (a '|' inside one is the caller's to replace); an empty cell is written as one space.
  /// Throws std::logic_error when the count differs from the header's: a programming error.
  MarkdownTable& row(std::vector<std::string> cells);

  size_t rows() const { return rows_.size(); }
  /// "| a | b |\n|---|---:|\n| ... |\n", one line per row.
  std::string str() const;

 private:
  std::vector<std::string> header_;
  std::string align_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace rgbd

#include "harness/io/markdown_table.hpp"

#include <stdexcept>

namespace rgbd {
namespace {

std::string line(const std::vector<std::string>& cells) {
  std::string out = "|";
  for (const auto& c : cells) out += c.empty() ? " |" : " " + c + " |";
  return out + "\n";
}

}  // namespace

MarkdownTable::MarkdownTable(std::vector<std::string> header, std::string align)
    : header_(std::move(header)), align_(std::move(align)) {
  if (align_.size() != header_.size())
    throw std::logic_error("MarkdownTable: " + std::to_string(header_.size()) + " columns but " +
                           std::to_string(align_.size()) + " alignments");
  for (char a : align_)
    if (a != 'l' && a != 'r') throw std::logic_error(std::string("MarkdownTable: alignment '") + a + "' is not l or r");
}

MarkdownTable& MarkdownTable::row(std::vector<std::string> cells) {
  if (cells.size() != header_.size())
    throw std::logic_error("MarkdownTable: a row of " + std::to_string(cells.size()) + " cells in a table of " +
                           std::to_string(header_.size()) + " columns");
  rows_.push_back(std::move(cells));
  return *this;
}

std::string MarkdownTable::str() const {
  std::string rule = "|";
  for (char a : align_) rule += a == 'r' ? "---:|" : "---|";
  std::string out = line(header_) + rule + "\n";
  for (const auto& r : rows_) out += line(r);
  return out;
}

}  // namespace rgbd

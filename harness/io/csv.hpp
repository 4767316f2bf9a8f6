#pragma once
// Minimal RFC 4180 CSV: fields with commas, quotes or newlines are quoted.
#include <map>
#include <string>
#include <vector>

namespace rgbd {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  /// Column index by name, or -1.
  int column(const std::string& name) const;
};

std::string to_csv(const CsvTable& table);
/// InputError naming the file on a missing file or a row with a different column count.
CsvTable read_csv(const std::string& path);
/// The same for CSV text already in memory (a decompressed file); `path` names it in the errors.
CsvTable parse_csv(const std::string& text, const std::string& path);
/// `path`, or its gzipped copy `path`.gz (the committed form of per-pair and per-frame files): InputError
/// naming the file when neither exists or the gzip file is cut short.
CsvTable read_csv_or_gz(const std::string& path);
/// Whether `path` or `path`.gz exists.
bool csv_or_gz_exists(const std::string& path);

/// v with `digits` decimals; `if_not_finite` for NaN / infinity (an empty CSV field, a dash in a table).
std::string format_fixed(double v, int digits, const char* if_not_finite = "");
/// A Markdown table cell: `digits` decimals, an en dash for a value that is not finite.
inline std::string format_cell(double v, int digits = 6) { return format_fixed(v, digits, "\u2013"); }

/// A CSV field as a number; NaN for an empty or non-numeric field.
double parse_number(const std::string& field);

/// Median of the finite values (numpy's rule for an even count); NaN if there are none.
double median_of_finite(std::vector<double> values);

/// Builds a table from rows given as name -> value, with the `first` columns first and the rest sorted
/// by name.
CsvTable table_from_rows(const std::vector<std::map<std::string, std::string>>& rows,
                         const std::vector<std::string>& first);

}  // namespace rgbd

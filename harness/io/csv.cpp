#include "harness/io/csv.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "harness/core/error.hpp"

#include <zlib.h>

namespace rgbd {
namespace {

std::string escape(const std::string& f) {
  if (f.find_first_of(",\"\n\r") == std::string::npos) return f;
  std::string out = "\"";
  for (char c : f) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

int CsvTable::column(const std::string& name) const {
  auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? -1 : int(it - header.begin());
}

std::string to_csv(const CsvTable& t) {
  std::string out;
  auto line = [&](const std::vector<std::string>& fields) {
    for (size_t i = 0; i < fields.size(); ++i) out += (i ? "," : "") + escape(fields[i]);
    out += "\n";
  };
  line(t.header);
  for (const auto& r : t.rows) line(r);
  return out;
}

CsvTable read_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_csv(ss.str(), path);
}

namespace {
/// The bytes of a gzip file (zlib), or InputError naming the file.
std::string gunzip(const std::string& gz) {
  gzFile f = gzopen(gz.c_str(), "rb");
  if (!f) throw InputError(gz + ": cannot open");
  std::string text;
  char buffer[1 << 16];
  int n = 0;
  while ((n = gzread(f, buffer, sizeof buffer)) > 0) text.append(buffer, size_t(n));
  gzclose(f);
  if (n < 0) throw InputError(gz + ": not a complete gzip file");
  return text;
}
}  // namespace

bool csv_or_gz_exists(const std::string& path) {
  return std::filesystem::exists(path) || std::filesystem::exists(path + ".gz");
}

CsvTable read_csv_or_gz(const std::string& path) {
  if (std::filesystem::exists(path)) return read_csv(path);
  const std::string gz = path + ".gz";
  if (!std::filesystem::exists(gz)) throw InputError(path + ": no such file (nor " + gz + ")");
  return parse_csv(gunzip(gz), gz);
}

CsvTable parse_csv(const std::string& text, const std::string& path) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string field;
  bool quoted = false, any = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"')
        field += '"', ++i;
      else if (c == '"')
        quoted = false;
      else
        field += c;
    } else if (c == '"') {
      quoted = true;
      any = true;
    } else if (c == ',') {
      record.push_back(field);
      field.clear();
      any = true;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      if (any || !field.empty()) {
        record.push_back(field);
        records.push_back(record);
      }
      record.clear();
      field.clear();
      any = false;
    } else {
      field += c;
      any = true;
    }
  }
  if (quoted) throw InputError(path + ": unterminated quoted field");
  if (any || !field.empty()) {
    record.push_back(field);
    records.push_back(record);
  }
  CsvTable t;
  if (records.empty()) throw InputError(path + ": empty CSV");
  t.header = records[0];
  for (size_t r = 1; r < records.size(); ++r) {
    if (records[r].size() != t.header.size())
      throw InputError(path + ": row " + std::to_string(r + 1) + " has " + std::to_string(records[r].size()) +
                       " fields, header has " + std::to_string(t.header.size()));
    t.rows.push_back(records[r]);
  }
  return t;
}

std::string format_fixed(double v, int digits, const char* if_not_finite) {
  if (!std::isfinite(v)) return if_not_finite;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

double parse_number(const std::string& s) {
  if (s.empty()) return NAN;
  try {
    return std::stod(s);
  } catch (const std::exception&) {
    return NAN;
  }
}

double median_of_finite(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

CsvTable table_from_rows(const std::vector<std::map<std::string, std::string>>& rows,
                         const std::vector<std::string>& first) {
  CsvTable t;
  t.header = first;
  for (const auto& r : rows)
    for (const auto& kv : r)
      if (std::find(t.header.begin(), t.header.end(), kv.first) == t.header.end()) t.header.push_back(kv.first);
  for (const auto& r : rows) {
    std::vector<std::string> line;
    for (const auto& h : t.header) {
      auto it = r.find(h);
      line.push_back(it == r.end() ? "" : it->second);
    }
    t.rows.push_back(line);
  }
  return t;
}

}  // namespace rgbd

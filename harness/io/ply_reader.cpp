#include "harness/io/ply_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "harness/core/error.hpp"

namespace rgbd {
namespace {

enum class Scalar { i8, u8, i16, u16, i32, u32, f32, f64 };

Scalar scalar_type(const std::string& t, const std::string& path) {
  if (t == "char" || t == "int8") return Scalar::i8;
  if (t == "uchar" || t == "uint8") return Scalar::u8;
  if (t == "short" || t == "int16") return Scalar::i16;
  if (t == "ushort" || t == "uint16") return Scalar::u16;
  if (t == "int" || t == "int32") return Scalar::i32;
  if (t == "uint" || t == "uint32") return Scalar::u32;
  if (t == "float" || t == "float32") return Scalar::f32;
  if (t == "double" || t == "float64") return Scalar::f64;
  throw InputError(path + ": unknown PLY property type '" + t + "'");
}

size_t scalar_size(Scalar s) {
  static const size_t sizes[] = {1, 1, 2, 2, 4, 4, 4, 8};
  return sizes[int(s)];
}

struct Property {
  std::string name;
  Scalar type = Scalar::f32;
  bool list = false;
  Scalar count_type = Scalar::u8;
};

struct Element {
  std::string name;
  size_t count = 0;
  std::vector<Property> properties;
};

enum class Format { ascii, little, big };

/// The value of type T in the first sizeof(T) bytes (already in this machine's order).
template <typename T>
double as(const unsigned char* b) {
  T v;
  std::memcpy(&v, b, sizeof v);
  return double(v);
}

/// The file's bytes after the header and a cursor over them; every read checks the end first.
class Body {
 public:
  Body(std::string bytes, size_t start, Format f, std::string path)
      : bytes_(std::move(bytes)), pos_(start), start_(start), format_(f), path_(std::move(path)) {
    if (f == Format::ascii) text_.str(bytes_.substr(start));
  }
  double read(Scalar s) {
    if (format_ == Format::ascii) return read_ascii();
    const size_t n = scalar_size(s);
    if (pos_ + n > bytes_.size()) throw InputError(path_ + ": PLY body ends early (truncated file)");
    unsigned char b[8];
    std::memcpy(b, bytes_.data() + pos_, n);
    pos_ += n;
    if (format_ == Format::big) std::reverse(b, b + n);  // this reader runs on little-endian x86-64
    switch (s) {
      case Scalar::i8:
        return as<int8_t>(b);
      case Scalar::u8:
        return as<uint8_t>(b);
      case Scalar::i16:
        return as<int16_t>(b);
      case Scalar::u16:
        return as<uint16_t>(b);
      case Scalar::i32:
        return as<int32_t>(b);
      case Scalar::u32:
        return as<uint32_t>(b);
      case Scalar::f32:
        return as<float>(b);
      case Scalar::f64:
        return as<double>(b);
    }
    return 0;
  }
  /// Bytes left, which bound an element count before anything is allocated (a value takes at least one byte
  /// in binary and at least one character in ASCII; the ASCII bound counts from the body's start).
  size_t remaining() const { return bytes_.size() - (format_ == Format::ascii ? start_ : pos_); }

 private:
  double read_ascii() {
    double v;
    if (!(text_ >> v)) throw InputError(path_ + ": PLY body ends early or holds a non-number");
    return v;
  }
  std::string bytes_;
  size_t pos_, start_;
  Format format_;
  std::string path_;
  std::istringstream text_;
};

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot be opened");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The header's elements and where the body starts.
std::vector<Element> parse_header(const std::string& bytes, const std::string& path, Format& format, size_t& body) {
  if (bytes.compare(0, 4, "ply\n") != 0 && bytes.compare(0, 5, "ply\r\n") != 0)
    throw InputError(path + ": not a PLY file (no 'ply' magic line)");
  const size_t end = bytes.find("end_header");
  if (end == std::string::npos) throw InputError(path + ": PLY header has no end_header line");
  body = bytes.find('\n', end);
  if (body == std::string::npos) throw InputError(path + ": PLY file ends after its header");
  ++body;
  std::istringstream header(bytes.substr(0, end));
  std::vector<Element> elements;
  std::string line;
  bool have_format = false;
  while (std::getline(header, line)) {
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "format") {
      std::string f;
      words >> f;
      if (f == "ascii")
        format = Format::ascii;
      else if (f == "binary_little_endian")
        format = Format::little;
      else if (f == "binary_big_endian")
        format = Format::big;
      else
        throw InputError(path + ": unknown PLY format '" + f + "'");
      have_format = true;
    } else if (key == "element") {
      Element e;
      long long count = -1;
      words >> e.name >> count;
      if (e.name.empty() || count < 0) throw InputError(path + ": bad PLY element line '" + line + "'");
      e.count = size_t(count);
      elements.push_back(e);
    } else if (key == "property") {
      if (elements.empty()) throw InputError(path + ": PLY property before any element");
      Property p;
      std::string type;
      words >> type;
      if (type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type >> p.name;
        p.list = true;
        p.count_type = scalar_type(count_type, path);
        p.type = scalar_type(item_type, path);
      } else {
        p.type = scalar_type(type, path);
        words >> p.name;
      }
      elements.back().properties.push_back(p);
    }
  }
  if (!have_format) throw InputError(path + ": PLY header has no format line");
  return elements;
}

int index_of(const Element& e, std::initializer_list<const char*> names) {
  for (size_t i = 0; i < e.properties.size(); ++i)
    for (const char* n : names)
      if (e.properties[i].name == n && !e.properties[i].list) return int(i);
  return -1;
}

void read_vertices(const Element& e, Body& body, const std::string& scalar, PlyData& out, const std::string& path) {
  const int x = index_of(e, {"x"}), y = index_of(e, {"y"}), z = index_of(e, {"z"});
  if (x < 0 || y < 0 || z < 0) throw InputError(path + ": PLY vertices have no x, y, z");
  const int r = index_of(e, {"red", "r"}), g = index_of(e, {"green", "g"}), b = index_of(e, {"blue", "b"});
  const int s = scalar.empty() ? -1 : index_of(e, {scalar.c_str()});
  out.has_colour = r >= 0 && g >= 0 && b >= 0;
  if (e.count > body.remaining() / std::max<size_t>(1, e.properties.size()))
    throw InputError(path + ": PLY header declares " + std::to_string(e.count) + " vertices, more than the file holds");
  out.vertices.resize(e.count);
  if (s >= 0) out.scalar.resize(e.count);
  std::vector<double> v(e.properties.size());
  for (size_t i = 0; i < e.count; ++i) {
    for (size_t k = 0; k < e.properties.size(); ++k) {
      const Property& p = e.properties[k];
      if (!p.list) {
        v[k] = body.read(p.type);
        continue;
      }
      const double n = body.read(p.count_type);
      for (long j = 0; j < long(n); ++j) body.read(p.type);
    }
    ColoredPoint& q = out.vertices[i];
    q.xyz = Eigen::Vector3f(float(v[x]), float(v[y]), float(v[z]));
    if (out.has_colour) {  // float colours are in [0, 1]
      const double k = e.properties[r].type == Scalar::f32 || e.properties[r].type == Scalar::f64 ? 255.0 : 1.0;
      auto byte = [&](int c) { return uint8_t(std::clamp(std::lround(v[c] * k), 0L, 255L)); };
      q.r = byte(r), q.g = byte(g), q.b = byte(b);
    }
    if (s >= 0) out.scalar[i] = float(v[s]);
  }
}

void read_faces(const Element& e, Body& body, PlyData& out, const std::string& path) {
  int list = -1;
  for (size_t i = 0; i < e.properties.size(); ++i)
    if (e.properties[i].list && (e.properties[i].name == "vertex_indices" || e.properties[i].name == "vertex_index"))
      list = int(i);
  if (list < 0) throw InputError(path + ": PLY faces have no vertex_indices list");
  if (e.count > body.remaining()) throw InputError(path + ": PLY header declares more faces than the file holds");
  out.faces.reserve(std::min<size_t>(e.count, 1 << 24));
  std::vector<uint32_t> polygon;
  for (size_t i = 0; i < e.count; ++i)
    for (size_t k = 0; k < e.properties.size(); ++k) {
      const Property& p = e.properties[k];
      if (!p.list) {
        body.read(p.type);
        continue;
      }
      const double n = body.read(p.count_type);
      if (n < 0 || n > 1e6) throw InputError(path + ": PLY face " + std::to_string(i) + " has a bad vertex count");
      polygon.resize(size_t(n));
      for (auto& idx : polygon) {
        const double value = body.read(p.type);
        if (value < 0 || value >= double(out.vertices.size()))
          throw InputError(path + ": PLY face " + std::to_string(i) + " refers to vertex " +
                           std::to_string(long(value)) + " of " + std::to_string(out.vertices.size()));
        idx = uint32_t(value);
      }
      if (int(k) != list) continue;
      for (size_t j = 2; j < polygon.size(); ++j)
        out.faces.push_back(Triangle{{polygon[0], polygon[j - 1], polygon[j]}});
    }
}

}  // namespace

PlyData read_ply(const std::string& path, const std::string& scalar_property) {
  std::string bytes = read_all(path);
  Format format = Format::ascii;
  size_t start = 0;
  const std::vector<Element> elements = parse_header(bytes, path, format, start);
  Body body(std::move(bytes), start, format, path);
  PlyData out;
  bool vertices = false;
  for (const Element& e : elements) {
    if (e.name == "vertex") {
      read_vertices(e, body, scalar_property, out, path);
      vertices = true;
    } else if (e.name == "face") {
      if (!vertices) throw InputError(path + ": PLY faces come before the vertices");
      read_faces(e, body, out, path);
    } else {
      for (size_t i = 0; i < e.count; ++i)  // any other element: read past it
        for (const Property& p : e.properties) {
          const double n = p.list ? body.read(p.count_type) : 1;
          for (long j = 0; j < long(n); ++j) body.read(p.type);
        }
    }
  }
  if (!vertices) throw InputError(path + ": PLY file has no vertex element");
  return out;
}

}  // namespace rgbd

#include "horopter/sim/mesh_io.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <system_error>

#include "horopter/error.hpp"

namespace horopter::sim {
namespace {

std::string lower_ext(const std::string& p) {
  const auto dot = p.find_last_of('.');
  std::string e = dot == std::string::npos ? "" : p.substr(dot + 1);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

void add_polygon(TriangleMesh& m, const std::vector<int>& idx, const std::string& path) {
  const int n = static_cast<int>(m.vertices.size());
  for (int i : idx)
    if (i < 0 || i >= n) throw IoError("mesh: face index out of range", path, std::to_string(i));
  for (std::size_t k = 2; k < idx.size(); ++k) m.faces.push_back({idx[0], idx[k - 1], idx[k]});
}

int type_size(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

double read_binary(std::istream& in, const std::string& t, bool big, const std::string& path) {
  const int n = type_size(t);
  unsigned char b[8];
  if (n == 0) throw IoError("ply: unknown property type", path, t);
  if (!in.read(reinterpret_cast<char*>(b), n)) throw IoError("ply: file is truncated", path);
  if (big != (std::endian::native == std::endian::big))  // a loop: GCC 12 -O3 warns falsely on std::reverse here
    for (int i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
  auto as = [&](auto v) { std::memcpy(&v, b, sizeof v); return static_cast<double>(v); };
  if (t == "char" || t == "int8") return as(std::int8_t{});
  if (t == "uchar" || t == "uint8") return as(std::uint8_t{});
  if (t == "short" || t == "int16") return as(std::int16_t{});
  if (t == "ushort" || t == "uint16") return as(std::uint16_t{});
  if (t == "int" || t == "int32") return as(std::int32_t{});
  if (t == "uint" || t == "uint32") return as(std::uint32_t{});
  if (t == "float" || t == "float32") return as(float{});
  return as(double{});
}

struct Property {
  std::string name, type, count_type;  // count_type non-empty for lists
};
struct Element {
  std::string name;
  long count = 0;
  std::vector<Property> props;
};

}  // namespace

TriangleMesh load_off(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IoError("mesh: cannot open the file", path);
  // Tokens, skipping comments.
  std::stringstream body;
  std::string line;
  while (std::getline(in, line)) {
    const auto h = line.find('#');
    body << (h == std::string::npos ? line : line.substr(0, h)) << '\n';
  }
  std::string magic;
  body >> magic;
  if (magic != "OFF") throw IoError("off: the file does not start with OFF", path, magic);
  long nv = 0, nf = 0, ne = 0;
  if (!(body >> nv >> nf >> ne) || nv < 0 || nf < 0) throw IoError("off: bad header counts", path);
  // The counts' budget, before anything is allocated: a vertex takes at least
  // 6 bytes of text ("0 0 0\n"), a face at least 8 ("3 0 1 2\n"), so a header
  // that claims more than the file can hold is malformed (not std::bad_alloc).
  const auto text = static_cast<long double>(body.str().size());
  if (static_cast<long double>(nv) * 6 + static_cast<long double>(nf) * 8 > text)
    throw IoError("off: the header counts are more than the file can hold (6 bytes a vertex, 8 a face)", path,
                  std::to_string(nv) + " vertices, " + std::to_string(nf) + " faces in " +
                      std::to_string(body.str().size()) + " bytes");
  TriangleMesh m;
  m.vertices.resize(static_cast<std::size_t>(nv));
  for (auto& v : m.vertices)
    if (!(body >> v.x() >> v.y() >> v.z())) throw IoError("off: file is truncated in the vertex list", path);
  for (long f = 0; f < nf; ++f) {
    int k = 0;
    // k indices take at least 2k bytes of text ("0 "): a larger k is malformed (not std::bad_alloc).
    if (!(body >> k) || k < 3 || static_cast<long double>(k) * 2 > text) throw IoError("off: bad face", path, std::to_string(f));
    std::vector<int> idx(static_cast<std::size_t>(k));
    for (int& i : idx)
      if (!(body >> i)) throw IoError("off: file is truncated in the face list", path);
    std::getline(body, line);  // optional colour
    add_polygon(m, idx, path);
  }
  return m;
}

TriangleMesh load_ply(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("mesh: cannot open the file", path);
  std::string line;
  std::getline(in, line);
  if (line.rfind("ply", 0) != 0) throw IoError("ply: the file does not start with ply", path);
  std::string format;
  std::vector<Element> elems;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream ls(line);
    std::string kw;
    ls >> kw;
    if (kw == "format") {
      ls >> format;
    } else if (kw == "element") {
      Element e;
      ls >> e.name >> e.count;
      if (e.count < 0) throw IoError("ply: bad element count", path, e.name + " " + std::to_string(e.count));
      elems.push_back(e);
    } else if (kw == "property") {
      if (elems.empty()) throw IoError("ply: property before any element", path);
      Property p;
      std::string t;
      ls >> t;
      if (t == "list") {
        ls >> p.count_type >> p.type >> p.name;
      } else {
        p.type = t;
        ls >> p.name;
      }
      elems.back().props.push_back(p);
    } else if (kw == "end_header") {
      break;
    }
  }
  if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
    throw IoError("ply: unknown format", path, format);
  const bool ascii = format == "ascii", big = format == "binary_big_endian";
  // The counts' budget, before anything is allocated: a row takes at least
  // one byte a value in ASCII and its properties' sizes in binary (a list at
  // least its count), so a header that claims more rows than the rest of the
  // file can hold is malformed (not a loop over 1e12 rows or std::bad_alloc).
  {
    std::error_code ec;
    const auto total = std::filesystem::file_size(path, ec);
    const auto at = in.tellg();
    const long double rest = ec || at < 0 ? 0.0L : static_cast<long double>(total) - static_cast<long double>(at);
    long double need = 0;
    for (const auto& e : elems) {
      long double row = 0;
      for (const auto& p : e.props) row += ascii ? 1 : type_size(p.count_type.empty() ? p.type : p.count_type);
      if (e.count > 0 && !(row > 0))
        throw IoError("ply: an element with rows but no properties (or a property of unknown type)", path,
                      e.name + " " + std::to_string(e.count));
      need += row * static_cast<long double>(e.count);
    }
    if (need > rest)
      throw IoError("ply: the element counts are more than the file can hold", path,
                    std::to_string(static_cast<long long>(std::min(need, 9e18L))) + " bytes needed, " +
                        std::to_string(static_cast<long long>(rest)) + " after the header");
  }
  TriangleMesh m;
  auto read = [&](const std::string& type) -> double {
    if (!ascii) return read_binary(in, type, big, path);
    double v;
    if (!(in >> v)) throw IoError("ply: file is truncated", path);
    return v;
  };
  for (const auto& e : elems) {
    int ix = -1, iy = -1, iz = -1;
    for (std::size_t k = 0; k < e.props.size(); ++k) {
      if (e.props[k].name == "x") ix = static_cast<int>(k);
      if (e.props[k].name == "y") iy = static_cast<int>(k);
      if (e.props[k].name == "z") iz = static_cast<int>(k);
    }
    for (long r = 0; r < e.count; ++r) {
      Eigen::Vector3f v = Eigen::Vector3f::Zero();
      std::vector<int> idx;
      for (std::size_t k = 0; k < e.props.size(); ++k) {
        const auto& p = e.props[k];
        if (!p.count_type.empty()) {
          const double c = read(p.count_type);
          if (!(c >= 0 && c <= 1000 && c == std::floor(c))) throw IoError("ply: bad list length", path, std::to_string(c));
          std::vector<int> vals(static_cast<std::size_t>(c));
          for (int& x : vals) {
            const double v = read(p.type);  // an index: an integer that an int holds
            if (!(std::abs(v) <= std::numeric_limits<int>::max() && v == std::floor(v)))
              throw IoError("ply: a list value is not an integer of int range", path, std::to_string(v));
            x = static_cast<int>(v);
          }
          if (e.name == "face" && (p.name == "vertex_indices" || p.name == "vertex_index")) idx = vals;
        } else {
          const double x = read(p.type);
          if (static_cast<int>(k) == ix) v.x() = static_cast<float>(x);
          if (static_cast<int>(k) == iy) v.y() = static_cast<float>(x);
          if (static_cast<int>(k) == iz) v.z() = static_cast<float>(x);
        }
      }
      if (e.name == "vertex") m.vertices.push_back(v);
      if (e.name == "face" && idx.size() >= 3) add_polygon(m, idx, path);
    }
  }
  return m;
}

TriangleMesh load_mesh(const std::string& path) {
  const std::string e = lower_ext(path);
  if (e == "ply") return load_ply(path);
  if (e == "off") return load_off(path);
  throw IoError("mesh: unknown mesh format (expected .ply or .off)", path, e);
}

}  // namespace horopter::sim

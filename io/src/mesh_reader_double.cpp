// Double-precision OBJ, OFF, PLY and ASCII STL readers (why not assimp or CGAL: the header).
#include "cdecom/io/mesh_reader_double.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "cdecom/error.h"

namespace cdecom {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

std::string quoted(std::string_view t) {
  std::string s(t.substr(0, 40));
  for (char& c : s)
    if (!std::isprint(static_cast<unsigned char>(c))) c = '?';
  return "'" + s + (t.size() > 40 ? "...'" : "'");
}

[[noreturn]] void fail(const std::string& name, std::size_t line, const std::string& rule) {
  throw InputError(name + ": cannot read mesh: line " + std::to_string(line) + ": " + rule);
}

// A decimal (or inf/nan) token, converted once and correctly rounded; locale independent.
bool parse_double(std::string_view t, double& out) {
  if (!t.empty() && t[0] == '+') {
    t.remove_prefix(1);
    if (!t.empty() && (t[0] == '-' || t[0] == '+')) return false;
  }
  if (t.empty()) return false;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), out);
  if (r.ptr != t.data() + t.size()) return false;
  if (r.ec == std::errc::result_out_of_range) {
    // Overflow or underflow: strtod (glibc, correctly rounded; the C locale, which the programs
    // never change) gives ±inf or the nearest tiny value; from_chars leaves `out` unset.
    out = std::strtod(std::string(t).c_str(), nullptr);
    return true;
  }
  return r.ec == std::errc();
}

bool parse_int(std::string_view t, long long& out) {
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);
  const auto r = std::from_chars(t.data(), t.data() + t.size(), out);
  return r.ec == std::errc() && r.ptr == t.data() + t.size() && !t.empty();
}

// Splits data into lines (\n or \r\n), calling f(line_number, text) for each.
template <class F>
void for_each_line(std::string_view data, F&& f) {
  std::size_t no = 0, pos = 0;
  while (pos < data.size()) {
    std::size_t end = data.find('\n', pos);
    if (end == std::string_view::npos) end = data.size();
    std::string_view line = data.substr(pos, end - pos);
    ++no;
    if (!f(no, line)) return;
    pos = end + 1;
  }
}

void split(std::string_view line, std::vector<std::string_view>& tokens) {
  tokens.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
}

std::string_view strip_comment(std::string_view line) {
  const std::size_t hash = line.find('#');
  return hash == std::string_view::npos ? line : line.substr(0, hash);
}

// Whitespace-separated tokens with the line each starts on (PLY ASCII body, ASCII STL).
class Tokens {
 public:
  Tokens(std::string_view data, std::size_t first_line) : data_(data), line_(first_line) {}
  bool next(std::string_view& token) {
    while (pos_ < data_.size() && is_space(data_[pos_])) {
      if (data_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ >= data_.size()) return false;
    const std::size_t start = pos_;
    while (pos_ < data_.size() && !is_space(data_[pos_])) ++pos_;
    token = data_.substr(start, pos_ - start);
    return true;
  }
  void skip_line() {
    while (pos_ < data_.size() && data_[pos_] != '\n') ++pos_;
  }
  std::size_t line() const { return line_; }

 private:
  std::string_view data_;
  std::size_t pos_ = 0, line_;
};

void check_finite(const std::string& name, std::size_t line, std::size_t vertex, const Vec3& p) {
  if (p.allFinite()) return;
  char buf[160];
  std::snprintf(buf, sizeof buf, "line %zu: vertex %zu: coordinates must be finite (got %g, %g, %g)", line, vertex,
                p.x(), p.y(), p.z());
  throw InputError(name + ": " + buf);
}

const char* kTextPrecision = "double (decimal text, correctly rounded)";

}  // namespace

DoubleFormat double_format_for(const std::string& path, std::string_view head, std::size_t file_size) {
  std::string e = std::filesystem::path(path).extension().string();
  for (char& ch : e) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (e == ".obj") return DoubleFormat::obj;
  if (e == ".off") return DoubleFormat::off;
  if (e == ".ply") return DoubleFormat::ply;
  if (e != ".stl") return DoubleFormat::none;
  // Binary STL: 80-byte header, a uint32 count n, then 50 bytes per triangle (float32 by format).
  if (head.size() >= 84) {
    std::uint32_t n = 0;
    for (int i = 3; i >= 0; --i) n = (n << 8) | static_cast<unsigned char>(head[80 + i]);
    if (84 + 50 * static_cast<std::uint64_t>(n) == file_size) return DoubleFormat::none;
  }
  // Everything else is ours, as ASCII (a file that is not one gets our error): assimp would take a
  // 'solid' after any run of spaces as ASCII too, and its ASCII reader leaks on malformed input
  // (found by fuzz_mesh_stl), so it reads binary STL only.
  (void)head;
  return DoubleFormat::stl_ascii;
}

PolygonSoup read_obj(std::string_view data, const std::string& name) {
  PolygonSoup soup;
  soup.reader = "cdecom obj";
  soup.precision = kTextPrecision;
  std::vector<std::size_t> polygon_line;  // for out-of-range messages (positive refs may point forward)
  std::vector<std::string_view> tok;
  for_each_line(data, [&](std::size_t no, std::string_view line) {
    split(strip_comment(line), tok);
    if (tok.empty()) return true;
    const std::string_view tag = tok[0];
    if (tag == "v") {
      if (tok.size() < 4) fail(name, no, "a vertex ('v') needs 3 coordinates (got " + std::to_string(tok.size() - 1) + ")");
      Vec3 p;
      for (int k = 0; k < 3; ++k)
        if (!parse_double(tok[k + 1], p[k])) fail(name, no, "vertex coordinate " + quoted(tok[k + 1]) + " is not a number");
      check_finite(name, no, soup.points.size() + 1, p);
      soup.points.push_back(p);
    } else if (tag == "f" || tag == "fo") {
      const std::size_t refs = tok.size() - 1;
      if (refs < 3)  // assimp skipped such a line silently; the file is malformed ('p', 'l' are points and lines)
        throw InputError(name + ": line " + std::to_string(no) + ": a face ('f') needs at least 3 vertices (got " +
                         std::to_string(refs) + ")");
      std::vector<int> poly;
      poly.reserve(refs);
      for (std::size_t k = 1; k < tok.size(); ++k) {
        const std::string_view ref = tok[k].substr(0, tok[k].find('/'));
        long long idx = 0;
        if (!parse_int(ref, idx)) fail(name, no, "face vertex " + quoted(tok[k]) + " is not an index");
        if (idx < 0) idx += static_cast<long long>(soup.points.size()) + 1;  // relative to the vertices so far
        if (idx < 1 || idx > INT_MAX)
          fail(name, no, "face vertex " + quoted(tok[k]) + " refers to no vertex (OBJ counts from 1; " +
                             std::to_string(soup.points.size()) + " vertices so far)");
        poly.push_back(static_cast<int>(idx - 1));
      }
      soup.polygons.push_back(std::move(poly));
      polygon_line.push_back(no);
    } else if (tag == "p" || tag == "l") {
      ++soup.points_or_lines;
    }
    return true;  // vt, vn, o, g, s, usemtl, mtllib, ...: no geometry of the surface
  });
  for (std::size_t f = 0; f < soup.polygons.size(); ++f)
    for (int i : soup.polygons[f])
      if (static_cast<std::size_t>(i) >= soup.points.size())
        fail(name, polygon_line[f], "face vertex " + std::to_string(i + 1) + " refers to no vertex (the file has " +
                                        std::to_string(soup.points.size()) + ")");
  return soup;
}

PolygonSoup read_off(std::string_view data, const std::string& name) {
  PolygonSoup soup;
  soup.reader = "cdecom off";
  soup.precision = kTextPrecision;
  enum { header, counts, vertices, faces, done } state = header;
  long long nv = 0, nf = 0;
  std::size_t last = 0;
  std::vector<std::string_view> tok;
  auto read_counts = [&](std::size_t no, std::size_t from) {
    if (tok.size() < from + 2) fail(name, no, "expected the vertex and face counts");
    if (!parse_int(tok[from], nv) || !parse_int(tok[from + 1], nf) || nv < 0 || nf < 0)
      fail(name, no, "vertex and face counts must be integers >= 0");
    if (nv > INT_MAX || nf > INT_MAX) fail(name, no, "more than 2^31 vertices or faces");
    soup.points.reserve(static_cast<std::size_t>(std::min<long long>(nv, data.size() / 6 + 1)));
    soup.polygons.reserve(static_cast<std::size_t>(std::min<long long>(nf, data.size() / 8 + 1)));
    state = nv > 0 ? vertices : nf > 0 ? faces : done;
  };
  for_each_line(data, [&](std::size_t no, std::string_view line) {
    last = no;
    split(strip_comment(line), tok);
    if (tok.empty()) return true;
    switch (state) {
      case header: {
        const std::string_view kw = tok[0];
        double number;
        if (parse_double(kw, number)) {  // no keyword: the counts come first
          read_counts(no, 0);
          break;
        }
        if (kw.size() < 3 || kw.substr(kw.size() - 3) != "OFF") fail(name, no, "an OFF file starts with 'OFF'");
        if (kw.find('4') != std::string_view::npos || kw.find('n') != std::string_view::npos)
          fail(name, no, quoted(kw) + ": only 3-D OFF is read");
        if (tok.size() > 1 && tok[1] == "BINARY") fail(name, no, "binary OFF is not supported");
        if (tok.size() > 1)
          read_counts(no, 1);
        else
          state = counts;
        break;
      }
      case counts:
        read_counts(no, 0);
        break;
      case vertices: {
        if (tok.size() < 3) fail(name, no, "a vertex needs 3 coordinates (got " + std::to_string(tok.size()) + ")");
        Vec3 p;
        for (int k = 0; k < 3; ++k)
          if (!parse_double(tok[k], p[k])) fail(name, no, "vertex coordinate " + quoted(tok[k]) + " is not a number");
        check_finite(name, no, soup.points.size(), p);
        soup.points.push_back(p);
        if (static_cast<long long>(soup.points.size()) == nv) state = nf > 0 ? faces : done;
        break;
      }
      case faces: {
        long long k = 0;
        if (!parse_int(tok[0], k)) fail(name, no, "a face starts with its vertex count, got " + quoted(tok[0]));
        if (k < 3) fail(name, no, "a face needs at least 3 vertices (got " + std::to_string(k) + ")");
        if (static_cast<long long>(tok.size()) - 1 < k)
          fail(name, no, "the face declares " + std::to_string(k) + " vertices but lists " + std::to_string(tok.size() - 1));
        std::vector<int> poly(static_cast<std::size_t>(k));
        for (long long j = 0; j < k; ++j) {
          long long idx = 0;
          if (!parse_int(tok[j + 1], idx) || idx < 0 || idx >= nv)
            fail(name, no, "face vertex " + quoted(tok[j + 1]) + " is not an index in [0, " + std::to_string(nv) + ")");
          poly[j] = static_cast<int>(idx);
        }
        soup.polygons.push_back(std::move(poly));
        if (static_cast<long long>(soup.polygons.size()) == nf) state = done;
        break;
      }
      case done:
        return false;  // anything after the declared elements (edges, trailing text) is not read
    }
    return true;
  });
  if (state == header || state == counts) fail(name, last, "no vertex and face counts");
  if (state == vertices || state == faces)
    fail(name, last, "the file ends after " + std::to_string(soup.points.size()) + " of " + std::to_string(nv) +
                         " vertices and " + std::to_string(soup.polygons.size()) + " of " + std::to_string(nf) + " faces");
  return soup;
}

namespace {

enum class PlyType { i8, u8, i16, u16, i32, u32, f32, f64, invalid };

PlyType ply_type(std::string_view t) {
  if (t == "char" || t == "int8") return PlyType::i8;
  if (t == "uchar" || t == "uint8") return PlyType::u8;
  if (t == "short" || t == "int16") return PlyType::i16;
  if (t == "ushort" || t == "uint16") return PlyType::u16;
  if (t == "int" || t == "int32") return PlyType::i32;
  if (t == "uint" || t == "uint32") return PlyType::u32;
  if (t == "float" || t == "float32") return PlyType::f32;
  if (t == "double" || t == "float64") return PlyType::f64;
  return PlyType::invalid;
}

std::size_t ply_size(PlyType t) {
  switch (t) {
    case PlyType::i8: case PlyType::u8: return 1;
    case PlyType::i16: case PlyType::u16: return 2;
    case PlyType::i32: case PlyType::u32: case PlyType::f32: return 4;
    default: return 8;
  }
}

struct PlyProperty {
  std::string name;
  bool list = false;
  PlyType count_type = PlyType::invalid, type = PlyType::invalid;
  std::string type_name;
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> props;
};

// One binary value at `pos`, as double (every PLY type is exact in double).
double read_binary(std::string_view body, std::size_t pos, PlyType t, bool big_endian) {
  unsigned char b[8];
  const std::size_t n = ply_size(t);
  for (std::size_t i = 0; i < n; ++i) b[i] = static_cast<unsigned char>(body[pos + (big_endian ? n - 1 - i : i)]);
  switch (t) {
    case PlyType::i8: { std::int8_t v; std::memcpy(&v, b, 1); return v; }
    case PlyType::u8: return b[0];
    case PlyType::i16: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
    case PlyType::u16: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
    case PlyType::i32: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
    case PlyType::u32: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
    case PlyType::f32: { float v; std::memcpy(&v, b, 4); return v; }
    default: { double v; std::memcpy(&v, b, 8); return v; }
  }
}

}  // namespace

PolygonSoup read_ply(std::string_view data, const std::string& name) {
  PolygonSoup soup;
  enum class Format { ascii, little, big } format = Format::ascii;
  bool have_format = false;
  std::vector<PlyElement> elements;
  std::size_t pos = 0, no = 0;
  std::vector<std::string_view> tok;
  bool ended = false;
  while (pos < data.size()) {  // the header, line by line
    std::size_t end = data.find('\n', pos);
    if (end == std::string_view::npos) end = data.size();
    const std::string_view line = data.substr(pos, end - pos);
    pos = std::min(end + 1, data.size());
    ++no;
    split(line, tok);
    if (no == 1) {
      if (tok.size() != 1 || tok[0] != "ply") fail(name, no, "a PLY file starts with the line 'ply'");
      continue;
    }
    if (tok.empty()) continue;
    if (tok[0] == "end_header") {
      ended = true;
      break;
    }
    if (tok[0] == "comment" || tok[0] == "obj_info") continue;
    if (tok[0] == "format") {
      if (tok.size() < 2) fail(name, no, "'format' needs ascii, binary_little_endian or binary_big_endian");
      if (tok[1] == "ascii") format = Format::ascii;
      else if (tok[1] == "binary_little_endian") format = Format::little;
      else if (tok[1] == "binary_big_endian") format = Format::big;
      else fail(name, no, "unknown format " + quoted(tok[1]));
      have_format = true;
    } else if (tok[0] == "element") {
      long long count = 0;
      if (tok.size() != 3 || !parse_int(tok[2], count) || count < 0)
        fail(name, no, "'element' needs a name and a count >= 0");
      if (count > static_cast<long long>(data.size()))
        fail(name, no, "element " + quoted(tok[1]) + " declares " + std::to_string(count) + " items but the file has " +
                           std::to_string(data.size()) + " bytes");
      elements.push_back({std::string(tok[1]), count, {}});
    } else if (tok[0] == "property") {
      if (elements.empty()) fail(name, no, "'property' before any 'element'");
      PlyProperty p;
      if (tok.size() == 5 && tok[1] == "list") {
        p.list = true;
        p.count_type = ply_type(tok[2]);
        p.type = ply_type(tok[3]);
        p.name = std::string(tok[4]);
        if (p.count_type == PlyType::invalid || p.type == PlyType::invalid || p.count_type == PlyType::f32 ||
            p.count_type == PlyType::f64)
          fail(name, no, "list property " + quoted(tok[4]) + ": unknown or non-integer type");
      } else if (tok.size() == 3) {
        p.type = ply_type(tok[1]);
        p.type_name = std::string(tok[1]);
        p.name = std::string(tok[2]);
        if (p.type == PlyType::invalid) fail(name, no, "property " + quoted(tok[2]) + ": unknown type " + quoted(tok[1]));
      } else {
        fail(name, no, "'property TYPE NAME' or 'property list COUNTTYPE TYPE NAME' expected");
      }
      elements.back().props.push_back(p);
    } else {
      fail(name, no, "unknown header line starting with " + quoted(tok[0]));
    }
  }
  if (!ended) fail(name, no, "the header has no 'end_header'");
  if (!have_format) fail(name, no, "the header has no 'format' line");

  int ex = -1, ey = -1, ez = -1, vertex_element = -1, face_element = -1, face_list = -1;
  for (std::size_t e = 0; e < elements.size(); ++e) {
    const auto& props = elements[e].props;
    if (elements[e].name == "vertex" && vertex_element < 0) {
      vertex_element = static_cast<int>(e);
      for (std::size_t k = 0; k < props.size(); ++k) {
        int* slot = props[k].name == "x" ? &ex : props[k].name == "y" ? &ey : props[k].name == "z" ? &ez : nullptr;
        if (slot && !props[k].list) *slot = static_cast<int>(k);
      }
    }
    if (elements[e].name == "face" && face_element < 0) {
      face_element = static_cast<int>(e);
      for (std::size_t k = 0; k < props.size(); ++k)
        if (props[k].list && (props[k].name == "vertex_indices" || props[k].name == "vertex_index") && face_list < 0)
          face_list = static_cast<int>(k);
    }
  }
  if (vertex_element < 0 || ex < 0 || ey < 0 || ez < 0)
    fail(name, no, "no 'vertex' element with scalar properties x, y and z");
  if (face_element >= 0 && face_list < 0) fail(name, no, "the 'face' element has no list 'vertex_indices'");
  const long long nv = elements[vertex_element].count;
  if (nv > INT_MAX) fail(name, no, "more than 2^31 vertices");

  if (format == Format::ascii) {
    soup.reader = "cdecom ply (ascii)";
    soup.precision = kTextPrecision;  // a 'float' property in a text file is still decimal text
  } else {
    soup.reader = format == Format::little ? "cdecom ply (binary little-endian)" : "cdecom ply (binary big-endian)";
    const auto& vp = elements[vertex_element].props;
    const PlyType t = vp[ex].type;
    if (vp[ey].type == t && vp[ez].type == t && (t == PlyType::f32 || t == PlyType::f64))
      soup.precision = t == PlyType::f64 ? "float64 as stored" : "float32 as stored (the file's own precision)";
    else
      soup.precision = "x, y, z as stored (" + vp[ex].type_name + ", " + vp[ey].type_name + ", " + vp[ez].type_name + ")";
  }

  const std::string_view body = data.substr(pos);
  Tokens tokens(body, no + 1);
  std::size_t bpos = 0;
  const bool big = format == Format::big;
  // Reads the next value of type t; `what` names it for the message.
  auto value = [&](PlyType t, const char* what, std::size_t e, long long item) -> double {
    if (format == Format::ascii) {
      std::string_view token;
      if (!tokens.next(token))
        fail(name, tokens.line(), "the file ends inside element '" + elements[e].name + "' " + std::to_string(item) +
                                      " of " + std::to_string(elements[e].count));
      double v = 0;
      if (!parse_double(token, v))
        fail(name, tokens.line(), std::string(what) + " " + quoted(token) + " of element '" + elements[e].name + "' " +
                                      std::to_string(item) + " is not a number");
      return v;
    }
    if (body.size() - bpos < ply_size(t))
      fail(name, no, "the binary body ends inside element '" + elements[e].name + "' " + std::to_string(item) + " of " +
                         std::to_string(elements[e].count) + " (byte " + std::to_string(pos + bpos) + ")");
    const double v = read_binary(body, bpos, t, big);
    bpos += ply_size(t);
    return v;
  };
  soup.points.reserve(static_cast<std::size_t>(std::min<long long>(nv, body.size() / 3 + 1)));
  for (std::size_t e = 0; e < elements.size(); ++e) {
    const PlyElement& el = elements[e];
    for (long long item = 0; item < el.count; ++item) {
      Vec3 p = Vec3::Zero();
      const std::size_t line = tokens.line();
      for (std::size_t k = 0; k < el.props.size(); ++k) {
        const PlyProperty& pr = el.props[k];
        if (!pr.list) {
          const double v = value(pr.type, "value", e, item);
          if (static_cast<int>(e) == vertex_element) {
            if (static_cast<int>(k) == ex) p.x() = v;
            if (static_cast<int>(k) == ey) p.y() = v;
            if (static_cast<int>(k) == ez) p.z() = v;
          }
          continue;
        }
        const double count = value(pr.count_type, "list count", e, item);
        if (!(count >= 0) || count != std::floor(count) || count > static_cast<double>(body.size()))
          fail(name, tokens.line(), "list count of element '" + el.name + "' " + std::to_string(item) +
                                        " must be an integer >= 0 within the file");
        const bool is_face = static_cast<int>(e) == face_element && static_cast<int>(k) == face_list;
        if (format != Format::ascii && count * ply_size(pr.type) > static_cast<double>(body.size() - bpos))
          fail(name, no, "the binary body ends inside element '" + el.name + "' " + std::to_string(item));
        std::vector<int> poly;
        for (long long j = 0; j < static_cast<long long>(count); ++j) {
          const double v = value(pr.type, "list entry", e, item);
          if (!is_face) continue;
          if (!(v >= 0 && v < static_cast<double>(nv)) || v != std::floor(v))
            fail(name, tokens.line(), "face " + std::to_string(item) + ": vertex index " + std::to_string(v) +
                                          " is not an index in [0, " + std::to_string(nv) + ")");
          poly.push_back(static_cast<int>(v));
        }
        if (!is_face) continue;
        if (poly.size() < 3)
          fail(name, tokens.line(), "face " + std::to_string(item) + " needs at least 3 vertices (got " +
                                        std::to_string(poly.size()) + ")");
        soup.polygons.push_back(std::move(poly));
      }
      if (static_cast<int>(e) == vertex_element) {
        if (!p.allFinite()) {
          char buf[160];
          std::snprintf(buf, sizeof buf, "vertex %lld (from 0): coordinates must be finite (got %g, %g, %g)", item,
                        p.x(), p.y(), p.z());
          throw InputError(name + ": " + (format == Format::ascii ? "line " + std::to_string(line) + ": " : "") + buf);
        }
        soup.points.push_back(p);
      }
    }
  }
  return soup;
}

PolygonSoup read_stl_ascii(std::string_view data, const std::string& name) {
  PolygonSoup soup;
  soup.reader = "cdecom stl (ascii)";
  soup.precision = kTextPrecision;
  soup.meshes = 0;
  Tokens tokens(data, 1);
  std::string_view t;
  bool in_loop = false, in_solid = false;
  std::vector<int> poly;
  while (tokens.next(t)) {
    if (t == "solid") {
      if (in_solid) fail(name, tokens.line(), "'solid' inside a solid");
      in_solid = true;
      ++soup.meshes;
      tokens.skip_line();  // the solid's name
    } else if (!in_solid && soup.meshes == 0) {
      fail(name, tokens.line(), "expected 'solid', got " + quoted(t) + " (an ASCII STL starts with 'solid'; a binary "
           "STL has 84 + 50n bytes for the n triangles its header counts, and this file's " +
           std::to_string(data.size()) + " bytes are not that)");
    } else if (!in_solid) {
      fail(name, tokens.line(), "expected 'solid', got " + quoted(t));
    } else if (t == "endsolid") {
      if (in_loop) fail(name, tokens.line(), "'endsolid' inside a facet's loop");
      in_solid = false;
      tokens.skip_line();
    } else if (t == "facet") {
      std::string_view w;
      if (!tokens.next(w) || w != "normal") fail(name, tokens.line(), "'facet' must be followed by 'normal'");
      for (int k = 0; k < 3; ++k) {
        double v;
        if (!tokens.next(w) || !parse_double(w, v)) fail(name, tokens.line(), "a facet normal needs 3 numbers");
      }
    } else if (t == "outer") {
      std::string_view w;
      if (!tokens.next(w) || w != "loop") fail(name, tokens.line(), "'outer' must be followed by 'loop'");
      if (in_loop) fail(name, tokens.line(), "'outer loop' inside a loop");
      in_loop = true;
      poly.clear();
    } else if (t == "vertex") {
      if (!in_loop) fail(name, tokens.line(), "'vertex' outside 'outer loop'");
      Vec3 p;
      for (int k = 0; k < 3; ++k) {
        std::string_view w;
        if (!tokens.next(w) || !parse_double(w, p[k])) fail(name, tokens.line(), "a vertex needs 3 numbers");
      }
      check_finite(name, tokens.line(), soup.points.size(), p);
      if (soup.points.size() >= static_cast<std::size_t>(INT_MAX)) fail(name, tokens.line(), "more than 2^31 vertices");
      poly.push_back(static_cast<int>(soup.points.size()));
      soup.points.push_back(p);
    } else if (t == "endloop") {
      if (!in_loop) fail(name, tokens.line(), "'endloop' without 'outer loop'");
      if (poly.size() < 3)
        fail(name, tokens.line(), "a facet needs at least 3 vertices (got " + std::to_string(poly.size()) + ")");
      soup.polygons.push_back(poly);
      in_loop = false;
    } else if (t == "endfacet") {
      if (in_loop) fail(name, tokens.line(), "'endfacet' before 'endloop'");
    } else {
      fail(name, tokens.line(), "unexpected " + quoted(t));
    }
  }
  if (in_loop) fail(name, tokens.line(), "the file ends inside a facet");
  return soup;
}

PolygonSoup read_polygon_soup(DoubleFormat format, std::string_view data, const std::string& name) {
  switch (format) {
    case DoubleFormat::obj: return read_obj(data, name);
    case DoubleFormat::off: return read_off(data, name);
    case DoubleFormat::ply: return read_ply(data, name);
    case DoubleFormat::stl_ascii: return read_stl_ascii(data, name);
    default: throw InputError(name + ": no double-precision reader for this format");
  }
}

}  // namespace cdecom

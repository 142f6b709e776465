#pragma once
// Double-precision readers for the mesh formats whose files carry more than single precision:
// OBJ, OFF, PLY (ASCII, and binary with float or double properties) and ASCII STL.
//
// Why our own small readers and not assimp (floats, issue 16) or CGAL's polygon-soup readers:
// a decimal number in a text file is converted once, correctly rounded (std::from_chars), so a
// coordinate written with %.17g comes back to the bit; every rule broken is reported with the line
// (or byte offset) and the rule, which CGAL's readers (a bool) cannot give; and io/ keeps compiling
// without CGAL. Binary STL stores 32-bit floats by definition and stays with assimp, as do the
// formats only assimp reads (Collada, glTF, 3DS, ...): there assimp is the authority.
//
// Each reader parses the bytes it is given (no file access), so the fuzz targets drive exactly
// the code load_mesh() runs. Errors are InputError("NAME: ..."), one line.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "cdecom/types.h"

namespace cdecom {

// A polygon soup as the file states it: points in file coordinates, polygons as indices into
// them (validated in range, at least 3 each).
struct PolygonSoup {
  std::vector<Vec3> points;
  std::vector<std::vector<int>> polygons;
  std::size_t meshes = 1;             // solids in an STL file, otherwise 1
  std::size_t points_or_lines = 0;    // OBJ 'p' and 'l' elements (not surfaces), ignored
  std::string reader;                 // e.g. "cdecom ply (binary little-endian)"
  std::string precision;              // e.g. "float64 as stored", "double (decimal text, correctly rounded)"
};

enum class DoubleFormat { none, obj, off, ply, stl_ascii };

// Which double reader handles a file, from its extension and (STL) its first bytes and size:
// none means assimp reads it (binary STL, by its size 84 + 50n; Collada, glTF, ...). Every other
// .stl goes to the ASCII reader, whose error names both rules when it is neither.
DoubleFormat double_format_for(const std::string& path, std::string_view head, std::size_t file_size);

PolygonSoup read_obj(std::string_view data, const std::string& name);
PolygonSoup read_off(std::string_view data, const std::string& name);
PolygonSoup read_ply(std::string_view data, const std::string& name);
PolygonSoup read_stl_ascii(std::string_view data, const std::string& name);
PolygonSoup read_polygon_soup(DoubleFormat format, std::string_view data, const std::string& name);

}  // namespace cdecom

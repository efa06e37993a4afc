#pragma once
/// \file mesh_io.hpp
/// Deterministic writers of triangle meshes for CAD (binary and ASCII STL, OBJ, PLY, OFF) and a
/// reader through CGAL::IO (used to check the files). The writers scale the coordinates from
/// the internal unit (metres) to the output unit and print every number in one fixed format:
/// the shortest decimal text that reads back to the same double (std::to_chars) for the text
/// formats, IEEE 754 little-endian binary32 (STL) or binary64 (PLY) for the binary ones. The
/// same mesh and comments give byte-identical files.
///
/// File conventions: triangles counter-clockwise seen from the positive side (outward for
/// closed meshes); STL facet normals are the unit (v1 - v0) x (v2 - v0); the comment lines
/// (STL: the 80-byte header or the `solid` name line; OBJ, PLY, OFF: `#`/`comment` lines) state
/// the unit and the tolerance.

#include <string>
#include <vector>

#include "geometry/exact/surface_mesh.hpp"

namespace pmloci::geometry::exact {

/// Output formats of write_mesh().
enum class MeshFormat {
  stl_binary,  ///< "stl": binary STL (80-byte header, uint32 count, 50 bytes per facet)
  stl_ascii,   ///< "stl-ascii": `solid ... endsolid`
  obj,         ///< "obj": Wavefront OBJ, `v x y z` and `f i j k` (1-based)
  ply_ascii,   ///< "ply": PLY 1.0 ascii, double x, y, z and int vertex_indices
  ply_binary,  ///< "ply-binary": PLY 1.0 binary_little_endian, same properties
  off,         ///< "off": OFF
};

/// Parses "stl", "stl-ascii", "obj", "ply", "ply-binary" or "off".
/// @throws std::invalid_argument naming the accepted forms.
MeshFormat parse_mesh_format(const std::string& text);
/// The name accepted by parse_mesh_format().
std::string to_string(MeshFormat format);

/// The file content of `mesh` in `format`. @param scale output units per internal unit (1000
/// for millimetres from metres), > 0. @param comments lines written as comments (ASCII, no
/// newlines); for binary STL they are joined with "; " and cut to the 80-byte header.
/// @throws std::invalid_argument for a non-finite coordinate, a bad index or a bad scale.
std::string write_mesh(const TriangleMesh& mesh, MeshFormat format, double scale,
                       const std::vector<std::string>& comments);

/// Reads a mesh file with CGAL::IO::read_polygon_soup (format from the extension: .stl, .obj,
/// .ply, .off), in the file's units; STL points are merged when identical. Only triangles are
/// accepted. @throws std::runtime_error if the file cannot be read.
TriangleMesh read_mesh(const std::string& path);

}  // namespace pmloci::geometry::exact

#pragma once
/// \file mesh_io.hpp
/// Deterministic writers of triangle meshes for CAD (binary and ASCII STL, OBJ, PLY, OFF). The writers scale the coordinates from
/// the internal unit (metres) to the output unit and print every number in one fixed format:
/// the shortest decimal text that reads back to the same double (std::to_chars) for the text
/// formats, IEEE 754 little-endian binary32 (STL) or binary64 (PLY) for the binary ones. The
/// same mesh and comments give byte-identical files.
///
/// File conventions: triangles counter-clockwise seen from the positive side (outward for
/// closed meshes); STL facet normals are the unit (v1 - v0) x (v2 - v0); the comment lines
/// (STL: the 80-byte header or the `solid` name line; OBJ, PLY, OFF: `#`/`comment` lines) state
/// the unit and the tolerance.

#include <optional>
#include <string>
#include <vector>

#include "mesh/surface_mesh.hpp"

namespace pmloci::mesh {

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
/// The file name extension of a format: ".stl" (both STL), ".obj", ".ply" (both PLY), ".off".
std::string mesh_file_extension(MeshFormat format);

/// The format a file name's extension implies (".stl" binary STL, ".obj", ".ply" ASCII PLY,
/// ".off"; case-insensitive), or std::nullopt for another extension.
std::optional<MeshFormat> mesh_format_from_extension(const std::string& path);

/// Parses the bytes of a file written by write_mesh() (any of its formats; the coordinates in
/// the file's unit), for the verification of what is about to be written. Not a general reader:
/// the tests read files with a reader of their own.
/// @throws std::invalid_argument if the bytes are not such a file.
TriangleMesh read_mesh_bytes(const std::string& bytes, MeshFormat format);

std::string write_mesh(const TriangleMesh& mesh, MeshFormat format, double scale,
                       const std::vector<std::string>& comments);

}  // namespace pmloci::mesh

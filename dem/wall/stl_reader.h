#pragma once
// Reads a triangle surface from an STL file, ASCII or binary (told apart by the file itself),
// for a TriangleMeshWall. STL stores every triangle with its own three corners, so coincident
// corners are merged into shared vertices here: triangles that meet then share edge and vertex
// indices, which the wall needs to count a contact on a shared edge or vertex once. The reader
// does not repair meshes (no hole filling, no re-orientation) and keeps no facet normals (the
// wall's contact normals come from the geometry). STL has no unit: the coordinates come back as
// written, and the caller scales them.
#include "dem/input_error.h"
#include "dem/vector.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace floe::dem
{
  /// A triangle surface with shared vertices.
  struct StlMesh
  {
    std::vector<Vec3>                         vertices;  ///< as written in the file
    std::vector<std::array<std::uint32_t, 3>> triangles; ///< vertex indices, in file order
    /// Facets dropped because two of their corners merged into one vertex [-].
    std::size_t n_collapsed_facets = 0;
  };

  /// Reads @p path. Corners closer than @p merge_tolerance (in the file's unit, >= 0) become
  /// one vertex; 0 merges exactly equal corners only. ASCII when the file starts with "solid"
  /// and its first kilobyte holds "facet" or "endsolid" (binary headers may start with "solid"
  /// too, but are followed by binary numbers); binary otherwise, 84 + 50 n bytes for n facets.
  /// Throws InputError naming the file and the line or facet for a missing or unreadable file,
  /// a truncated binary file, malformed ASCII, a non-finite coordinate, or no facet at all.
  StlMesh read_stl(const std::string &path, double merge_tolerance = 0.0);

  /// The same for an STL file's contents @p data already in memory, named @p name in messages
  /// (the fuzz target's way in, without a file per input).
  StlMesh parse_stl(const std::string &data, const std::string &name, double merge_tolerance = 0.0);
} // namespace floe::dem

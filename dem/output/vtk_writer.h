#pragma once
// Time series for ParaView: one VTK XML PolyData file (.vtp, binary appended, zlib-compressed)
// per frame, and a ParaView collection file (.pvd) that lists every frame with its time, so that
// opening the .pvd opens the whole series with its time steps. The .pvd is rewritten after each
// frame through a temporary file and a rename, so that a run that stops, or a ParaView that
// reloads mid-run, always finds a complete collection. Only vtk_writer.cc sees VTK: the DEM and
// its users include this header without it, and the library floe_dem_vtk is optional.
//
// One writer is one series and holds one kind of frame, particles, a triangle mesh or cracks:
//   VtkSeriesWriter ice(output_folder, "particles");   ice.write_particles(t, particles, bonds);
//   VtkSeriesWriter cone(output_folder, "cone");       cone.write_mesh(t, vertices, triangles, f);
//   VtkSeriesWriter cracks(output_folder, "cracks");   cracks.write_cracks(t, broken_bonds);
#include "dem/bond/parallel_bond.h"
#include "dem/particles.h"
#include "dem/vector.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace floe::dem
{
  class VtkSeriesWriter
  {
  public:
    /// A series named @p name (letters, digits, '_', '-', '.') in @p folder, created with its
    /// parents if needed: the collection is folder/name.pvd, the frames
    /// folder/name/name_NNNNNN.vtp. Throws InputError naming the path when the folder cannot be
    /// created.
    VtkSeriesWriter(const std::filesystem::path &folder, const std::string &name);

    /// Writes a particle frame at @p time [s] (finite, not before the previous frame): one
    /// vertex cell per particle at its position [m] (render as points, or glyph by radius), with
    /// point data velocity [m/s], angular_velocity [rad/s], radius [m], id, n_broken_bonds,
    /// material and motion (how it is driven: 0 free, 1 prescribed, 2 pushed along x, 3 behind a
    /// plate; dem::Motion); and one line cell per bond of @p bonds between its particles'
    /// current positions, in the order of the store. Cell data bond_state: 0 intact, 1 broken in
    /// tension (+ bending), 2 broken in shear (+ twist), and -1 on the particles' vertex cells,
    /// which are no bond (threshold bond_state >= 0 to see only the bonds). Reads only first,
    /// second and state of the bonds; their slots must be those of @p particles.
    void write_particles(double time, const ParticleStore &particles, const BondStore &bonds);

    /// Writes a triangle-mesh frame at @p time [s]: points @p vertices [m], one triangle cell per
    /// entry of @p triangles (indices into vertices), with cell data force [N], the load of the
    /// step on each triangle (@p triangle_forces, one per triangle), and pressure [Pa], the
    /// magnitude of its component along the triangle's normal divided by the triangle's area.
    /// Throws InputError for a triangle of zero area, std::invalid_argument for sizes or indices
    /// that do not match.
    void write_mesh(double                                           time,
                    const std::vector<Vec3>                         &vertices,
                    const std::vector<std::array<std::uint32_t, 3>> &triangles,
                    const std::vector<Vec3>                         &triangle_forces);

    /// Writes a crack frame at @p time [s]: one vertex cell per broken bond of @p cracks at the
    /// bond's centre when it broke [m], with point data time_s, when it broke [s], and mode, 1 in
    /// tension (+ bending), 2 in shear (+ twist), as bond_state of the particle frames.
    void write_cracks(double time, const std::vector<BrokenBond> &cracks);

    /// (time [s], path relative to the .pvd) of every frame written, for a checkpoint.
    const std::vector<std::pair<double, std::string>> &frames() const { return frames_; }

    /// Continues a series whose first frames are @p frames (from a checkpoint): the next frame
    /// gets the next number, and the collection lists those frames and the new ones.
    void resume(std::vector<std::pair<double, std::string>> frames) { frames_ = std::move(frames); }

    /// The .pvd file that ParaView opens.
    const std::filesystem::path &
    collection_path() const
    {
      return collection_path_;
    }

    std::size_t
    n_frames() const
    {
      return frames_.size();
    }

  private:
    enum class Content
    {
      none,
      particles,
      mesh,
      cracks
    };

    /// Checks the frame's time and kind, and returns the path of its .vtp file.
    std::filesystem::path next_frame_path(double time, Content content);

    /// Lists the frame just written in the collection and rewrites the .pvd.
    void add_frame(double time, const std::filesystem::path &frame_path);

    std::string           name_;
    std::filesystem::path collection_path_;
    std::filesystem::path frame_folder_;
    Content               content_ = Content::none;

    /// (time [s], path relative to the .pvd) of every frame written.
    std::vector<std::pair<double, std::string>> frames_;
  };

  /// Named cell fields of a triangle mesh, one value (or vector) per triangle each.
  struct MeshCellFields
  {
    std::vector<std::pair<std::string, std::vector<double>>> scalars;
    std::vector<std::pair<std::string, std::vector<Vec3>>>   vectors;
  };

  /// One triangle mesh with @p fields in one .vtp file @p path (a map, not a time series: the
  /// analysis's pressure map). Throws std::invalid_argument for sizes or indices that do not match.
  void write_mesh_fields(const std::filesystem::path &path, const std::vector<Vec3> &vertices,
                         const std::vector<std::array<std::uint32_t, 3>> &triangles, const MeshCellFields &fields);
} // namespace floe::dem

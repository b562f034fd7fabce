#include "dem/output/vtk_writer.h"

#include "dem/input_error.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSignedCharArray.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnsignedIntArray.h>
#include <vtkUnsignedShortArray.h>
#include <vtkXMLPolyDataWriter.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <locale>
#include <sstream>
#include <stdexcept>

namespace floe::dem
{
  namespace
  {
    /// bond_state of the particles' vertex cells, which are no bond.
    constexpr signed char no_bond = -1;

    template <typename T> using Pointer = vtkSmartPointer<T>;

    Pointer<vtkPoints>
    make_points(const std::vector<Vec3> &positions)
    {
      auto points = Pointer<vtkPoints>::New();
      points->SetDataTypeToDouble();
      points->SetNumberOfPoints(static_cast<vtkIdType>(positions.size()));
      for (std::size_t i = 0; i < positions.size(); ++i)
        points->SetPoint(static_cast<vtkIdType>(i), positions[i].data());
      return points;
    }

    /// Cells of @p points_per_cell points each, from their point indices listed cell after cell.
    Pointer<vtkCellArray>
    make_cells(const std::vector<vtkIdType> &connectivity, const vtkIdType points_per_cell)
    {
      const vtkIdType n_cells = static_cast<vtkIdType>(connectivity.size()) / points_per_cell;
      auto            offsets = Pointer<vtkIdTypeArray>::New();
      offsets->SetNumberOfValues(n_cells + 1);
      for (vtkIdType c = 0; c <= n_cells; ++c)
        offsets->SetValue(c, c * points_per_cell);
      auto point_ids = Pointer<vtkIdTypeArray>::New();
      point_ids->SetNumberOfValues(static_cast<vtkIdType>(connectivity.size()));
      for (std::size_t k = 0; k < connectivity.size(); ++k)
        point_ids->SetValue(static_cast<vtkIdType>(k), connectivity[k]);
      auto cells = Pointer<vtkCellArray>::New();
      cells->SetData(offsets, point_ids);
      return cells;
    }

    /// A named array of 3-vectors, one tuple per entry of @p values.
    Pointer<vtkDoubleArray>
    make_vector_array(const char *name, const std::vector<Vec3> &values)
    {
      auto array = Pointer<vtkDoubleArray>::New();
      array->SetName(name);
      array->SetNumberOfComponents(3);
      array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
      for (std::size_t i = 0; i < values.size(); ++i)
        array->SetTypedTuple(static_cast<vtkIdType>(i), values[i].data());
      return array;
    }

    /// A named scalar array of VTK type @p Array (vtkDoubleArray, vtkUnsignedIntArray, ...).
    template <typename Array, typename T>
    Pointer<Array>
    make_scalar_array(const char *name, const std::vector<T> &values)
    {
      auto array = Pointer<Array>::New();
      array->SetName(name);
      array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
      for (std::size_t i = 0; i < values.size(); ++i)
        array->SetValue(static_cast<vtkIdType>(i), values[i]);
      return array;
    }

    /// Points @p positions [m] as vertex cells, one per point.
    Pointer<vtkPolyData>
    vertex_polydata(const std::vector<Vec3> &positions)
    {
      auto data = Pointer<vtkPolyData>::New();
      data->SetPoints(make_points(positions));
      std::vector<vtkIdType> vertices(positions.size());
      for (std::size_t i = 0; i < vertices.size(); ++i)
        vertices[i] = static_cast<vtkIdType>(i);
      data->SetVerts(make_cells(vertices, 1));
      return data;
    }

    /// The particles as vertices with their point data.
    Pointer<vtkPolyData>
    particle_polydata(const ParticleStore &particles)
    {
      auto          data       = vertex_polydata(particles.position);
      vtkPointData *point_data = data->GetPointData();
      point_data->AddArray(make_vector_array("velocity", particles.velocity));
      point_data->AddArray(make_vector_array("angular_velocity", particles.angular_velocity));
      point_data->AddArray(make_scalar_array<vtkDoubleArray>("radius", particles.radius));
      point_data->AddArray(make_scalar_array<vtkUnsignedIntArray>("id", particles.id));
      point_data->AddArray(
        make_scalar_array<vtkUnsignedShortArray>("n_broken_bonds", particles.n_broken_bonds));
      point_data->AddArray(make_scalar_array<vtkUnsignedCharArray>("material", particles.material));
      std::vector<signed char> motion(particles.size());
      for (std::size_t i = 0; i < motion.size(); ++i)
        motion[i] = static_cast<signed char>(particles.motion[i]);
      point_data->AddArray(make_scalar_array<vtkSignedCharArray>("motion", motion));
      point_data->SetActiveScalars("radius");
      return data;
    }

    /// The broken bonds as vertices at their centres, with when and how each broke.
    Pointer<vtkPolyData>
    crack_polydata(const std::vector<BrokenBond> &cracks)
    {
      std::vector<Vec3>          position(cracks.size());
      std::vector<double>        time(cracks.size());
      std::vector<unsigned char> mode(cracks.size());
      for (std::size_t k = 0; k < cracks.size(); ++k)
        {
          position[k] = cracks[k].position;
          time[k]     = cracks[k].time;
          mode[k]     = static_cast<unsigned char>(cracks[k].mode);
        }
      auto          data       = vertex_polydata(position);
      vtkPointData *point_data = data->GetPointData();
      point_data->AddArray(make_scalar_array<vtkDoubleArray>("time_s", time));
      point_data->AddArray(make_scalar_array<vtkUnsignedCharArray>("mode", mode));
      point_data->SetActiveScalars("time_s");
      return data;
    }

    /// Adds the bonds as lines, with bond_state on every cell (vertices first, as VTK orders
    /// the cells of a polydata: verts, lines, polys).
    void
    add_bond_lines(vtkPolyData *data, const std::size_t n_particles, const BondStore &bonds)
    {
      std::vector<vtkIdType>   line_points(2 * bonds.size());
      std::vector<signed char> state(n_particles + bonds.size(), no_bond);
      for (std::size_t k = 0; k < bonds.size(); ++k)
        {
          if (bonds.first[k] >= n_particles || bonds.second[k] >= n_particles)
            throw std::invalid_argument("VTK output: bond " + std::to_string(k) +
                                        " refers to a particle slot beyond the store");
          line_points[2 * k]     = bonds.first[k];
          line_points[2 * k + 1] = bonds.second[k];
          state[n_particles + k] = static_cast<signed char>(bonds.state[k]);
        }
      data->SetLines(make_cells(line_points, 2));
      data->GetCellData()->AddArray(make_scalar_array<vtkSignedCharArray>("bond_state", state));
    }

    /// |F . n| / area [Pa] of a triangle of corners a, b, c [m] carrying force [N].
    double
    normal_pressure(
      const Vec3 &a, const Vec3 &b, const Vec3 &c, const Vec3 &force, const std::size_t triangle)
    {
      const Vec3   twice_area_normal = (b - a).cross(c - a);
      const double twice_area        = twice_area_normal.norm();
      if (!(twice_area > 0.0))
        throw InputError("VTK output: mesh triangle " + std::to_string(triangle) +
                         " has zero area, so no pressure");
      return 2.0 * std::abs(force.dot(twice_area_normal)) / (twice_area * twice_area);
    }

    /// The triangles as polygons over @p vertices, without data.
    Pointer<vtkPolyData>
    mesh_geometry(const std::vector<Vec3> &vertices, const std::vector<std::array<std::uint32_t, 3>> &triangles)
    {
      std::vector<vtkIdType> corners;
      corners.reserve(3 * triangles.size());
      for (std::size_t t = 0; t < triangles.size(); ++t)
        for (const std::uint32_t v : triangles[t])
          {
            if (v >= vertices.size())
              throw std::invalid_argument("VTK output: triangle " + std::to_string(t) + " refers to vertex " +
                                          std::to_string(v) + " of " + std::to_string(vertices.size()));
            corners.push_back(v);
          }
      auto data = Pointer<vtkPolyData>::New();
      data->SetPoints(make_points(vertices));
      data->SetPolys(make_cells(corners, 3));
      return data;
    }

    /// Throws unless @p values holds one entry per triangle.
    template <typename T>
    void
    require_one_per_triangle(const std::vector<T> &values, const std::string &what, const std::size_t n_triangles)
    {
      if (values.size() != n_triangles)
        throw std::invalid_argument("VTK output: " + std::to_string(values.size()) + " " + what + " for " +
                                    std::to_string(n_triangles) + " triangles");
    }

    Pointer<vtkPolyData>
    mesh_polydata(const std::vector<Vec3>                         &vertices,
                  const std::vector<std::array<std::uint32_t, 3>> &triangles,
                  const std::vector<Vec3>                         &triangle_forces)
    {
      require_one_per_triangle(triangle_forces, "triangle forces", triangles.size());
      auto                data = mesh_geometry(vertices, triangles);
      std::vector<double> pressure(triangles.size());
      for (std::size_t t = 0; t < triangles.size(); ++t)
        {
          const auto &[a, b, c] = triangles[t];
          pressure[t]           = normal_pressure(vertices[a], vertices[b], vertices[c], triangle_forces[t], t);
        }
      data->GetCellData()->AddArray(make_vector_array("force", triangle_forces));
      data->GetCellData()->AddArray(make_scalar_array<vtkDoubleArray>("pressure", pressure));
      return data;
    }

    void
    write_polydata(vtkPolyData *data, const std::filesystem::path &path)
    {
      auto writer = Pointer<vtkXMLPolyDataWriter>::New();
      writer->SetFileName(path.c_str());
      writer->SetInputData(data);
      writer->SetDataModeToAppended();
      writer->EncodeAppendedDataOff(); // raw binary, not base64
      writer->SetCompressorTypeToZLib();
      if (writer->Write() != 1)
        throw std::runtime_error("cannot write the VTK file '" + path.string() + "'");
    }

    bool
    is_valid_series_name(const std::string &name)
    {
      return !name.empty() && name != "." && name != ".." &&
             name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                    "0123456789_-.") == std::string::npos;
    }

    /// The collection file's text: one DataSet per frame, with its time.
    std::string
    collection_text(const std::vector<std::pair<double, std::string>> &frames)
    {
      std::ostringstream text;
      text.imbue(std::locale::classic());
      text.precision(std::numeric_limits<double>::max_digits10);
      text << "<?xml version=\"1.0\"?>\n"
           << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
           << "  <Collection>\n";
      for (const auto &[time, file] : frames)
        text << "    <DataSet timestep=\"" << time << "\" group=\"\" part=\"0\" file=\"" << file
             << "\"/>\n";
      text << "  </Collection>\n</VTKFile>\n";
      return text.str();
    }
  } // namespace

  VtkSeriesWriter::VtkSeriesWriter(const std::filesystem::path &folder, const std::string &name)
    : name_(name)
    , collection_path_(folder / (name + ".pvd"))
    , frame_folder_(folder / name)
  {
    if (!is_valid_series_name(name))
      throw InputError("VTK output: series name '" + name +
                       "' must be letters, digits, '_', '-' or '.'");
    std::error_code error;
    std::filesystem::create_directories(frame_folder_, error);
    if (error)
      throw InputError("cannot create the VTK output folder '" + frame_folder_.string() +
                       "': " + error.message());
  }

  std::filesystem::path
  VtkSeriesWriter::next_frame_path(const double time, const Content content)
  {
    const double previous = frames_.empty() ? -HUGE_VAL : frames_.back().first;
    require_in_range("VTK series '" + name_ + "': time of frame " + std::to_string(frames_.size()),
                     time, "s", previous, Bound::closed, HUGE_VAL, Bound::open);
    if (content_ != Content::none && content_ != content)
      throw std::logic_error("VTK series '" + name_ +
                             "' holds one kind of frame: particles, a mesh or cracks");
    content_ = content;
    char file_name[32];
    std::snprintf(file_name, sizeof(file_name), "_%06zu.vtp", frames_.size());
    return frame_folder_ / (name_ + file_name);
  }

  void
  VtkSeriesWriter::add_frame(const double time, const std::filesystem::path &frame_path)
  {
    frames_.emplace_back(time, (std::filesystem::path(name_) / frame_path.filename()).string());
    const std::filesystem::path temporary = collection_path_.string() + ".tmp";
    {
      std::ofstream file(temporary, std::ios::out | std::ios::trunc);
      file << collection_text(frames_);
      if (!file.flush())
        throw std::runtime_error("cannot write the VTK collection '" + temporary.string() + "'");
    }
    std::filesystem::rename(temporary, collection_path_);
  }

  void
  VtkSeriesWriter::write_particles(const double         time,
                                   const ParticleStore &particles,
                                   const BondStore     &bonds)
  {
    const std::filesystem::path path = next_frame_path(time, Content::particles);
    const auto                  data = particle_polydata(particles);
    add_bond_lines(data, particles.size(), bonds);
    write_polydata(data, path);
    add_frame(time, path);
  }

  void
  VtkSeriesWriter::write_mesh(const double                                     time,
                              const std::vector<Vec3>                         &vertices,
                              const std::vector<std::array<std::uint32_t, 3>> &triangles,
                              const std::vector<Vec3>                         &triangle_forces)
  {
    const std::filesystem::path path = next_frame_path(time, Content::mesh);
    write_polydata(mesh_polydata(vertices, triangles, triangle_forces), path);
    add_frame(time, path);
  }

  void
  write_mesh_fields(const std::filesystem::path &path, const std::vector<Vec3> &vertices,
                    const std::vector<std::array<std::uint32_t, 3>> &triangles, const MeshCellFields &fields)
  {
    auto data = mesh_geometry(vertices, triangles);
    for (const auto &[name, values] : fields.scalars)
      {
        require_one_per_triangle(values, "values of '" + name + "'", triangles.size());
        data->GetCellData()->AddArray(make_scalar_array<vtkDoubleArray>(name.c_str(), values));
      }
    for (const auto &[name, values] : fields.vectors)
      {
        require_one_per_triangle(values, "values of '" + name + "'", triangles.size());
        data->GetCellData()->AddArray(make_vector_array(name.c_str(), values));
      }
    write_polydata(data, path);
  }

  void
  VtkSeriesWriter::write_cracks(const double time, const std::vector<BrokenBond> &cracks)
  {
    const std::filesystem::path path = next_frame_path(time, Content::cracks);
    write_polydata(crack_polydata(cracks), path);
    add_frame(time, path);
  }
} // namespace floe::dem

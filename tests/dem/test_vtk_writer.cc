// Tests of the ParaView output (dem/output/vtk_writer.h): frames read back with VTK's own reader
// hold the particles, bonds and mesh that were written, and the .pvd lists every frame.
#include "dem/input_error.h"
#include "dem/output/vtk_writer.h"

#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace floe::dem;

namespace
{
  /// A fresh folder in the temporary folder, removed with everything in it at the end.
  class TemporaryFolder
  {
  public:
    explicit TemporaryFolder(const std::string &name)
      : path_(std::filesystem::temp_directory_path() /
              ("floe_test_vtk_" + std::to_string(getpid()) + "_" + name))
    {
      std::filesystem::remove_all(path_);
    }
    ~TemporaryFolder() { std::filesystem::remove_all(path_); }
    const std::filesystem::path &
    path() const
    {
      return path_;
    }

  private:
    std::filesystem::path path_;
  };

  vtkSmartPointer<vtkPolyData>
  read_polydata(const std::filesystem::path &path)
  {
    auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkSmartPointer<vtkPolyData> data = reader->GetOutput();
    return data;
  }

  /// The text between @p key=" and the next quote, searching from @p position (moved past it).
  std::string
  attribute(const std::string &text, const std::string &key, std::size_t &position)
  {
    const std::string opening = key + "=\"";
    const std::size_t begin   = text.find(opening, position) + opening.size();
    position                  = text.find('"', begin);
    return text.substr(begin, position - begin);
  }

  /// (timestep, file) of every DataSet entry of a .pvd file.
  std::vector<std::pair<double, std::string>>
  collection_entries(const std::filesystem::path &path)
  {
    std::ifstream                               file(path);
    const std::string                           text((std::istreambuf_iterator<char>(file)),
                                                     std::istreambuf_iterator<char>());
    std::vector<std::pair<double, std::string>> entries;
    std::size_t                                 position = text.find("<DataSet");
    while (position != std::string::npos)
      {
        const double time = std::stod(attribute(text, "timestep", position));
        entries.emplace_back(time, attribute(text, "file", position));
        position = text.find("<DataSet", position);
      }
    return entries;
  }

  /// Four particles in a row and three bonds between them, one in each state.
  struct Scene
  {
    ParticleStore particles;
    BondStore     bonds;

    Scene()
    {
      for (int i = 0; i < 4; ++i)
        particles.add(Vec3(0.01 * i, 0.0, 0.0), 0.005 + 0.001 * i, 900.0,
                      static_cast<std::uint8_t>(i % 2), Vec3(0.1 * i, 0.0, -0.2));
      particles.angular_velocity[3] = Vec3(0.0, 7.0, 0.0);
      particles.n_broken_bonds[2]   = 1;
      particles.drive(1, Motion::plate);
      const BondState states[]      = {BondState::intact, BondState::broken_tension,
                                       BondState::broken_shear};
      for (std::uint32_t k = 0; k < 3; ++k)
        {
          bonds.first.push_back(k);
          bonds.second.push_back(k + 1);
          bonds.state.push_back(states[k]);
        }
    }
  };
} // namespace

TEST(VtkSeriesWriter, ParticleFrameReadsBackWithBondsAsLines)
{
  const TemporaryFolder folder("particles");
  Scene                 scene;
  VtkSeriesWriter       writer(folder.path(), "ice");
  writer.write_particles(0.0, scene.particles, scene.bonds);
  scene.particles.position[1].z() = 0.25; // the bonds follow the particles' current positions
  writer.write_particles(0.5, scene.particles, scene.bonds);

  const auto data = read_polydata(folder.path() / "ice" / "ice_000001.vtp");
  ASSERT_EQ(data->GetNumberOfPoints(), 4);
  EXPECT_EQ(data->GetNumberOfVerts(), 4);
  EXPECT_EQ(data->GetNumberOfLines(), 3);
  EXPECT_EQ(data->GetPoint(1)[2], 0.25);

  vtkPointData *points = data->GetPointData();
  EXPECT_EQ(points->GetArray("radius")->GetTuple1(3), 0.008);
  EXPECT_EQ(points->GetArray("velocity")->GetComponent(2, 0), 0.2);
  EXPECT_EQ(points->GetArray("angular_velocity")->GetComponent(3, 1), 7.0);
  EXPECT_EQ(points->GetArray("id")->GetTuple1(2), 2.0);
  EXPECT_EQ(points->GetArray("n_broken_bonds")->GetTuple1(2), 1.0);
  EXPECT_EQ(points->GetArray("material")->GetTuple1(1), 1.0);
  EXPECT_EQ(points->GetArray("motion")->GetTuple1(1), 3.0); // behind a plate
  EXPECT_EQ(points->GetArray("motion")->GetTuple1(0), 0.0); // free

  // Cells are ordered verts, lines: bond k is cell 4 + k, joining particles k and k + 1.
  vtkDataArray *state = data->GetCellData()->GetArray("bond_state");
  ASSERT_EQ(state->GetNumberOfTuples(), 7);
  for (int i = 0; i < 4; ++i)
    EXPECT_EQ(state->GetTuple1(i), -1.0) << "vertex cells are no bond";
  for (int k = 0; k < 3; ++k)
    EXPECT_EQ(state->GetTuple1(4 + k), static_cast<double>(k)) << "bond " << k;
  auto line = vtkSmartPointer<vtkIdList>::New();
  data->GetCellPoints(4 + 2, line);
  ASSERT_EQ(line->GetNumberOfIds(), 2);
  EXPECT_EQ(line->GetId(0), 2);
  EXPECT_EQ(line->GetId(1), 3);
}

TEST(VtkSeriesWriter, CollectionListsEveryFrameWithItsTime)
{
  const TemporaryFolder folder("collection");
  Scene                 scene;
  VtkSeriesWriter       writer(folder.path() / "nested" / "output", "ice");
  const double          times[] = {0.0, 1.0 / 3.0, 2.5e-4 + 1.0};
  for (const double t : times)
    writer.write_particles(t, scene.particles, scene.bonds);
  EXPECT_EQ(writer.n_frames(), 3u);

  const auto entries = collection_entries(writer.collection_path());
  ASSERT_EQ(entries.size(), 3u);
  for (std::size_t k = 0; k < entries.size(); ++k)
    {
      EXPECT_EQ(entries[k].first, times[k]) << "times are printed with 17 digits, exactly";
      const auto frame = writer.collection_path().parent_path() / entries[k].second;
      EXPECT_TRUE(std::filesystem::exists(frame)) << frame;
    }
  EXPECT_EQ(entries[2].second, "ice/ice_000002.vtp");
  EXPECT_FALSE(std::filesystem::exists(writer.collection_path().string() + ".tmp"));
  EXPECT_THROW(writer.write_particles(0.5, scene.particles, scene.bonds), InputError)
    << "a frame before the previous one";
  EXPECT_THROW(writer.write_mesh(2.0, {}, {}, {}), std::logic_error) << "one kind per series";
}

TEST(VtkSeriesWriter, MeshFrameCarriesForceAndNormalPressure)
{
  // A unit square of two triangles in the plane z = 0 (area 0.5 each): the pressure is the
  // normal force component over the area, |F_z| / 0.5.
  const TemporaryFolder   folder("mesh");
  const std::vector<Vec3> vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  const std::vector<std::array<std::uint32_t, 3>> triangles = {{0, 1, 2}, {0, 2, 3}};
  const std::vector<Vec3> forces = {Vec3(1.0, 2.0, -4.0), Vec3(0.0, 3.0, 0.0)};
  VtkSeriesWriter         writer(folder.path(), "cone");
  writer.write_mesh(0.0, vertices, triangles, forces);

  const auto data = read_polydata(folder.path() / "cone" / "cone_000000.vtp");
  EXPECT_EQ(data->GetNumberOfPoints(), 4);
  EXPECT_EQ(data->GetNumberOfPolys(), 2);
  vtkCellData *cells = data->GetCellData();
  EXPECT_EQ(cells->GetArray("force")->GetComponent(0, 2), -4.0);
  EXPECT_DOUBLE_EQ(cells->GetArray("pressure")->GetTuple1(0), 8.0);
  EXPECT_EQ(cells->GetArray("pressure")->GetTuple1(1), 0.0) << "a purely tangential load";

  EXPECT_THROW(writer.write_mesh(1.0, vertices, {{0, 1, 4}}, {Vec3::Zero()}),
               std::invalid_argument);
  EXPECT_THROW(writer.write_mesh(1.0, vertices, triangles, {Vec3::Zero()}), std::invalid_argument);
  EXPECT_THROW(writer.write_mesh(1.0, vertices, {{0, 1, 1}}, {Vec3::Zero()}), InputError)
    << "a triangle of zero area";
}

TEST(VtkSeriesWriter, CrackFrameHoldsEveryCrackAsAPointWithTimeAndMode)
{
  const TemporaryFolder         folder("cracks");
  const std::vector<BrokenBond> cracks = {{3, 7, 0.25, Vec3(0.1, 0.2, -0.01), BondState::broken_tension},
                                          {4, 9, 0.5, Vec3(0.3, -0.2, 0.0), BondState::broken_shear}};
  VtkSeriesWriter               writer(folder.path(), "cracks");
  writer.write_cracks(0.0, {});
  writer.write_cracks(0.5, cracks);

  EXPECT_EQ(read_polydata(folder.path() / "cracks" / "cracks_000000.vtp")->GetNumberOfPoints(), 0);
  const auto data = read_polydata(folder.path() / "cracks" / "cracks_000001.vtp");
  ASSERT_EQ(data->GetNumberOfPoints(), 2);
  EXPECT_EQ(data->GetNumberOfVerts(), 2);
  double point[3];
  data->GetPoint(1, point);
  EXPECT_EQ(Vec3(point[0], point[1], point[2]), cracks[1].position);
  vtkPointData *points = data->GetPointData();
  EXPECT_EQ(points->GetArray("time_s")->GetTuple1(0), 0.25);
  EXPECT_EQ(points->GetArray("mode")->GetTuple1(0), 1.0) << "tension";
  EXPECT_EQ(points->GetArray("mode")->GetTuple1(1), 2.0) << "shear";
  EXPECT_EQ(collection_entries(folder.path() / "cracks.pvd").size(), 2u);
}

TEST(VtkSeriesWriter, ErrorsNameTheFolderOrSeries)
{
  const TemporaryFolder folder("errors");
  std::filesystem::create_directories(folder.path());
  std::ofstream(folder.path() / "file") << "a file where a folder should go";
  try
    {
      VtkSeriesWriter writer(folder.path() / "file", "ice");
      FAIL() << "no error for a folder that cannot be created";
    }
  catch (const InputError &error)
    {
      EXPECT_NE(std::string(error.what()).find((folder.path() / "file").string()),
                std::string::npos)
        << error.what();
    }
  EXPECT_THROW(VtkSeriesWriter(folder.path(), "a/b"), InputError);
  EXPECT_THROW(VtkSeriesWriter(folder.path(), ""), InputError);
}

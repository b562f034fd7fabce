// The STL reader: a unit cube written by the test as ASCII and as binary must come back as the
// same closed surface with shared vertices (8 vertices, 12 triangles, every edge shared by two
// triangles: Euler's V - E + F = 2), and broken files must be refused with a message that says
// where.
#include "dem/wall/stl_reader.h"
#include "dem/wall/triangle_mesh_wall.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <unistd.h>

using namespace floe::dem;

namespace
{
  using Corners = std::array<Vec3, 3>;

  /// The 12 triangles of the unit cube [0, 1]^3, two per face.
  std::vector<Corners>
  cube_facets()
  {
    const auto corner = [](const int i) { return Vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1); };
    const int faces[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1},
                             {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
    std::vector<Corners> facets;
    for (const auto &f : faces)
      {
        facets.push_back({corner(f[0]), corner(f[1]), corner(f[2])});
        facets.push_back({corner(f[0]), corner(f[2]), corner(f[3])});
      }
    return facets;
  }

  /// A fresh folder under the system's temporary directory, removed at the end of the test.
  class StlReader : public ::testing::Test
  {
  protected:
    void
    SetUp() override
    {
      const auto *test = ::testing::UnitTest::GetInstance()->current_test_info();
      folder_ = std::filesystem::temp_directory_path() /
                ("floe_stl_" + std::string(test->name()) + "_" + std::to_string(::getpid()));
      std::filesystem::create_directories(folder_);
    }

    void
    TearDown() override
    {
      std::filesystem::remove_all(folder_);
    }

    std::string
    write(const std::string &name, const std::string &content) const
    {
      const std::string path = (folder_ / name).string();
      std::ofstream(path, std::ios::binary) << content;
      return path;
    }

    static std::string
    ascii(const std::vector<Corners> &facets, const Vec3 &jitter_per_facet = Vec3::Zero())
    {
      std::ostringstream s;
      s.precision(17);
      s << "solid cube\n";
      for (std::size_t f = 0; f < facets.size(); ++f)
        {
          s << "  facet normal 0 0 0\n    outer loop\n";
          for (const Vec3 &x : facets[f])
            {
              const Vec3 y = x + double(f) * jitter_per_facet;
              s << "      vertex " << y.x() << ' ' << y.y() << ' ' << y.z() << '\n';
            }
          s << "    endloop\n  endfacet\n";
        }
      s << "endsolid cube\n";
      return s.str();
    }

    static std::string
    binary(const std::vector<Corners> &facets, const std::string &header_text)
    {
      std::string data(80, ' ');
      data.replace(0, header_text.size(), header_text);
      const auto put_uint32 = [&data](const std::uint32_t value) {
        for (int b = 0; b < 4; ++b)
          data.push_back(static_cast<char>((value >> (8 * b)) & 0xff)); // little-endian
      };
      const auto put_float = [&](const float value) {
        std::uint32_t bits;
        std::memcpy(&bits, &value, sizeof bits);
        put_uint32(bits);
      };
      put_uint32(facets.size());
      for (const Corners &facet : facets)
        {
          for (int d = 0; d < 3; ++d)
            put_float(0.0f); // normal, ignored
          for (const Vec3 &x : facet)
            for (int d = 0; d < 3; ++d)
              put_float(static_cast<float>(x[d]));
          data.append(2, '\0'); // attribute byte count
        }
      return data;
    }

    std::filesystem::path folder_;
  };

  /// Number of distinct edges (unordered vertex pairs) and the largest number of triangles
  /// sharing one.
  std::pair<std::size_t, int>
  edges(const StlMesh &mesh)
  {
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> count;
    for (const auto &t : mesh.triangles)
      for (int k = 0; k < 3; ++k)
        ++count[std::minmax(t[k], t[(k + 1) % 3])];
    int most = 0, least = 3;
    for (const auto &[edge, n] : count)
      {
        most  = std::max(most, n);
        least = std::min(least, n);
      }
    return {count.size(), most == least ? most : -1};
  }

  std::string
  message_of(const std::string &path, const double tolerance = 0.0)
  {
    try
      {
        read_stl(path, tolerance);
      }
    catch (const InputError &e)
      {
        return e.what();
      }
    return "accepted";
  }
} // namespace

TEST_F(StlReader, AsciiCubeSharesItsEightCorners)
{
  const StlMesh mesh = read_stl(write("cube.stl", ascii(cube_facets())));
  // Oracle: the cube has 8 corners, 12 triangles, 18 edges each shared by exactly 2 triangles
  // (a closed surface, V - E + F = 8 - 18 + 12 = 2). Exact: integers.
  EXPECT_EQ(mesh.vertices.size(), 8u);
  EXPECT_EQ(mesh.triangles.size(), 12u);
  EXPECT_EQ(edges(mesh), std::make_pair(std::size_t(18), 2));
  EXPECT_EQ(mesh.n_collapsed_facets, 0u);
  // Oracle: the corners come back as written, in file order. Exact: 0 and 1 print exactly.
  const std::vector<Corners> facets = cube_facets();
  for (std::size_t f = 0; f < facets.size(); ++f)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(mesh.vertices[mesh.triangles[f][k]], facets[f][k]) << "facet " << f;
}

TEST_F(StlReader, BinaryCubeReadsLikeTheAsciiOne)
{
  // The header starts with "solid", as some exporters write it: the file is binary all the same.
  const StlMesh binary_mesh = read_stl(write("cube.stl", binary(cube_facets(), "solid cube")));
  const StlMesh ascii_mesh  = read_stl(write("cube_ascii.stl", ascii(cube_facets())));
  // Oracle: the same surface, vertex for vertex (0 and 1 are exact in float32).
  EXPECT_EQ(binary_mesh.vertices, ascii_mesh.vertices);
  EXPECT_EQ(binary_mesh.triangles, ascii_mesh.triangles);
  EXPECT_EQ(edges(binary_mesh), std::make_pair(std::size_t(18), 2));
}

TEST_F(StlReader, NearlyCoincidentCornersMergeWithinTheTolerance)
{
  // Every facet's corners are shifted by f * 1e-9 (f its number): exact merging keeps them apart,
  // a tolerance of 1e-7 (above the largest shift difference, 1.1e-8 * sqrt(3)) merges them.
  const std::string path = write("jittered.stl", ascii(cube_facets(), Vec3(1e-9, 1e-9, 1e-9)));
  // Oracle: no two facets share a shift, so exact merging gives every facet its own 3 corners.
  EXPECT_EQ(read_stl(path, 0.0).vertices.size(), 36u);
  // Oracle: the cube's 8 corners.
  const StlMesh merged = read_stl(path, 1.0e-7);
  EXPECT_EQ(merged.vertices.size(), 8u);
  EXPECT_EQ(edges(merged), std::make_pair(std::size_t(18), 2));
}

TEST_F(StlReader, FarCornersMergeByTheirDistanceWhateverTheirCell)
{
  // A cube 1e300 on a side read with a merge tolerance of 1e-6: the corners' cell indices
  // (coordinate / tolerance, 1e306) lie far outside an int64. The fuzzer found the conversion
  // undefined (fuzz/, UBSan); far corners now share the outermost cells, and only the distance
  // decides a merge. The sanitized build replays this file (fuzz/corpus/stl/far_cube.stl).
  std::vector<Corners> facets = cube_facets();
  for (Corners &facet : facets)
    for (Vec3 &x : facet)
      x *= 1e300;
  const StlMesh mesh = read_stl(write("far.stl", ascii(facets)), 1e-6);
  // Oracle: the cube's 8 corners and its closed surface, the corners as written (0 and 1e300
  // print exactly at 17 digits).
  EXPECT_EQ(mesh.vertices.size(), 8u);
  EXPECT_EQ(edges(mesh), std::make_pair(std::size_t(18), 2));
  for (std::size_t f = 0; f < facets.size(); ++f)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(mesh.vertices[mesh.triangles[f][k]], facets[f][k]) << "facet " << f;
}

TEST_F(StlReader, TruncatedBinaryNamesTheFileAndTheFacet)
{
  std::string data = binary(cube_facets(), "exported by a test");
  data.resize(data.size() - 10); // the last facet loses 10 of its 50 bytes
  const std::string path    = write("short.stl", data);
  const std::string message = message_of(path);
  // Oracle: style.md, the message names the file and where it breaks (facet 12 of 12).
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("truncated"), std::string::npos) << message;
  EXPECT_NE(message.find("facet 12 is incomplete"), std::string::npos) << message;
}

TEST_F(StlReader, MalformedAsciiNamesTheLine)
{
  std::string text = ascii(cube_facets());
  text.replace(text.find("vertex 1 0 0"), 12, "vertex 1 0"); // line 5: facet 1, corner 2
  const std::string message = message_of(write("bad.stl", text));
  // Oracle: style.md, the message names the file, the line and what was expected.
  EXPECT_NE(message.find("bad.stl', line 5: expected 'vertex x y z'"), std::string::npos)
    << message;
}

TEST_F(StlReader, MissingFileIsNamed)
{
  const std::string path = (folder_ / "nowhere.stl").string();
  // Oracle: style.md, the message names the file.
  EXPECT_EQ(message_of(path), "cannot open STL file '" + path + "'");
}

TEST_F(StlReader, CubeBecomesAMeshWall)
{
  const StlMesh              mesh = read_stl(write("cube.stl", binary(cube_facets(), "")));
  TriangleMeshWallParameters p;
  p.name      = "cube";
  p.vertices  = mesh.vertices;
  p.triangles = mesh.triangles;
  const TriangleMeshWall wall(p);
  // Oracle: the cube's surface, 6 faces of 1 m^2. Tolerance: rounding of 12 areas.
  double area = 0.0;
  for (const double a : wall.triangle_areas())
    area += a;
  EXPECT_NEAR(area, 6.0, 1.0e-14);
}

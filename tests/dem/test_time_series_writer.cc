// Tests of the CSV time series (dem/output/time_series_writer.h): the header, rows that read back
// to the same doubles, flushing, and the errors.
#include "dem/input_error.h"
#include "dem/output/time_series_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace floe::dem;

namespace
{
  std::string
  temporary_path(const std::string &name)
  {
    return (std::filesystem::temp_directory_path() /
            ("floe_test_time_series_" + std::to_string(getpid()) + "_" + name))
      .string();
  }

  std::vector<std::string>
  lines_of(const std::string &path)
  {
    std::ifstream            file(path);
    std::vector<std::string> lines;
    for (std::string line; std::getline(file, line);)
      lines.push_back(line);
    return lines;
  }
} // namespace

TEST(TimeSeriesWriter, RowsReadBackToTheSameDoubles)
{
  // 17 significant digits identify every double (max_digits10), so a reader recovers each value
  // bit for bit; the header is the column names in order.
  const std::string         path = temporary_path("round_trip.csv");
  const std::vector<double> row  = {1.0 / 3.0, -2.5e-300, 6.02214076e23, 0.1, 0.0};
  {
    TimeSeriesWriter writer(path, {"t_s", "Fx_N", "Fy_N", "Fz_N", "n_broken"});
    writer.write_row(row);
    writer.write_row({1.0, 2.0, 3.0, NAN, INFINITY});
    EXPECT_EQ(writer.n_rows(), 2u);
  }
  const auto lines = lines_of(path);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "t_s,Fx_N,Fy_N,Fz_N,n_broken");
  EXPECT_EQ(lines[2], "1,2,3,nan,inf");
  std::istringstream fields(lines[1]);
  std::string        field;
  for (const double expected : row)
    {
      ASSERT_TRUE(std::getline(fields, field, ','));
      EXPECT_EQ(std::strtod(field.c_str(), nullptr), expected) << field;
    }
  std::filesystem::remove(path);
}

TEST(TimeSeriesWriter, CellsMixNumbersAndWords)
{
  // A category column (cracks.csv's mode) between numbers printed as write_row() prints them.
  const std::string path = temporary_path("cells.csv");
  {
    TimeSeriesWriter writer(path, {"t_s", "mode", "particle_a"});
    writer.write_cells({1.0 / 3.0, std::string("shear"), 12345.0});
    EXPECT_THROW(writer.write_cells({1.0, std::string("a,b"), 2.0}), std::invalid_argument);
    EXPECT_THROW(writer.write_cells({1.0, std::string(""), 2.0}), std::invalid_argument);
    EXPECT_THROW(writer.write_cells({1.0, 2.0}), std::invalid_argument);
    EXPECT_EQ(writer.n_rows(), 1u);
  }
  const auto lines = lines_of(path);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[1], "0.33333333333333331,shear,12345");
  std::filesystem::remove(path);
}

TEST(TimeSeriesWriter, FlushesEveryIntervalRows)
{
  // With a flush every 2 rows, a reader sees rows 1-2 after the second call, before any close.
  const std::string path = temporary_path("flush.csv");
  TimeSeriesWriter  writer(path, {"t_s"}, 2);
  EXPECT_EQ(lines_of(path).size(), 1u) << "the header is flushed at once";
  writer.write_row({0.0});
  writer.write_row({1.0});
  EXPECT_EQ(lines_of(path).size(), 3u);
  writer.write_row({2.0});
  writer.flush();
  EXPECT_EQ(lines_of(path).size(), 4u);
  std::filesystem::remove(path);
}

TEST(TimeSeriesWriter, ErrorsNameThePathOrColumn)
{
  const std::string missing = "/nonexistent/folder/series.csv";
  try
    {
      TimeSeriesWriter writer(missing, {"t_s"});
      FAIL() << "no error for an unwritable path";
    }
  catch (const InputError &error)
    {
      EXPECT_NE(std::string(error.what()).find(missing), std::string::npos) << error.what();
    }
  const std::string path = temporary_path("bad.csv");
  EXPECT_THROW(TimeSeriesWriter(path, {"t_s", "F,x"}), InputError);
  EXPECT_THROW(TimeSeriesWriter(path, {}), InputError);
  EXPECT_THROW(TimeSeriesWriter(path, {"t_s"}, 0), InputError);
  TimeSeriesWriter writer(path, {"t_s", "Fx_N"});
  EXPECT_THROW(writer.write_row({1.0}), std::invalid_argument);
  std::filesystem::remove(path);
}

TEST(TimeSeriesWriter, ResumeCutsTheRowsAfterTheCheckpointAndAppends)
{
  // A run wrote 5 rows, its checkpoint was taken after row 3: the restart keeps rows 1-3 and
  // writes row 4 again, so that the file holds every row once.
  const std::string              path = temporary_path("resume.csv");
  const std::vector<std::string> columns{"t_s", "Fx_N"};
  {
    TimeSeriesWriter writer(path, columns);
    for (int row = 1; row <= 5; ++row)
      writer.write_row({double(row), 10.0 * row});
  }
  {
    TimeSeriesWriter writer = TimeSeriesWriter::resume(path, columns, 3);
    EXPECT_EQ(writer.n_rows(), 3u);
    writer.write_row({4.0, 40.0});
  }
  EXPECT_EQ(lines_of(path), (std::vector<std::string>{"t_s,Fx_N", "1,10", "2,20", "3,30", "4,40"}));
  EXPECT_THROW(TimeSeriesWriter::resume(path, {"t_s", "Fz_N"}, 3), InputError);
  EXPECT_THROW(TimeSeriesWriter::resume(path, columns, 9), InputError);
  std::filesystem::remove(path);
}

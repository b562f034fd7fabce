// The output folder of a new run: a new or empty folder is taken; one holding an earlier run's
// results is refused, naming them and the way out, unless overwriting, when it is cleared; a
// folder holding anything a run does not write, or a file, is refused either way and left as it
// was.
#include "cases/output_folder.h"
#include "dem/input_error.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <string>

using floe::cases::clear_output_folder;
using floe::cases::output_folder_to_clear;
namespace fs = std::filesystem;

namespace
{
  /// A fresh folder under the system's temporary folder, removed at the end.
  class OutputFolder : public ::testing::Test
  {
  protected:
    void SetUp() override
    {
      root_ = fs::temp_directory_path() / ("floe_output_folder_" + std::to_string(::getpid()) + "_" +
                                           ::testing::UnitTest::GetInstance()->current_test_info()->name());
      fs::remove_all(root_);
      fs::create_directories(root_);
    }
    void TearDown() override { fs::remove_all(root_); }
    void write(const fs::path &file) { std::ofstream(file) << "x\n"; }
    void write_a_run()
    {
      write(root_ / "scene.prm"), write(root_ / "summary.json"), write(root_ / "particles.pvd");
      fs::create_directories(root_ / "particles");
      write(root_ / "particles" / "particles_000001.vtp");
    }
    /// The message of the refusal of root_ / @p name, or "" when it is taken.
    std::string refusal(const bool overwrite, const std::string &name = "")
    {
      try
        {
          output_folder_to_clear(name.empty() ? root_ : root_ / name, overwrite);
        }
      catch (const floe::dem::InputError &e)
        {
          return e.what();
        }
      return "";
    }
    fs::path root_;
  };
} // namespace

TEST_F(OutputFolder, ANewOrEmptyFolderIsTakenWithNothingToClear)
{
  EXPECT_FALSE(output_folder_to_clear(root_ / "new", false));
  EXPECT_FALSE(output_folder_to_clear(root_, false));
}

TEST_F(OutputFolder, AnEarlierRunIsRefusedNamingItsFilesAndClearedOnlyWhenOverwriting)
{
  write_a_run();
  const std::string message = refusal(false);
  EXPECT_NE(message.find("scene.prm, summary.json"), std::string::npos) << message;
  EXPECT_NE(message.find("--restart"), std::string::npos) << message;
  EXPECT_NE(message.find("--overwrite"), std::string::npos) << message;
  EXPECT_TRUE(fs::exists(root_ / "scene.prm"));
  EXPECT_TRUE(output_folder_to_clear(root_, true));
  EXPECT_TRUE(fs::exists(root_ / "scene.prm")); // cleared only when asked to, after the run is built
  clear_output_folder(root_);
  EXPECT_TRUE(fs::is_directory(root_));
  EXPECT_TRUE(fs::is_empty(root_));
}

TEST_F(OutputFolder, WhatNoRunWritesOrAFileAreRefusedEvenWhenOverwritingAndKept)
{
  write(root_ / "notes.txt");
  EXPECT_NE(refusal(true).find("holds what no run writes (notes.txt)"), std::string::npos) << refusal(true);
  write_a_run();
  EXPECT_NE(refusal(true).find("notes.txt"), std::string::npos) << refusal(true);
  EXPECT_TRUE(fs::exists(root_ / "notes.txt"));
  EXPECT_TRUE(fs::exists(root_ / "scene.prm"));
  EXPECT_NE(refusal(true, "notes.txt").find("is a file"), std::string::npos);
}

// The output folder of a new run: a new or empty folder is taken; one holding an earlier run's
// results is refused, naming them and the way out, unless overwriting, which clears it; a folder
// of other files, or a file, is refused either way and left as it was.
#include "cases/output_folder.h"
#include "dem/input_error.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

using floe::cases::prepare_output_folder;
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
    std::string refusal(const fs::path &folder, const bool overwrite)
    {
      try
        {
          prepare_output_folder(folder, overwrite);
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

TEST_F(OutputFolder, ANewOrEmptyFolderIsTaken)
{
  EXPECT_NO_THROW(prepare_output_folder(root_ / "new", false));
  EXPECT_NO_THROW(prepare_output_folder(root_, false));
}

TEST_F(OutputFolder, AnEarlierRunIsRefusedNamingItsFilesAndClearedOnlyWhenOverwriting)
{
  write(root_ / "scene.prm"), write(root_ / "summary.json");
  fs::create_directories(root_ / "particles");
  write(root_ / "particles" / "particles_000001.vtp");
  const std::string message = refusal(root_, false);
  EXPECT_NE(message.find("scene.prm, summary.json"), std::string::npos) << message;
  EXPECT_NE(message.find("--restart"), std::string::npos) << message;
  EXPECT_NE(message.find("--overwrite"), std::string::npos) << message;
  EXPECT_TRUE(fs::exists(root_ / "scene.prm"));
  EXPECT_EQ(refusal(root_, true), "");
  EXPECT_TRUE(fs::is_directory(root_));
  EXPECT_TRUE(fs::is_empty(root_));
}

TEST_F(OutputFolder, OtherFilesOrAFileAreRefusedEvenWhenOverwritingAndKept)
{
  write(root_ / "notes.txt");
  EXPECT_NE(refusal(root_, true).find("holds no run's results"), std::string::npos);
  EXPECT_TRUE(fs::exists(root_ / "notes.txt"));
  EXPECT_NE(refusal(root_ / "notes.txt", true).find("is a file"), std::string::npos);
}

// The members of a sweep from its --vary options (cases/sweep_members.h): one parameter at a
// time or every combination, in a stated order, folder names that a shell and a file system
// take, and every malformed option refused by name before anything runs.
#include "cases/sweep_members.h"
#include "dem/input_error.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace floe;

namespace
{
  std::vector<cases::VariedParameter>
  varied(const std::vector<std::string> &options)
  {
    std::vector<cases::VariedParameter> v;
    for (const std::string &o : options)
      v.push_back(cases::parse_varied(o));
    return v;
  }

  /// The message of what parsing @p options (and making their members) throws, or "".
  std::string
  refusal(const std::vector<std::string> &options)
  {
    try
      {
        cases::sweep_members(varied(options), false);
      }
    catch (const dem::InputError &e)
      {
        return e.what();
      }
    return "";
  }
} // namespace

TEST(SweepMembers, OneAtATimeSetsOneParameterPerMember)
{
  // Each value of each option in turn, the other parameter left at the scene's value (not set).
  const auto members = cases::sweep_members(varied({"Run/time step=4e-6, 6e-6", "Ice/layers=2,3,4"}), false);
  ASSERT_EQ(members.size(), 5u);
  const std::vector<std::string> expected = {"Run/time step=4e-6", "Run/time step=6e-6", "Ice/layers=2",
                                             "Ice/layers=3", "Ice/layers=4"};
  for (std::size_t k = 0; k < members.size(); ++k)
    EXPECT_EQ(members[k].settings, std::vector<std::string>{expected[k]});
}

TEST(SweepMembers, GridMakesEveryCombinationTheLastFastest)
{
  const auto members = cases::sweep_members(varied({"Ice/layers=2,3", "Ice/drift speed=0.08,0.2"}), true);
  ASSERT_EQ(members.size(), 4u);
  EXPECT_EQ(members[0].settings, (std::vector<std::string>{"Ice/layers=2", "Ice/drift speed=0.08"}));
  EXPECT_EQ(members[1].settings, (std::vector<std::string>{"Ice/layers=2", "Ice/drift speed=0.2"}));
  EXPECT_EQ(members[3].settings, (std::vector<std::string>{"Ice/layers=3", "Ice/drift speed=0.2"}));
  EXPECT_EQ(members[1].folder, "Ice_layers=2,Ice_drift_speed=0.2");
}

TEST(SweepMembers, FolderNamesKeepLettersDigitsAndNumberSigns)
{
  // '/', blanks and anything a shell would read (here '*' and a quote) become '_'; . = + - stay,
  // so that a number's text (1e+05, -0.05) reads in the name as in the option.
  const auto members = cases::sweep_members(varied({"Run/time step=1e+05", "Structure/mode=a*'b", "A/b=-0.05"}),
                                            false);
  EXPECT_EQ(members[0].folder, "Run_time_step=1e+05");
  EXPECT_EQ(members[1].folder, "Structure_mode=a__b");
  EXPECT_EQ(members[2].folder, "A_b=-0.05");
}

TEST(SweepMembers, MalformedOptionsAreRefusedByName)
{
  // Each message names the option and what is wrong with it.
  EXPECT_NE(refusal({"Ice/layers"}).find("option '--vary' = 'Ice/layers' names no parameter"), std::string::npos);
  EXPECT_NE(refusal({"=2,3"}).find("names no parameter"), std::string::npos);
  EXPECT_NE(refusal({"Ice/layers=2,,3"}).find("has an empty value"), std::string::npos);
  EXPECT_NE(refusal({"Ice/layers=2,3,"}).find("has an empty value"), std::string::npos);
  EXPECT_NE(refusal({"Ice/layers="}).find("has an empty value"), std::string::npos);
  EXPECT_NE(refusal({"Ice/layers=2, 2"}).find("gives the value '2' twice"), std::string::npos);
  EXPECT_NE(refusal({"Ice/layers=2", "Ice/layers=3"}).find("'Ice/layers' is varied twice"), std::string::npos);
  EXPECT_NE(refusal({"Structure/mode=a b,a_b"}).find("would share the folder 'Structure_mode=a_b'"),
            std::string::npos);
  EXPECT_EQ(refusal({"Ice/layers=2,3"}), "");
}

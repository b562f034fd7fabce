#include "cases/sweep.h"

#include "cases/parameters/scene_file.h"
#include "cases/parameters/scene_kind.h"
#include "cases/program.h"
#include "cases/scene.h"
#include "cases/sweep_members.h"
#include "dem/input_error.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace floe::cases
{
  namespace
  {
    namespace fs = std::filesystem;

    /// Exit status of a run that became unstable (cases/main.cc).
    constexpr int unstable_status = 3;
    /// Exit statuses from here up: a run interrupted by a signal (128 + the signal).
    constexpr int interrupted_status = 128;

    /// What a member's folder holds, and so how its run goes on.
    enum class Start
    {
      finished, ///< a run done at the sweep's end time: not rerun
      unstable, ///< a run that became unstable: kept as it is
      restart,  ///< a checkpoint: continued with floe run --restart
      fresh     ///< nothing to go on from: run from t = 0
    };

    /// One member, its scene read.
    struct PlannedMember
    {
      SweepMember              member;
      std::vector<std::string> overrides; ///< the sweep's --set, then the member's settings
      fs::path                 folder;
      std::string              end_time;  ///< Run/end time [s] as the scene has it
      std::vector<std::string> values;    ///< the member's value of each varied parameter
      Start                    start = Start::fresh;
    };

    /// How the run in @p folder goes on to @p end_time [s]: a run counts as finished where its
    /// summary.json says it is done within half a step of the end time (Run's own test).
    Start
    start_of(const fs::path &folder, const double end_time)
    {
      if (fs::is_regular_file(folder / "summary.json"))
        {
          const nlohmann::json summary = nlohmann::json::parse(std::ifstream(folder / "summary.json"));
          const std::string    status  = summary.value("status", "");
          const double         t = summary.value("simulated_time", 0.0), half_step = 0.5 * summary.value("dt", 0.0);
          if (status == "unstable")
            return Start::unstable;
          if (status == "done" && t > end_time + half_step)
            throw dem::InputError("'" + folder.string() + "' holds a run to t = " + summary["simulated_time"].dump() +
                                  " s, past the sweep's end time " + nlohmann::json(end_time).dump() +
                                  " s: remove it, or give the sweep another -o");
          if (status == "done" && t >= end_time - half_step)
            return Start::finished;
        }
      return fs::is_regular_file(folder / "checkpoint.bin") ? Start::restart : Start::fresh;
    }

    /// The member @p m of the sweep @p c over @p varied, its scene read with its overrides (which
    /// throws dem::InputError on a key the scene does not declare, or a bad value).
    PlannedMember
    plan(const CommandLine &c, const SweepMember &m, const std::vector<VariedParameter> &varied)
    {
      PlannedMember p;
      p.member    = m;
      p.overrides = c.overrides;
      p.folder    = fs::path(c.output) / m.folder;
      p.overrides.insert(p.overrides.end(), m.settings.begin(), m.settings.end());
      dealii::ParameterHandler prm;
      const Scene              scene = Scene::read(c.scene_file, p.overrides, prm);
      p.end_time                     = entry_text(prm, "Run/end time");
      for (const VariedParameter &v : varied)
        p.values.push_back(entry_text(prm, v.path));
      p.start = start_of(p.folder, scene.run.end_time);
      return p;
    }

    /// @p arguments as one line, those with a blank or another character a shell reads in double
    /// quotes.
    std::string
    command_text(const std::vector<std::string> &arguments)
    {
      std::string text;
      for (const std::string &a : arguments)
        {
          const bool plain = a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
                                                 "_-+=./,:") == std::string::npos;
          text += (text.empty() ? "" : " ") + (plain ? a : "\"" + a + "\"");
        }
      return text;
    }

    /// The floe command that runs @p p with the executable @p floe: a new run of the scene, or
    /// the restart of its folder with the sweep's Run/... values and its end time.
    std::vector<std::string>
    member_command(const std::string &floe, const CommandLine &c, const PlannedMember &p)
    {
      if (p.start != Start::restart)
        {
          // a fresh member's folder may hold what a run left without a checkpoint: run it anew
          std::vector<std::string> a{floe, "run", c.scene_file};
          for (const std::string &o : p.overrides)
            a.insert(a.end(), {"--set", o});
          a.insert(a.end(), {"-o", p.folder.string(), "--overwrite"});
          return a;
        }
      std::vector<std::string> a{floe, "run", "--restart", p.folder.string()};
      for (const std::string &o : p.overrides)
        if (o.rfind("Run/", 0) == 0 && o.rfind("Run/end time=", 0) != 0)
          a.insert(a.end(), {"--set", o});
      a.insert(a.end(), {"--set", "Run/end time=" + p.end_time});
      return a;
    }

    /// Runs member #@p k of @p n (or says why not); returns its exit status.
    int
    run_member(const std::string &floe, const CommandLine &c, const PlannedMember &p, const std::size_t k,
               const std::size_t n)
    {
      std::printf("sweep: member #%zu of %zu, %s: ", k, n, p.member.folder.c_str());
      if (p.start == Start::finished)
        {
          std::printf("finished earlier, not rerun\n");
          return 0;
        }
      if (p.start == Start::unstable)
        {
          std::printf("became unstable earlier, kept (remove its folder to run it again)\n");
          return unstable_status;
        }
      const std::vector<std::string> command = member_command(floe, c, p);
      std::printf("%s\n", command_text(command).c_str());
      return run_program(command);
    }

    /// The sweep's own command, for its table.
    std::string
    sweep_text(const CommandLine &c)
    {
      std::vector<std::string> a{"floe", "sweep", c.scene_file};
      for (const std::string &v : c.varied)
        a.insert(a.end(), {"--vary", v});
      if (c.grid)
        a.push_back("--grid");
      for (const std::string &o : c.overrides)
        a.insert(a.end(), {"--set", o});
      a.insert(a.end(), {"--reference", std::to_string(c.reference), "-o", c.output});
      return command_text(a);
    }

    /// Runs cases/report/floe_sweep.py on the members' folders; returns its exit status. Every
    /// argument is "--option=value", so that a value starting with '-' stays a value.
    int
    write_table(const CommandLine &c, const std::vector<PlannedMember> &members,
                const std::vector<VariedParameter> &varied)
    {
      std::vector<std::string> a{FLOE_PYTHON, FLOE_SWEEP_SCRIPT, "--output=" + c.output,
                                 "--reference=" + std::to_string(c.reference), "--command=" + sweep_text(c)};
      for (const VariedParameter &v : varied)
        a.push_back("--key=" + v.path);
      for (const PlannedMember &p : members)
        {
          a.push_back("--member=" + p.folder.string());
          for (const std::string &value : p.values)
            a.push_back("--value=" + value);
        }
      return run_program(std::move(a));
    }
  } // namespace

  int
  run_sweep(const CommandLine &c)
  {
    if (read_scene_kind(c.scene_file, c.overrides) != SceneKind::cone)
      throw dem::InputError("floe sweep takes a cone scene; '" + c.scene_file + "' is a four-point bending scene");
    std::vector<VariedParameter> varied;
    for (const std::string &option : c.varied)
      varied.push_back(parse_varied(option));
    std::vector<PlannedMember> members;
    for (const SweepMember &m : sweep_members(varied, c.grid))
      members.push_back(plan(c, m, varied));
    if (c.reference >= members.size())
      throw dem::InputError("option '--reference' = " + std::to_string(c.reference) + ": the sweep has " +
                            std::to_string(members.size()) + " members; give 0 to " +
                            std::to_string(members.size() - 1) + " (the table's order)");
    const std::string floe   = fs::read_symlink("/proc/self/exe").string();
    int               status = 0;
    for (std::size_t k = 0; k < members.size(); ++k)
      {
        const int s = run_member(floe, c, members[k], k, members.size());
        if (s >= interrupted_status)
          {
            std::fprintf(stderr, "floe: the sweep stopped at member #%zu (%s), interrupted: give the same command "
                                 "again to go on\n", k, members[k].member.folder.c_str());
            return s;
          }
        status = status ? status : s;
      }
    const int table = write_table(c, members, varied);
    return status ? status : table;
  }
} // namespace floe::cases

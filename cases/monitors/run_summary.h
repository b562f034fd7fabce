#pragma once
// summary.json's run-level part, and the closing lines on the terminal: the scene, the version,
// the sign convention and the moment's reference point, particles and bonds, steps and time,
// wall time and speed, the energies of the ice and (elastic, modal) of the interface and the
// structure, the structure's model and cost, and the wall time by phase. The other monitors add
// their own parts (the force statistics and the analysis: LoadAnalysis) after it.
#include "cases/monitor.h"
#include "cases/run_clock.h"
#include "cases/simulation.h"

#include <string>

namespace floe::cases
{
  class RunSummary : public Monitor
  {
  public:
    RunSummary(const Simulation &simulation, const RunClock &clock, std::string scene_file);

    void finish(nlohmann::ordered_json &summary) override;

    /// The closing lines of a run whose summary is @p summary; @p status: "done", "interrupted"
    /// or "unstable".
    static void print(const nlohmann::ordered_json &summary, const std::string &status, const std::string &folder);

  private:
    static void            print_loads(const nlohmann::ordered_json &summary);
    nlohmann::ordered_json energy() const;
    nlohmann::ordered_json structure() const;

    const Simulation &simulation_;
    const RunClock   &clock_;
    std::string       scene_file_;
  };
} // namespace floe::cases

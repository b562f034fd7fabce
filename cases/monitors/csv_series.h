#pragma once
// What the time-series monitors share: one CSV file (dem::TimeSeriesWriter) with a row every
// interval of simulated time, the first at t = 0, and one at the end of a run done, continued
// after a restart from the row the checkpoint counted. A series says only what its row holds (row()) and may keep more state
// through archive_extra().
#include "cases/monitor.h"
#include "cases/simulation.h"
#include "dem/output/time_series_writer.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace floe::cases
{
  class CsvSeries : public Monitor
  {
  public:
    void start() override;
    void sample() override;
    void archive_state(dem::StateArchive &archive) override;
    void flush() override
    {
      if (writer_)
        writer_->flush();
    }
    /// The final row (a run done), then flush.
    void finish(nlohmann::ordered_json &summary) override;

  protected:
    /// The series @p path with @p columns (names with units), a row every @p interval [s].
    CsvSeries(const Simulation &simulation, std::filesystem::path path, std::vector<std::string> columns,
              double interval);

    /// The row of now, one value per column.
    virtual std::vector<double> row() = 0;
    /// Whatever else the series keeps through a checkpoint.
    virtual void archive_extra(dem::StateArchive &) {}

    const Simulation &simulation_;

  private:
    std::string                          path_;
    std::vector<std::string>             columns_;
    SampleTimes                          times_;
    std::optional<dem::TimeSeriesWriter> writer_;
  };
} // namespace floe::cases

#include "cases/monitors/csv_series.h"

namespace floe::cases
{
  CsvSeries::CsvSeries(const Simulation &simulation, std::filesystem::path path, std::vector<std::string> columns,
                       const double interval)
    : simulation_(simulation)
    , path_(path.string())
    , columns_(std::move(columns))
    , times_(interval, interval, simulation.system->time_step())
  {}

  void
  CsvSeries::start()
  {
    writer_.emplace(path_, columns_);
    writer_->write_row(row());
  }

  void
  CsvSeries::sample()
  {
    if (times_.due(simulation_.system->time()))
      writer_->write_row(row());
  }

  void
  CsvSeries::finish(nlohmann::ordered_json &summary)
  {
    if (writer_ && run_done(summary) && !times_.at_last(simulation_.system->time()))
      writer_->write_row(row());
    flush();
  }

  void
  CsvSeries::archive_state(dem::StateArchive &archive)
  {
    std::size_t rows = writer_ ? writer_->n_rows() : 0;
    archive(rows);
    times_.archive_state(archive);
    archive_extra(archive);
    if (archive.reading())
      writer_.emplace(dem::TimeSeriesWriter::resume(path_, columns_, rows));
  }
} // namespace floe::cases

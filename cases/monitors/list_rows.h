#pragma once
// A CSV file that mirrors a list the System only appends to (the cracks, the inflow's refused
// bonds): one row per entry, in the list's order, appended as the list grows. The rows are the
// list's, so they do not depend on when they were written: a restart cuts the file back to the
// rows the checkpoint counted and goes on in the same file. The monitors that own one decide when
// it is written.
#include "dem/checkpoint.h"
#include "dem/output/time_series_writer.h"

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace floe::cases
{
  template <typename Entry>
  class ListRows
  {
  public:
    using Cells = std::vector<dem::TimeSeriesWriter::Cell>;
    /// One entry's cells, in the columns' order.
    using ToCells = Cells (*)(const Entry &);

    ListRows(const std::filesystem::path &path, std::vector<std::string> columns, const ToCells to_cells)
      : path_(path.string()), columns_(std::move(columns)), to_cells_(to_cells)
    {}

    /// Creates the file with its header (a new run).
    void start() { rows_.emplace(path_, columns_); }

    /// Appends the entries of @p list after those already written.
    void
    write_new(const std::vector<Entry> &list)
    {
      if (!rows_)
        return;
      for (std::size_t k = rows_->n_rows(); k < list.size(); ++k)
        rows_->write_cells(to_cells_(list[k]));
    }

    /// The rows written go through the checkpoint; reading it reopens the file after them.
    void
    archive_state(dem::StateArchive &archive)
    {
      std::size_t rows = rows_ ? rows_->n_rows() : 0;
      archive(rows);
      if (archive.reading())
        rows_.emplace(dem::TimeSeriesWriter::resume(path_, columns_, rows));
    }

    void
    flush()
    {
      if (rows_)
        rows_->flush();
    }

  private:
    std::string                          path_;
    std::vector<std::string>             columns_;
    ToCells                              to_cells_;
    std::optional<dem::TimeSeriesWriter> rows_;
  };
} // namespace floe::cases

#pragma once
// A time series as a CSV file that pandas (`pandas.read_csv(path)`) and a spreadsheet read
// directly: one header row of column names that carry their units (`t_s,Fx_N,Fy_N`), then one row
// of numbers per call, each printed with 17 significant digits so that it reads back to the same
// double (or of numbers and words, such as a category: write_cells()). Rows are flushed every few
// calls, so that a run that stops keeps nearly everything it wrote and a running case can be
// watched. It is not a general CSV library: numbers and plain words only, no quoting, one writer
// per file.
#include <cstddef>
#include <fstream>
#include <string>
#include <variant>
#include <vector>

namespace floe::dem
{
  class TimeSeriesWriter
  {
  public:
    /// One cell of write_cells(): a number, printed as write_row() prints it, or a word
    /// (non-empty, no comma, quote or line break).
    using Cell = std::variant<double, std::string>;

    /// Creates (or truncates) @p path and writes the header. Column names must be non-empty and
    /// hold no comma, quote or line break. Throws InputError naming the path when the file
    /// cannot be opened, or naming the column when a name is not valid.
    /// @param flush_interval  rows between flushes [-], >= 1
    TimeSeriesWriter(const std::string              &path,
                     const std::vector<std::string> &column_names,
                     unsigned int                    flush_interval = 64);

    /// Continues the series in @p path after its first @p rows_kept rows (a restarted run):
    /// the rows after them, written after the checkpoint, are cut off, so that no row is lost or
    /// written twice. Throws InputError when the file has another header or fewer rows.
    static TimeSeriesWriter resume(const std::string              &path,
                                   const std::vector<std::string> &column_names,
                                   std::size_t                     rows_kept,
                                   unsigned int                    flush_interval = 64);

    /// Appends one row; @p values holds one number per column, in the header's order
    /// (std::invalid_argument otherwise). NaN and infinity print as nan and inf.
    void write_row(const std::vector<double> &values);

    /// Appends one row of numbers and words, one cell per column (std::invalid_argument when the
    /// count differs or a word is not valid).
    void write_cells(const std::vector<Cell> &cells);

    /// Writes the buffered rows to the file now; std::runtime_error if that fails (disk full).
    void flush();

    const std::string &
    path() const
    {
      return path_;
    }
    std::size_t
    n_columns() const
    {
      return n_columns_;
    }
    std::size_t
    n_rows() const
    {
      return n_rows_;
    }

  private:
    TimeSeriesWriter(const std::string &path, std::size_t n_columns, unsigned int flush_interval,
                     std::size_t n_rows);
    void open(std::ios::openmode mode);
    /// Throws std::invalid_argument unless a row has @p n_cells cells, one per column.
    void check_row_size(std::size_t n_cells) const;
    /// Ends the row just written, flushing every flush_interval rows.
    void end_row();
    static std::string header(const std::string &path, const std::vector<std::string> &column_names);

    std::string   path_;
    std::ofstream file_;
    std::size_t   n_columns_;
    unsigned int  flush_interval_;
    std::size_t   n_rows_ = 0;
  };
} // namespace floe::dem

#include "dem/output/time_series_writer.h"

#include "dem/input_error.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <locale>
#include <stdexcept>

namespace floe::dem
{
  namespace
  {
    /// A column name or a word cell: non-empty, no comma, quote or line break.
    bool
    is_plain_word(const std::string &text)
    {
      return !text.empty() && text.find_first_of(",\"\r\n") == std::string::npos;
    }

    void
    check_column_name(const std::string &path, const std::string &name)
    {
      if (!is_plain_word(name))
        throw InputError("time series '" + path + "': column name '" + name +
                         "' must be non-empty and hold no comma, quote or line break");
    }
  } // namespace

  TimeSeriesWriter::TimeSeriesWriter(const std::string &path, const std::size_t n_columns,
                                     const unsigned int flush_interval, const std::size_t n_rows)
    : path_(path)
    , n_columns_(n_columns)
    , flush_interval_(flush_interval)
    , n_rows_(n_rows)
  {
    require_in_range("time series '" + path + "': flush_interval", flush_interval, "rows", 1.0,
                     Bound::closed, HUGE_VAL, Bound::open);
  }

  TimeSeriesWriter::TimeSeriesWriter(const std::string              &path,
                                     const std::vector<std::string> &column_names,
                                     const unsigned int              flush_interval)
    : TimeSeriesWriter(path, column_names.size(), flush_interval, 0)
  {
    const std::string first_line = header(path, column_names);
    open(std::ios::out | std::ios::trunc);
    file_ << first_line;
    flush();
  }

  TimeSeriesWriter
  TimeSeriesWriter::resume(const std::string &path, const std::vector<std::string> &column_names,
                           const std::size_t rows_kept, const unsigned int flush_interval)
  {
    const std::string first_line = header(path, column_names);
    std::ifstream     in(path, std::ios::binary);
    std::string       line;
    if (!std::getline(in, line) || line + '\n' != first_line)
      throw InputError("time series '" + path + "' to continue is missing or has another header");
    for (std::size_t row = 0; row < rows_kept; ++row)
      if (!std::getline(in, line))
        throw InputError("time series '" + path + "' holds " + std::to_string(row) +
                         " rows, fewer than the " + std::to_string(rows_kept) + " of the checkpoint");
    const auto end_of_kept = static_cast<std::uintmax_t>(in.tellg());
    in.close();
    std::filesystem::resize_file(path, end_of_kept);
    TimeSeriesWriter writer(path, column_names.size(), flush_interval, rows_kept);
    writer.open(std::ios::out | std::ios::app);
    return writer;
  }

  std::string
  TimeSeriesWriter::header(const std::string &path, const std::vector<std::string> &column_names)
  {
    require_in_range("time series '" + path + "': number of columns", column_names.size(), "", 1.0,
                     Bound::closed, HUGE_VAL, Bound::open);
    std::string line;
    for (const std::string &name : column_names)
      {
        check_column_name(path, name);
        line += (line.empty() ? "" : ",") + name;
      }
    return line + '\n';
  }

  void
  TimeSeriesWriter::open(const std::ios::openmode mode)
  {
    file_.open(path_, mode);
    if (!file_)
      throw InputError("cannot open the time series file '" + path_ + "' for writing");
    // The "C" locale prints a point as the decimal separator whatever the user's locale says.
    file_.imbue(std::locale::classic());
    file_.precision(std::numeric_limits<double>::max_digits10);
  }

  void
  TimeSeriesWriter::check_row_size(const std::size_t n_cells) const
  {
    if (n_cells != n_columns_)
      throw std::invalid_argument("time series '" + path_ + "': a row of " +
                                  std::to_string(n_cells) + " values for " +
                                  std::to_string(n_columns_) + " columns");
  }

  void
  TimeSeriesWriter::end_row()
  {
    file_ << '\n';
    if (++n_rows_ % flush_interval_ == 0)
      flush();
  }

  void
  TimeSeriesWriter::write_row(const std::vector<double> &values)
  {
    check_row_size(values.size());
    for (std::size_t k = 0; k < n_columns_; ++k)
      file_ << (k == 0 ? "" : ",") << values[k];
    end_row();
  }

  void
  TimeSeriesWriter::write_cells(const std::vector<Cell> &cells)
  {
    check_row_size(cells.size());
    for (const Cell &cell : cells)
      if (const std::string *word = std::get_if<std::string>(&cell); word && !is_plain_word(*word))
        throw std::invalid_argument("time series '" + path_ + "': the word '" + *word +
                                    "' must be non-empty and hold no comma, quote or line break");
    for (std::size_t k = 0; k < n_columns_; ++k)
      {
        file_ << (k == 0 ? "" : ",");
        std::visit([this](const auto &value) { file_ << value; }, cells[k]);
      }
    end_row();
  }

  void
  TimeSeriesWriter::flush()
  {
    file_.flush();
    if (!file_)
      throw std::runtime_error("cannot write to the time series file '" + path_ + "'");
  }
} // namespace floe::dem

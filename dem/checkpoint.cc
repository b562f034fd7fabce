#include "dem/checkpoint.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace floe::dem
{
  namespace
  {
    constexpr char          magic[8]   = {'F', 'L', 'O', 'E', 'D', 'E', 'M', '\n'};
    constexpr std::uint32_t byte_order = 0x01020304u;

    /// Section names are short; a longer one means the file is not a checkpoint.
    constexpr std::uint64_t max_name_length = 256;

    [[noreturn]] void
    truncated(const std::string &where)
    {
      throw InputError("the checkpoint ends early, in " + where +
                       ": the file is truncated or damaged");
    }

    template <typename T>
    void
    write_raw(std::ostream &out, const T &value)
    {
      out.write(reinterpret_cast<const char *>(&value), sizeof(T));
    }

    template <typename T>
    T
    read_raw(std::istream &in, const std::string &where)
    {
      T value;
      if (!in.read(reinterpret_cast<char *>(&value), sizeof(T)))
        truncated(where);
      return value;
    }
  } // namespace

  StateArchive::StateArchive(std::ostream *out, std::istream *in)
    : out_(out)
    , in_(in)
  {}

  StateArchive
  StateArchive::writer(std::ostream &out)
  {
    StateArchive archive(&out, nullptr);
    archive.write_header();
    return archive;
  }

  StateArchive
  StateArchive::reader(std::istream &in)
  {
    StateArchive archive(nullptr, &in);
    archive.read_header();
    return archive;
  }

  void
  StateArchive::write_header()
  {
    out_->write(magic, sizeof(magic));
    write_raw(*out_, byte_order);
    write_raw(*out_, format_version);
  }

  void
  StateArchive::read_header()
  {
    char found[sizeof(magic)];
    if (!in_->read(found, sizeof(found)) || std::memcmp(found, magic, sizeof(magic)) != 0)
      throw InputError("not a floe DEM checkpoint (the file does not begin with its magic bytes)");
    if (read_raw<std::uint32_t>(*in_, "the header") != byte_order)
      throw InputError("the checkpoint was written on a machine of the other byte order");
    const auto version = read_raw<std::uint32_t>(*in_, "the header");
    if (version != format_version)
      throw InputError("the checkpoint has format version " + std::to_string(version) +
                       "; this build reads version " + std::to_string(format_version));
  }

  void
  StateArchive::begin_section(const std::string &name)
  {
    section_ = name;
    buffer_.clear();
    position_ = 0;
    if (!reading())
      return;
    const std::string where = "the header of section '" + name + "'";
    const auto length = read_raw<std::uint64_t>(*in_, where);
    if (length > max_name_length)
      throw InputError("the checkpoint is damaged: expected section '" + name + "'");
    std::string found(length, '\0');
    if (!in_->read(found.data(), length))
      truncated(where);
    if (found != name)
      throw InputError("the checkpoint has section '" + found + "' where section '" + name +
                       "' belongs: it is of another format or damaged");
    // Read in pieces, so that a damaged size cannot ask for a huge buffer up front.
    const auto size = read_raw<std::uint64_t>(*in_, where);
    char       piece[1 << 16];
    while (buffer_.size() < size)
      {
        const std::size_t n = std::min<std::uint64_t>(sizeof(piece), size - buffer_.size());
        if (!in_->read(piece, n))
          truncated("section '" + name + "'");
        buffer_.append(piece, n);
      }
  }

  void
  StateArchive::end_section()
  {
    if (reading())
      {
        if (position_ != buffer_.size())
          throw InputError("the checkpoint's section '" + section_ + "' holds " +
                           std::to_string(buffer_.size()) + " bytes, of which this scene read " +
                           std::to_string(position_) + ": it is of another format or damaged");
        return;
      }
    const std::uint64_t length = section_.size(), size = buffer_.size();
    write_raw(*out_, length);
    out_->write(section_.data(), length);
    write_raw(*out_, size);
    out_->write(buffer_.data(), size);
    if (!*out_)
      throw std::runtime_error("writing the checkpoint failed in section '" + section_ + "'");
  }

  void
  StateArchive::require_available(const std::uint64_t n, const std::size_t size) const
  {
    if (n > (buffer_.size() - position_) / size)
      truncated("section '" + section_ + "'");
  }

  void
  StateArchive::bytes(void *data, const std::size_t n)
  {
    if (n == 0)
      return;
    if (!reading())
      {
        buffer_.append(static_cast<const char *>(data), n);
        return;
      }
    require_available(n, 1);
    std::memcpy(data, buffer_.data() + position_, n);
    position_ += n;
  }
} // namespace floe::dem

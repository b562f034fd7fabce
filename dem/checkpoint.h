#pragma once
// Checkpoints of a DEM run: the binary archive through which System::save_state() and
// System::load_state() pass everything that evolves, so that a restarted run continues bit for bit.
// One StateArchive either writes or reads, and every class with dynamic state lists its fields
// once, in archive_state(StateArchive &), for both directions. The file is a header (magic, byte
// order, format version) and named sections, each preceded by its size in bytes; values and
// arrays are stored as their bytes, in the byte order of the machine that wrote them. Reading
// checks the header, the section names and that each section is read to its last byte, and
// refuses a checkpoint of another scene (see same()), all with InputError.
#include "dem/input_error.h"

#include <cstdint>
#include <iomanip>
#include <istream>
#include <ostream>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace floe::dem
{
  class StateArchive
  {
  public:
    /// Bumped whenever the layout of any section changes.
    /// 2: bonds keep 1/L (no L, Rb, stiffness); 3: the scene section names the contact law;
    /// 4: the time section counts the particles and bonds added while running; 5: and the bonds
    /// refused; 6: and the particle-steps; 7: the particles dropped counted by the domain's face
    /// 8: the coupling's interface account keeps each window's work; 9: the particles keep their
    /// plate's face, the time section the plates' speed; 10: and the fed particles left out;
    /// 11: and the loose particles fed ones replaced; 12: the bonds section lists the refused
    /// pairs (the time section no longer counts them); 13: the coupling section keeps the
    /// structure's substeps a window and each one's loads and motion
    static constexpr std::uint32_t format_version = 13;

    /// An archive writing to @p out; writes the header at once.
    static StateArchive writer(std::ostream &out);
    /// An archive reading from @p in; reads and checks the header at once.
    static StateArchive reader(std::istream &in);

    bool reading() const { return in_ != nullptr; }

    /// The section @p name holding whatever @p body archives.
    template <typename Body>
    void
    section(const std::string &name, const Body &body)
    {
      begin_section(name);
      body();
      end_section();
    }

    /// A value stored as its bytes. Eigen's fixed-size vectors (and structs holding them) are
    /// bitwise copyable without being formally trivially copyable, so the check is that the
    /// type owns no memory.
    template <typename T>
    void
    operator()(T &value)
    {
      static_assert(std::is_trivially_destructible_v<T>, "only plain values are stored as bytes");
      bytes(&value, sizeof(T));
    }

    /// An array (or a string) of such values, preceded by its length; resized when reading.
    template <typename T>
    void
    operator()(std::vector<T> &values)
    {
      sequence(values);
    }
    void operator()(std::string &text) { sequence(text); }

    /// A property of the scene, such as its number of particles: written, or read and compared
    /// with @p value, throwing InputError "<what> is <stored> in the checkpoint, <value> in this
    /// scene" when they differ.
    template <typename T>
    void
    same(const T &value, const std::string &what)
    {
      T stored = value;
      (*this)(stored);
      if (reading() && !(stored == value))
        {
          std::ostringstream message;
          message << std::setprecision(17) << "the checkpoint is of another scene: " << what
                  << " is " << stored << " in the checkpoint, " << value << " in this scene";
          throw InputError(message.str());
        }
    }

  private:
    StateArchive(std::ostream *out, std::istream *in);

    template <typename Sequence>
    void
    sequence(Sequence &values)
    {
      using T = typename Sequence::value_type;
      static_assert(std::is_trivially_destructible_v<T>, "only plain values are stored as bytes");
      std::uint64_t n = values.size();
      (*this)(n);
      if (reading())
        {
          require_available(n, sizeof(T));
          values.resize(n);
        }
      bytes(values.data(), n * sizeof(T));
    }

    void write_header();
    void read_header();
    void begin_section(const std::string &name);
    void end_section();
    /// Throws InputError unless the section has @p n values of @p size bytes left to read.
    void require_available(std::uint64_t n, std::size_t size) const;
    /// Appends @p n bytes at @p data to the section, or fills them from it.
    void bytes(void *data, std::size_t n);

    std::ostream *out_;
    std::istream *in_;
    std::string   section_;  ///< the name of the open section
    std::string   buffer_;   ///< its bytes
    std::size_t   position_ = 0; ///< reading: bytes of the section read so far
  };
} // namespace floe::dem

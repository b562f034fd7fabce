#include "dem/wall/stl_reader.h"

#include "dem/input_error.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unordered_map>

namespace floe::dem
{
  namespace
  {
    constexpr std::size_t binary_header_bytes = 84; ///< 80 bytes of text, a uint32 facet count
    constexpr std::size_t binary_facet_bytes  = 50; ///< normal, 3 corners (12 float32), uint16
    constexpr std::size_t ascii_probe_bytes   = 1024; ///< how far to look for "facet"

    std::string
    read_whole_file(const std::string &path)
    {
      std::ifstream file(path, std::ios::binary);
      if (!file)
        throw InputError("cannot open STL file '" + path + "'");
      std::ostringstream content;
      content << file.rdbuf();
      return content.str();
    }

    bool
    looks_ascii(const std::string &data)
    {
      const std::size_t start = data.find_first_not_of(" \t\r\n");
      if (start == std::string::npos || data.compare(start, 5, "solid") != 0)
        return false;
      const std::string probe = data.substr(0, ascii_probe_bytes);
      return probe.find("facet") != std::string::npos ||
             probe.find("endsolid") != std::string::npos;
    }

    /// Merges coincident corners into shared vertices: within a tolerance through a hash of
    /// cells of that size, or exactly through a hash of the coordinates' bits.
    class VertexMerger
    {
    public:
      explicit VertexMerger(const double tolerance)
        : tolerance_(tolerance)
      {}

      std::uint32_t
      index_of(const Vec3 &p, std::vector<Vec3> &vertices)
      {
        const Key key = key_of(p);
        if (tolerance_ == 0.0)
          {
            const auto found = cells_.find(key);
            if (found != cells_.end())
              return found->second.front();
          }
        else if (const std::uint32_t near = nearby(p, key, vertices); near != none)
          return near;
        vertices.push_back(p);
        cells_[key].push_back(vertices.size() - 1);
        return vertices.size() - 1;
      }

    private:
      using Key = std::array<std::int64_t, 3>;
      struct KeyHash
      {
        std::size_t
        operator()(const Key &k) const
        {
          std::size_t h = 0;
          for (const std::int64_t c : k)
            h = h * 0x9e3779b97f4a7c15ull + std::hash<std::int64_t>()(c);
          return h;
        }
      };
      static constexpr std::uint32_t none = 0xffffffffu;
      /// The largest cell index: an int64 with room for the neighbours' +-1.
      static constexpr double outermost_cell = 4.0e18;

      Key
      key_of(const Vec3 &p) const
      {
        Key key;
        for (int d = 0; d < 3; ++d)
          if (tolerance_ == 0.0)
            {
              const double coordinate = p[d] + 0.0; // -0 and +0 are the same point
              std::memcpy(&key[d], &coordinate, sizeof(double));
            }
          else // far corners share the outermost cells, whose distances nearby() still checks
            key[d] = static_cast<std::int64_t>(std::clamp(std::floor(p[d] / tolerance_), -outermost_cell, outermost_cell));
        return key;
      }

      /// A vertex within the tolerance of p in p's cell or the 26 round it, or none.
      std::uint32_t
      nearby(const Vec3 &p, const Key &key, const std::vector<Vec3> &vertices) const
      {
        for (std::int64_t i = -1; i <= 1; ++i)
          for (std::int64_t j = -1; j <= 1; ++j)
            for (std::int64_t k = -1; k <= 1; ++k)
              {
                const auto found = cells_.find({key[0] + i, key[1] + j, key[2] + k});
                if (found == cells_.end())
                  continue;
                for (const std::uint32_t v : found->second)
                  if ((vertices[v] - p).norm() <= tolerance_)
                    return v;
              }
        return none;
      }

      double                                                    tolerance_;
      std::unordered_map<Key, std::vector<std::uint32_t>, KeyHash> cells_;
    };

    /// Adds a facet (counted from 1 in messages) to the mesh, or counts it as collapsed.
    void
    add_facet(const std::array<Vec3, 3> &corners, const std::size_t facet, const std::string &path,
              VertexMerger &merger, StlMesh &mesh)
    {
      std::array<std::uint32_t, 3> index;
      for (int k = 0; k < 3; ++k)
        {
          if (!corners[k].allFinite())
            throw InputError("STL file '" + path + "': facet " + std::to_string(facet) +
                             " has a non-finite coordinate");
          index[k] = merger.index_of(corners[k], mesh.vertices);
        }
      if (index[0] == index[1] || index[1] == index[2] || index[2] == index[0])
        ++mesh.n_collapsed_facets;
      else
        mesh.triangles.push_back(index);
    }

    std::uint32_t
    little_endian_uint32(const std::string &data, const std::size_t offset)
    {
      std::uint32_t value = 0;
      for (int b = 3; b >= 0; --b)
        value = (value << 8) | static_cast<unsigned char>(data[offset + b]);
      return value;
    }

    float
    little_endian_float(const std::string &data, const std::size_t offset)
    {
      const std::uint32_t bits = little_endian_uint32(data, offset);
      float               value;
      std::memcpy(&value, &bits, sizeof(float));
      return value;
    }

    void
    check_binary_size(const std::string &data, const std::string &path)
    {
      if (data.size() < binary_header_bytes)
        throw InputError("binary STL file '" + path + "' has " + std::to_string(data.size()) +
                         " bytes, fewer than the " + std::to_string(binary_header_bytes) +
                         " of its header");
      const std::size_t n        = little_endian_uint32(data, 80);
      const std::size_t expected = binary_header_bytes + binary_facet_bytes * n;
      const std::size_t first_incomplete =
        (data.size() - binary_header_bytes) / binary_facet_bytes + 1;
      if (data.size() < expected)
        throw InputError("binary STL file '" + path + "' is truncated: its header announces " +
                         std::to_string(n) + " facets (" + std::to_string(expected) +
                         " bytes) but it has " + std::to_string(data.size()) + " bytes; facet " +
                         std::to_string(first_incomplete) + " is incomplete");
      if (data.size() > expected)
        throw InputError("binary STL file '" + path + "' has " +
                         std::to_string(data.size() - expected) + " bytes after the " +
                         std::to_string(n) + " facets its header announces");
    }

    void
    parse_binary(const std::string &data, const std::string &path, VertexMerger &merger,
                 StlMesh &mesh)
    {
      check_binary_size(data, path);
      const std::size_t n = little_endian_uint32(data, 80);
      for (std::size_t f = 0; f < n; ++f)
        {
          const std::size_t corner_offset =
            binary_header_bytes + binary_facet_bytes * f + 12; // after the facet's normal
          std::array<Vec3, 3> corners;
          for (int k = 0; k < 3; ++k)
            for (int d = 0; d < 3; ++d)
              corners[k][d] = little_endian_float(data, corner_offset + 12 * k + 4 * d);
          add_facet(corners, f + 1, path, merger, mesh);
        }
    }

    /// The lines of an ASCII STL file as whitespace-separated words, with the line number for
    /// messages.
    class AsciiLines
    {
    public:
      AsciiLines(const std::string &data, const std::string &path)
        : stream_(data)
        , path_(path)
      {}

      /// Reads the next non-blank line into words(); false at the end of the file.
      bool
      next()
      {
        while (std::getline(stream_, line_))
          {
            ++line_number_;
            std::istringstream words(line_);
            words_.clear();
            for (std::string w; words >> w;)
              words_.push_back(w);
            if (!words_.empty())
              return true;
          }
        at_end_ = true;
        return false;
      }

      /// Reads the next line and requires it to start with @p keywords.
      void
      expect(const std::vector<std::string> &keywords, const std::string &what)
      {
        if (!next() || words_.size() < keywords.size() ||
            !std::equal(keywords.begin(), keywords.end(), words_.begin()))
          fail(what);
      }

      /// Reads a "vertex x y z" line.
      Vec3
      vertex()
      {
        expect({"vertex"}, "'vertex x y z'");
        if (words_.size() != 4)
          fail("'vertex x y z'");
        Vec3 p;
        for (int d = 0; d < 3; ++d)
          {
            const char *text = words_[d + 1].c_str();
            char       *end  = nullptr;
            p[d]             = std::strtod(text, &end);
            if (end == text || *end != '\0')
              fail("'vertex x y z' with three numbers");
          }
        return p;
      }

      [[noreturn]] void
      fail(const std::string &expected) const
      {
        throw InputError("STL file '" + path_ + "', line " + std::to_string(line_number_) +
                         ": expected " + expected + ", found " +
                         (at_end_ ? std::string("the end of the file") : "'" + line_ + "'"));
      }

      const std::vector<std::string> &words() const { return words_; }

    private:
      std::istringstream       stream_;
      std::string              path_;
      std::string              line_;
      std::vector<std::string> words_;
      std::size_t              line_number_ = 0;
      bool                     at_end_      = false;
    };

    /// solid ... { facet normal nx ny nz / outer loop / vertex x3 / endloop / endfacet }
    /// endsolid, possibly several solids one after another.
    void
    parse_ascii(const std::string &data, const std::string &path, VertexMerger &merger,
                StlMesh &mesh)
    {
      AsciiLines lines(data, path);
      lines.expect({"solid"}, "'solid'");
      std::size_t facet = 0;
      while (true)
        {
          if (!lines.next())
            lines.fail("'facet normal' or 'endsolid'");
          const std::string &word = lines.words().front();
          if (word == "endsolid")
            {
              if (!lines.next())
                return;
              if (lines.words().front() != "solid")
                lines.fail("'solid' or the end of the file");
              continue;
            }
          if (word != "facet")
            lines.fail("'facet normal' or 'endsolid'");
          lines.expect({"outer", "loop"}, "'outer loop'");
          std::array<Vec3, 3> corners;
          for (Vec3 &corner : corners)
            corner = lines.vertex();
          lines.expect({"endloop"}, "'endloop'");
          lines.expect({"endfacet"}, "'endfacet'");
          add_facet(corners, ++facet, path, merger, mesh);
        }
    }
  } // namespace

  StlMesh
  read_stl(const std::string &path, const double merge_tolerance)
  {
    return parse_stl(read_whole_file(path), path, merge_tolerance);
  }

  StlMesh
  parse_stl(const std::string &data, const std::string &path, const double merge_tolerance)
  {
    require_non_negative("STL file '" + path + "': merge_tolerance", merge_tolerance, "");
    VertexMerger      merger(merge_tolerance);
    StlMesh           mesh;
    if (looks_ascii(data))
      parse_ascii(data, path, merger, mesh);
    else
      parse_binary(data, path, merger, mesh);
    if (mesh.triangles.empty())
      throw InputError("STL file '" + path + "' contains no facet with three distinct vertices (" +
                       std::to_string(mesh.n_collapsed_facets) + " collapsed)");
    return mesh;
  }
} // namespace floe::dem

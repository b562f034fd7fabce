// libFuzzer target for the STL reader (dem/wall/stl_reader.h): any bytes, read as an STL file,
// either give a mesh or an InputError naming what is wrong; anything else (another exception, a
// crash, a sanitizer's report of undefined behaviour or a bad access) is a defect. Each input is
// read with exact merging of corners and with a merge tolerance, the two paths of the merger.
#include "dem/input_error.h"
#include "dem/wall/stl_reader.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t *bytes, const std::size_t size)
{
  const std::string data(reinterpret_cast<const char *>(bytes), size);
  for (const double merge_tolerance : {0.0, 1e-6})
    try
      {
        const floe::dem::StlMesh mesh = floe::dem::parse_stl(data, "fuzz input", merge_tolerance);
        for (const auto &triangle : mesh.triangles)
          for (const std::uint32_t v : triangle)
            if (v >= mesh.vertices.size())
              __builtin_trap(); // a triangle pointing past the vertices
      }
    catch (const floe::dem::InputError &)
      {
      }
  return 0;
}

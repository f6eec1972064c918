// read_mesh on arbitrary bytes as an OBJ or an STL (ASCII or binary; the first byte
// picks the suffix): refused naming the file, or triangles whose indices are in range.
#include "fuzz_input.h"
#include "ggtwin/sim/mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const auto file = ggtwin::fuzz::write_input(data + 1, size - 1, data[0] % 2 ? ".stl" : ".obj");
  ggtwin::fuzz::expect_refusal_or_success([&] {
    const ggtwin::sim::TriangleMesh m = ggtwin::sim::read_mesh(file);
    const auto n = static_cast<int>(m.vertices.size());
    for (const auto& t : m.triangles)
      for (const int i : t)
        if (i < 0 || i >= n) std::abort();
    for (const auto& g : m.groups)
      for (const int i : g)
        if (i < 0 || i >= n) std::abort();
  });
  return 0;
}

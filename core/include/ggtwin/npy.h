// NumPy .npy files (format versions 1.0, 2.0 and 3.0), C order only.
// Reading accepts little-endian float32 '<f4', float64 '<f8', uint16 '<u2' and int32
// '<i4', all converted to float; writing always produces '<f4', format 1.0 when the
// header fits (2.0 otherwise), atomically (temporary file + rename).
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "ggtwin/error.h"

namespace ggtwin {

// A malformed, truncated or unsupported .npy file, or an inconsistent write request.
// The message is one line naming the file.
class NpyError : public InputError {
 public:
  using InputError::InputError;
  ~NpyError() override;
};

struct NpyArray {
  std::vector<std::int64_t> shape;  // empty for a 0-d array (one element)
  std::vector<float> data;          // row-major (C order)

  // Product of the shape (1 for a 0-d array).
  [[nodiscard]] std::int64_t element_count() const;
};

NpyArray read_npy(const std::filesystem::path& path);

// Writes element_count(shape) floats from `data` as '<f4'. `data` may be null only
// when the shape holds no elements.
void write_npy(const std::filesystem::path& path, const std::vector<std::int64_t>& shape,
               const float* data);
// Throws NpyError when array.data.size() does not match the shape.
void write_npy(const std::filesystem::path& path, const NpyArray& array);

}  // namespace ggtwin

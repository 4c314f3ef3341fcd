// PNG files: encoding with fixed settings (the same pixels give the same
// bytes), atomic writes, and reading for comparison.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/image.hpp"

namespace tinydem::render {

// A file that is missing, unreadable or not a PNG. The message is one line
// naming the file.
struct ImageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Fixed settings whatever the content (zlib level 5, the Up filter on every
// row), so that the same pixels give the same bytes.
std::vector<std::uint8_t> encode_png(const Image& image);

// Writes "<path>.tmp<pid>" and renames it onto path: a reader sees the old
// file or the whole new one. Throws std::runtime_error "<path>: cannot write: ...".
void write_file_atomically(const std::string& path, const std::vector<std::uint8_t>& bytes);

// The picture as RGBA (an RGB file gets alpha 255). Throws ImageError.
Image read_png_rgba(const std::string& path);

}  // namespace tinydem::render

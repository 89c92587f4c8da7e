#pragma once
// Reading back the window's framebuffer and writing it as a PNG (stb_image_write).

#include <cstdint>
#include <string>
#include <vector>

namespace redline {

/// The current read framebuffer, `width`×`height`, as RGB rows from the top.
std::vector<std::uint8_t> readPixels(int width, int height);
/// False when the file cannot be written.
bool writePng(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb);

}  // namespace redline

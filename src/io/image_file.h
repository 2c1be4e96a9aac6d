#pragma once
// Image files read without an image library: an image's size from its header (PNG, JPEG, PNM,
// BMP), and a 16-bit grey PNG (a depth map) decoded. For the dataset loaders, which need an
// image's size and, for ICL-NUIM's camera convention, a few depth maps, and run in the commands
// that plan a matrix without loading OpenCV's codecs (140 shared libraries).
#include <cstdint>
#include <string>
#include <vector>

namespace bench {

// Width and height from the file's header. Throws fileError naming the file when it is missing,
// not one of these formats, or its header is cut short.
void imageFileSize(const std::string& path, int& width, int& height);

struct GreyImage16 {
  int width = 0, height = 0;
  std::vector<std::uint16_t> pixels;  // row by row
  std::uint16_t at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
};
// A non-interlaced 16-bit grey PNG, decoded (zlib, PNG's five row filters). Throws fileError
// naming the file for anything else or a damaged file (bad CRC-free structure, short data).
GreyImage16 readGreyPng16(const std::string& path);

}  // namespace bench

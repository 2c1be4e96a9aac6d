#include "src/io/image_file.h"

#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include "src/util/error.h"

namespace bench {

namespace {
std::string readAll(const std::string& path, std::size_t at_most) {
  requireReadableFile(path, "image");
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  const std::streamoff size = in.tellg();
  std::string s(static_cast<std::size_t>(std::max<std::streamoff>(0, std::min<std::streamoff>(size, static_cast<std::streamoff>(at_most)))), '\0');
  in.seekg(0);
  in.read(&s[0], static_cast<std::streamsize>(s.size()));
  s.resize(static_cast<std::size_t>(in.gcount()));
  return s;
}
std::uint32_t be32(const std::string& s, std::size_t i) {
  return (std::uint32_t(std::uint8_t(s[i])) << 24) | (std::uint32_t(std::uint8_t(s[i + 1])) << 16) | (std::uint32_t(std::uint8_t(s[i + 2])) << 8) |
         std::uint8_t(s[i + 3]);
}
unsigned be16(const std::string& s, std::size_t i) { return (unsigned(std::uint8_t(s[i])) << 8) | std::uint8_t(s[i + 1]); }
std::int32_t le32(const std::string& s, std::size_t i) {
  return static_cast<std::int32_t>(std::uint32_t(std::uint8_t(s[i])) | (std::uint32_t(std::uint8_t(s[i + 1])) << 8) |
                                   (std::uint32_t(std::uint8_t(s[i + 2])) << 16) | (std::uint32_t(std::uint8_t(s[i + 3])) << 24));
}
const char kPngSignature[] = "\x89PNG\r\n\x1a\n";

bool pngSize(const std::string& s, int& w, int& h) {
  if (s.compare(0, 8, kPngSignature, 8) != 0) return false;
  if (s.size() < 24 || s.compare(12, 4, "IHDR") != 0) return false;
  w = static_cast<int>(be32(s, 16));
  h = static_cast<int>(be32(s, 20));
  return true;
}
// The first frame header (SOF0..SOF15 but DHT, JPG, DAC) after the markers before it.
bool jpegSize(const std::string& s, int& w, int& h) {
  if (s.size() < 4 || std::uint8_t(s[0]) != 0xFF || std::uint8_t(s[1]) != 0xD8) return false;
  std::size_t i = 2;
  while (i + 4 <= s.size()) {
    if (std::uint8_t(s[i]) != 0xFF) return false;
    const unsigned m = std::uint8_t(s[i + 1]);
    if (m == 0xFF) {  // fill byte
      ++i;
      continue;
    }
    if (m == 0x01 || (m >= 0xD0 && m <= 0xD7)) {  // markers without a length
      i += 2;
      continue;
    }
    const unsigned len = be16(s, i + 2);
    if (m >= 0xC0 && m <= 0xCF && m != 0xC4 && m != 0xC8 && m != 0xCC) {
      if (i + 9 > s.size()) return false;
      h = static_cast<int>(be16(s, i + 5));
      w = static_cast<int>(be16(s, i + 7));
      return true;
    }
    if (len < 2) return false;
    i += 2 + len;
  }
  return false;
}
// P1..P6: magic, then width and height as text, separated by white space and # comments.
bool pnmSize(const std::string& s, int& w, int& h) {
  if (s.size() < 3 || s[0] != 'P' || s[1] < '1' || s[1] > '6') return false;
  std::size_t i = 2;
  long v[2];
  for (long& x : v) {
    for (;;) {
      while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
      if (i < s.size() && s[i] == '#') {
        while (i < s.size() && s[i] != '\n') ++i;
        continue;
      }
      break;
    }
    if (i >= s.size() || !std::isdigit(static_cast<unsigned char>(s[i]))) return false;
    x = 0;  // every digit read; a number past 10^9 stays there (refused as a size below)
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) x = std::min(10 * x + (s[i++] - '0'), 1000000000L);
  }
  w = static_cast<int>(v[0]);
  h = static_cast<int>(v[1]);
  return true;
}
bool bmpSize(const std::string& s, int& w, int& h) {
  if (s.size() < 26 || s[0] != 'B' || s[1] != 'M') return false;
  w = le32(s, 18);
  h = std::abs(le32(s, 22));  // negative: stored top-down
  return true;
}

unsigned paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return static_cast<unsigned>(a);
  return static_cast<unsigned>(pb <= pc ? b : c);
}
}  // namespace

void imageFileSize(const std::string& path, int& width, int& height) {
  // A JPEG's frame header may follow large metadata (EXIF thumbnails): up to 1 MB is read.
  const std::string s = readAll(path, 1 << 20);
  int w = 0, h = 0;
  if (!(pngSize(s, w, h) || jpegSize(s, w, h) || pnmSize(s, w, h) || bmpSize(s, w, h)))
    throw fileError(path, 0, "not an image this harness reads the size of (PNG, JPEG, PNM, BMP), or its header is cut short");
  // No image a loader reads is a million pixels wide: such a header is damaged, not a size.
  if (w <= 0 || h <= 0 || w > 1000000 || h > 1000000)
    throw fileError(path, 0, "image header gives a size of " + std::to_string(w) + "x" + std::to_string(h));
  width = w;
  height = h;
}

GreyImage16 readGreyPng16(const std::string& path) {
  const std::string s = readAll(path, std::size_t(1) << 30);
  GreyImage16 img;
  if (!pngSize(s, img.width, img.height)) throw fileError(path, 0, "not a PNG file");
  if (s.size() < 33) throw fileError(path, 0, "PNG header cut short");
  const unsigned depth = std::uint8_t(s[24]), colour = std::uint8_t(s[25]), interlace = std::uint8_t(s[28]);
  if (depth != 16 || colour != 0 || interlace != 0)
    throw fileError(path, 0,
                    "expected a non-interlaced 16-bit grey PNG (bit depth " + std::to_string(depth) + ", colour type " + std::to_string(colour) +
                        ", interlace " + std::to_string(interlace) + ")");
  if (img.width <= 0 || img.height <= 0 || img.width > 65536 || img.height > 65536) throw fileError(path, 0, "PNG size out of range");
  std::string data;
  for (std::size_t i = 8; i + 12 <= s.size();) {
    const std::uint32_t len = be32(s, i);
    if (len > s.size() - i - 12) throw fileError(path, 0, "PNG chunk runs past the end of the file");
    const std::string type = s.substr(i + 4, 4);
    if (type == "IDAT") data.append(s, i + 8, len);
    if (type == "IEND") break;
    i += 12 + len;
  }
  const std::size_t stride = static_cast<std::size_t>(img.width) * 2;
  const std::size_t raw_size = (stride + 1) * static_cast<std::size_t>(img.height);
  // Deflate makes at most 1032 bytes of one (a run of zeros): a header that claims more pixels
  // than its data can hold is refused before their memory is taken.
  if (raw_size / 1032 > data.size() + 64)
    throw fileError(path, 0,
                    "PNG image data cut short (" + std::to_string(data.size()) + " bytes for " + std::to_string(img.width) + "x" +
                        std::to_string(img.height) + ")");
  std::vector<unsigned char> raw(raw_size);
  uLongf got = static_cast<uLongf>(raw.size());
  if (uncompress(raw.data(), &got, reinterpret_cast<const Bytef*>(data.data()), static_cast<uLong>(data.size())) != Z_OK || got != raw.size())
    throw fileError(path, 0, "PNG image data damaged or cut short");
  // Row filters (PNG spec 9.2), 2 bytes per pixel; each row in place over the one above.
  std::vector<unsigned char> prev(stride, 0);
  img.pixels.resize(static_cast<std::size_t>(img.width) * img.height);
  for (int y = 0; y < img.height; ++y) {
    unsigned char* row = raw.data() + static_cast<std::size_t>(y) * (stride + 1);
    const unsigned filter = row[0];
    unsigned char* r = row + 1;
    for (std::size_t x = 0; x < stride; ++x) {
      const unsigned a = x >= 2 ? r[x - 2] : 0, b = prev[x], c = x >= 2 ? prev[x - 2] : 0;
      unsigned v = r[x];
      switch (filter) {
        case 0:
          break;
        case 1:
          v += a;
          break;
        case 2:
          v += b;
          break;
        case 3:
          v += (a + b) / 2;
          break;
        case 4:
          v += paeth(static_cast<int>(a), static_cast<int>(b), static_cast<int>(c));
          break;
        default:
          throw fileError(path, 0, "PNG row " + std::to_string(y) + " has an unknown filter " + std::to_string(filter));
      }
      r[x] = static_cast<unsigned char>(v);
    }
    for (int x = 0; x < img.width; ++x)
      img.pixels[static_cast<std::size_t>(y) * img.width + x] = static_cast<std::uint16_t>((r[2 * x] << 8) | r[2 * x + 1]);
    std::copy(r, r + stride, prev.begin());
  }
  return img;
}

}  // namespace bench

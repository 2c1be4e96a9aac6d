// Image files read without OpenCV (src/io/image_file.h): the sizes the dataset loaders take from
// the headers, and the 16-bit depth PNGs ICL-NUIM's loader decodes, checked against what OpenCV
// decodes from the same files.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <random>

#include "src/io/image_file.h"
#include "src/util/error.h"
#include "src/util/text.h"
#include "tests/test_paths.h"

namespace bench {
namespace {

cv::Mat randomImage(int w, int h, int type, unsigned seed) {
  cv::Mat m(h, w, type);
  cv::RNG rng(seed);
  rng.fill(m, cv::RNG::UNIFORM, 0, type == CV_16U ? 65536 : 256);
  return m;
}

// A depth map as a sensor gives one: smooth surfaces, edges, holes (0) and saturated readings.
cv::Mat depthLike(int w, int h, unsigned seed) {
  cv::Mat m(h, w, CV_16U);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> noise(-3, 3), rare(0, 99);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      int v = 5000 + 7 * x + 3 * y + (x > w / 2 ? 4000 : 0) + noise(rng);
      const int r = rare(rng);
      if (r == 0) v = 0;
      if (r == 1) v = 65535;
      m.at<std::uint16_t>(y, x) = static_cast<std::uint16_t>(v);
    }
  return m;
}

std::string write(const std::string& path, const cv::Mat& m, const std::vector<int>& params = {}) {
  EXPECT_TRUE(cv::imwrite(path, m, params)) << path;
  return path;
}

void expectSize(const std::string& path) {
  const cv::Mat m = cv::imread(path, cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(m.empty()) << path;
  int w = 0, h = 0;
  imageFileSize(path, w, h);
  EXPECT_EQ(w, m.cols) << path;
  EXPECT_EQ(h, m.rows) << path;
}

TEST(ImageFile, SizeFromTheHeaderIsWhatOpenCvDecodes) {
  const std::string d = scratchDir("image-size");
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{1, 1}, {640, 480}, {333, 17}, {17, 1201}}) {
    const std::string stem = d + "/" + std::to_string(w) + "x" + std::to_string(h);
    expectSize(write(stem + ".png", randomImage(w, h, CV_8UC3, 1)));
    expectSize(write(stem + "-16.png", randomImage(w, h, CV_16U, 2)));
    expectSize(write(stem + ".jpg", randomImage(w, h, CV_8UC3, 3)));
    expectSize(write(stem + "-progressive.jpg", randomImage(w, h, CV_8UC1, 4), {cv::IMWRITE_JPEG_PROGRESSIVE, 1}));
    expectSize(write(stem + ".pgm", randomImage(w, h, CV_8UC1, 5)));
    expectSize(write(stem + ".ppm", randomImage(w, h, CV_8UC3, 6)));
    expectSize(write(stem + ".bmp", randomImage(w, h, CV_8UC3, 7)));
  }
  // A JPEG whose frame header follows a large metadata segment (a camera's EXIF with a thumbnail).
  std::vector<uchar> jpg;
  cv::imencode(".jpg", randomImage(321, 123, CV_8UC3, 8), jpg);
  std::string bytes(jpg.begin(), jpg.end());
  const std::string app1 = std::string("\xFF\xE1\xF0\x00", 4) + std::string(0xF000 - 2, 'x');
  bytes.insert(2, app1);
  const std::string exif = d + "/exif.jpg";
  std::ofstream(exif, std::ios::binary) << bytes;
  expectSize(exif);
  // A PGM with a comment before its size, as ViSP's images have.
  const std::string pgm = d + "/comment.pgm";
  std::ofstream(pgm, std::ios::binary) << "P5\n# made by hand\n7 3\n255\n" << std::string(21, '\x80');
  expectSize(pgm);
}

TEST(ImageFile, Grey16PngDecodesAsOpenCvDoes) {
  const std::string d = scratchDir("image-png16");
  int n = 0;
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{640, 480}, {1, 9}, {37, 5}})
    for (int level : {0, 1, 6, 9})
      for (int strategy : {cv::IMWRITE_PNG_STRATEGY_DEFAULT, cv::IMWRITE_PNG_STRATEGY_FILTERED, cv::IMWRITE_PNG_STRATEGY_RLE})
        for (const cv::Mat& m : {depthLike(w, h, 10 + n), randomImage(w, h, CV_16U, 20 + n), cv::Mat(cv::Mat::zeros(h, w, CV_16U))}) {
          const std::string p =
              write(d + "/" + std::to_string(n++) + ".png", m, {cv::IMWRITE_PNG_COMPRESSION, level, cv::IMWRITE_PNG_STRATEGY, strategy});
          const cv::Mat ref = cv::imread(p, cv::IMREAD_ANYDEPTH);
          ASSERT_EQ(ref.type(), CV_16U);
          const GreyImage16 img = readGreyPng16(p);
          ASSERT_EQ(img.width, ref.cols) << p;
          ASSERT_EQ(img.height, ref.rows) << p;
          long differ = 0;
          for (int y = 0; y < ref.rows; ++y)
            for (int x = 0; x < ref.cols; ++x) differ += img.at(x, y) != ref.at<std::uint16_t>(y, x);
          EXPECT_EQ(differ, 0) << p << ": level " << level << ", strategy " << strategy;
          if (differ == 0) std::remove(p.c_str());  // 200 files of up to 0.6 MB: only a failing one is kept
        }
}

TEST(ImageFile, DamagedOrOtherFilesAreErrorsNamingTheFile) {
  const std::string d = scratchDir("image-bad");
  int w = 0, h = 0;
  const std::string text = d + "/notes.png";
  std::ofstream(text) << "not an image\n";
  EXPECT_NE(errorOf([&] { imageFileSize(text, w, h); }).find(text + ": not an image"), std::string::npos);
  EXPECT_NE(errorOf([&] { imageFileSize(d + "/missing.png", w, h); }).find("missing.png"), std::string::npos);
  // A width past any image's is a damaged header, never a size read from its first digits.
  const std::string wide = d + "/wide.pgm";
  std::ofstream(wide, std::ios::binary) << "P5 123456789012 3 255\n";
  EXPECT_NE(errorOf([&] { imageFileSize(wide, w, h); }).find("image header gives a size of 1000000000x3"), std::string::npos);
  const std::string grey8 = write(d + "/grey8.png", randomImage(8, 8, CV_8UC1, 1));
  EXPECT_NE(errorOf([&] { readGreyPng16(grey8); }).find("expected a non-interlaced 16-bit grey PNG (bit depth 8"), std::string::npos);
  // Cut short inside its image data: an error, never a depth map of zeros.
  const std::string whole = readFile(write(d + "/whole.png", depthLike(64, 48, 3)));
  const std::string cut = d + "/cut.png";
  std::ofstream(cut, std::ios::binary) << whole.substr(0, whole.size() / 2);
  const std::string why = errorOf([&] { readGreyPng16(cut); });
  // A header that claims more pixels than its data could ever hold (deflate's 1032:1): refused
  // before their memory is taken (the fuzzer's 8 GB find).
  std::string huge = whole;
  for (const std::size_t at : {std::size_t(16), std::size_t(20)}) huge.replace(at, 4, std::string("\x00\x00\xff\xff", 4));
  const std::string claims = d + "/claims.png";
  std::ofstream(claims, std::ios::binary) << huge;
  EXPECT_NE(errorOf([&] { readGreyPng16(claims); }).find("PNG image data cut short"), std::string::npos);
  EXPECT_TRUE(why.find("cut.png") != std::string::npos && (why.find("cut short") != std::string::npos || why.find("runs past") != std::string::npos))
      << why;
}

}  // namespace
}  // namespace bench

#pragma once
// Small datasets written in the public layouts of EuRoC MAV (ASL) and KITTI odometry, with
// known poses, for the loader and fetch tests.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <string>

namespace bench {
namespace layouts {

inline void put(const std::string& path, const std::string& s) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream(path) << s;
}

inline void textureImage(const std::string& path, int w, int h, int seed) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  cv::Mat m(h, w, CV_8UC1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) m.at<unsigned char>(y, x) = static_cast<unsigned char>((x * 7 + y * 13 + seed * 31 + (x / 8 + y / 8) * 50) % 256);
  cv::imwrite(path, m);
}

// EuRoC's cam0 T_BS (MH_01_easy's sensor.yaml): the camera in the body (IMU) frame.
constexpr double kEurocTBS[16] = {0.0148655429818,
                                  -0.999880929698,
                                  0.00414029679422,
                                  -0.0216401454975,
                                  0.999557249008,
                                  0.0149672133247,
                                  0.025715529948,
                                  -0.064676986768,
                                  -0.0257744366974,
                                  0.00375618835797,
                                  0.999660727178,
                                  0.00981073058949,
                                  0.0,
                                  0.0,
                                  0.0,
                                  1.0};
constexpr long long kEurocT0 = 1403636579763555584LL;  // ns

// ROOT/mav0/... with `frames` images at 20 Hz from kEurocT0 and ground truth at 200 Hz from 20 ms
// before: the body at (0.1 t, 2, 3), turned about z by 0.1 t rad (t in s since kEurocT0).
inline void writeEuroc(const std::string& root, int frames, int w = 64, int h = 48) {
  const std::string cam = root + "/mav0/cam0";
  std::string list = "#timestamp [ns],filename\n";
  for (int i = 0; i < frames; ++i) {
    const std::string ns = std::to_string(kEurocT0 + 50000000LL * i);
    list += ns + "," + ns + ".png\n";
    textureImage(cam + "/data/" + ns + ".png", w, h, i);
  }
  put(cam + "/data.csv", list);
  std::string tbs;
  for (int i = 0; i < 16; ++i) {
    char b[40];
    std::snprintf(b, sizeof b, "%.12g", kEurocTBS[i]);
    tbs += (i ? ", " : "") + std::string(b);
  }
  put(cam + "/sensor.yaml",
      "%YAML:1.0\n---\nsensor_type: camera\ncomment: VI-Sensor cam0 (MT9M034)\n\nT_BS:\n  cols: 4\n  rows: 4\n  data: [" + tbs +
          "]\n\nrate_hz: 20\nresolution: [" + std::to_string(w) + ", " + std::to_string(h) +
          "]\ncamera_model: pinhole\nintrinsics: [458.654, 457.296, 367.215, 248.375] #fu, fv, cu, cv\n"
          "distortion_model: radial-tangential\ndistortion_coefficients: [-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05]\n");
  std::string gt =
      "#timestamp, p_RS_R_x [m], p_RS_R_y [m], p_RS_R_z [m], q_RS_w [], q_RS_x [], q_RS_y [], q_RS_z [], v_RS_R_x [m s^-1], "
      "v_RS_R_y [m s^-1], v_RS_R_z [m s^-1], b_w_RS_S_x [rad s^-1], b_w_RS_S_y [rad s^-1], b_w_RS_S_z [rad s^-1], "
      "b_a_RS_S_x [m s^-2], b_a_RS_S_y [m s^-2], b_a_RS_S_z [m s^-2]\n";
  for (long long k = -4; k <= 10LL * frames + 4; ++k) {
    const double t = 0.005 * static_cast<double>(k);
    const double a = 0.1 * t;
    char b[400];
    std::snprintf(b, sizeof b, "%lld,%.9f,2,3,%.12f,0,0,%.12f,0,0,0,0,0,0,0,0,0\n", kEurocT0 + 5000000LL * k, 0.1 * t, std::cos(a / 2),
                  std::sin(a / 2));
    gt += b;
  }
  put(root + "/mav0/state_groundtruth_estimate0/data.csv", gt);
  put(root + "/mav0/state_groundtruth_estimate0/sensor.yaml",
      "%YAML:1.0\nsensor_type: visual-inertial\ncomment: The nonlinear least-squares batch solution over the Vicon pose and IMU measurements\n"
      "T_BS:\n  cols: 4\n  rows: 4\n  data: [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]\n");
}

// KITTI 00's P0 and P2 (the left grey and left colour rectified cameras).
constexpr const char* kKittiCalib =
    "P0: 7.188560000000e+02 0.000000000000e+00 6.071928000000e+02 0.000000000000e+00 0.000000000000e+00 7.188560000000e+02 "
    "1.852157000000e+02 0.000000000000e+00 0.000000000000e+00 0.000000000000e+00 1.000000000000e+00 0.000000000000e+00\n"
    "P1: 7.188560000000e+02 0.000000000000e+00 6.071928000000e+02 -3.861448000000e+02 0.000000000000e+00 7.188560000000e+02 "
    "1.852157000000e+02 0.000000000000e+00 0.000000000000e+00 0.000000000000e+00 1.000000000000e+00 0.000000000000e+00\n"
    "P2: 7.188560000000e+02 0.000000000000e+00 6.071928000000e+02 4.538225000000e+01 0.000000000000e+00 7.188560000000e+02 "
    "1.852157000000e+02 -1.130887000000e-01 0.000000000000e+00 0.000000000000e+00 1.000000000000e+00 3.779761000000e-03\n"
    "P3: 7.188560000000e+02 0.000000000000e+00 6.071928000000e+02 -3.372877000000e+02 0.000000000000e+00 7.188560000000e+02 "
    "1.852157000000e+02 2.369057000000e+00 0.000000000000e+00 0.000000000000e+00 1.000000000000e+00 4.915215000000e-03\n"
    "Tr: 4.276802385584e-04 -9.999672484946e-01 -8.084491683471e-03 -1.198459927713e-02 -7.210626507497e-03 8.081198471645e-03 "
    "-9.999413164504e-01 -5.403984729748e-02 9.999738645903e-01 4.859485810390e-04 -7.206933692422e-03 -2.921968648686e-01\n";

// ROOT/dataset/sequences/NN/{image_0 or image_2, calib.txt, times.txt} and ROOT/dataset/poses/NN.txt:
// the camera drives straight ahead (0.8 m per frame along its z) with identity rotation.
inline void writeKitti(const std::string& root, const std::string& seq, int frames, const std::string& image_dir = "image_0", int w = 96,
                       int h = 32) {
  const std::string s = root + "/dataset/sequences/" + seq;
  std::string times, poses;
  for (int i = 0; i < frames; ++i) {
    char name[16];
    std::snprintf(name, sizeof name, "%06d.png", i);
    textureImage(s + "/" + image_dir + "/" + name, w, h, i);
    char t[64];
    std::snprintf(t, sizeof t, "%.6e\n", 0.103638 * i);
    times += t;
    char p[200];
    std::snprintf(p, sizeof p,
                  "1.000000e+00 0.000000e+00 0.000000e+00 0.000000e+00 0.000000e+00 1.000000e+00 0.000000e+00 0.000000e+00 "
                  "0.000000e+00 0.000000e+00 1.000000e+00 %.6e\n",
                  0.8 * i);
    poses += p;
  }
  put(s + "/calib.txt", kKittiCalib);
  put(s + "/times.txt", times);
  put(root + "/dataset/poses/" + seq + ".txt", poses);
}

}  // namespace layouts
}  // namespace bench

// Shared by the GeoJSON and FIRMS tests: temporary files, running the garst binary, and an
// independent geodesic distance (Vincenty's inverse formula on the WGS84 ellipsoid).
#pragma once

#include <unistd.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

namespace garst::test {

// A fresh folder per test, removed at the end.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("garst-" + std::string(info->test_suite_name()) + "-" + info->name() + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(file(name), std::ios::binary) << text;
    return file(name);
  }

 private:
  std::filesystem::path path_;
};

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

struct RunResult {
  int status = -1;
  std::string out, err;
};

// Runs `command` through the shell with stdout and stderr captured in `dir`.
inline RunResult run(const TempDir& dir, const std::string& command) {
  const std::string out = dir.file("stdout.txt"), err = dir.file("stderr.txt");
  const int raw = std::system((command + " >" + out + " 2>" + err).c_str());
  RunResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

inline RunResult run_garst(const TempDir& dir, const std::string& arguments) {
  return run(dir, std::string("'") + GARST_BINARY + "' " + arguments);
}

// Geodesic distance in metres between two (lon, lat) points in degrees on WGS84, by Vincenty's
// inverse formula (T. Vincenty, Survey Review 23(176), 1975), iterated to 1e-13 rad; good to
// well under a millimetre for points that are not nearly antipodal.
inline double vincenty_distance(double lon1, double lat1, double lon2, double lat2) {
  const double a = 6378137.0, f = 1 / 298.257223563, b = (1 - f) * a;
  const double deg = std::numbers::pi / 180;
  const double L = (lon2 - lon1) * deg;
  const double U1 = std::atan((1 - f) * std::tan(lat1 * deg)), U2 = std::atan((1 - f) * std::tan(lat2 * deg));
  const double sinU1 = std::sin(U1), cosU1 = std::cos(U1), sinU2 = std::sin(U2), cosU2 = std::cos(U2);
  double lambda = L, sin_sigma = 0, cos_sigma = 0, sigma = 0, cos2_alpha = 0, cos_2sigma_m = 0;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double sin_lambda = std::sin(lambda), cos_lambda = std::cos(lambda);
    sin_sigma = std::hypot(cosU2 * sin_lambda, cosU1 * sinU2 - sinU1 * cosU2 * cos_lambda);
    if (sin_sigma == 0) return 0;  // the same point
    cos_sigma = sinU1 * sinU2 + cosU1 * cosU2 * cos_lambda;
    sigma = std::atan2(sin_sigma, cos_sigma);
    const double sin_alpha = cosU1 * cosU2 * sin_lambda / sin_sigma;
    cos2_alpha = 1 - sin_alpha * sin_alpha;
    cos_2sigma_m = cos2_alpha != 0 ? cos_sigma - 2 * sinU1 * sinU2 / cos2_alpha : 0;
    const double C = f / 16 * cos2_alpha * (4 + f * (4 - 3 * cos2_alpha));
    const double previous = lambda;
    lambda = L + (1 - C) * f * sin_alpha *
                     (sigma + C * sin_sigma * (cos_2sigma_m + C * cos_sigma * (-1 + 2 * cos_2sigma_m * cos_2sigma_m)));
    if (std::abs(lambda - previous) < 1e-13) break;
  }
  const double u2 = cos2_alpha * (a * a - b * b) / (b * b);
  const double A = 1 + u2 / 16384 * (4096 + u2 * (-768 + u2 * (320 - 175 * u2)));
  const double B = u2 / 1024 * (256 + u2 * (-128 + u2 * (74 - 47 * u2)));
  const double c2 = cos_2sigma_m * cos_2sigma_m;
  const double delta_sigma =
      B * sin_sigma *
      (cos_2sigma_m + B / 4 * (cos_sigma * (-1 + 2 * c2) - B / 6 * cos_2sigma_m * (-3 + 4 * sin_sigma * sin_sigma) * (-3 + 4 * c2)));
  return b * A * (sigma - delta_sigma);
}

}  // namespace garst::test

// Shared by the GeoJSON and FIRMS tests: an independent geodesic distance (Vincenty's inverse
// formula on the WGS84 ellipsoid), and the test helpers for folders and runs.
#pragma once

#include <cmath>
#include <numbers>
#include <utility>

#include <nlohmann/json.hpp>

#include "support/run.hpp"

namespace garst::test {

// A GeoJSON Point feature at (lon, lat) with these properties.
inline nlohmann::json point_feature(double lon, double lat, nlohmann::json properties) {
  return {{"type", "Feature"},
          {"geometry", {{"type", "Point"}, {"coordinates", {lon, lat}}}},
          {"properties", std::move(properties)}};
}

// Geodesic distance in metres between two (lon, lat) points in degrees on WGS84, by Vincenty's
// inverse formula (T. Vincenty, Survey Review 23(176), 1975), iterated to 1e-13 rad; good to
// well under a millimetre for points that are not nearly antipodal.
inline double vincenty_distance(double lon1, double lat1, double lon2, double lat2) {
  const double a = 6378137.0, f = 1 / 298.257223563, b = (1 - f) * a;
  const double deg = std::numbers::pi / 180;
  const double L = (lon2 - lon1) * deg;
  const double U1 = std::atan((1 - f) * std::tan(lat1 * deg)),
               U2 = std::atan((1 - f) * std::tan(lat2 * deg));
  const double sinU1 = std::sin(U1), cosU1 = std::cos(U1), sinU2 = std::sin(U2),
               cosU2 = std::cos(U2);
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
                     (sigma +
                      C * sin_sigma *
                          (cos_2sigma_m + C * cos_sigma * (-1 + 2 * cos_2sigma_m * cos_2sigma_m)));
    if (std::abs(lambda - previous) < 1e-13) break;
  }
  const double u2 = cos2_alpha * (a * a - b * b) / (b * b);
  const double A = 1 + u2 / 16384 * (4096 + u2 * (-768 + u2 * (320 - 175 * u2)));
  const double B = u2 / 1024 * (256 + u2 * (-128 + u2 * (74 - 47 * u2)));
  const double c2 = cos_2sigma_m * cos_2sigma_m;
  const double delta_sigma =
      B * sin_sigma *
      (cos_2sigma_m +
       B / 4 *
           (cos_sigma * (-1 + 2 * c2) -
            B / 6 * cos_2sigma_m * (-3 + 4 * sin_sigma * sin_sigma) * (-3 + 4 * c2)));
  return b * A * (sigma - delta_sigma);
}

}  // namespace garst::test

// A local metric plane for longitude/latitude data: PROJ's ellipsoidal azimuthal equidistant
// projection (WGS84) centred on the data. Distances from the centre are exact geodesic
// distances; between two other points the error is at most about (r/R)²/6, with r their
// distance from the centre and R the Earth's radius: 4e-5 at 100 km, 3.7e-4 (0.04 %) at
// kMaxRadius. See docs/geo.md.
#pragma once

#include <cmath>
#include <memory>
#include <span>
#include <string>

namespace garst::io {

struct LonLat {
  double lon = 0, lat = 0;  // degrees, WGS84
};
struct PlanePoint {
  double x = 0, y = 0;  // metres east and north of the projection's centre
};

class LocalProjection {
 public:
  // Data farther than this from the centre is rejected by the readers (see above): it keeps
  // every distance well under 0.1 % off, and no UAV quench mission spans 600 km.
  static constexpr double kMaxRadius = 300e3;  // m

  // Centred on `centre`; throws std::runtime_error if PROJ cannot build the projection.
  explicit LocalProjection(LonLat centre);
  ~LocalProjection();
  LocalProjection(LocalProjection&&) noexcept;
  LocalProjection& operator=(LocalProjection&&) noexcept;

  PlanePoint forward(LonLat p) const;
  LonLat inverse(PlanePoint p) const;

  LonLat centre() const { return centre_; }
  const std::string& definition() const { return definition_; }  // the PROJ string

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  LonLat centre_;
  std::string definition_;
};

// Degrees as every map and mission file garst writes them: rounded to 1e-9° (0.1 mm), far below
// any position error, which keeps the files short.
inline double round_degrees(double d) { return std::round(d * 1e9) / 1e9; }

// The centre used for a set of points: the normalised mean of their unit vectors on the sphere,
// so that data straddling the antimeridian is centred correctly (a plain mean of longitudes
// would put the centre on the other side of the Earth). `points` must not be empty.
LonLat centre_of(std::span<const LonLat> points);

}  // namespace garst::io

#include "garst/io/projection.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include <proj.h>

namespace garst::io {

// One PROJ context per projection, so that projections may be used from different threads.
struct LocalProjection::Impl {
  PJ_CONTEXT* context = nullptr;
  PJ* pj = nullptr;
  ~Impl() {
    if (pj) proj_destroy(pj);
    if (context) proj_context_destroy(context);
  }
};

namespace {

std::string aeqd_definition(LonLat c) {
  char text[160];
  std::snprintf(text, sizeof text,
                "+proj=aeqd +lat_0=%.17g +lon_0=%.17g +x_0=0 +y_0=0 +ellps=WGS84 +units=m", c.lat,
                c.lon);
  return text;
}

constexpr double kDegree = std::numbers::pi / 180.0;

}  // namespace

LocalProjection::LocalProjection(LonLat centre)
    : impl_(std::make_unique<Impl>()), centre_(centre), definition_(aeqd_definition(centre)) {
  impl_->context = proj_context_create();
  if (!impl_->context) throw std::runtime_error("PROJ: cannot create a context");
  // A bare "+proj=aeqd" string is a conversion (not a CRS): it needs no proj.db and takes
  // radians in, metres out.
  impl_->pj = proj_create(impl_->context, definition_.c_str());
  if (!impl_->pj) throw std::runtime_error("PROJ: cannot create the projection " + definition_);
}

LocalProjection::~LocalProjection() = default;
LocalProjection::LocalProjection(LocalProjection&&) noexcept = default;
LocalProjection& LocalProjection::operator=(LocalProjection&&) noexcept = default;

PlanePoint LocalProjection::forward(LonLat p) const {
  const PJ_COORD in = proj_coord(p.lon * kDegree, p.lat * kDegree, 0, 0);
  const PJ_COORD out = proj_trans(impl_->pj, PJ_FWD, in);
  if (!std::isfinite(out.xy.x) || !std::isfinite(out.xy.y) || out.xy.x == HUGE_VAL)
    throw std::runtime_error("PROJ: cannot project a point");
  return {out.xy.x, out.xy.y};
}

LonLat LocalProjection::inverse(PlanePoint p) const {
  const PJ_COORD in = proj_coord(p.x, p.y, 0, 0);
  const PJ_COORD out = proj_trans(impl_->pj, PJ_INV, in);
  if (!std::isfinite(out.lp.lam) || !std::isfinite(out.lp.phi) || out.lp.lam == HUGE_VAL)
    throw std::runtime_error("PROJ: cannot unproject a point");
  return {out.lp.lam / kDegree, out.lp.phi / kDegree};
}

LonLat centre_of(std::span<const LonLat> points) {
  double sx = 0, sy = 0, sz = 0;
  for (const LonLat& p : points) {
    const double lon = p.lon * kDegree, lat = p.lat * kDegree;
    sx += std::cos(lat) * std::cos(lon);
    sy += std::cos(lat) * std::sin(lon);
    sz += std::sin(lat);
  }
  const double norm = std::sqrt(sx * sx + sy * sy + sz * sz);
  // Points spread evenly over the sphere have no meaningful centre; the readers reject such
  // data anyway (kMaxRadius), so any centre will do.
  if (!(norm > 1e-12 * static_cast<double>(points.size()))) return points.front();
  const double lat = std::asin(std::clamp(sz / norm, -1.0, 1.0)) / kDegree;
  const double lon = std::atan2(sy, sx) / kDegree;
  return {lon, lat};
}

}  // namespace garst::io

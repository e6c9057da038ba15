#include "garst/model/fire_model.hpp"

#include <cmath>
#include <numbers>

#include "garst/model/physics.hpp"

namespace garst {
namespace {

constexpr double kMetresPerSecondPerMph = 0.44704;  // exact: 1 mph = 1609.344 m / 3600 s

}  // namespace

FireModel::FireModel(double spread_rate, double wind_speed, double wind_from_deg)
    : head_rate_(spread_rate) {
  // BehavePlus (Andrews 2018, the simple length-to-width rule): LW from the mid-flame wind in mph.
  length_to_width_ = 1.0 + 0.25 * (wind_speed / kMetresPerSecondPerMph);
  eccentricity_ = std::sqrt(length_to_width_ * length_to_width_ - 1.0) / length_to_width_;
  backing_rate_ = head_rate_ * (1.0 - eccentricity_) / (1.0 + eccentricity_);
  // Without wind: (R + R)/(2·1) = R exactly, so every windless quantity is the circle's to the bit.
  equivalent_rate_ = (head_rate_ + backing_rate_) / (2.0 * std::sqrt(length_to_width_));
  // The head runs downwind: toward the bearing wind_from + 180°, clockwise from north (+y).
  const double heading = (wind_from_deg + 180.0) * std::numbers::pi / 180.0;
  heading_x_ = std::sin(heading);
  heading_y_ = std::cos(heading);
}

double FireModel::area_after(double area, double elapsed) const {
  return physics::area_at(area, equivalent_rate_, elapsed);
}

double FireModel::growth_time(double from_area, double to_area) const {
  return physics::deadline(from_area, to_area, equivalent_rate_);
}

double FireModel::critical_area(double quench_rate) const {
  return physics::critical_area(quench_rate, equivalent_rate_);
}

double FireModel::quench_time(double area, double quench_rate) const {
  return physics::quench_time(area, quench_rate, equivalent_rate_);
}

double FireModel::area_under_mitigation(double area, double quench_rate, double elapsed) const {
  return physics::area_under_mitigation(area, quench_rate, equivalent_rate_, elapsed);
}

double FireModel::area_under_spray(double area, double quench_rate, double elapsed) const {
  return physics::area_under_spray(area, quench_rate, equivalent_rate_, elapsed);
}

// Area A = π·a·b with b = a/LW, so a = sqrt(A·LW/π); the ignition point is the rear focus, e·a
// behind the centre (docs/model.md#wind-driven-fires).
FireEllipse FireModel::ellipse(double area) const {
  const double a = std::sqrt(area * length_to_width_ / std::numbers::pi);
  const double offset = eccentricity_ * a;
  return {offset * heading_x_,  offset * heading_y_, a,
          a / length_to_width_, heading_x_,          heading_y_};
}

}  // namespace garst

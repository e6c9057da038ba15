// Problem data. ScenarioSpec is what a scenario file says; Scenario is the immutable problem a
// solver works on, with flight times, deadlines and quench constants precomputed per
// (UAV, fire) pair so that the evaluator's inner loop is a few multiplications and one log.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "garst/model/fire_model.hpp"
#include "garst/model/physics.hpp"

namespace garst {

struct UavSpec {
  double x = 0, y = 0;
  std::optional<double> speed;        // overrides ScenarioSpec::speed
  std::optional<double> quench_rate;  // overrides ScenarioSpec::quench_rate
  std::string id{};                   // a label for people (model/ids.hpp); "" = uav-<k>
  double available_s = 0;             // when it can leave its start (docs/model.md#release-times)
  std::optional<double> lost_s{};     // when it leaves the mission (docs/model.md#losses)
  // Water and battery (docs/model.md#water-and-batteries): seconds of spraying in a full tank,
  // seconds of flight and spraying on one battery; absent = unlimited, the model without them.
  std::optional<double> tank_s{};
  std::optional<double> endurance_s{};
  // The id of the base it starts at (its x, y are the base's); absent: it starts at its own
  // x, y, which is no refill point.
  std::optional<std::string> base{};
  // Its levels at its start, for a UAV already at work (a re-plan from a mission state,
  // docs/model.md#levels-at-the-start): the seconds of spraying left in its tank (absent: full),
  // and the seconds of flight left on its battery; given, the UAV is in the air at its start, its
  // sortie under way, and the battery drains from then on; absent, it is on the ground with a
  // full battery (the model before these fields).
  std::optional<double> tank_left_s{};
  std::optional<double> battery_left_s{};
};

// A place a UAV refills at (docs/model.md#water-and-batteries): a base refills the tank and
// swaps the battery, a water point refills the tank only; either takes `refill_s`.
struct RefillPointSpec {
  std::string id;
  double x = 0, y = 0;
  double refill_s = 0;
};

// A UAV this close to a base (m) is at it: a GeoJSON UAV placed on a base's point, or a mission
// state's UAV idle there, whose position went through a map projection and back.
inline constexpr double kAtBaseTolerance_m = 1.0;

struct FireSpec {
  double x = 0, y = 0;
  double initial_area = 0;            // m², A_j0 (= pi·radius² when a radius was given)
  std::optional<double> radius;       // m, as the file gave it (kept for exact round trips)
  std::optional<double> spread_rate;  // overrides ScenarioSpec::spread_rate (the head's rate)
  // Mid-flame wind (docs/model.md#wind-driven-fires): m/s, and the bearing it blows from, in
  // degrees clockwise from north. Absent = 0: a circular fire, as before wind was modelled.
  std::optional<double> wind_speed{};
  std::optional<double> wind_from_deg{};
  std::string id{};      // a label for people (model/ids.hpp); "" = fire-<k>
  double appears_s = 0;  // when it is reported; initial_area is its size then
  // How much the fire matters (docs/model.md#priorities): a positive weight; absent = 1.
  std::optional<double> priority{};
};

struct AreaSpec {
  double width = 0, height = 0;
};

// The mission's rates where nothing else is said: the paper's v and φq, and the φs that
// follows from the same group's MSCIDC constants (the paper gives none). The one place of these
// values: ScenarioSpec, the generator, the GeoJSON reader and the FIRMS import refer to them.
inline constexpr double kDefaultSpeed = 20;         // v, m/s
inline constexpr double kDefaultQuenchRate = 20;    // φq, m²/s
inline constexpr double kDefaultSpreadRate = 0.07;  // φs, m/s
// The strongest mid-flame wind a scenario may give (docs/limits.md): 100 m/s, past any fire
// weather (LW = 57 there).
inline constexpr double kMaxWindSpeed = 100;  // m/s

// Priorities are kept in whole millionths (docs/model.md#priorities), so that the unserved
// weight of a plan is an integer: sums of it are exact in any order, and two plans leaving the
// same fires unserved tie exactly and are told apart by their quench time. A priority of 1 is
// kPriorityUnit; the largest is kMaxPriority, so a plan's weight fits an int64 with room.
inline constexpr std::int64_t kPriorityUnit = 1'000'000;
inline constexpr double kMinPriority = 1e-6, kMaxPriority = 1e6;
// The weight of a priority (a number in [kMinPriority, kMaxPriority]): the nearest millionths.
inline std::int64_t priority_weight(double priority) {
  return std::llround(priority * static_cast<double>(kPriorityUnit));
}
// A weight as a priority again: exact for whole-number priorities.
inline double weight_as_priority(std::int64_t weight) {
  return static_cast<double>(weight) / static_cast<double>(kPriorityUnit);
}

struct ScenarioSpec {
  std::string name;
  std::optional<AreaSpec> area;
  double speed = kDefaultSpeed;
  double quench_rate = kDefaultQuenchRate;
  double spread_rate = kDefaultSpreadRate;
  std::vector<UavSpec> uavs;
  std::vector<FireSpec> fires;
  std::vector<RefillPointSpec> bases{}, water_points{};
};

// Refill point k of `spec` (docs/model.md#water-and-batteries): the bases, then the water points,
// as Scenario::point indexes them; and the index of the one whose id is `id`, or −1.
inline int num_refill_points(const ScenarioSpec& spec) {
  return static_cast<int>(spec.bases.size() + spec.water_points.size());
}
inline const RefillPointSpec& refill_point(const ScenarioSpec& spec, int k) {
  const auto bases = static_cast<int>(spec.bases.size());
  return k < bases ? spec.bases[k] : spec.water_points[k - bases];
}
inline int refill_point_index(const ScenarioSpec& spec, const std::string& id) {
  for (int k = 0; k < num_refill_points(spec); ++k)
    if (refill_point(spec, k).id == id) return k;
  return -1;
}

// Why a UAV's level `level` (its tank_left_s or battery_left_s, or a mission state's tank_s or
// battery_s) does not fit the full level `full` it would be part of (its tank_s or endurance_s,
// named `full_name`): "is given but the UAV has no tank_s", "must be at most the UAV's tank_s
// (got 61, tank_s 60)", for the reader to put after the field's name; nullopt when it fits or is
// absent (docs/model.md#levels-at-the-start).
std::optional<std::string> level_problem(const std::optional<double>& level,
                                         const std::optional<double>& full,
                                         const std::string& full_name);

// Whether the water-and-battery model applies to `spec` (docs/model.md#water-and-batteries): it
// lists refill points, or some UAV has a tank or a battery limit.
inline bool has_supplies(const ScenarioSpec& spec) {
  for (const UavSpec& u : spec.uavs)
    if (u.tank_s || u.endurance_s) return true;
  return !spec.bases.empty() || !spec.water_points.empty();
}

class Scenario {
 public:
  explicit Scenario(ScenarioSpec spec);
  // A scenario whose fire k is fire parent_fire[k] of `parent` (a re-plan problem: the same
  // fires, fewer of them, at another time): the distances between fires at the same positions
  // are copied from the parent's table rather than computed again, so they are the same values.
  Scenario(ScenarioSpec spec, const Scenario& parent, const std::vector<int>& parent_fire);

  const ScenarioSpec& spec() const { return spec_; }
  int num_uavs() const { return m_; }
  int num_fires() const { return n_; }
  // True when every UAV and fire uses the mission-wide speed, quench and spread rates.
  bool homogeneous() const { return homogeneous_; }

  double speed(int uav) const { return 1.0 / inv_speed_[uav]; }
  double quench_rate(int uav) const { return quench_rate_[uav]; }
  double spread_rate(int fire) const { return fire_model_[fire].spread_rate(); }
  double initial_area(int fire) const { return spec_.fires[fire].initial_area; }
  double appears(int fire) const { return appears_[fire]; }  // dense: read in the inner loop
  double available(int uav) const { return available_[uav]; }
  double lost(int uav) const { return lost_[uav]; }  // infinity when it is never lost

  double distance(int from_fire, int to_fire) const {
    return fire_distance_[from_fire * n_ + to_fire];
  }
  double flight_time_from_start(int uav, int fire) const { return start_flight_[pair(uav, fire)]; }
  double flight_time(int uav, int from_fire, int to_fire) const {
    return fire_distance_[from_fire * n_ + to_fire] * inv_speed_[uav];
  }
  // The time UAV `uav` takes to fly `metres`.
  double flight_time_over(int uav, double metres) const { return metres * inv_speed_[uav]; }

  // How fire `fire` grows and how a quench of it goes (model/fire_model.hpp): every question
  // about a fire's area, outline or quench at a given rate is asked here.
  const FireModel& fire_model(int fire) const { return fire_model_[fire]; }

  // Per (UAV, fire): A_c and T_d (absolute: from t = 0, not from the fire's appearance).
  double critical_area(int uav, int fire) const { return critical_area_[pair(uav, fire)]; }
  double deadline(int uav, int fire) const { return deadline_[pair(uav, fire)]; }

  // The quench time of a task of UAV `uav` on `fire` started at `start` (≥ the fire's report):
  // +inf when the fire is then at or past the UAV's critical area. It obeys the monotonicity rule
  // (model/fire_model.hpp). Precomputed per pair so that the evaluator's inner loop is a
  // multiply-add and one log: the load x(t) = sqrt(A(t)/A_c) is linear in time, and
  // Q = scale·F(x) (physics.hpp).
  double quench_time_from(int uav, int fire, double start) const {
    const int p = pair(uav, fire);
    const double x = load0_[p] + load_rate_[p] * start;
    if (!(x < 1.0)) return INFINITY;
    return quench_scale_[p] * physics::quench_shape(x);
  }

  // The area of a free fire at time t (before it appears: its size when it appears). (Whether and
  // how fast a UAV can quench it then is the schedule's rule: next_task() in
  // schedule/evaluator.hpp.)
  double area_at(int fire, double t) const;

  // The fewest UAVs that could put `fire` out together, all spraying from the latest of their
  // earliest starts there (each flying straight from its start when it becomes available, not
  // lost by then); 0 when the whole fleet could not (docs/model.md#crews). Precomputed.
  int smallest_team(int fire) const { return smallest_team_[fire]; }

  // Refill points (docs/model.md#water-and-batteries): the bases, then the water points, indexed
  // 0 .. num_points() − 1 in that order; a route's stop names one (schedule/evaluator.hpp).
  int num_points() const { return static_cast<int>(points_.size()); }
  const RefillPointSpec& point(int k) const { return points_[k]; }
  bool is_base(int k) const { return k < static_cast<int>(spec_.bases.size()); }
  // The refill point whose id is `id`, or −1.
  int point_index(const std::string& id) const;
  double tank(int uav) const { return tank_[uav]; }            // s of spraying; inf: unlimited
  double endurance(int uav) const { return endurance_[uav]; }  // s per battery; inf: unlimited
  int start_base(int uav) const { return start_base_[uav]; }   // a point index, or −1
  // Its levels at its start (UavSpec::tank_left_s, battery_left_s): the tank then, the seconds
  // of its sortie already flown (0 on the ground), and whether it starts in the air.
  double tank_at_start(int uav) const { return tank_at_start_[uav]; }
  double sortie_flown_at_start(int uav) const { return sortie_flown_at_start_[uav]; }
  bool starts_in_the_air(int uav) const { return spec_.uavs[uav].battery_left_s.has_value(); }
  // Whether the water-and-battery model applies: some UAV has a tank or an endurance, or the
  // scenario lists refill points. When not, every plan is evaluated exactly as before it.
  bool has_supplies() const { return has_supplies_; }
  // Flight distances (m) between refill point k and fire j, and from UAV i's start to point k.
  double point_distance(int k, int fire) const { return point_distance_[k * n_ + fire]; }
  double start_point_distance(int uav, int k) const {
    return start_point_distance_[uav * num_points() + k];
  }
  // The nearest base to fire j (−1 when there is none), and the nearest refill point of any kind.
  int nearest_base(int fire) const { return nearest_base_[fire]; }
  int nearest_point(int fire) const { return nearest_point_[fire]; }

  // Fire `fire`'s priority as a weight (kPriorityUnit for the default priority 1), the sum over
  // all fires, and whether every fire weighs the same 1: then the unserved weight is the number
  // of unserved fires times kPriorityUnit, and the solvers that count fires (exact, the bound,
  // memetic's regrouping) apply (docs/model.md#priorities).
  std::int64_t weight(int fire) const { return weight_[fire]; }
  std::int64_t total_weight() const { return total_weight_; }
  bool unit_priorities() const { return unit_priorities_; }

 private:
  int fewest_uavs_for(int fire) const;
  int pair(int uav, int fire) const { return uav * n_ + fire; }

  ScenarioSpec spec_;
  int m_ = 0, n_ = 0;
  bool homogeneous_ = true;
  std::vector<double> inv_speed_, quench_rate_, available_, lost_, appears_;
  std::vector<FireModel> fire_model_;
  std::vector<double> fire_distance_;  // n × n
  Scenario(ScenarioSpec spec, const Scenario* parent, const std::vector<int>* parent_fire);
  std::vector<double> start_flight_, critical_area_, deadline_, load0_, load_rate_,
      quench_scale_;  // m × n
  std::vector<int> smallest_team_;
  std::vector<std::int64_t> weight_;
  std::int64_t total_weight_ = 0;
  void settle_supplies();
  std::vector<RefillPointSpec> points_;
  std::vector<double> tank_, endurance_, point_distance_, start_point_distance_;
  std::vector<double> tank_at_start_, sortie_flown_at_start_;
  std::vector<int> start_base_, nearest_base_, nearest_point_;
  bool has_supplies_ = false;
  bool unit_priorities_ = true;
};

}  // namespace garst

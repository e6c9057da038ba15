// One UAV's route run item by item with its tank, battery and stops
// (docs/model.md#water-and-batteries): the physics of schedule/supplies.hpp, step by step. The
// evaluator runs whole routes with it; exact with supplies (src/solvers/exact_supplies.cpp)
// walks routes one item at a time, copying the run at each branch. Not a stable API.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "garst/schedule/evaluator.hpp"

namespace garst::supplies_detail {

// What became of a fire this route has visited.
struct FireRecord {
  enum class State { pending, out, lost };
  int fire = -1;
  State state = State::pending;
  double first_spray = 0;  // the first visit's start
  double left_t = 0;       // pending: when the UAV left it
  // Its area then: computed when it is wanted (a visit again, a record), from the area the last
  // spray began on and how long it lasted; most dry visits are never followed by another.
  // (A first spray's area is the free fire's at its start: spray_area is NaN, spray_t0 says when.)
  double spray_area = 0, spray_t0 = 0, spray_s = 0;
  double left_area(const Scenario& s, double rate) const {
    const double from = std::isnan(spray_area) ? s.area_at(fire, spray_t0) : spray_area;
    return s.fire_model(fire).area_under_mitigation(from, rate, spray_s);
  }
  double first_area = 0;  // its area at the first spray (for the FER)
  double out_s = 0;       // out: when
  int visits = 0;         // sprays
  int changes = -1;       // with a record: its index in RouteRun::changes()
};

// One visit to a fire: the task as the schedule writes it, and what it did to the fire.
struct Visit {
  TaskStep step;       // step.quench is the time sprayed on this visit
  double area = 0;     // at step.start
  bool flies = false;  // the UAV goes there
  bool tank_empty = false;
  bool puts_out = false;
};

// A route run item by item (docs/model.md#water-and-batteries). Copyable, so that the refill
// rule can try a step ahead.
class RouteRun {
 public:
  // `record`: keep each fire's spray changes (for the full evaluation; the search needs none).
  RouteRun(const Scenario& s, int uav, InfeasiblePolicy policy, bool record = false) {
    reset(s, uav, policy, record);
  }

  // The route of UAV `uav` from its start again, keeping the records' memory (the search runs
  // millions of routes: one allocation per thread, not per route).
  void reset(const Scenario& s, int uav, InfeasiblePolicy policy, bool record) {
    s_ = &s;
    uav_ = uav;
    policy_ = policy;
    record_ = record;
    // A UAV already at work starts with what its tank and battery hold then, in the air when it
    // gives its battery level (docs/model.md#levels-at-the-start).
    tank_ = s.tank_at_start(uav);
    const RouteState start = route_start(s, uav);
    at_ = start.at;
    free_ = start.free;
    sortie_start_ = start.free - s.sortie_flown_at_start(uav);
    in_the_air_at_start_ = s.starts_in_the_air(uav);
    records_.clear();
    if (!index_.empty()) index_.clear();  // clear() sweeps every bucket, even of an empty map
    changes_.clear();
    result_ = {};
    named_weight_ = open_weight_ = 0;
    open_ = 0;
    levels_.clear();
    track_levels_ = record && (s.tank(uav) < INFINITY || s.endurance(uav) < INFINITY);
    level(free_);
  }

  // A run at the same place, time, tank and battery, but with no fire visited: what a first
  // visit from here would do, at no cost to copy (greedy's look-ahead, greedy_supplied_routes).
  RouteRun probe() const {
    RouteRun p(*s_, uav_, policy_, false);
    p.at_ = at_;
    p.free_ = free_;
    p.tank_ = tank_;
    p.sortie_start_ = sortie_start_;
    p.in_the_air_at_start_ = in_the_air_at_start_;
    return p;
  }

  const Place& at() const { return at_; }
  double free() const { return free_; }
  double tank() const { return tank_; }
  const RouteResult& result() const { return result_; }
  const std::vector<FireRecord>& records() const { return records_; }
  // Each recorded fire's spray changes, apart from the records so that a record stays small.
  const std::vector<std::vector<SprayChange>>& changes() const { return changes_; }
  // With a record, for a UAV with a tank or a battery limit: its levels so far
  // (Evaluation::levels).
  const std::vector<LevelPoint>& levels() const { return levels_; }

  // The flight time from where the UAV is to fire `fire` or refill point `point`.
  double flight_to_fire(int fire) const {
    if (at_.is_point()) return s_->flight_time_over(uav_, s_->point_distance(at_.index, fire));
    return arrival(*s_, uav_, {at_, 0.0}, fire);
  }
  double flight_to_point(int point) const {
    return s_->flight_time_over(uav_, distance_to_point(point));
  }
  double distance_to_point(int point) const {
    switch (at_.kind) {
      case Place::Kind::start: return s_->start_point_distance(uav_, point);
      case Place::Kind::fire: return s_->point_distance(point, at_.index);
      case Place::Kind::point: break;
    }
    const RefillPointSpec &a = s_->point(at_.index), &b = s_->point(point);
    return std::hypot(a.x - b.x, a.y - b.y);
  }

  // The visit to `fire` taken.
  Visit fire(int fire) {
    FireRecord* record = find(fire);
    const double flight = flight_to_fire(fire);
    const double arrive = free_ + flight;
    Visit v;
    if (record && record->state != FireRecord::State::pending) {
      // Out already, or lost: the UAV does not go (docs/model.md#water-and-batteries).
      v.step = {arrive, arrive, 0.0, false};
      return v;
    }
    const bool first = record == nullptr;
    double need = 0;
    if (first) {
      v.step = task_on_arrival(*s_, uav_, fire, arrive);
      need = v.step.quench;
      // The area is wanted for a record only (a dry visit's is computed if the fire is visited
      // again: FireRecord::left_area).
      if (record_) v.area = s_->area_at(fire, v.step.start);
    } else {
      const FireModel& model = s_->fire_model(fire);
      v.step = {arrive, arrive, 0.0, false};
      v.area =
          model.area_after(record->left_area(*s_, s_->quench_rate(uav_)), arrive - record->left_t);
      need = model.quench_time(v.area, s_->quench_rate(uav_));
      v.step.feasible = need < INFINITY;
    }
    const double spray = std::min(need, tank_);
    if (v.step.feasible && v.step.start + spray > s_->lost(uav_)) v.step.feasible = false;
    if (first) record = &add_record(fire);
    if (!v.step.feasible) {
      v.step.quench = 0;
      record->state = FireRecord::State::lost;
      v.flies = flies_to(v.step, policy_);
      if (v.flies) {
        at_ = Place::at_fire(fire), free_ = v.step.start;
        level(free_);
      }
      return v;
    }
    v.flies = true;
    // A UAV on the ground (at its start or a base) waits there for a fire not reported yet, and
    // takes off to arrive at the report: the wait costs no battery. (Only then: start − flight
    // is not exactly the free time when nothing waits, and the sortie must start at that.)
    if (on_ground() && v.step.start > arrive) {
      sortie_start_ = std::max(sortie_start_, v.step.start - flight);
      level(sortie_start_);  // its take-off
    }
    v.step.quench = spray;
    v.puts_out = spray == need;
    v.tank_empty = !v.puts_out;
    const double rate = s_->quench_rate(uav_);
    if (first) record->first_spray = v.step.start, record->first_area = v.area;
    ++record->visits;
    if (record_) change(*record, {v.step.start, v.area, rate});
    at_ = Place::at_fire(fire);
    level(v.step.start);
    free_ = v.step.start + spray;
    tank_ -= spray;
    level(free_);
    if (v.puts_out) {
      record->state = FireRecord::State::out;
      --open_;
      open_weight_ -= s_->weight(fire);
      record->out_s = free_;
      if (record_) change(*record, {free_, 0.0, 0.0});
      // A fire put out in one visit adds its quench time as the model without supplies does,
      // to the bit; one visited again, from its first spray to its out time.
      result_.total_quench += first ? need : free_ - record->first_spray;
      result_.completion = free_;
    } else {
      record->left_t = free_;
      record->spray_area = first ? NAN : v.area;
      record->spray_t0 = v.step.start;
      record->spray_s = spray;
      if (record_) change(*record, {free_, record->left_area(*s_, rate), 0.0});
    }
    return v;
  }

  // The stop at refill point `point` taken: its arrival and the end of its refill.
  // Levels: as flown on arrival; at a base the battery is swapped then (it drains no more on the
  // ground); the tank is full at the refill's end.
  StopVisit stop(int point) {
    const double arrive = free_ + flight_to_point(point);
    level(arrive);
    const double end = arrive + s_->point(point).refill_s;
    if (s_->is_base(point)) {
      close_sortie(arrive);
      sortie_start_ = end;
      level(arrive);
    }
    level(end);
    tank_ = s_->tank(uav_);
    level(end);
    at_ = Place::at_point(point);
    free_ = end;
    return {uav_, point, arrive, end, false};
  }

  // After the route's last item, a UAV with a battery limit flies to the nearest base (unless it
  // is on the ground: at one, or at a start it did not leave in the air): that flight ends its
  // last sortie.
  std::optional<StopVisit> home() {
    if (!(s_->endurance(uav_) < INFINITY) || on_ground()) return std::nullopt;
    const int base = nearest_base();
    if (base < 0) return std::nullopt;  // the reader refuses such a scenario
    const double arrive = free_ + flight_to_point(base);
    level(arrive);
    close_sortie(arrive);
    return StopVisit{uav_, base, arrive, arrive, true};
  }

  // The battery time left if the UAV flew from its place now to its nearest base.
  double battery_margin_home() const {
    const int base = nearest_base();
    if (base < 0) return INFINITY;
    return s_->endurance(uav_) - (free_ + flight_to_point(base) - sortie_start_);
  }

  // On the ground: at a base, or at a start it did not leave in the air (its battery is full).
  bool on_ground() const {
    if (at_.is_start()) return !in_the_air_at_start_;
    return at_.is_point() && s_->is_base(at_.index);
  }

  int nearest_base() const { return nearest(true); }
  int nearest_point() const { return nearest(false); }

  // The fires the route names, each once, and their total weight.
  int fires_named() const { return static_cast<int>(records_.size()); }
  std::int64_t weight_named() const { return named_weight_; }

  // The route's totals: every fire it names once, unserved unless put out.
  RouteResult finish() {
    result_.infeasible += open_;
    result_.unserved_weight += open_weight_;
    return result_;
  }

 private:
  void change(FireRecord& r, const SprayChange& c) {
    if (r.changes < 0) {
      r.changes = static_cast<int>(changes_.size());
      changes_.emplace_back();
    }
    changes_[r.changes].push_back(c);
  }
  // A route names a few fires: a scan finds one. A long one (a file may hold millions of items)
  // gets an index, so that a route costs linear time whatever its length.
  static constexpr std::size_t kScanRecords = 32;
  FireRecord* find(int fire) {
    if (records_.size() <= kScanRecords) {
      for (FireRecord& r : records_)
        if (r.fire == fire) return &r;
      return nullptr;
    }
    if (index_.empty())
      for (std::size_t k = 0; k < records_.size(); ++k) index_[records_[k].fire] = k;
    const auto it = index_.find(fire);
    return it == index_.end() ? nullptr : &records_[it->second];
  }
  // A fire named for the first time: not out (yet), so counted among the open ones.
  FireRecord& add_record(int fire) {
    const std::int64_t weight = s_->weight(fire);
    named_weight_ += weight;
    ++open_;
    open_weight_ += weight;
    records_.push_back({fire});
    if (!index_.empty()) index_[fire] = records_.size() - 1;
    return records_.back();
  }
  // The levels at time t from the UAV's last change: its tank now, and its battery drained since
  // its sortie began (full before: on the ground). Recorded unless the same as the last point.
  void level(double t) {
    if (!track_levels_) return;
    const double battery = s_->endurance(uav_) - std::max(0.0, t - sortie_start_);
    const LevelPoint p{uav_, t, tank_, battery};
    if (levels_.empty() || !(levels_.back() == p)) levels_.push_back(p);
  }
  void close_sortie(double arrive) {
    result_.battery_excess += std::max(0.0, arrive - sortie_start_ - s_->endurance(uav_));
  }
  int nearest(bool bases_only) const {
    if (at_.kind == Place::Kind::fire)
      return bases_only ? s_->nearest_base(at_.index) : s_->nearest_point(at_.index);
    int best = -1;
    for (int k = 0; k < s_->num_points(); ++k) {
      if (bases_only && !s_->is_base(k)) continue;
      if (best < 0 || distance_to_point(k) < distance_to_point(best)) best = k;
    }
    return best;
  }

  const Scenario* s_ = nullptr;
  int uav_ = 0;
  InfeasiblePolicy policy_ = InfeasiblePolicy::skip;
  bool record_ = false;
  Place at_;
  double free_ = 0, tank_ = 0, sortie_start_ = 0;
  std::vector<FireRecord> records_;
  std::unordered_map<int, std::size_t> index_;  // fire → its record, for long routes only
  std::vector<std::vector<SprayChange>> changes_;
  RouteResult result_;
  // The weight of the fires named, and the number and weight of those not out.
  std::int64_t named_weight_ = 0, open_weight_ = 0;
  int open_ = 0;
  bool track_levels_ = false;
  bool in_the_air_at_start_ = false;  // Scenario::starts_in_the_air
  std::vector<LevelPoint> levels_;
};

}  // namespace garst::supplies_detail

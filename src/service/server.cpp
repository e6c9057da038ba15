#include "garst/service/server.hpp"

#include <chrono>
#include <condition_variable>
#include <ctime>
#include <fcntl.h>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <sstream>
#include <sys/socket.h>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

#include <httplib.h>

#include "garst/io/geojson.hpp"
#include "garst/io/json_fields.hpp"
#include "garst/io/mission_io.hpp"
#include "garst/io/qgc.hpp"
#include "garst/io/scenario_io.hpp"
#include "garst/io/timeline.hpp"
#include "garst/plot/basemap.hpp"
#include "garst/plot/html.hpp"
#include "garst/service/live_mission.hpp"
#include "garst/service/store.hpp"
#include "garst/util/error.hpp"
#include "garst/util/xml.hpp"
#include "live_resources.hpp"

namespace garst::service {

using nlohmann::json;

namespace {

std::string utc_now() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t secs = std::chrono::system_clock::to_time_t(now);
  const auto ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm tm{};
  gmtime_r(&secs, &tm);
  char text[64];
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900,
                tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, static_cast<int>(ms));
  return text;
}

// Equal-length texts compared without an early exit, so a wrong token takes as long as a right one.
bool same_secret(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (std::size_t k = 0; k < a.size(); ++k) diff |= static_cast<unsigned char>(a[k] ^ b[k]);
  return diff == 0;
}

bool token_character(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' ||
         c == '~';
}

struct Published {
  std::int64_t version = 0;
  std::string document;  // compact JSON: one line, as the stream sends it
  std::string view;      // the viewer's data of the same plan: {"version", "made_utc", "data"}
};

// The viewer's data (plot/html.hpp, garst-viewer/1) of the plan `m` has in force: the live map
// draws what the evaluator scheduled, as every other picture does.
std::string view_of(const LiveMission& m, const io::LocalProjection* map, std::int64_t version,
                    const std::string& made_utc, const std::string& tiles_url) {
  const mission::ReplanResult r = m.plan_in_force();
  plot::ViewerOptions o;
  o.projection = map;
  if (map) o.tiles_url = tiles_url;
  json data = plot::plan_view_data(r.problem.scenario, r.evaluation, o);
  return json{{"version", version}, {"made_utc", made_utc}, {"t_s", m.state().t_s}, {"data", data}}
      .dump();
}

// One mission: its state under `mutex` (events and plan adoptions, each with its database write),
// its published plan under a lock of its own that is only ever held for a pointer copy, so that
// reading the plan never waits for an event or a re-plan.
struct Slot {
  explicit Slot(LiveMission m) : mission(std::move(m)) {
    if (const auto& c = mission.options().map_centre)
      projection.emplace(io::LonLat{(*c)[0], (*c)[1]});
  }
  std::mutex mutex;
  LiveMission mission;
  std::optional<io::LocalProjection> projection;  // a GeoJSON mission's map
  const io::LocalProjection* map() const { return projection ? &*projection : nullptr; }
  bool needs_plan = false;

  std::mutex published_mutex;
  std::condition_variable published_cv;
  std::shared_ptr<const Published> published;

  std::shared_ptr<const Published> plan() {
    const std::lock_guard lock(published_mutex);
    return published;
  }
  void publish(std::shared_ptr<const Published> p) {
    {
      const std::lock_guard lock(published_mutex);
      published = std::move(p);
    }
    published_cv.notify_all();
  }
};

void reply(httplib::Response& res, int status, const json& body) {
  res.status = status;
  res.set_content(body.dump() + "\n", "application/json");
}

void reply_error(httplib::Response& res, int status, const std::string& message) {
  reply(res, status, {{"error", message}});
}

// The URL's query parameters as the JSON values they spell (numbers stay numbers), for
// parse_options. Only the URL's: cpp-httplib would add a form-encoded body's fields to params.
json query_options(const httplib::Request& req) {
  httplib::Params params;
  const std::size_t q = req.target.find('?');
  if (q != std::string::npos) httplib::detail::parse_query_text(req.target.substr(q + 1), params);
  json out = json::object();
  for (const auto& [key, value] : params) {
    if (key == "solver") {
      out[key] = value;
      continue;
    }
    try {
      out[key] = json::parse(value);
    } catch (const json::exception&) {
      out[key] = value;
    }
  }
  return out;
}

class Service {
 public:
  Service(const ServeOptions& options, const std::atomic<bool>& stop)
      : options_(options), stop_(stop), store_(options.db) {
    token_ = read_or_create_token(options.token_file.empty() ? options.db + ".token"
                                                             : options.token_file);
    recover();
  }

  void run() {
    httplib::Server server;
    server.new_task_queue = [n = options_.threads] {
      return new httplib::ThreadPool(static_cast<std::size_t>(n));
    };
    server.set_payload_max_length(options_.max_body_bytes);
    server.set_tcp_nodelay(true);  // an answer is sent at once, not held for the client's ACK
    // SO_REUSEADDR only: cpp-httplib's default adds SO_REUSEPORT, with which a second service
    // binds the same port and the two share its requests. A port in use is an error instead.
    server.set_socket_options([](socket_t sock) {
      int yes = 1;
      ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    });
    server.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
      if (req.path != "/" && !authorized(req)) {
        res.set_header("WWW-Authenticate", "Bearer");
        reply_error(res, 401, "missing or wrong bearer token (Authorization: Bearer TOKEN)");
        return httplib::Server::HandlerResponse::Handled;
      }
      // cpp-httplib reads a form-encoded body (curl -d's default) as a form and refuses one
      // over 8 KiB with an empty 413: say what to send instead, before the body is read.
      const std::string type = req.get_header_value("Content-Type");
      if (req.method == "POST" && type.rfind("application/json", 0) != 0 &&
          type.rfind("application/geo+json", 0) != 0) {
        reply_error(res, 415,
                    "send the body as JSON: Content-Type: application/json (got " +
                        (type.empty() ? std::string("none") : type) + ")");
        return httplib::Server::HandlerResponse::Handled;
      }
      return httplib::Server::HandlerResponse::Unhandled;
    });
    routes(server);
    const int port = options_.port == 0
                         ? server.bind_to_any_port(options_.host)
                         : (server.bind_to_port(options_.host, options_.port) ? options_.port : -1);
    if (port < 0)
      throw InputError("cannot listen on " + options_.host + ":" + std::to_string(options_.port) +
                       " (is the port in use?)");
    log("listening on http://" + options_.host + ":" + std::to_string(port) + " (" +
        std::to_string(slots_.size()) + " mission(s) in " + options_.db + ")");
    std::thread planner([this] { plan_forever(); });
    std::thread watcher([this, &server] {
      // Until a signal, or until the server has stopped by itself (then stopping_ is set).
      while (!stop_ && !stopping_) std::this_thread::sleep_for(std::chrono::milliseconds(50));
      stopping_ = true;
      planner_cv_.notify_all();
      for (const auto& [id, slot] : snapshot_slots()) slot->published_cv.notify_all();
      server.stop();
    });
    server.listen_after_bind();
    stopping_ = true;
    planner_cv_.notify_all();
    watcher.join();
    planner.join();
    log("stopped");
  }

 private:
  void log(const std::string& line) const {
    if (options_.log) options_.log(line);
  }

  bool authorized(const httplib::Request& req) const {
    const std::string header = req.get_header_value("Authorization");
    const std::string prefix = "Bearer ";
    return header.rfind(prefix, 0) == 0 && same_secret(header.substr(prefix.size()), token_);
  }

  // Every mission as the database has it: the latest plan's snapshot, with the events after it
  // applied again (the same events on the same state give the same mission).
  void recover() {
    for (const MissionRow& row : store_.missions()) {
      const MissionOptions o = parse_options(json::parse(row.options), row.id + " options", true);
      const std::optional<PlanRow> plan = store_.latest_plan(row.id);
      if (!plan) throw InputError(options_.db + ": mission " + row.id + " has no plan");
      auto slot = std::make_shared<Slot>(LiveMission(json::parse(plan->snapshot), o));
      LiveMission& m = slot->mission;
      const io::LocalProjection* map = slot->map();
      // The snapshot is the mission as the plan was adopted: its plan in force is the plan.
      slot->published = std::make_shared<const Published>(
          Published{plan->version, plan->document,
                    view_of(m, map, plan->version, plan->made_utc, options_.tiles_url)});
      for (const EventRow& e : store_.events(row.id, plan->adopted_seq))
        m = m.applied(event_in_plane(json::parse(e.body), map));
      slot->needs_plan = slot->mission.seq() > plan->planned_seq || plan->version == 1;
      slots_[row.id] = slot;
    }
  }

  std::map<std::string, std::shared_ptr<Slot>> snapshot_slots() {
    const std::lock_guard lock(slots_mutex_);
    return slots_;
  }

  std::shared_ptr<Slot> find(const std::string& id) {
    const std::lock_guard lock(slots_mutex_);
    const auto it = slots_.find(id);
    return it == slots_.end() ? nullptr : it->second;
  }

  // The document of a plan adopted by `m` (a copy the caller keeps only once it is stored).
  Published document(LiveMission& m, const io::LocalProjection* map, const Routes& routes,
                     bool budget_cut, std::int64_t version, std::int64_t planned_seq,
                     PlanRow& row) const {
    json doc = m.adopt(routes, budget_cut);
    row = {version, utc_now(), planned_seq, m.seq(), m.snapshot().dump(), ""};
    doc["version"] = version;
    doc["made_utc"] = row.made_utc;
    doc["planned_seq"] = planned_seq;
    doc["adopted_seq"] = m.seq();
    row.document = doc.dump();
    return {version, row.document, view_of(m, map, version, row.made_utc, options_.tiles_url)};
  }

  void create_mission(const httplib::Request& req, httplib::Response& res) {
    MissionOptions o = parse_options(query_options(req), "options");
    const json doc = io::parse_json_text(req.body, "scenario");
    ScenarioSpec spec;
    if (doc.is_object() && doc.value("type", json()) == "FeatureCollection") {
      io::GeoContext geo;
      spec = io::parse_geojson_scenario(doc, "scenario", &geo);
      if (geo.projection)
        o.map_centre = {geo.projection->centre().lon, geo.projection->centre().lat};
    } else {
      spec = io::parse_scenario(doc, "scenario");
    }
    auto slot = std::make_shared<Slot>(LiveMission(std::move(spec), o));
    LiveMission& m = slot->mission;
    const mission::ReplanResult first = plan_mission(m.planning_input(), o, 1, &stopping_);
    PlanRow row;
    const Published p = document(m, slot->map(), first.routes, first.budget_cut, 1, 0, row);
    const std::string id = store_.add_mission(utc_now(), options_to_json(o).dump(),
                                              io::scenario_to_json(m.scenario()).dump(), row);
    slot->needs_plan = true;
    slot->published = std::make_shared<const Published>(p);
    {
      const std::lock_guard lock(slots_mutex_);
      slots_[id] = slot;
    }
    planner_cv_.notify_one();
    log("mission " + id + " created: " + std::to_string(slot->mission.scenario().fires.size()) +
        " fire(s), " + std::to_string(slot->mission.scenario().uavs.size()) + " UAV(s)");
    reply(res, 201, {{"id", id}, {"plan_version", 1}});
  }

  void post_event(const std::shared_ptr<Slot>& slot, const std::string& id,
                  const httplib::Request& req, httplib::Response& res) {
    const json event = io::parse_json_text(req.body, "event");
    std::int64_t seq = 0;
    {
      const std::lock_guard lock(slot->mutex);
      LiveMission next = slot->mission.applied(event_in_plane(event, slot->map()));
      seq = next.seq();
      store_.add_event(id, {seq, utc_now(), event.dump()});  // on disk before it is acknowledged
      slot->mission = std::move(next);
      slot->needs_plan = true;
    }
    planner_cv_.notify_one();
    reply(res, 201, {{"seq", seq}});
  }

  void get_events(const std::string& id, httplib::Response& res) {
    json events = json::array();
    for (const EventRow& e : store_.events(id))
      events.push_back(
          {{"seq", e.seq}, {"received_utc", e.received_utc}, {"event", json::parse(e.body)}});
    reply(res, 200, {{"mission", id}, {"events", events}});
  }

  void get_state(const std::shared_ptr<Slot>& slot, httplib::Response& res) {
    const std::lock_guard lock(slot->mutex);
    reply(res, 200, io::state_to_json(slot->mission.scenario(), slot->mission.state()));
  }

  // The plan in force as QGroundControl missions (docs/qgc.md): one .plan and one WPL per UAV.
  static void get_qgc(const std::shared_ptr<Slot>& slot, const httplib::Request& req,
                      httplib::Response& res) {
    if (!slot->projection)
      return reply_error(res, 400,
                         "the mission has no map (it was made from a JSON scenario): "
                         "post a GeoJSON scenario to export to flight stacks");
    io::QgcOptions q;
    const json query = query_options(req);
    if (query.contains("altitude_m"))
      q.altitude_m =
          *io::Fields(query, "options", "")
               .optional_in_range("altitude_m", io::kMinQgcAltitude, io::kMaxQgcAltitude, "m");
    const std::lock_guard lock(slot->mutex);
    const LiveMission& m = slot->mission;
    const auto timelines = io::replan_timelines(m.world(), m.plan_in_force());
    json uavs = json::array();
    for (const io::QgcMission& f : io::qgc_missions(m.world(), *slot->projection, timelines, q))
      uavs.push_back({{"uav", m.scenario().uavs[f.uav].id},
                      {"stem", f.stem},
                      {"plan", json::parse(f.plan)},
                      {"wpl", f.wpl}});
    reply(res, 200, {{"t_s", m.state().t_s}, {"uavs", uavs}});
  }

  void stream(const std::shared_ptr<Slot>& slot, httplib::Response& res) {
    res.set_header("Cache-Control", "no-cache");
    res.set_chunked_content_provider(
        "text/event-stream",
        [this, slot, sent = std::int64_t{0}](std::size_t, httplib::DataSink& sink) mutable {
          std::shared_ptr<const Published> p;
          {
            std::unique_lock lock(slot->published_mutex);
            slot->published_cv.wait_for(lock, std::chrono::seconds(1), [&] {
              return stopping_.load() || slot->published->version > sent;
            });
            if (stopping_) return false;
            p = slot->published;
          }
          if (p->version <= sent) {  // a comment line: finds a reader that has gone
            static constexpr char kKeepAlive[] = ": keep-alive\n\n";
            return sink.write(kKeepAlive, sizeof kKeepAlive - 1);
          }
          sent = p->version;
          const std::string message =
              "event: plan\nid: " + std::to_string(p->version) + "\ndata: " + p->document + "\n\n";
          return sink.write(message.data(), message.size());
        });
  }

  void routes(httplib::Server& server) {
    server.Get("/", [](const httplib::Request&, httplib::Response& res) {
      res.set_content(viewer_page(), "text/html; charset=utf-8");
    });
    server.Post("/missions", [this](const httplib::Request& req, httplib::Response& res) {
      guarded(res, [&] { create_mission(req, res); });
    });
    server.Get("/missions", [this](const httplib::Request&, httplib::Response& res) {
      json list = json::array();
      for (const auto& [id, slot] : snapshot_slots())
        list.push_back({{"id", id}, {"plan_version", slot->plan()->version}});
      reply(res, 200, {{"missions", list}});
    });
    with_mission(server, "events", [this](auto& slot, auto& id, auto& req, auto& res) {
      if (req.method == "POST")
        post_event(slot, id, req, res);
      else
        get_events(id, res);
    });
    with_mission(server, "plan", [](auto& slot, auto&, auto&, auto& res) {
      res.set_content(slot->plan()->document + "\n", "application/json");
    });
    with_mission(server, "state",
                 [this](auto& slot, auto&, auto&, auto& res) { get_state(slot, res); });
    with_mission(server, "view", [](auto& slot, auto&, auto&, auto& res) {
      res.set_content(slot->plan()->view + "\n", "application/json");
    });
    with_mission(server, "basemap", [](auto& slot, auto&, auto&, auto& res) {
      // The offline basemap around the mission (plot/basemap.hpp), null for one without a map.
      json basemap = nullptr;
      if (slot->projection)
        basemap = plot::read_basemap(plot::basemap_dir(),
                                     plot::viewer_box(json::parse(slot->plan()->view).at("data")));
      reply(res, 200, basemap);
    });
    with_mission(server, "qgc",
                 [](auto& slot, auto&, auto& req, auto& res) { get_qgc(slot, req, res); });
    with_mission(server, "stream",
                 [this](auto& slot, auto&, auto&, auto& res) { stream(slot, res); });
  }

  template <class Handler>
  void with_mission(httplib::Server& server, const std::string& leaf, Handler handler) {
    const std::string pattern = "/missions/([^/]+)/" + leaf;
    auto h = [this, handler](const httplib::Request& req, httplib::Response& res) {
      guarded(res, [&] {
        const std::string id = req.matches[1];
        const std::shared_ptr<Slot> slot = find(id);
        if (!slot) return reply_error(res, 404, "no mission " + id);
        handler(slot, id, req, res);
      });
    };
    server.Get(pattern, h);
    if (leaf == "events") server.Post(pattern, h);
  }

  // Bad input is the client's (400, the CLI's one line); anything else is ours (500).
  template <class Body>
  static void guarded(httplib::Response& res, Body body) {
    try {
      body();
    } catch (const InputError& e) {
      reply_error(res, 400, e.what());
    } catch (const std::exception& e) {
      reply_error(res, 500, std::string("internal error: ") + e.what());
    }
  }

  static const std::string& viewer_page();

  // The planner: one mission at a time, each re-planned from a copy of its state while events
  // go on; the plan is adopted (with the fires reported meanwhile inserted), stored, and only
  // then published.
  void plan_forever() {
    std::string last;
    while (!stopping_) {
      const auto [id, slot] = next_to_plan(last);
      if (!slot) continue;
      last = id;
      PlanningInput input;
      std::int64_t version = 0;
      MissionOptions o;
      {
        const std::lock_guard lock(slot->mutex);
        if (!slot->needs_plan) continue;
        slot->needs_plan = false;
        input = slot->mission.planning_input();
        version = slot->plan()->version + 1;
        o = slot->mission.options();
      }
      try {
        const mission::ReplanResult r = plan_mission(input, o, version, &stopping_);
        if (stopping_) break;  // cut short by the stop: not a plan to keep
        const std::lock_guard lock(slot->mutex);
        LiveMission next = slot->mission;
        PlanRow row;
        Published p = document(next, slot->map(), r.routes, r.budget_cut, version, input.seq, row);
        store_.add_plan(id, row);
        slot->mission = std::move(next);
        slot->publish(std::make_shared<const Published>(std::move(p)));
      } catch (const std::exception& e) {
        log("mission " + id + ": plan " + std::to_string(version) + " failed: " + e.what());
      }
    }
  }

  // The next mission after `last` (in id order, round the list) that has events its plan has
  // not seen; waits up to 200 ms for one.
  std::pair<std::string, std::shared_ptr<Slot>> next_to_plan(const std::string& last) {
    std::unique_lock lock(planner_mutex_);
    planner_cv_.wait_for(lock, std::chrono::milliseconds(200));
    const auto slots = snapshot_slots();
    std::pair<std::string, std::shared_ptr<Slot>> first{}, after{};
    for (const auto& [id, slot] : slots) {
      {
        const std::lock_guard l(slot->mutex);
        if (!slot->needs_plan) continue;
      }
      if (!first.second) first = {id, slot};
      if (id > last && !after.second) after = {id, slot};
    }
    return after.second ? after : first;
  }

  ServeOptions options_;
  const std::atomic<bool>& stop_;
  std::atomic<bool> stopping_{false};
  Store store_;
  std::string token_;
  std::mutex slots_mutex_;
  std::map<std::string, std::shared_ptr<Slot>> slots_;
  std::mutex planner_mutex_;
  std::condition_variable planner_cv_;
};

// The live map: the viewer's page with no mission drawn yet and the live script, which loads the
// mission named in the address's fragment. Without Leaflet the page says what to install.
std::string live_page() {
  plot::LeafletAssets leaflet;
  try {
    leaflet = plot::read_leaflet(plot::leaflet_dir());
  } catch (const InputError& e) {
    return "<!doctype html><html><head><meta charset=\"utf-8\"><title>garst serve</title></head>"
           "<body><p>The live map needs Leaflet: " +
           xml_escape(e.what()) + "</p></body></html>\n";
  }
  ScenarioSpec nothing;  // one UAV and no fire: an empty map until the mission's view arrives
  nothing.uavs.push_back({0, 0, {}, {}});
  const Scenario empty(nothing);
  json data = plot::plan_view_data(empty, evaluate(empty, Routes(1)), {});
  std::string page = plot::viewer_html(data, leaflet);
  const std::string script = "<script>" + std::string(plot::resources::kLiveJs) + "</script>\n";
  page.insert(page.rfind("</body>"), script);
  return page;
}

const std::string& Service::viewer_page() {
  static const std::string page = live_page();
  return page;
}

}  // namespace

std::string read_or_create_token(const std::string& path) {
  std::ifstream in(path);
  if (in) {
    std::string token;
    std::getline(in, token);
    while (!token.empty() && std::isspace(static_cast<unsigned char>(token.back())))
      token.pop_back();
    if (token.size() < 16 || !std::all_of(token.begin(), token.end(), token_character))
      throw InputError(path +
                       ": must hold a token of at least 16 characters from A-Z a-z 0-9 - _ . ~");
    return token;
  }
  std::random_device device;  // the operating system's entropy, not the planners' seeded generator
  std::ostringstream hex;
  for (int k = 0; k < 8; ++k) {
    char word[9];
    std::snprintf(word, sizeof word, "%08x", static_cast<unsigned>(device()));
    hex << word;
  }
  std::string token = hex.str();
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) throw InputError(path + ": cannot create the token file");
  const std::string line = token + "\n";
  const bool written = ::write(fd, line.data(), line.size()) == static_cast<ssize_t>(line.size());
  ::close(fd);
  if (!written) throw InputError(path + ": cannot write the token file");
  return token;
}

void serve(const ServeOptions& options, const std::atomic<bool>& stop) {
  Service(options, stop).run();
}

}  // namespace garst::service

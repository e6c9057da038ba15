#include "garst/io/firms_options.hpp"

#include <optional>
#include <vector>

#include "garst/util/error.hpp"
#include "garst/util/text.hpp"

namespace garst::io {

namespace {

std::optional<int> two_digits(std::string_view text) {
  if (text.size() != 2 || text[0] < '0' || text[0] > '9' || text[1] < '0' || text[1] > '9')
    return std::nullopt;
  return (text[0] - '0') * 10 + (text[1] - '0');
}

// `count` comma-separated numbers (spaces around them allowed), else InputError.
std::vector<double> numbers_list(const std::string& text, const std::string& option,
                                 std::size_t count, const char* form) {
  std::vector<double> out;
  std::size_t begin = 0;
  bool ok = true;
  while (ok) {
    const std::size_t comma = text.find(',', begin);
    std::string_view part(text);
    part = part.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    while (!part.empty() && part.front() == ' ') part.remove_prefix(1);
    while (!part.empty() && part.back() == ' ') part.remove_suffix(1);
    const auto v = finite_number(part);
    ok = v.has_value();
    if (ok) out.push_back(*v);
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  if (!ok || out.size() != count)
    throw InputError(option + " must be " + form + " (got " + in_quotes(text) + ")");
  return out;
}

void check_lonlat(double lon, double lat, const std::string& option, const std::string& text) {
  if (lon < -180 || lon > 180 || lat < -90 || lat > 90)
    throw InputError(option +
                     " needs a longitude in [-180, 180] and a latitude in [-90, 90] (got " +
                     in_quotes(text) + ")");
}

}  // namespace

BBox parse_bbox(const std::string& text, const std::string& option) {
  const auto v = numbers_list(text, option, 4, "W,S,E,N in degrees");
  BBox b{v[0], v[1], v[2], v[3]};
  check_lonlat(b.west, b.south, option, text);
  check_lonlat(b.east, b.north, option, text);
  // A box across the antimeridian (W > E) is not supported: give two imports instead.
  if (b.west > b.east || b.south > b.north)
    throw InputError(option + " must have W <= E and S <= N (got " + in_quotes(text) + ")");
  return b;
}

LonLat parse_lonlat(const std::string& text, const std::string& option) {
  const auto v = numbers_list(text, option, 2, "LON,LAT in degrees");
  check_lonlat(v[0], v[1], option, text);
  return {v[0], v[1]};
}

FirmsTime parse_firms_time(const std::string& text, const std::string& option) {
  std::string_view t = text;
  if (!t.empty() && (t.back() == 'Z' || t.back() == 'z')) t.remove_suffix(1);
  const auto date = parse_firms_date(t.substr(0, std::min<std::size_t>(t.size(), 10)));
  std::optional<int> hhmm = 0;
  if (t.size() != 10) {
    hhmm.reset();
    if (t.size() == 16 && (t[10] == 'T' || t[10] == ' ') && t[13] == ':') {
      const auto h = two_digits(t.substr(11, 2)), m = two_digits(t.substr(14, 2));
      if (h && m && *h < 24 && *m < 60) hhmm = *h * 100 + *m;
    }
  }
  if (!date || !hhmm)
    throw InputError(option + " must be a UTC time YYYY-MM-DD or YYYY-MM-DDThh:mm (got " +
                     in_quotes(text) + ")");
  return *date * 10000 + *hhmm;
}

RadiusRule parse_radius_rule(const std::string& text, const std::string& option) {
  if (text == "frp") return {};
  if (text.rfind("fixed:", 0) == 0) {
    const auto r = finite_number(std::string_view(text).substr(6));
    if (r && *r >= 1e-3 && *r <= 1e5) return {false, *r};
  }
  throw InputError(option + " must be frp or fixed:R with R in [0.001, 1e5] metres (got " +
                   in_quotes(text) + ")");
}

}  // namespace garst::io

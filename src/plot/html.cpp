// The viewer page put together: the template built into garst from src/plot/html/ (see
// cmake/embed_text.cmake), Leaflet read from the system, and the data.
#include "garst/plot/html.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "garst/util/error.hpp"
#include "viewer_resources.hpp"  // generated: kViewerHtml, kViewerJs, kViewerCss

namespace garst::plot {

namespace {

std::string read_asset(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  if (in) text << in.rdbuf();
  if (!in || text.str().empty())
    throw InputError("plot --view html needs Leaflet: cannot read " + one_line(path) +
                     " (install the Debian package libjs-leaflet, or point GARST_LEAFLET_DIR at "
                     "a folder with leaflet.js and leaflet.css)");
  return text.str();
}

// Text inside <script>: no "</" may end the element early. "<\/" is the same string to JSON and
// to JavaScript string literals, and no other place in JSON or Leaflet has "</".
std::string script_safe(std::string text) {
  for (std::size_t at = text.find("</"); at != std::string::npos; at = text.find("</", at + 3))
    text.replace(at, 2, "<\\/");
  return text;
}

void replace_once(std::string& page, const std::string& marker, const std::string& with) {
  const std::size_t at = page.find(marker);
  if (at == std::string::npos) throw std::logic_error("viewer template has no " + marker);
  page.replace(at, marker.size(), with);
}

}  // namespace

std::string leaflet_dir() {
  const char* dir = std::getenv("GARST_LEAFLET_DIR");
  return dir && *dir ? std::string(dir) : std::string(kLeafletDir);
}

LeafletAssets read_leaflet(const std::string& dir) {
  return {read_asset(dir + "/leaflet.js"), read_asset(dir + "/leaflet.css")};
}

std::string viewer_html(const nlohmann::json& data, const LeafletAssets& leaflet,
                        const nlohmann::json& basemap) {
  std::string page(resources::kViewerHtml);
  // Markers are replaced in the order they appear, each inserted text after the marker that
  // follows it, so nothing inserted is searched again.
  replace_once(page, "/*GARST_LEAFLET_CSS*/", leaflet.css);
  replace_once(page, "/*GARST_VIEWER_CSS*/", std::string(resources::kViewerCss));
  replace_once(page, "/*GARST_DATA*/", script_safe(data.dump(-1, ' ', true)));
  replace_once(page, "/*GARST_BASEMAP*/", script_safe(basemap.dump(-1, ' ', true)));
  replace_once(page, "/*GARST_LEAFLET_JS*/", script_safe(leaflet.js));
  replace_once(page, "/*GARST_VIEWER_JS*/", script_safe(std::string(resources::kViewerJs)));
  return page;
}

}  // namespace garst::plot

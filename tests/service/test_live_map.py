#!/usr/bin/python3
"""The live map of `garst serve` in headless Chromium (docs/service.md#the-live-map): the page at
/ follows a mission named in its fragment, redrawing when the plan stream announces a plan, and
fetches nothing from outside (the browser runs with the network off). Every wait is bounded.

usage: test_live_map.py GARST SOURCE_DIR WORK_DIR
Exit 0 on success, 1 on a failure, 77 (ctest's skip) without chromium, chromedriver or Leaflet.
"""
import importlib.util
import json
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def module(name, path):
    spec = importlib.util.spec_from_file_location(name, path)
    m = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(m)
    return m


def wait_for(browser, script, what, seconds=30):
    deadline = time.time() + seconds
    while time.time() < deadline:
        value = browser.js(script)
        if value:
            return value
        time.sleep(0.2)
    raise AssertionError("timed out waiting for " + what)


def main():
    if not shutil.which("chromedriver") or not shutil.which("chromium"):
        print("SKIP: chromium and chromium-driver are needed")
        return 77
    if not os.path.exists("/usr/share/javascript/leaflet/leaflet.js"):
        print("SKIP: Leaflet is needed (Debian package libjs-leaflet)")
        return 77
    service_test = module("service_test", os.path.join(HERE, "test_service.py"))
    viewer_test = module("viewer_test", os.path.join(HERE, "..", "plot", "viewer_browser_test.py"))
    garst, source, work = (os.path.abspath(a) for a in sys.argv[1:4])
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    os.environ["VIEWER_PROFILE"] = os.path.join(work, "profile")
    tiles = "http://127.0.0.1:9/{z}/{x}/{y}.png"  # a local tile server that is not there
    service = service_test.Service(os.path.join(work, "live.db"), extra=["--tiles", tiles])
    browser = viewer_test.Browser(shutil.which("chromedriver"), loopback=True)
    try:
        status, page = service.request("GET", "/", token=None)
        assert status == 200, status
        assert "garstViewer" in page and "live-status" in page, "GET / is not the live map"
        status, answer = service.json(
            "POST", "/missions?replan_time_limit_s=0.3",
            open(os.path.join(source, "data", "paper-n15.json")).read())
        assert status == 201, answer
        mission = answer["id"]
        browser.open(f"{service.url}/#mission={mission}&token={service.token}")
        wait_for(browser, "const s = document.getElementById('live-status');"
                          "return s && Number(s.dataset.version) >= 1;", "the first plan")
        fires = browser.js("return window.garstViewer.data.fires.map(f => f.id);")
        assert len(fires) == 15, f"the page draws {len(fires)} fires, the mission has 15"

        # A fire reported now: the page redraws with it once a plan has seen it.
        status, answer = service.json("POST", f"/missions/{mission}/events", json.dumps(
            {"type": "fires_reported", "t_s": 30,
             "fires": [{"id": "live-1", "x": 480, "y": 520, "radius": 4}]}))
        assert status == 201, answer
        wait_for(browser, "return window.garstViewer.data.fires.some(f => f.id === 'live-1');",
                 "the reported fire on the map")
        shown = browser.js("return Number(document.getElementById('live-status').dataset.version);")
        _, plan = service.json("GET", f"/missions/{mission}/plan")
        assert shown <= plan["version"], (shown, plan["version"])
        fetched = browser.js("return performance.getEntriesByType('resource').map(e => e.name);")
        outside = [u for u in fetched if not u.startswith(service.url + "/")]
        assert not outside and fetched, f"the page fetched {outside or 'nothing'}"
        table = browser.js("return document.body.innerText;")
        assert "live-1" in table, "the reported fire is not in the page's text"
        served = {f for route in plan["route_fire_ids"] for f in route}
        drawn = set(browser.js("return window.garstViewer.data.fires.map(f => f.id);"))
        assert served <= drawn, f"fires the plan serves are not drawn: {served - drawn}"

        # A NorCal mission from a GeoJSON scenario: on its offline basemap, with its towns.
        geo = os.path.join(work, "norcal.geojson")
        subprocess.run([garst, "import-firms",
                        os.path.join(source, "data", "firms", "modis_usa_2020-09-30.csv"),
                        "--bbox=-123,38,-122,39", "--uav=-122.435,38.578", "--static", "-o", geo],
                       check=True, capture_output=True)
        status, answer = service.json("POST", "/missions?replan_time_limit_s=0.3", open(geo).read())
        assert status == 201, answer
        _, basemap = service.json("GET", f"/missions/{answer['id']}/basemap")
        _, view = service.json("GET", f"/missions/{answer['id']}/view")
        assert view["data"]["tiles_url"] == tiles, f"the map mission's view has tiles {view['data'].get('tiles_url')}"
        _, metric = service.json("GET", f"/missions/{mission}/view")
        assert metric["data"]["tiles_url"] is None, "a mission without a map got tiles"
        browser.open(f"{service.url}/#mission={answer['id']}&token={service.token}")
        wait_for(browser, "const s = document.getElementById('live-status');"
                          "return s && Number(s.dataset.version) >= 1;", "the NorCal plan")
        if basemap and basemap.get("status") == "ok":
            want = {t[2] for t in basemap["towns"]}
            assert "Santa Rosa" in want, "the NorCal basemap lacks Santa Rosa"
            drawn = wait_for(browser, "const b = window.garstViewer.basemap;"
                                      "return b && b.towns && b.towns.map(t => t[2]);",
                             "the towns of the NorCal basemap")
            assert set(drawn) == want, f"the page drew towns {sorted(drawn)[:5]}..., not {sorted(want)[:5]}..."
        else:
            assert os.environ.get("CI") != "true", f"no basemap data in CI: {basemap}"
            print("note: no basemap data installed; the towns check is skipped", file=sys.stderr)

        # --tiles: the map mission's page asks the tile server for tiles (there is none: refused).
        wait_for(browser, "return performance.getEntriesByType('resource')"
                          ".some(e => e.name.startsWith('http://127.0.0.1:9/'));",
                 "a tile request to the --tiles server")

        # A wrong token: the page says so instead of drawing.
        browser.open(f"{service.url}/#mission={mission}&token=wrong")
        text = wait_for(browser, "const s = document.getElementById('live-status');"
                                 "return s && /401/.test(s.textContent) && s.textContent;",
                        "the page to report the refused token")
        assert "401" in text
        severe = [e for e in browser.logs() if e.get("level") == "SEVERE"
                  and "401" not in e.get("message", "") and "127.0.0.1:9/" not in e.get("message", "")]
        assert not severe, f"browser errors: {severe}"
    finally:
        browser.quit()
        service.stop()
    print("live map: all checks passed")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except AssertionError as e:
        print("FAIL:", e, file=sys.stderr)
        sys.exit(1)

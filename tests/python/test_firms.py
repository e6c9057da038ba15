"""import_firms from Python makes the scenario `garst import-firms` makes from the same FIRMS file
and options (the same reader, option parsers and builder): byte for byte the same .geojson."""

import datetime
import json
import math

import pytest

import garst

BASES = [(-122.435, 38.578), (-122.579, 38.579), (-122.470, 38.505)]


@pytest.fixture(scope="module")
def csv(data):
    return data / "firms" / "modis_usa_2020-09-30.csv"


def cli_import(cli, tmp_path, csv, *flags):
    out = tmp_path / "cli.geojson"
    args = ["import-firms", csv, "-o", out, *flags]
    for lon, lat in BASES:
        args.append(f"--uav={lon},{lat}")
    cli(*args)
    return out


def test_the_bundled_example(cli, tmp_path, csv, data):
    out = cli_import(cli, tmp_path, csv, "--bbox=-123,38,-122,39", "--static")
    mine = tmp_path / "py.geojson"
    s = garst.import_firms(csv, uavs=BASES, bbox=(-123, 38, -122, 39), static=True,
                           output=str(mine))
    assert mine.read_bytes() == out.read_bytes()
    assert s.to_dict() == garst.load(str(out)).to_dict()
    # The example scenario of data/ was made with these options (docs/geo.md): 164 fires.
    assert s.num_fires == 164 and s.num_uavs == 3
    assert s.to_dict() == garst.load(str(data / "firms-norcal-2020-09-30.geojson")).to_dict()


def test_times_clusters_and_radius(cli, tmp_path, csv):
    out = cli_import(cli, tmp_path, csv, "--bbox=-123,38,-122,39", "--since", "2020-09-30T10:00",
                     "--t0", "2020-09-30T09:00", "--cluster-distance", "800",
                     "--radius-from", "fixed:12.5")
    s = garst.import_firms(str(csv), uavs=[f"{lon},{lat}" for lon, lat in BASES],
                           bbox="-123,38,-122,39", since=datetime.datetime(2020, 9, 30, 10, 0),
                           t0="2020-09-30T09:00", cluster_distance=800, radius_from=12.5)
    assert s.to_dict() == garst.load(str(out)).to_dict()
    # Every fire appears after t0 (09:00) and at or after --since (10:00 = 3600 s).
    assert min(f.appears_s for f in s.fires) >= 3600
    # A fire's area is the sum of its detections' (docs/geo.md), each a disc of 12.5 m: a whole
    # multiple of it, and the 800 m clusters merge some.
    disc = math.pi * 12.5 ** 2
    counts = [f.initial_area / disc for f in s.fires]
    assert all(c >= 1 and abs(c - round(c)) < 1e-9 for c in counts)
    assert max(counts) >= 2


@pytest.mark.parametrize("kwargs, flag, flags", [
    ({"bbox": (-122, 38, -123, 39)}, "--bbox", ["--bbox=-122.0,38.0,-123.0,39.0"]),
    ({"since": "30/09/2020"}, "--since", ["--since", "30/09/2020"]),
    ({"radius_from": "brightness"}, "--radius-from", ["--radius-from", "brightness"]),
])
def test_same_messages_as_cli(cli, tmp_path, csv, kwargs, flag, flags):
    done = cli("import-firms", csv, "--uav=-122.4,38.5", "-o", tmp_path / "x.geojson", *flags,
               check=False)
    assert done.returncode == 2
    from_cli = done.stderr.strip().splitlines()[-1][len("error: "):]
    with pytest.raises(garst.InputError) as caught:
        garst.import_firms(csv, uavs=[(-122.4, 38.5)], **kwargs)
    python_name = flag[2:].replace("-", "_")
    assert str(caught.value) == from_cli.replace(flag, python_name)


def test_needs_a_base(csv):
    with pytest.raises(garst.InputError, match="at least one UAV base"):
        garst.import_firms(csv, uavs=[])


def test_a_bad_file_names_line_and_column(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("latitude,longitude,acq_date,acq_time\n38.5,-122.4,2020-13-01,0405\n")
    with pytest.raises(garst.InputError, match=r"bad\.csv:2:"):
        garst.import_firms(bad, uavs=[(-122.4, 38.5)])


def test_the_days_wind_as_the_cli_gives_it(cli, tmp_path, csv):
    out = cli_import(cli, tmp_path, csv, "--bbox=-123,38,-122,39", "--static",
                     "--wind-speed", "6", "--wind-from", "315")
    mine = tmp_path / "py.geojson"
    s = garst.import_firms(csv, uavs=BASES, bbox=(-123, 38, -122, 39), static=True,
                           wind_speed=6, wind_from=315, output=str(mine))
    assert mine.read_bytes() == out.read_bytes()
    assert all(f.wind_speed == 6 and f.wind_from_deg == 315 for f in s.fires)
    with pytest.raises(garst.InputError, match="wind_speed"):
        garst.import_firms(csv, uavs=BASES, wind_speed=-1)

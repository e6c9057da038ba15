"""The command line the side-by-side benches share (bench/crews.py, bench/priorities.py): which
garst binary, how many instances, how many solves at once, and where the files go; and the
generator's scenarios they start from."""
import argparse
import concurrent.futures
import os
import json
import subprocess
import tempfile

SOURCE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


def side_by_side(prefix, sections=()):
    """(args, work folder, thread pool of args.jobs) from --garst, --runs, --jobs, --work, and,
    when the bench has `sections`, --only SECTION (repeatable; default: every section)."""
    parser = argparse.ArgumentParser()
    if sections:
        parser.add_argument("--only", action="append", choices=sections)
    parser.add_argument("--garst", default=os.path.join(SOURCE, "build", "garst"))
    parser.add_argument("--runs", type=int, default=100)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--work", default=None)
    args = parser.parse_args()
    if sections and not args.only:
        args.only = list(sections)
    work = args.work or tempfile.mkdtemp(prefix=prefix)
    os.makedirs(work, exist_ok=True)
    return args, work, concurrent.futures.ThreadPoolExecutor(args.jobs)


def generated(garst, n, m, k, path):
    """The scenario `garst generate --fires n --uavs m --seed k` writes to `path`, as a dict."""
    subprocess.run([garst, "generate", "--fires", str(n), "--uavs", str(m), "--seed", str(k), "-o",
                    path], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(path) as f:
        return json.load(f)

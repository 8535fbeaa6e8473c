"""``marco-asp serve`` without a browser: Flask's test client against the page.

The demo map is drawn in maps/demo.yaml; the extra map of ``--maps`` is drawn below.
One application serves the whole module (its followers keep their groundings), except
where a test needs other folders or limits.
"""

from __future__ import annotations

import html
import json
import re
import socket
import subprocess
import sys
from pathlib import Path
from urllib.parse import parse_qs, parse_qsl, urlencode, urlsplit

import pytest

from marco_asp.errors import MarcoError
from marco_asp.io import limits
from marco_asp.web.server import create_app
from marco_asp.web.state import PageState, Setting, parse_state

REPO_ROOT = Path(__file__).resolve().parents[1]
TEXT = "Go down the blue hall to the lamp and turn left."

# -- TEE: the map of the --maps folder -------------------------------------------
#
#        x=0          x=1          x=2
# y=0    1 ---------- o ---------- 2
#           wood      |   wood  (chair)
#                     | grass
# y=1                 3
#
# positions 1 (0,0), 2 (2,0), 3 (1,1); a chair at 2.
TEE_YAML = """name: Tee
places:
  - {at: [0, 0], position: 1}
  - {at: [1, 0]}
  - {at: [2, 0], object: chair, position: 2}
  - {at: [1, 1], position: 3}
segments:
  - {from: [0, 0], to: [1, 0], floor: wood}
  - {from: [1, 0], to: [2, 0], floor: wood}
  - {from: [1, 0], to: [1, 1], floor: grass}
"""


@pytest.fixture(scope="module")
def folders(tmp_path_factory):
    root = tmp_path_factory.mktemp("web")
    maps = root / "maps"
    maps.mkdir()
    (maps / "tee.yaml").write_text(TEE_YAML, encoding="utf-8")
    (maps / "broken.yaml").write_text("places: [", encoding="utf-8")
    # a valid map beside the folder: no map name may reach it
    (root / "secret.yaml").write_text(TEE_YAML.replace("Tee", "Secret"), encoding="utf-8")
    return root


@pytest.fixture(scope="module")
def client(folders):
    app = create_app(maps_dir=folders / "maps")
    app.testing = True
    return app.test_client()


def get(client, **params):
    """(status, page text) of GET / with ``params`` (a list value repeats the key)."""
    pairs = [(k, v) for k, vs in params.items() for v in (vs if isinstance(vs, list) else [vs])]
    resp = client.get("/?" + urlencode(pairs))
    return resp.status_code, resp.get_data(as_text=True)


def errors(page: str) -> list[str]:
    return [
        html.unescape(re.sub(r"<[^>]+>", "", e)).strip()
        for e in re.findall(r'<p class="error">(.*?)</p>', page, flags=re.DOTALL)
    ]


def route_points(page: str, side: str = "a") -> list[str]:
    """The points of the drawn route of one side's result."""
    part = page.split(f'id="result-{side}"', 1)[1]
    return re.search(r'<polyline class="route" points="([^"]+)"', part).group(1).split()


def final(page: str, side: str = "a") -> str:
    return re.search(rf'id="result-{side}"[^>]*data-final="([^"]+)"', page).group(1)


# -- following ----------------------------------------------------------------------


def test_the_page_without_a_text_draws_the_map_to_pick_a_start(client):
    status, page = get(client)
    assert status == 200
    assert "<svg" in page and 'data-place="7,0"' in page  # every place can be clicked
    assert 'name="text"' in page and 'name="without"' in page
    assert "<?xml" not in page  # the SVG is inline
    assert 'class="start"' not in page  # no start chosen yet
    status, page = get(client, start="1")
    assert status == 200 and 'class="start"' in page


def test_a_route_is_rendered_into_the_page(client):
    status, page = get(client, map="demo", start="1", heading="0", text=TEXT)
    assert status == 200, errors(page)
    assert final(page) == "3,0,180"
    assert "ends at (3, 0, 180)" in page  # the SVG's title says where the route ends
    svg = page.split('id="result-a"', 1)[1].split("</svg>", 1)[0]
    assert "(3, 0, 180)" in svg
    # the implicit turn at the start is tagged in the SVG with the module that inferred it
    assert 'data-kind="implicit" data-module="implicit_turn"' in svg
    # the plan text, the facts and the timing are on the page
    assert "[implicit_turn] (7, 0, 0) -&gt; (7, 0, 270)" in page
    assert "step(s(1,1,1),travel)." in page
    assert re.search(r"Timing: \d+ ms", page)
    # five places walked, the turn at the lamp adds no point
    assert len(route_points(page)) == 5


def test_switching_a_module_off_changes_the_route(client):
    _, full = get(client, start="1", heading="0", text=TEXT)
    status, off = get(client, start="1", heading="0", text=TEXT, without="infer_turn")
    assert status == 200
    assert route_points(off) != route_points(full)
    assert final(off) == "7,0,270"  # no implicit turn: the travel is skipped
    assert "skipped" in off and "full without infer_turn" in off
    assert "implicit_turn" not in off.split('id="result-a"', 1)[1].split("<h3>Plan", 1)[0]


def test_an_implicit_walk_is_drawn_along_the_legs_it_walked(client):
    # from position 1 facing west, the lamp is four places ahead: an implicit travel
    _, page = get(
        client, start="1", heading="270", text="Turn left at the lamp. Go to the end of the hall."
    )
    svg = page.split('id="result-a"', 1)[1].split("</svg>", 1)[0]
    leg = re.search(
        r'<g class="mark" data-kind="implicit" data-module="implicit_travel">'
        r'<title>[^<]*</title><polyline class="mark-leg" points="([^"]+)"',
        svg,
    )
    assert leg, "no halo for the implicit travel"
    dots = {
        (cx, cy): place
        for cx, cy, place in re.findall(
            r'<circle cx="([\d.]+)" cy="([\d.]+)"[^>]*data-place="([^"]+)"', svg
        )
    }
    walked = [dots[tuple(p.split(","))] for p in leg.group(1).split()]
    assert walked == ["7,0", "6,0", "5,0", "4,0", "3,0"]
    assert "sentence 1, step 1: implicit_travel inferred (7, 0, 270) -&gt; (3, 0, 270)" in page


def test_a_variant_switches_modules_off(client):
    _, page = get(client, start="1", heading="0", text=TEXT, variant="no_implicit_turn")
    assert final(page) == "7,0,270"


def test_the_heading_unknown_search_matches_follow_on_the_command_line(client):
    status, page = get(client, start="1", heading="unknown", text=TEXT, without="infer_turn")
    assert status == 200
    cli = subprocess.run(
        [
            sys.executable,
            "-m",
            "marco_asp",
            "follow",
            "--map",
            "demo",
            "--start",
            "1",
            "--without",
            "infer_turn",
            "--json",
            "-",
            TEXT,
        ],
        check=False,
        capture_output=True,
        text=True,
        cwd=REPO_ROOT,
        env={
            "PYTHONPATH": str(REPO_ROOT),
            "PATH": "/usr/bin:/bin",
            "MARCO_ASP_CACHE": "off",
            "MARCO_ASP_MALLOC": "system",
        },
    )
    record = json.loads(cli.stdout)
    assert final(page) == ",".join(map(str, record["outcome"]["final"]))
    assert f"start heading {record['start']['chosen_heading']} (unknown" in page
    # the four headings were tried, and the table says which one was kept
    assert page.count('<tr class="chosen">') == 1
    assert all(f"<td>{h}</td>" in page for h in (0, 90, 180, 270))


def test_two_settings_side_by_side(client):
    status, page = get(
        client, start="1", heading="0", text=TEXT, compare="1", b_without="infer_turn"
    )
    assert status == 200
    assert final(page, "a") == "3,0,180" and final(page, "b") == "7,0,270"
    assert "The two settings walk different routes." in page
    _, same = get(client, start="1", heading="0", text=TEXT, compare="1", b_without="explore")
    assert "Both settings walk the same route." in same


def test_the_link_on_the_page_reproduces_the_state_and_the_route(client):
    _, page = get(
        client,
        start="1",
        heading="90",
        text=TEXT,
        without=["find", "explore"],
        compare="1",
        b_variant="explicit_only",
        b_mode="stepwise",
    )
    link = re.search(r'<a id="link" href="([^"]+)"', page).group(1).replace("&amp;", "&")
    query = parse_qs(urlsplit(link).query)
    assert query["without"] == ["find", "explore"] and query["b_mode"] == ["stepwise"]
    again = client.get(link).get_data(as_text=True)
    for side in "ab":
        assert route_points(again, side) == route_points(page, side)
        assert final(again, side) == final(page, side)


def test_state_round_trips_through_its_query():
    from werkzeug.datastructures import MultiDict

    state = PageState(
        map="tee",
        start="1",
        heading=270,
        text="turn left & go",
        a=Setting("full", ("find", "explore"), "stepwise"),
        compare=True,
        b=Setting("explicit_only"),
    )
    assert parse_state(MultiDict(parse_qsl(state.query()))) == state
    assert parse_state(MultiDict()) == PageState()


def test_a_map_of_the_maps_folder(client):
    status, page = get(client, map="tee", start="1", heading="90", text="Walk to the chair.")
    assert status == 200, errors(page)
    assert final(page) == "2,0,90"
    assert '<option value="tee"' in page and '<option value="demo"' in page


def test_nothing_to_follow_and_no_route_are_results_not_errors(client):
    status, page = get(client, start="1", heading="0", text="hello there")
    assert status == 200
    assert "nothing to follow: no sentence of the text gives a step to carry out" in page


# -- bad requests: a clear message, status 400, and the server goes on --------------


@pytest.mark.parametrize(
    "params, words",
    [
        ({"map": "atlantis"}, "no map named 'atlantis'"),
        ({"map": "../secret"}, "is not a map name"),
        ({"map": "../../../../etc/passwd"}, "is not a map name"),
        ({"map": "/etc/passwd"}, "is not a map name"),
        ({"map": "tee.yaml"}, "is not a map name"),
        ({"map": "broken"}, "broken.yaml"),
        ({"start": "99", "text": TEXT}, "no named position 99"),
        ({"start": "40,40", "text": TEXT}, "no place at 40,40"),
        ({"start": "x" * 500, "text": TEXT}, "neither a named position nor a place"),
        ({"text": TEXT}, "choose a start"),
        ({"heading": "45"}, "heading '45' is not one of 0, 90, 180, 270"),
        ({"variant": "fastest"}, "unknown variant 'fastest'"),
        ({"without": "implicit_turn"}, "implicit_turn: no such module"),
        ({"compare": "1", "b_without": "nope"}, "setting B: --without nope: no such module"),
        ({"mode": "sideways"}, "mode 'sideways' is not one of joint, stepwise"),
        ({"witout": "infer_turn"}, "unknown URL parameter 'witout'"),
        ({"map": ["demo", "tee"]}, "map is given 2 times"),
    ],
)
def test_bad_requests_get_a_message(client, params, words):
    status, page = get(client, **params)
    assert status == 400
    found = errors(page)
    assert len(found) == 1 and words in found[0], found
    assert "Traceback" not in page
    # and the next request is served as before
    status, page = get(client, start="1", heading="0", text=TEXT)
    assert status == 200 and final(page) == "3,0,180"


def test_no_file_outside_the_map_folders_is_read(client, folders, monkeypatch):
    import builtins

    opened = []
    real_open = builtins.open

    def spy(file, *args, **kwargs):
        opened.append(str(file))
        return real_open(file, *args, **kwargs)

    monkeypatch.setattr(builtins, "open", spy)
    for name in ("../secret", "..%2Fsecret", "secret", str(folders / "secret")):
        status, _ = get(client, map=name)
        assert status == 400
    assert not [f for f in opened if "secret" in f]


def test_a_text_over_the_input_limit_is_refused(client, monkeypatch):
    monkeypatch.setitem(limits.MAX_BYTES, "text", 200)
    status, page = get(client, start="1", text="go forward. " * 20)
    assert status == 400
    assert "240 bytes is longer than the 200 allowed" in errors(page)[0]


def test_a_rule_error_is_shown_and_the_server_goes_on(tmp_path):
    rules = tmp_path / "rules"
    rules.mkdir()
    (rules / "infer_turn.lp").write_text("imp(K,P) :- step(K,travel\n", encoding="utf-8")
    app = create_app(rules_dir=rules)
    client = app.test_client()
    status, page = get(client, start="1", heading="0", text=TEXT)
    assert status == 400
    (msg,) = errors(page)
    assert "infer_turn.lp" in msg and "line" in msg
    # the module switched off, the broken file is not loaded
    status, page = get(client, start="1", heading="0", text=TEXT, without="infer_turn")
    assert status == 200 and final(page) == "7,0,270"
    # the module mended on disk: the next request loads it
    (rules / "infer_turn.lp").write_text((REPO_ROOT / "asp" / "infer_turn.lp").read_text())
    status, page = get(client, start="1", heading="0", text=TEXT)
    assert status == 200 and final(page) == "3,0,180"
    assert "infer_turn.lp (replaces the shipped module)" in page


def test_the_time_limit_holds_as_on_the_command_line(tmp_path):
    rules = tmp_path / "rules"
    rules.mkdir()
    # a module whose grounding never ends: only the time limit stops it
    (rules / "forever.lp").write_text("inf(0). inf(X+1) :- inf(X).\n", encoding="utf-8")
    (rules / "variants.yaml").write_text("forever: {base: full, add: [forever]}\n")
    client = create_app(rules_dir=rules, time_limit=0.5).test_client()
    status, page = get(client, start="1", heading="0", text=TEXT, variant="forever")
    assert status == 200
    assert "no plan: grounding and solving did not end within the time limit of 0.5 s" in page
    status, page = get(client, start="1", heading="0", text=TEXT)
    assert status == 200 and final(page) == "3,0,180"


def test_bad_server_options_are_one_line_errors(tmp_path, capsys):
    from marco_asp.cli import main

    with pytest.raises(MarcoError, match="--time-limit must be a positive number"):
        create_app(time_limit=0)
    with pytest.raises(MarcoError, match="not a folder"):
        create_app(maps_dir=tmp_path / "none")
    assert main(["serve", "--maps", str(tmp_path / "none")]) == 2
    assert "marco-asp: error: --maps" in capsys.readouterr().err
    assert main(["serve", "--port", "70000"]) == 2
    capsys.readouterr()
    with socket.create_server(("127.0.0.1", 0)) as taken:
        port = taken.getsockname()[1]
        assert main(["serve", "--port", str(port)]) == 2
    err = capsys.readouterr().err
    assert err == f"marco-asp: error: cannot listen on 127.0.0.1:{port}: Address already in use\n"


def test_the_command_serves_until_it_is_stopped():
    import signal
    import urllib.request

    proc = subprocess.Popen(
        [sys.executable, "-m", "marco_asp", "serve", "--port", "0"],
        stderr=subprocess.PIPE,
        text=True,
        cwd=REPO_ROOT,
        env={"PYTHONPATH": str(REPO_ROOT), "PATH": "/usr/bin:/bin", "MARCO_ASP_CACHE": "off"},
    )
    try:
        first = proc.stderr.readline()
        url = re.search(r"(http://127\.0\.0\.1:\d+/)", first).group(1)
        with urllib.request.urlopen(url + "?map=demo&start=1", timeout=60) as resp:
            assert resp.status == 200 and b'data-place="7,0"' in resp.read()
        proc.send_signal(signal.SIGTERM)
        rest = proc.communicate(timeout=30)[1]
    finally:
        proc.kill()
    assert proc.returncode == 143
    assert rest.splitlines()[-1] == "marco-asp: terminated"


def test_the_page_files_ship_with_the_package():
    from marco_asp import web

    folder = Path(web.__file__).parent
    for name in ("templates/page.html", "static/page.js", "static/page.css"):
        assert (folder / name).is_file(), name
    setup = (REPO_ROOT / "setup.py").read_text()
    assert "marco_asp.web" in setup and "templates/*.html" in setup


def test_the_browser_tests_skip_saying_what_is_missing(monkeypatch):
    from marco_asp.web import headless

    monkeypatch.setattr(headless, "CHROMIUM", "/nonexistent/chromium")
    assert "chromium" in headless.missing_browser()
    assert "scripts/setup.sh installs it" in headless.missing_browser()

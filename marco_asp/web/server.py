"""The Flask application of ``marco-asp serve``: one page, its state in the URL.

``GET /`` with the state's query parameters (:mod:`.state`) renders the whole result
into the HTML (the route's SVG, the plan, the notes, the facts, the timing), so a link
reproduces a route and ``chromium --dump-dom URL`` shows it without running a script;
``static/page.js`` only adds picking the start by clicking the map.  A bad request
(unknown parameter, map, start, heading, variant or module, too long a text, a rule
error) is a message on the page with status 400, and the server goes on serving.
"""

from __future__ import annotations

import logging
from pathlib import Path

from flask import Flask, render_template, request, url_for

from ..errors import MarcoError, one_line
from ..world.maps import Map
from .drawing import map_svg
from .follow_adapter import FollowAdapter
from .map_shelf import MapShelf
from .state import MODES, PageState, parse_state

log = logging.getLogger(__name__)


def create_app(
    maps_dir: str | Path | None = None,
    rules_dir: str | Path | None = None,
    time_limit: float = 10.0,
) -> Flask:
    """The page for the shipped maps and ``maps_dir``'s, with the rules of ``rules_dir``
    (None: the shipped ones) and ``time_limit`` seconds per text.  A bad
    folder or time limit raises MarcoError here, before anything is served."""
    shelf = MapShelf(maps_dir)
    adapter = FollowAdapter(rules_dir, time_limit)
    adapter.variants()  # a broken variants.yaml in the rules folder: one error now
    app = Flask(__name__)
    app.config["MAX_CONTENT_LENGTH"] = 1 << 16  # the page takes no request bodies

    @app.get("/")
    def page():
        errors: list[str] = []
        try:
            state = parse_state(request.args)
        except MarcoError as exc:
            errors.append(one_line(str(exc)))
            state = _fallback_state(request.args)
        m, place, results = None, None, []
        try:
            m = shelf.get(state.map)
            if state.start:
                place = _start_place(m, state)
            for side, setting in state.sides():
                try:
                    adapter.check(setting)
                except MarcoError as exc:
                    errors.append(_side(state, side) + one_line(str(exc)))
        except MarcoError as exc:
            errors.append(one_line(str(exc)))
        if m is not None and state.text.strip() and not errors:
            if place is None:
                errors.append(
                    "start: choose a start: click a place on the map, or type a"
                    " position number (1) or a place (7,0)"
                )
            else:
                results = _follow_sides(adapter, m, place, state, errors)
        status = 400 if errors else 200
        return render_template(
            "page.html",
            state=state,
            errors=errors,
            results=results,
            map_svg=None if m is None or results else map_svg(m, place, state.heading),
            map_names=shelf.names(),
            variants=adapter.variants(),
            modules=adapter.modules(),
            modes=MODES,
            link=url_for("page") + "?" + state.query(),
            same_route=_same_route(results),
            page_data={"variants": adapter.variants()},
        ), status

    return app


def listen(app: Flask, host: str, port: int):
    """A threaded WSGI server of ``app`` bound to ``host``:``port`` (0: a free port), not
    yet serving; MarcoError in one line when it cannot listen there (werkzeug would
    print two lines and exit itself, so the socket is bound here first)."""
    import os
    import socket

    from werkzeug.serving import make_server, select_address_family

    if not 0 <= port <= 65535:
        raise MarcoError(f"--port {port}: want a port number from 0 to 65535")
    try:
        sock = socket.create_server((host, port), family=select_address_family(host, port))
    except OSError as exc:
        # the system's words ("Address already in use", "Name or service not known")
        # without the address that socket.create_server appends: it is in the message
        why = (os.strerror(exc.errno) if exc.errno and exc.errno > 0 else exc.strerror) or ""
        why = why.split(" (while attempting to bind", 1)[0] or str(exc)
        raise MarcoError(f"cannot listen on {host}:{port}: {why}") from None
    with sock:  # the server keeps a duplicate of the bound socket
        return make_server(host, sock.getsockname()[1], app, threaded=True, fd=sock.fileno())


def _follow_sides(
    adapter: FollowAdapter, m: Map, place, state: PageState, errors: list[str]
) -> list[dict]:
    """The result of each side; an error on one side is a message, the other side's
    result is still shown."""
    results = []
    for side, setting in state.sides():
        title = f"{side}: {setting.label()}" if state.compare else setting.label()
        try:
            result = adapter.follow(m, place, state.heading, state.text, setting, title=title)
        except MarcoError as exc:
            errors.append(_side(state, side) + one_line(str(exc)))
            continue
        except Exception as exc:
            log.exception("following failed")
            errors.append(
                _side(state, side) + f"internal error: {type(exc).__name__}:"
                f" {one_line(str(exc))[:300]}"
            )
            continue
        result["side"] = side
        results.append(result)
    return results


def _start_place(m: Map, state: PageState) -> tuple[int, int]:
    """The place of the start; its error names the map by the page's name for it, not
    by the server's path to its file."""
    try:
        return m.resolve_place(state.start)
    except MarcoError as exc:
        message = str(exc)
        if m.source and message.startswith(f"{m.source}: "):
            message = message[len(m.source) + 2 :]
        raise MarcoError(f"start {state.start} on map {state.map}: {message}") from None


def _side(state: PageState, side: str) -> str:
    return f"setting {side}: " if state.compare else ""


def _same_route(results: list[dict]) -> bool | None:
    """With two results: whether they walk the same route to the same pose."""
    if len(results) != 2:
        return None
    a, b = results
    return (a["final"], [x["from"] for x in a["actions"]]) == (
        b["final"],
        [x["from"] for x in b["actions"]],
    )


def _fallback_state(args) -> PageState:
    """The state to show with a request error: what can be read of the map and text,
    so that the form keeps what was typed."""

    def one(key: str, default: str = "") -> str:
        values = args.getlist(key)
        return values[0][:100_000] if values else default

    return PageState(map=one("map", "demo")[:64] or "demo", text=one("text"))

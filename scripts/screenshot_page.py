"""Take the screenshot of the web page that the README shows (docs/page.png).

The page of ``marco-asp serve`` is served from a thread on a free loopback port and
opened in Debian's headless Chromium (marco_asp/web/headless.py, as the browser tests
do): on the demo map, one instruction followed with the full rules and, side by side,
with the implicit travel switched off.

    python3 scripts/screenshot_page.py [-o docs/page.png] [--width 1500]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from urllib.parse import urlencode

ROOT = Path(__file__).resolve().parents[1]
#: the page's state in the picture
STATE = [
    ("map", "demo"),
    ("start", "1"),
    ("heading", "unknown"),
    ("text", "Turn left at the lamp. Go to the end of the hall."),
    ("compare", "1"),
    ("b_without", "infer_travel"),
    ("b_without", "find"),
]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-o", "--output", default=str(ROOT / "docs" / "page.png"))
    parser.add_argument("--width", type=int, default=1500)
    args = parser.parse_args()
    sys.path.insert(0, str(ROOT))  # this checkout's package, not another install's
    from marco_asp.web.headless import browser, missing_browser, served
    from marco_asp.web.server import create_app

    missing = missing_browser()
    if missing:
        print(f"screenshot_page: {missing}", file=sys.stderr)
        return 2
    with served(create_app()) as url, browser(args.width, 900) as driver:
        driver.get(url + "?" + urlencode(STATE))
        errors = driver.find_elements("css selector", "#errors")
        if errors:
            print(f"screenshot_page: the page says: {errors[0].text}", file=sys.stderr)
            return 1
        # the whole page, not the window: the viewport made as tall as the document
        height = driver.execute_script("return document.documentElement.scrollHeight")
        driver.execute_cdp_cmd(
            "Emulation.setDeviceMetricsOverride",
            {"width": args.width, "height": height, "deviceScaleFactor": 1, "mobile": False},
        )
        driver.save_screenshot(args.output)
    print(f"wrote {args.output} ({args.width} x {height})", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())

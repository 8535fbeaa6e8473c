"""The page in a real browser, for the browser tests and ``scripts/screenshot_page.py``:
the page served from a thread on a free loopback port, and Debian's Chromium driven by
Selenium through Debian's chromedriver (never a browser download).

Chromium runs headless with the flags that keep it off the network (this machine has
none but the package registries: background networking, component updates and sync
would try hosts that are not there) and a fresh profile folder each time; ``--no-sandbox``
because the tests run as root here.
"""

from __future__ import annotations

import shutil
import tempfile
import threading
from collections.abc import Iterator
from contextlib import contextmanager

#: Debian's packages chromium and chromium-driver (scripts/setup.sh installs them)
CHROMIUM = "/usr/bin/chromium"
CHROMEDRIVER = "/usr/bin/chromedriver"
CHROMIUM_FLAGS = (
    "--headless=new",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--disable-dev-shm-usage",
    "--hide-scrollbars",
)


def missing_browser() -> str | None:
    """Why no browser test can run here (None: chromium, chromedriver and selenium are
    all installed)."""
    for path, package in ((CHROMIUM, "chromium"), (CHROMEDRIVER, "chromium-driver")):
        if shutil.which(path) is None:
            return f"{path} not found (Debian package {package}; scripts/setup.sh installs it)"
    try:
        import selenium  # noqa: F401
    except ImportError:
        return "selenium is not installed (the test extra: pip install '.[test]')"
    return None


@contextmanager
def served(app) -> Iterator[str]:
    """Serve the Flask ``app`` on a free port of 127.0.0.1 from a thread; yields the base
    URL ("http://127.0.0.1:PORT/") and stops the server on leaving."""
    from .server import listen

    server = listen(app, "127.0.0.1", 0)
    thread = threading.Thread(target=server.serve_forever, name="marco-asp-page", daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.port}/"
    finally:
        server.shutdown()
        server.server_close()
        thread.join(5)


@contextmanager
def browser(width: int = 1400, height: int = 1000):
    """A headless Chromium under Selenium, in a window of ``width`` x ``height``, with a
    profile folder of its own (removed afterwards)."""
    from selenium import webdriver
    from selenium.webdriver.chrome.options import Options
    from selenium.webdriver.chrome.service import Service

    profile = tempfile.mkdtemp(prefix="marco-asp-chromium-")
    options = Options()
    options.binary_location = CHROMIUM
    for flag in CHROMIUM_FLAGS:
        options.add_argument(flag)
    options.add_argument(f"--user-data-dir={profile}")
    options.add_argument(f"--window-size={width},{height}")
    driver = webdriver.Chrome(service=Service(executable_path=CHROMEDRIVER), options=options)
    try:
        driver.set_page_load_timeout(120)
        yield driver
    finally:
        driver.quit()
        shutil.rmtree(profile, ignore_errors=True)

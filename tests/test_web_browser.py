"""The web page of ``marco-asp serve`` in a real browser: Debian's headless Chromium,
driven by Selenium through Debian's chromedriver (marco_asp/web/headless.py).

On the demo map (drawn in maps/demo.yaml): the page loads; a start picked by clicking
the map and an instruction typed in give a route whose drawing ends at the plan's final
pose; switching a module off changes the route; the page's URL gives the same route
again; a bad request shows its message.  One server and one browser for the module.
Where chromium, chromedriver or selenium is missing, the tests skip, saying which.
"""

from __future__ import annotations

import pytest

from marco_asp.web.headless import browser, missing_browser, served

_missing = missing_browser()
pytestmark = pytest.mark.skipif(_missing is not None, reason=_missing or "")

TEXT = "Go down the blue hall to the lamp and turn left."
#: the demo map's places (maps/demo.yaml)
DEMO_PLACES = 30


@pytest.fixture(scope="module")
def base_url():
    from marco_asp.web.server import create_app

    with served(create_app()) as url:
        yield url


@pytest.fixture(scope="module")
def driver():
    with browser() as d:
        yield d


def _by(css: str):
    from selenium.webdriver.common.by import By

    return (By.CSS_SELECTOR, css)


def find(driver, css: str):
    return driver.find_element(*_by(css))


#: what chromedriver may answer, instead of "stale element", when asked about an element
#: of a page that is being replaced at that moment
_DETACHED = "does not belong to the document"


def wait_for_new_page(driver, old, css: str):
    """Wait until the page that held ``old`` is replaced and ``css`` is on the new one."""
    from selenium.common.exceptions import StaleElementReferenceException, WebDriverException
    from selenium.webdriver.support import expected_conditions as EC
    from selenium.webdriver.support.ui import WebDriverWait

    def replaced(_driver) -> bool:
        try:
            old.is_enabled()
        except StaleElementReferenceException:
            return True
        except WebDriverException as exc:
            # mid-navigation the old node is detached before it is stale (CI, 2026-12-20:
            # "unhandled inspector error: Node with given id does not belong to the document")
            if _DETACHED in str(exc):
                return True
            raise
        return False

    wait = WebDriverWait(driver, 90)
    wait.until(replaced)
    return wait.until(EC.presence_of_element_located(_by(css)))


def points(element) -> list[tuple[float, float]]:
    return [tuple(float(v) for v in p.split(",")) for p in element.get_attribute("points").split()]


def drawn_end(driver, side: str = "a") -> tuple[int, int, int]:
    """The pose where the drawn route of a result ends: the place dot under the route's
    last point, and the heading its end arrow points."""
    svg = find(driver, f"#result-{side} .map svg")
    route = svg.find_element(*_by("polyline.route"))
    ex, ey = points(route)[-1]
    (place,) = [
        c.get_attribute("data-place")
        for c in svg.find_elements(*_by("circle[data-place]"))
        if (float(c.get_attribute("cx")), float(c.get_attribute("cy"))) == (ex, ey)
    ]
    tip = points(svg.find_element(*_by("g.trace-marks polygon.end")))[0]
    dx, dy = tip[0] - ex, tip[1] - ey
    heading = {(0, -1): 0, (1, 0): 90, (0, 1): 180, (-1, 0): 270}[
        ((dx > 0) - (dx < 0), (dy > 0) - (dy < 0))
    ]
    x, y = map(int, place.split(","))
    return x, y, heading


def final_pose(driver, side: str = "a") -> tuple[int, int, int]:
    """The final pose the page reports for the plan's walk."""
    text = find(driver, f"#final-{side}").text.strip("()")
    return tuple(int(v) for v in text.split(","))


def route_of(driver, side: str = "a") -> list[tuple[float, float]]:
    return points(find(driver, f"#result-{side} polyline.route"))


def test_the_page_loads(driver, base_url):
    driver.get(base_url)
    assert driver.title == "marco-asp"
    assert find(driver, "#form").is_displayed()
    dots = driver.find_elements(*_by(".map svg circle[data-place]"))
    assert len(dots) == DEMO_PLACES
    assert find(driver, "#text").get_attribute("value") == ""


def test_follow_an_instruction_picked_on_the_map(driver, base_url):
    from selenium.webdriver.support.ui import Select

    driver.get(base_url)
    find(driver, "#text").send_keys(TEXT)
    Select(find(driver, "#heading")).select_by_value("0")
    old = find(driver, "#form")
    # position 1 is at (7, 0): clicking it picks the start and follows the text
    find(driver, '.map svg g.position[data-place="7,0"]').click()
    wait_for_new_page(driver, old, "#result-a")
    assert find(driver, "#start").get_attribute("value") == "1"
    assert final_pose(driver) == (3, 0, 180)
    assert drawn_end(driver) == final_pose(driver)
    plan = find(driver, "#result-a pre.plan").text.splitlines()
    assert plan[-1].endswith("-> (3, 0, 180)")
    # the implicit turn is tagged on the map with the module that inferred it
    tag = find(driver, '#result-a svg g.mark[data-module="implicit_turn"]')
    assert tag.is_displayed() and "implicit_turn" in tag.text


def test_switching_a_module_off_changes_the_route(driver, base_url):
    driver.get(base_url + f"?map=demo&start=1&heading=0&text={TEXT}")
    before = route_of(driver)
    old = find(driver, "#form")
    find(driver, '#setting-a input[data-module="infer_turn"]').click()
    find(driver, "#follow").click()
    wait_for_new_page(driver, old, "#result-a")
    assert "without=infer_turn" in driver.current_url
    assert route_of(driver) != before
    assert final_pose(driver) == (7, 0, 270) == drawn_end(driver)


def test_the_url_gives_the_same_route_again(driver, base_url):
    driver.get(
        base_url + f"?map=demo&start=1&heading=90&text={TEXT}&compare=1&b_without=infer_turn"
    )
    route_a, route_b = route_of(driver, "a"), route_of(driver, "b")
    assert route_a != route_b
    url = driver.current_url
    driver.get("about:blank")
    driver.get(url)
    assert (route_of(driver, "a"), route_of(driver, "b")) == (route_a, route_b)
    # the page's own link is the same state
    driver.get(find(driver, "#link").get_attribute("href"))
    assert (route_of(driver, "a"), route_of(driver, "b")) == (route_a, route_b)


def test_a_bad_request_shows_its_message(driver, base_url):
    driver.get(base_url + f"?map=demo&start=1&text={TEXT}")
    start = find(driver, "#start")
    start.clear()
    start.send_keys("99")
    old = find(driver, "#form")
    find(driver, "#follow").click()
    error = wait_for_new_page(driver, old, "#errors")
    assert "no named position 99" in error.text
    driver.get(base_url + "?map=../../etc/passwd")
    assert "is not a map name" in find(driver, "#errors").text
    # and the server goes on serving
    driver.get(base_url + f"?map=demo&start=1&heading=0&text={TEXT}")
    assert final_pose(driver) == (3, 0, 180)

"""The web page of ``marco-asp serve``: follow an instruction on a drawn map, see the
route with what was inferred, switch rule modules off, compare two settings.

* :mod:`.map_shelf`: the maps the page may show (shipped and ``--maps DIR``), by plain
  name only;
* :mod:`.state`: the page's whole state as URL query parameters, read and checked;
* :mod:`.follow_adapter`: the one module that calls the follower (a plain dict out);
* :mod:`.drawing`: that dict drawn on the map with :mod:`marco_asp.render`;
* :mod:`.server`: the Flask application (``templates/page.html``, ``static/``);
* :mod:`.headless`: the page in Debian's headless Chromium, for the browser tests and
  ``scripts/screenshot_page.py``.
"""

#!/usr/bin/env bash
# One-stop set-up on a fresh machine: Debian packages (WordNet 3.0 for the lexicon's
# fallback, Chromium and chromedriver for the web page's browser tests), the Python
# package with its test extra, and WordNet placed where nltk's reader looks.  Safe to
# run again; prints what it does.
set -euo pipefail
cd "$(dirname "$0")/.."

if ! [ -f /usr/share/wordnet/data.noun ] || ! [ -f /usr/share/wordnet/index.sense ]; then
    if command -v apt-get >/dev/null 2>&1; then
        SUDO=""; [ "$(id -u)" = 0 ] || SUDO="sudo"
        echo "setup: installing Debian packages wordnet-base wordnet-sense-index"
        $SUDO apt-get update -qq >/dev/null
        DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq wordnet-base wordnet-sense-index >/dev/null
    else
        echo "setup: no apt-get here: WordNet fallback stays off" >&2
    fi
fi

# jemalloc: the faster allocator the batch commands preload (marco_asp/cli/allocator.py);
# optional, so a failure here only leaves them on the system allocator
if ! ls /usr/lib/*/libjemalloc.so.2 /usr/lib64/libjemalloc.so.2 >/dev/null 2>&1; then
    if command -v apt-get >/dev/null 2>&1; then
        SUDO=""; [ "$(id -u)" = 0 ] || SUDO="sudo"
        echo "setup: installing Debian package libjemalloc2"
        { $SUDO apt-get update -qq >/dev/null &&
          DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq libjemalloc2 >/dev/null; } ||
            echo "setup: libjemalloc2 not installed: batch commands use the system allocator" >&2
    fi
fi

# Chromium and its driver: the browser tests of the web page (tests/test_web_browser.py)
# drive Debian's browser through Selenium, never a browser download; without them those
# tests skip, saying why
if ! [ -x /usr/bin/chromium ] || ! [ -x /usr/bin/chromedriver ]; then
    if command -v apt-get >/dev/null 2>&1; then
        SUDO=""; [ "$(id -u)" = 0 ] || SUDO="sudo"
        echo "setup: installing Debian packages chromium chromium-driver"
        $SUDO apt-get update -qq >/dev/null
        DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq chromium chromium-driver >/dev/null
    else
        echo "setup: no apt-get here: the browser tests of the web page will skip" >&2
    fi
fi

echo "setup: installing the marco-asp package (editable, with the test extra)"
python3 -m pip install -q --disable-pip-version-check -e '.[test]'
command -v pyenv >/dev/null 2>&1 && pyenv rehash || true

python3 -m marco_asp.language.wordnet_setup

"""marco_asp.lru: the bounded memory of groundings, window plans and labelled texts."""

from marco_asp.lru import LRU


def test_the_least_recently_used_entry_goes_first():
    cache = LRU(2)
    cache.put("a", 1)
    cache.put("b", 2)
    assert cache.get("a") == 1  # a use: b is now the least recent
    cache.put("c", 3)
    assert "b" not in cache and cache.get("a") == 1 and cache.get("c") == 3
    assert len(cache) == 2


def test_a_put_again_refreshes_and_replaces():
    cache = LRU(2)
    cache.put("a", 1)
    cache.put("b", 2)
    cache.put("a", 10)
    cache.put("c", 3)
    assert cache.get("a") == 10 and "b" not in cache


def test_a_miss_is_none_and_clear_empties():
    cache = LRU(1)
    assert cache.get("x") is None
    cache.put("x", 0)
    assert cache.get("x") == 0  # a falsy value is still a hit
    cache.clear()
    assert len(cache) == 0 and list(cache.values()) == []

"""The test tree has no __init__.py files, so pytest imports test modules by basename: two
test files with one name in different folders break collection for the whole run."""

from collections import Counter
from pathlib import Path

TESTS = Path(__file__).parent


def test_test_module_basenames_are_unique():
    names = Counter(p.name for p in TESTS.rglob("test_*.py"))
    assert [n for n, k in names.items() if k > 1] == []

"""Shared paths: the tests run from any directory and read the repository's committed files."""

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]
FIXTURES = ROOT / "tests" / "fixtures"


@pytest.fixture(autouse=True)
def at_root(monkeypatch):
    """Relative paths in options (assets/mptg/...) resolve from the repository root, as the
    CLI's configs say to run them."""
    monkeypatch.chdir(ROOT)


def needs(module: str):
    """Skip (never pass) a test whose peer package is absent: CI installs neither SB3 nor
    torch; such tests run locally."""
    try:
        __import__(module)
        return pytest.mark.skipif(False, reason="")
    except ImportError:
        return pytest.mark.skip(reason=f"{module} is not installed (CI installs no {module}; run locally)")

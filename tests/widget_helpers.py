"""What the widget tests share: a small map, and fast stand-in pictures.

``fast_pictures`` (import it into a test module to use it there) replaces
:meth:`PngFigure.render` with a digest of what every artist shows: equal
drawings give equal bytes, ten times faster than matplotlib's drawing.  The
tests that check real pictures (tests/test_widgets_*.py) do not import it.
"""

import hashlib

import numpy as np
import pytest

from lecturekit.widgets import PngFigure

#: A 5x8 map with walls between S and G: a few dozen steps for any search.
SMALL = """
S....#..
.##..#.#
..#.....
..#.###.
.....#.G"""


def fingerprint(self) -> bytes:
    """Stands in for :meth:`PngFigure.render`: a digest of what every artist shows.

    These tests are about what the widgets hold and say, not about pixels.
    """
    parts = []
    for artist in self.figure.findobj():
        if not artist.get_visible():
            continue
        parts.append(type(artist).__name__)
        if hasattr(artist, "get_text"):
            parts.append(artist.get_text())
        for getter in ("get_xydata", "get_offsets", "get_facecolor", "get_array", "get_paths"):
            get = getattr(artist, getter, None)
            if get is None:
                continue
            try:
                value = get()
                if getter == "get_paths":
                    value = [p.vertices for p in value]
                parts.append(repr(np.round(np.asarray(value, dtype=float), 6).tolist()))
            except (TypeError, ValueError):
                pass
    return hashlib.sha1("|".join(parts).encode()).digest()


@pytest.fixture(scope="module", autouse=True)
def fast_pictures():
    """In the module that imports it: pictures as digests (see the module's docstring)."""
    mp = pytest.MonkeyPatch()
    mp.setattr(PngFigure, "render", fingerprint)
    yield
    mp.undo()

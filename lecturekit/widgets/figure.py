"""PngFigure: one matplotlib figure outside pyplot, turned into PNG bytes for an ipywidgets.Image."""

from __future__ import annotations

import io
from collections import OrderedDict
from collections.abc import Callable

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from lecturekit._validate import shown
from lecturekit.errors import InvalidInputError

__all__ = ["PngFigure"]


class PngFigure:
    """A matplotlib figure outside pyplot, rendered to PNG bytes with a frame cache.

    Parameters
    ----------
    figsize : (float, float)
        Inches; keep it small (4–5 in wide) so a step stays fast.
    dpi : int
    cache_size : int
        How many frames to keep (least recently used are dropped).

    Examples
    --------
    >>> pf = PngFigure((2, 1), dpi=50)
    >>> png = pf.frame("empty", lambda: None)
    >>> png[:4] == b"\\x89PNG", pf.frame("empty", lambda: 1 / 0) is png
    (True, True)
    """

    def __init__(self, figsize=(4.8, 3.4), dpi: int = 90, cache_size: int = 128) -> None:
        from lecturekit._validate import finite_array, integer, positive

        size = finite_array("figsize", figsize, "give (width, height) in inches, e.g. (4.8, 3.4)")
        if size.shape != (2,) or not ((0 < size) & (size <= 50)).all():
            raise InvalidInputError(
                f"figsize must be (width, height) in inches, each above 0 and at most 50, got "
                f"{shown(figsize)}")
        dpi = positive("dpi", dpi, "dots per inch", "give the resolution, e.g. dpi=90")
        if dpi > 600:
            raise InvalidInputError(f"dpi must be at most 600, got {dpi:g}; e.g. dpi=90")
        cache_size = integer("cache_size", cache_size, "give how many frames to keep, e.g. 128",
                             minimum=1)
        figsize = (float(size[0]), float(size[1]))
        self.figure = Figure(figsize=figsize, dpi=dpi)
        FigureCanvasAgg(self.figure)
        self.dpi = dpi
        self.cache_size = int(cache_size)
        self._frames: OrderedDict = OrderedDict()

    def render(self) -> bytes:
        """The figure as it is now, as PNG bytes (deterministic: no timestamps)."""
        buf = io.BytesIO()
        self.figure.savefig(buf, format="png", dpi=self.dpi, metadata={"Software": None},
                            pil_kwargs={"compress_level": 1})
        return buf.getvalue()

    def frame(self, key, update: Callable[[], object]) -> bytes:
        """The PNG for ``key``: from the cache, or ``update()`` the artists and render."""
        if key in self._frames:
            self._frames.move_to_end(key)
            return self._frames[key]
        update()
        png = self.render()
        self._frames[key] = png
        if len(self._frames) > self.cache_size:
            self._frames.popitem(last=False)
        return png

    def clear(self) -> None:
        """Forget every cached frame (call when the drawing itself changes)."""
        self._frames.clear()

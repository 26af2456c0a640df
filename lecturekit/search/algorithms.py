"""The algorithms' identities, named once.

Each is a string too (``Algorithm.ASTAR == "astar"``), so a trace's or a
result's ``algorithm`` can be compared with the plain name; ``title`` is how
the lecture writes it and ``informed`` says whether it keeps costs (g) and
orders OPEN by them.

>>> Algorithm("dstar_lite").title
'D* Lite'
>>> [a.value for a in Algorithm if not a.informed]
['bfs', 'dfs', 'wavefront']
"""

from __future__ import annotations

from enum import Enum

__all__ = ["Algorithm", "TITLES"]


class Algorithm(str, Enum):
    BFS = "bfs"
    DFS = "dfs"
    WAVEFRONT = "wavefront"
    DIJKSTRA = "dijkstra"
    ASTAR = "astar"
    DSTAR = "dstar"
    DSTAR_LITE = "dstar_lite"

    __str__ = str.__str__  # "astar", as the plain string would print
    __format__ = str.__format__

    @property
    def title(self) -> str:
        """The name as the lecture writes it: ``"A*"``, ``"D* Lite"``."""
        return TITLES[self.value]

    @property
    def informed(self) -> bool:
        """True for the searches that keep g and order OPEN by it (not BFS, DFS, wavefront)."""
        return self.value not in ("bfs", "dfs", "wavefront")

    @classmethod
    def _missing_(cls, value):
        if isinstance(value, str):  # the spelling before 0.2, and titles
            spelled = {"dstarlite": "dstar_lite", "a*": "astar", "d*": "dstar", "d* lite": "dstar_lite"}
            name = spelled.get(value.lower().replace("-", "_"))
            if name is not None:
                return cls(name)
        return None


TITLES = {"bfs": "BFS", "dfs": "DFS", "wavefront": "wavefront", "dijkstra": "Dijkstra",
          "astar": "A*", "dstar": "D*", "dstar_lite": "D* Lite"}

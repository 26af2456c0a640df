"""Drawing a graph and a search state on it (:func:`draw_graph`)."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from lecturekit._validate import boolean, integer
from lecturekit.plotting.style import (
    _EDGE_STYLE,
    _check_search_state,
    _fmt,
    _graph_path,
    _style_node,
    check_axes,
    check_space,
    status_legend,
    statuses_for,
)


# ---------------------------------------------------------------------- graphs
def graph_layout(graph, seed: int = 1) -> dict:
    """Drawing positions: the graph's own, else a seeded networkx spring layout.

    Nodes without a position are placed by the spring layout with the known
    ones held fixed, so the picture is the same on every run.  ``seed`` is a
    whole number from 0 to 2**32 - 1.
    """
    check_space("graph_layout", graph, "Graph")
    seed = integer("seed", seed, "give a whole number, e.g. 1", minimum=0, maximum=2**32 - 1)
    pos = {n: tuple(map(float, p)) for n, p in graph.positions.items() if n in graph}
    missing = [n for n in graph.nodes if n not in pos]
    if missing:
        import networkx as nx

        G = graph.to_networkx()
        sp = nx.spring_layout(G, pos=pos or None, fixed=list(pos) or None, seed=seed)
        for n in missing:
            pos[n] = (float(sp[n][0]), float(sp[n][1]))
    return pos


@dataclass
class GraphArtists:
    """What :func:`draw_graph` drew, keyed by node and edge, for restyling.

    Attributes
    ----------
    nodes : dict
        node -> the marker (a one-point ``PathCollection``).
    labels, h_texts, g_texts : dict
        node -> its name, its ``h = …`` note, its ``g = …`` note (empty text
        when the state does not know g).
    edges, edge_labels : dict
        ``(u, v)`` as in ``graph.edges()`` -> the line (or arrow) and its cost.
    status : dict
        node -> the status drawn now.
    """

    ax: Any
    graph: Any
    nodes: dict = field(default_factory=dict)
    labels: dict = field(default_factory=dict)
    h_texts: dict = field(default_factory=dict)
    g_texts: dict = field(default_factory=dict)
    edges: dict = field(default_factory=dict)
    edge_labels: dict = field(default_factory=dict)
    status: dict = field(default_factory=dict)
    edge_status: dict = field(default_factory=dict)

    def update(self, state=None, path: Iterable = ()) -> dict:
        """Restyle for ``state`` (and a final ``path``); return the new status dict.

        Only artists whose status changed are touched.  The result depends on
        ``state`` and ``path`` alone, never on what was drawn before.
        """
        state = _check_search_state(state)
        path = _graph_path(self.graph, path)
        new = statuses_for(self.graph.nodes, state, path)
        for n, s in new.items():
            if self.status.get(n) != s:
                _style_node(self.nodes[n], self.labels[n], s)
        self.status = new
        # g notes
        for n, t in self.g_texts.items():
            txt = ""
            if state is not None and n in state.g:
                txt = f"g={_fmt(state.g[n])}"
            if t.get_text() != txt:
                t.set_text(txt)
        # edges: the answer's path, the back-pointer tree (parent -> child), the rest
        path_pairs = set(zip(path, path[1:]))
        tree_pairs = set()
        if state is not None:
            tree_pairs = {(p, c) for c, p in state.parent.items() if p is not None}
        directed = self.graph.directed
        for (u, v), art in self.edges.items():
            def has(pairs, u=u, v=v):
                return (u, v) in pairs or (not directed and (v, u) in pairs)

            es = "path" if has(path_pairs) else "tree" if has(tree_pairs) else "plain"
            if self.edge_status.get((u, v)) != es:
                st = _EDGE_STYLE[es]
                art.set_color(st["color"])
                art.set_linewidth(st["linewidth"])
                art.set_zorder(st["zorder"])
                self.edge_status[(u, v)] = es
        return dict(new)


def draw_graph(graph, ax=None, state=None, path=None, show_h: bool = True,
               show_g: bool = True, legend: bool = False) -> GraphArtists:
    """Draw a :class:`~lecturekit.graphs.Graph`: nodes, edge costs, h at the nodes.

    Parameters
    ----------
    graph : Graph
    ax : matplotlib Axes, optional
        Drawn on a new pyplot figure when not given.
    state : SearchState, optional
        Colour the nodes by their status at this step (see the module table),
        write ``g`` under the nodes it knows and draw its back-pointer tree.
    path : list of nodes, optional
        The final path, drawn on top.
    show_h : bool
        Write ``h = …`` beside each node that has a heuristic value.
    show_g : bool
        Make room for ``g = …`` notes (filled from ``state``).
    legend : bool
        Add the status legend (:func:`status_legend`) below the drawing.

    Returns
    -------
    GraphArtists
        ``.nodes`` maps each node to its marker; ``.update(state, path)``
        restyles in place.
    """
    check_space("draw_graph", graph, "Graph")
    ax = check_axes("ax", ax)
    state = _check_search_state(state)
    path = _graph_path(graph, path)
    show_h = boolean("show_h", show_h)
    show_g = boolean("show_g", show_g)
    legend = boolean("legend", legend)
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=(5, 3.6))
    pos = graph_layout(graph)
    xs = np.array([p[0] for p in pos.values()] or [0.0])
    ys = np.array([p[1] for p in pos.values()] or [0.0])
    span = max(float(xs.max() - xs.min()), float(ys.max() - ys.min()), 1.0)
    off = 0.075 * span
    art = GraphArtists(ax=ax, graph=graph)
    for u, v, w in graph.edges():
        (x0, y0), (x1, y1) = pos[u], pos[v]
        st = _EDGE_STYLE["plain"]
        if graph.directed:
            from matplotlib.patches import FancyArrowPatch

            line = FancyArrowPatch((x0, y0), (x1, y1), arrowstyle="-|>", mutation_scale=12,
                                   shrinkA=11, shrinkB=11, color=st["color"],
                                   linewidth=st["linewidth"], zorder=st["zorder"])
            ax.add_patch(line)
        else:
            (line,) = ax.plot([x0, x1], [y0, y1], color=st["color"],
                              linewidth=st["linewidth"], zorder=st["zorder"],
                              solid_capstyle="round")
        art.edges[(u, v)] = line
        art.edge_status[(u, v)] = "plain"
        art.edge_labels[(u, v)] = ax.text(
            (x0 + x1) / 2, (y0 + y1) / 2, _fmt(w), fontsize=8, ha="center", va="center",
            zorder=4, bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none", alpha=0.9))
    for n in graph.nodes:
        x, y = pos[n]
        coll = ax.scatter([x], [y], zorder=5)
        label = ax.text(x, y, graph.node_label(n), ha="center", va="center", fontsize=9,
                        fontweight="bold", zorder=6)
        art.nodes[n], art.labels[n] = coll, label
        _style_node(coll, label, "unvisited")
        art.status[n] = "unvisited"
        if show_h and n in graph.heuristic:
            art.h_texts[n] = ax.text(x + off * 0.55, y + off * 0.95, f"h={_fmt(graph.heuristic[n])}",
                                     fontsize=7, color="#555555", ha="left", va="bottom", zorder=6)
        if show_g:
            art.g_texts[n] = ax.text(x, y - off * 1.05, "", fontsize=7, color="#000000",
                                     ha="center", va="top", zorder=6)
    pad = 0.1 * span
    ax.set_xlim(xs.min() - pad, xs.max() + pad)
    ax.set_ylim(ys.min() - pad * 1.5, ys.max() + pad * 1.4)  # room for the g and h notes
    ax.set_axis_off()
    art.update(state, path or ())
    if legend:
        status_legend(ax, kind="graph")
    return art

"""Drawing with matplotlib: graphs, grids, search states, trajectories, the arm.

Every function takes ``ax=None`` (or ``axes=None``), returns the artists it
made so a widget can update them, and never calls ``plt.show()``.  Nothing
here runs a search: drawings take a result or a replayed trace state.
"""

from lecturekit.plotting.graph import draw_graph, graph_layout
from lecturekit.plotting.grid import draw_grid
from lecturekit.plotting.replan import draw_replan
from lecturekit.plotting.style import node_status, status_legend
from lecturekit.plotting.trajectory import (
    TRAJECTORY_LABELS,
    ArmArtists,
    TrajectoryArtists,
    arm_animation_html,
    plot_arm,
    plot_trajectory,
)

__all__ = ["draw_graph", "draw_grid", "draw_replan", "graph_layout", "node_status", "status_legend",
           "plot_trajectory", "plot_arm", "arm_animation_html", "TrajectoryArtists", "ArmArtists",
           "TRAJECTORY_LABELS"]

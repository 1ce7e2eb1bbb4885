"""Motion: the motion list, time laws, the sampled trajectory and the planner-made joint moves (transits).

What the controller is told and how long each part takes.
"""

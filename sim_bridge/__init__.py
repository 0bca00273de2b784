"""The pybullet bridge that will check plans in simulation (issue 11): empty for now.

Nothing is here yet; pybullet stays in the ``[sim]`` extra and will be imported lazily.
"""

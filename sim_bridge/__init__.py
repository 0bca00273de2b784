"""The thin pybullet bridge that checks plans in simulation.

It comes in later issues; pybullet is imported lazily.
"""

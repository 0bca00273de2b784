"""The thin pybullet bridge that checks plans in simulation (later issues; pybullet is imported lazily)."""

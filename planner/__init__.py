"""The task planner: program composition and incremental multi-shot planning (later issues)."""

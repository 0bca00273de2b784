"""The task planner: planning only.

``substrate`` (a substrate folder, declared as data), ``compose`` (a task and the taught
knowledge as the parts of an incremental program), ``solving`` (every clingo Control of
the project), ``incremental`` (shortest plans, one horizon at a time), ``feasibility``
(proving a task impossible, and saying why) and ``export`` (a KB as one ASP program).
"""

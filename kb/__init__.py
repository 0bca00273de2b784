"""The knowledge base: the world model and what was taught, kept safe on disk.

``world`` reads a world file (schema 1) into ASP facts with file:line for each; ``worlds/``
holds the built-in worlds; ``predicates`` declares the Python↔ASP interface as clorm
classes; ``store`` is a KB folder (``knowledge.yaml`` with provenance per rule, the world's
copy, ``history.jsonl``, ``dialogue.yaml``), written by ``atomic``, locked and checked by
``folder``, replayed by ``history`` and ``recover``; ``taught`` turns stored entries back
into translations for the planner.
"""

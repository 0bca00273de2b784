"""The shells and what they drive: the ``kejia`` CLI and the Textual TUI.

``cli``/``commands``/``kb_commands`` are the verbs; ``tui/`` the terminal workbench;
``dialogue/`` the dialogue manager both shells call (requests, referents, session,
teaching, explanations, replies); ``bench/`` the benchmarks; ``runners/`` the golden
suites, scenario folders and dialogues run by ``kejia test`` and ``kejia run``.
"""

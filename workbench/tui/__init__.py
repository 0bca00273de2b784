"""The Textual workbench: a dialogue with the robot beside what it knows and plans.

One `App` (``app.py`` with ``app.tcss``) over one `Session`; the panes are widgets
(``widgets/``), the key list is a screen (``screens/``). Every handler calls the session
API and nothing else; a turn runs in a worker thread, so the screen never freezes.
"""

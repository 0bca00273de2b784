"""Lexicon, interpretation and transformation rule modules: data only.

Read with importlib.resources.
"""

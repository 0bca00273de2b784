"""Lexicon, interpretation and transformation rule modules: data only, read with importlib.resources."""

"""Data only, read with importlib.resources: the vocabulary and the substrate.

``lexicon/`` (words, their sorts, verb senses, pronouns), ``transform/`` (transformation
rule modules with ASP templates) and ``substrate/`` (one folder per substrate: its ``.lp``
programs and a ``substrate.yaml`` declaring its fluents and actions).
"""

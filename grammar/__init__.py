"""The LSNL: its grammar, lexicon and semantics, from text to DRS.

``lsnl.lark`` and its loader (``parser``), the lexicon (``lexicon``), the DRS types
(``drs``) and the semantics that builds them (``semantics`` and its ``_semantics_*``
parts, one per construct); ``errors`` is the project's exception tree, ``_yaml`` the one
checked YAML reader every layer uses.
"""

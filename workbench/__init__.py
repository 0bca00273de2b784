"""The shells: the kejia CLI, benchmarks, golden-suite runner (and later the TUI and session)."""

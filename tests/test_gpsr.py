"""RoboCup@home GPSR Category I commands transform into goal programs (a CI sample;
`kejia bench gpsr` measures the full 500)."""

from __future__ import annotations

from pathlib import Path

import pytest

from kejia.workbench.bench.suites import bench_gpsr, gpsr_commands

GPSR = Path(__file__).resolve().parent.parent.parent / "shared" / "gpsr"


@pytest.mark.skipif(not (GPSR / "gpsr_gen.py").is_file(), reason="../shared/gpsr not present")
def test_a_seed_of_category_one_commands_all_transform(transformer):
    commands = gpsr_commands(GPSR, seeds=(7,), n=100)
    assert len(commands) == 100
    result = bench_gpsr(transformer, commands)
    assert result["failures"] == []

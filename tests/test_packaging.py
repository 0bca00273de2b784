"""Packaging guards: every subpackage is listed, no bare layer imports, data ships."""

from __future__ import annotations

import ast
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
LAYERS = {"grammar", "rules", "transform", "kb", "planner", "sim_bridge", "workbench"}


def _pyproject() -> dict:
    return tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))


def test_every_folder_with_init_is_a_listed_package():
    config = _pyproject()["tool"]["setuptools"]
    packages = set(config["packages"])
    mapping = config["package-dir"]
    for init in ROOT.glob("**/__init__.py"):
        folder = init.parent.relative_to(ROOT)
        if folder.parts[0] in (".venv", "tests", "build"):
            continue
        name = "kejia." + ".".join(folder.parts)
        assert name in packages, f"{folder} is not listed in pyproject.toml: it would be dropped"
        assert mapping.get("kejia." + folder.parts[0]) == folder.parts[0]


def test_no_module_imports_a_bare_layer_name():
    for path in ROOT.glob("*/**/*.py"):
        if path.parts[len(ROOT.parts)] in (".venv", "build"):
            continue
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            names = ([a.name for a in node.names] if isinstance(node, ast.Import) else
                     [node.module or ""] if isinstance(node, ast.ImportFrom) and not node.level
                     else [])
            for name in names:
                assert name.split(".")[0] not in LAYERS, f"{path}: bare 'import {name}'"


def test_rule_data_and_grammar_are_package_data():
    data = _pyproject()["tool"]["setuptools"]["package-data"]
    assert "*.lark" in data["kejia.grammar"]
    assert "**/*.yaml" in data["kejia.rules"]
    assert list((ROOT / "rules" / "lexicon").glob("*.yaml"))
    assert list((ROOT / "rules" / "transform").glob("*.yaml"))


def test_built_in_worlds_are_kb_data_not_rules():
    data = _pyproject()["tool"]["setuptools"]["package-data"]
    assert "worlds/*.yaml" in data["kejia.kb"]
    assert (ROOT / "kb" / "worlds" / "balance.yaml").is_file()
    assert not (ROOT / "rules" / "worlds").exists()
    # the example shows the built-in world itself, not a copy that could drift
    example = ROOT / "examples" / "balance" / "world.yaml"
    assert example.resolve() == (ROOT / "kb" / "worlds" / "balance.yaml").resolve()


def test_pybullet_is_only_an_extra():
    project = _pyproject()["project"]
    assert not any("pybullet" in d for d in project["dependencies"])
    assert any("pybullet" in d for d in project["optional-dependencies"]["sim"])

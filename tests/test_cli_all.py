"""The command line's modules declare their public names too: every module under
src/rsrkit/cli has an ``__all__`` that lists exactly the names it defines without a
leading underscore (a subcommand's NAME, HELP, add_arguments and run, and the constants
tests and other modules read), besides names it re-exports."""

from __future__ import annotations

import ast
import importlib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
CLI = ROOT / "src" / "rsrkit" / "cli"
MODULES = sorted(CLI.glob("*.py"))


def _declared(tree: ast.Module) -> tuple[list[str] | None, set[str], set[str]]:
    """(``__all__`` or None, the top-level names the module defines, those it imports)."""
    declared, defined, imported = None, set(), set()
    for node in tree.body:
        if isinstance(node, ast.ImportFrom):
            imported |= {alias.asname or alias.name for alias in node.names}
        elif isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            defined.add(node.name)
        elif isinstance(node, (ast.Assign, ast.AnnAssign)):
            targets = node.targets if isinstance(node, ast.Assign) else [node.target]
            for target in targets:
                if isinstance(target, ast.Tuple):  # VELOCITY, ACCELERATION = ...
                    defined |= {t.id for t in target.elts if isinstance(t, ast.Name)}
                elif isinstance(target, ast.Name) and target.id == "__all__":
                    declared = list(ast.literal_eval(node.value)) if node.value else []
                elif isinstance(target, ast.Name):
                    defined.add(target.id)
    return declared, defined, imported


def test_the_walk_sees_every_subcommand():
    from rsrkit.cli import SUBCOMMANDS

    assert {f"{name}.py" for name in SUBCOMMANDS} <= {p.name for p in MODULES}


@pytest.mark.parametrize("path", MODULES, ids=lambda p: p.stem)
def test_all_lists_the_public_names_the_module_defines(path):
    declared, defined, imported = _declared(ast.parse(path.read_text()))
    assert declared is not None, f"{path.name} declares no __all__"
    assert len(declared) == len(set(declared)), declared
    public = {name for name in defined if not name.startswith("_")}
    assert set(declared) - defined - imported == set(), f"{path.name}: neither defined nor imported"
    assert public - set(declared) == set(), f"{path.name}: public but not in __all__"
    if path.stem != "__main__":  # importing it would run the command line
        module = importlib.import_module(f"rsrkit.cli.{path.stem}".removesuffix(".__init__"))
        assert all(hasattr(module, name) for name in declared)


def test_every_subcommand_exports_what_the_parser_uses():
    from rsrkit.cli import SUBCOMMANDS

    for name in SUBCOMMANDS:
        module = importlib.import_module(f"rsrkit.cli.{name}")
        assert {"NAME", "HELP", "add_arguments", "run"} <= set(module.__all__), name

"""The API reference shows every public name (issue 24).

docs/hooks/api.py writes the reference pages from the sources' ``__all__`` (it reads them
with ``ast``). Here the package is imported and walked independently (``pkgutil``), and
every name of every public module's runtime ``__all__`` must be in the generated pages:
rendered in its module's ``::: module`` block, or listed as a re-export linked to the block
that renders the very same object. No mkdocs build is needed (test_architecture.py runs
the strict build, which fails on a broken link).
"""

from __future__ import annotations

import ast
import importlib
import inspect
import pkgutil
import re
import sys
from pathlib import Path

import pytest
import yaml

import rsrkit

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "docs" / "hooks"))
import api  # noqa: E402  (docs/hooks/api.py, the generator)

_BLOCK = re.compile(r"^::: (\S+)\n    options:\n((?:      .*\n)+)", re.M)
_LINK = re.compile(r"^\| \[`(\w+)`\]\[([\w.]+)\] \|", re.M)


def _public_module_names() -> list[str]:
    names = ["rsrkit"]
    for info in pkgutil.walk_packages(rsrkit.__path__, "rsrkit."):
        parts = info.name.split(".")
        if any(p.startswith("_") for p in parts) or (parts[1] == "cli" and len(parts) > 2):
            continue
        names.append(info.name)
    return sorted(names)


PUBLIC = _public_module_names()


@pytest.fixture(scope="module")
def reference() -> tuple[dict[str, list[str]], dict[str, dict[str, str]]]:
    """From the generated pages: module -> rendered members, module -> {re-export: link}."""
    rendered: dict[str, list[str]] = {}
    exported: dict[str, dict[str, str]] = {}
    for text in api.pages().values():
        blocks = list(_BLOCK.finditer(text))
        for k, block in enumerate(blocks):
            name, options = block.group(1), block.group(2)
            assert name not in rendered, f"{name} is rendered twice"
            rendered[name] = re.findall(r"^        - (\w+)$", options, re.M)
            end = blocks[k + 1].start() if k + 1 < len(blocks) else len(text)
            exported[name] = dict(_LINK.findall(text[block.end() : end]))
    return rendered, exported


def test_the_walk_finds_the_modules_the_guides_use():
    for name in [
        "rsrkit.viz.explorer",
        "rsrkit.core.dynamics.inverse_dynamics",
        "rsrkit.rsr.design.search",
        "rsrkit.core.io.example_robots",
        "rsrkit.limits",
        "rsrkit.rsr.dof",
        "rsrkit.cli",  # main(argv), the command line in-process
    ]:
        assert name in PUBLIC
    # The subcommand modules are the command line's plumbing, documented in docs/cli.md.
    assert not [name for name in PUBLIC if name.startswith("rsrkit.cli.")]
    assert len(PUBLIC) >= 100, len(PUBLIC)


def test_every_public_module_has_a_block(reference):
    rendered, _ = reference
    assert sorted(rendered) == PUBLIC


@pytest.mark.parametrize("name", PUBLIC)
def test_every_name_of_all_is_in_the_reference(name, reference):
    rendered, exported = reference
    module = importlib.import_module(name)
    assert hasattr(module, "__all__"), f"{name} has no __all__"
    mine, links = rendered[name], exported[name]
    assert not set(mine) & set(links), f"{name}: rendered and linked: {set(mine) & set(links)}"
    assert sorted([*mine, *links]) == sorted(module.__all__), name
    for public, target in links.items():
        home, _, attr = target.rpartition(".")
        if target in rendered:  # a submodule, rendered on its own
            assert getattr(module, public) is importlib.import_module(target)
            continue
        assert attr in rendered.get(home, []), f"{name}.{public} links to {target}: not rendered"
        obj = getattr(importlib.import_module(home), attr)
        assert getattr(module, public) is obj, f"{name}.{public} is not {target}"


def test_the_landing_page_lists_the_top_level_names_with_a_summary():
    page = api.pages()["api/index.md"]
    rows = {m.group(1): m.group(0) for m in re.finditer(r"^\| \[`(\w+)`\].*$", page, re.M)}
    assert set(rows) == set(rsrkit.__all__)
    no_summary = [n for n, row in rows.items() if row.rstrip().endswith("|  |")]
    assert not no_summary, f"top-level names without a one-line summary: {no_summary}"


def test_every_page_is_in_the_navigation_and_the_hook_is_registered():
    config = yaml.load((ROOT / "mkdocs.yml").read_text(), Loader=yaml.BaseLoader)
    assert "docs/hooks/api.py" in config["hooks"]

    def leaves(node):
        if isinstance(node, str):
            yield node
        elif isinstance(node, list):
            for item in node:
                yield from leaves(item)
        elif isinstance(node, dict):
            for item in node.values():
                yield from leaves(item)

    listed = {p for p in leaves(config["nav"]) if p.startswith("api/")}
    assert listed == set(api.pages())
    # no hand-written page left to shadow a generated one
    assert not list((ROOT / "docs" / "api").glob("*.md"))


_ROLE = re.compile(r":(?:class|meth|func|mod|attr|data|exc|obj|const):`")
#: Public modules whose docstrings still hold Sphinx roles (shown as raw text): other parts
#: of issue 24 edit these files in the same round; ``python docs/hooks/crossrefs.py --write
#: FILE...`` converts them once merged.
ROLES_LEFT: set[str] = set()


def _docstrings(tree: ast.AST):
    for node in ast.walk(tree):
        if (
            isinstance(node, ast.Expr)
            and isinstance(node.value, ast.Constant)
            and isinstance(node.value.value, str)
        ):
            yield node.lineno, node.value.value


def test_docstrings_cross_reference_in_markdown_not_sphinx_roles():
    """A role such as ``:class:`Foo``` shows as raw text in the reference; ``[`Foo`][]``
    is the cross-reference mkdocstrings renders (and the strict build checks)."""
    found = {}
    for module in api.modules().values():
        rel = str(module.path.relative_to(api.SRC / "rsrkit"))
        tree = api.source_tree(module.path)
        hits = [line for line, text in _docstrings(tree) if _ROLE.search(text)]
        if hits:
            found[rel] = hits
    assert not set(found) - ROLES_LEFT, {k: v for k, v in found.items() if k not in ROLES_LEFT}
    # the list shrinks with the files: one converted leaves it
    assert not ROLES_LEFT - set(found), f"no roles left in {ROLES_LEFT - set(found)}"


_DOTTED = re.compile(r"(?<![\w./-])rsrkit(?:\.[A-Za-z_]\w*)+")
#: Dotted names in docstrings that are not Python paths -> what they are.
NOT_PATHS = {"rsrkit.design": "the design record of a loop sidecar (YAML keys)"}


def _resolves(path: str) -> bool:
    parts = path.split(".")
    for k in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:k]))
        except ImportError:
            continue
        for part in parts[k:]:
            if not hasattr(obj, part):
                return False
            obj = getattr(obj, part)
        return True
    return False


def test_every_rsrkit_path_a_docstring_names_exists():
    """``rsrkit.viewer.show(...)`` in an example raised AttributeError: a dotted path in a
    public docstring is a module or an attribute that exists."""
    wrong = []
    for module in api.modules().values():
        for line, text in _docstrings(api.source_tree(module.path)):
            for path in set(_DOTTED.findall(text)) - set(NOT_PATHS):
                if not _resolves(path):
                    wrong.append(f"{module.name} (docstring at line {line}): {path}")
    assert not wrong, "\n".join(wrong)


@pytest.mark.parametrize("name", PUBLIC)
def test_every_public_function_and_class_is_in_all(name):
    """A function or class a public module defines under a name without an underscore is
    public: it is in the module's ``__all__`` (hence in the reference)."""
    module = importlib.import_module(name)
    defined = [
        attr
        for attr, obj in vars(module).items()
        if not attr.startswith("_")
        and (inspect.isfunction(obj) or inspect.isclass(obj))
        and obj.__module__ == name
    ]
    assert not set(defined) - set(module.__all__), f"{name}: public but not in __all__"

"""The API reference, generated from ``__all__`` so that a public name cannot be left out.

mkdocs calls ``on_files`` (``hooks:`` in mkdocs.yml): it adds one page per package of
``src/rsrkit`` (``api/<package>.md``, grouped as ``PAGES`` says) and the landing page
``api/index.md``. Each page has one ``::: module`` block per public module, listing as
``members`` the names of its ``__all__`` that the module defines; the names a module
re-exports (``rsrkit.load``, ``rsrkit.core.Mechanism``) follow its block in a table,
linked to where they are documented, with their one-line summaries. The rule for
"public" is the one tests/test_architecture.py checks: no part of the path starts with
``_``, no ``__main__``, and not the command line (``rsrkit.cli``, documented as commands
in docs/cli.md).

Everything here reads the sources (``ast``), nothing imports rsrkit: the build does not
depend on the compiled modules, and tests/test_api_reference.py compares the result with
the ``__all__`` of the imported modules.
"""

from __future__ import annotations

import ast
import re
from dataclasses import dataclass
from functools import cache
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SRC = ROOT / "src"
PACKAGE = "rsrkit"

#: Page (under api/) -> (title, the packages whose modules it shows, in order). A module
#: goes to the page of the longest package prefix listed here.
PAGES: dict[str, tuple[str, tuple[str, ...]]] = {
    "index.md": ("API reference", ("rsrkit", "rsrkit.errors")),
    "core.md": ("Mechanism and loops (rsrkit.core)", ("rsrkit.core",)),
    "core.solve.md": ("Closing the loops (rsrkit.core.solve)", ("rsrkit.core.solve",)),
    "core.analysis.md": ("Analysis (rsrkit.core.analysis)", ("rsrkit.core.analysis",)),
    "core.dynamics.md": ("Dynamics (rsrkit.core.dynamics)", ("rsrkit.core.dynamics",)),
    "core.io.md": ("Files and robots (rsrkit.core.io)", ("rsrkit.core.io",)),
    "core.io.sdf.md": ("SDF conversion (rsrkit.core.io.sdf)", ("rsrkit.core.io.sdf",)),
    "core.calibration.md": ("Calibration (rsrkit.core.calibration)", ("rsrkit.core.calibration",)),
    "rsr.md": ("The 3-RSR family (rsrkit.rsr)", ("rsrkit.rsr",)),
    "rsr.design.md": ("Design synthesis (rsrkit.rsr.design)", ("rsrkit.rsr.design",)),
    "viz.md": ("Viewing and plots (rsrkit.viz)", ("rsrkit.viz",)),
    "viz.explorer.md": ("The explorer (rsrkit.viz.explorer)", ("rsrkit.viz.explorer",)),
    "interop.md": ("Other engines (rsrkit.interop)", ("rsrkit.interop",)),
    "reports.md": (
        "Reports, limits and the demo",
        ("rsrkit.reports", "rsrkit.limits", "rsrkit.demo", "rsrkit.demo_outputs"),
    ),
}


@dataclass(frozen=True)
class Module:
    """One public module as its source declares it."""

    name: str  # dotted, e.g. "rsrkit.core.mechanism"
    path: Path
    docstring: str
    all: tuple[str, ...]  # its __all__, in order (empty if it declares none)
    defined: frozenset[str]  # top-level names it defines (def, class, assignment)
    imported: dict[str, tuple[str, str]]  # name -> (absolute module, name there)

    @property
    def is_package(self) -> bool:
        return self.path.name == "__init__.py"


def _dotted(path: Path) -> str:
    parts = list(path.relative_to(SRC).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def is_public(name: str) -> bool:
    """Whether a dotted module name is part of the documented API."""
    parts = name.split(".")
    return (
        parts[0] == PACKAGE
        and not any(p.startswith("_") for p in parts[1:])
        and parts[:2] != [PACKAGE, "cli"]
    )


def _absolute(module: str, is_package: bool, node: ast.ImportFrom) -> str:
    if not node.level:
        return node.module or ""
    base = module.split(".")
    base = base if is_package else base[:-1]
    base = base[: len(base) - (node.level - 1)]
    return ".".join(base + ([node.module] if node.module else []))


def _top_level(body: list[ast.stmt]):
    """The statements of a module body, those under a top-level ``if``/``try`` included
    (``if TYPE_CHECKING:`` imports, optional-dependency fallbacks)."""
    for node in body:
        if isinstance(node, ast.If):
            yield from _top_level(node.body + node.orelse)
        elif isinstance(node, ast.Try):
            yield from _top_level(node.body + node.orelse + node.finalbody)
            for handler in node.handlers:
                yield from _top_level(handler.body)
        else:
            yield node


@cache
def source_tree(path: Path) -> ast.Module:
    """The parsed source of a file (read once)."""
    return ast.parse(path.read_text(encoding="utf-8"))


def _parse(path: Path) -> Module:
    name = _dotted(path)
    tree = source_tree(path)
    names: list[str] = []
    defined: set[str] = set()
    imported: dict[str, tuple[str, str]] = {}
    for node in _top_level(tree.body):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            defined.add(node.name)
        elif isinstance(node, (ast.Assign, ast.AnnAssign)):
            targets = node.targets if isinstance(node, ast.Assign) else [node.target]
            for target in targets:
                if isinstance(target, ast.Name):
                    defined.add(target.id)
                    if target.id == "__all__" and node.value is not None:
                        names = list(ast.literal_eval(node.value))
        elif isinstance(node, ast.ImportFrom):
            source = _absolute(name, path.name == "__init__.py", node)
            for alias in node.names:
                imported[alias.asname or alias.name] = (source, alias.name)
    return Module(
        name,
        path,
        ast.get_docstring(tree) or "",
        tuple(names),
        frozenset(defined),
        imported,
    )


@cache
def modules() -> dict[str, Module]:
    """Every public module of the package, by dotted name, sorted."""
    every = _every_module()
    return {
        name: every[name]
        for name in sorted(every)
        if is_public(name) and every[name].path.stem != "__main__"
    }


@cache
def _every_module() -> dict[str, Module]:
    """Every module of the package, private ones included (re-exports start there)."""
    return {_dotted(p): _parse(p) for p in sorted((SRC / PACKAGE).rglob("*.py"))}


def defining_module(module: str, name: str) -> str | None:
    """The module that defines ``name`` as seen from ``module`` (following re-exports),
    or None when it comes from outside rsrkit."""
    every = _every_module()
    seen = set()
    while (module, name) not in seen:
        seen.add((module, name))
        m = every.get(module)
        if m is None:
            return None
        if name in m.defined:
            return module
        if name in m.imported:
            module, name = m.imported[name]
            continue
        sub = f"{module}.{name}"  # a submodule reached as an attribute of its package
        return sub if sub in every else None
    return None


def documented_at(module: str, name: str) -> str:
    """The identifier under which a public name of ``module`` is rendered: where it is
    defined when that module is public, else in ``module`` itself."""
    home = defining_module(module, name)
    if home is not None and home == f"{module}.{name}":
        return home  # a submodule
    if home is not None and is_public(home) and name in _every_module()[home].all:
        return f"{home}.{name}"
    return f"{module}.{name}"


def own_members(module: Module) -> list[str]:
    """The names of ``module.__all__`` rendered in the module's own block."""
    return [n for n in module.all if documented_at(module.name, n) == f"{module.name}.{n}"]


def page_of(module: str) -> str:
    """The page (under api/) that shows ``module``."""
    best, length = "index.md", 0
    for page, (_, packages) in PAGES.items():
        for package in packages:
            if (module == package or module.startswith(package + ".")) and len(package) > length:
                best, length = page, len(package)
    return best


def _comment_above(path: Path, line: int) -> str:
    """The ``#:`` comment lines right above line ``line`` (1-based) of a file."""
    lines = path.read_text(encoding="utf-8").splitlines()[: line - 1]
    found = []
    while lines and lines[-1].lstrip().startswith("#:"):
        found.insert(0, lines.pop().lstrip()[2:].strip())
    return " ".join(found)


def _summary(module: str, name: str) -> str:
    """The first line of the docstring of what ``name`` refers to (source-level)."""
    home = defining_module(module, name)
    every = _every_module()
    if home is None:
        return ""
    if home == f"{module}.{name}" or (home in every and name not in every[home].defined):
        text = every[home].docstring if home in every else ""
    else:
        tree = source_tree(every[home].path)
        text = ""
        for k, node in enumerate(tree.body):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
                if node.name == name:
                    text = ast.get_docstring(node) or ""
            elif isinstance(node, (ast.Assign, ast.AnnAssign)):
                targets = node.targets if isinstance(node, ast.Assign) else [node.target]
                if any(isinstance(t, ast.Name) and t.id == name for t in targets):
                    text = _comment_above(every[home].path, node.lineno)
                    following = tree.body[k + 1] if k + 1 < len(tree.body) else None
                    if not text and (
                        isinstance(following, ast.Expr)
                        and isinstance(following.value, ast.Constant)
                        and isinstance(following.value.value, str)
                    ):
                        text = following.value.value
    first = " ".join(text.strip().split("\n\n")[0].split())
    # cross-references resolve in their docstring's scope only: plain code here
    first = re.sub(r"\[(`[^`]*`)\]\[[^\]]*\]", r"\1", first)
    first = re.sub(r":\w+:`~?([^`]*)`", r"`\1`", first)
    return first.replace("|", "\\|")


def _block(module: Module) -> str:
    members = own_members(module)
    lines = [f"::: {module.name}", "    options:"]
    if members:
        lines.append("      members:")
        lines += [f"        - {n}" for n in members]
    else:
        lines.append("      members: false")
    return "\n".join(lines)


def _exports_table(module: Module) -> str:
    rows = [
        (n, documented_at(module.name, n))
        for n in module.all
        if documented_at(module.name, n) != f"{module.name}.{n}"
    ]
    if not rows:
        return ""
    out = [
        f"`{module.name}` exports, documented where they are defined:",
        "",
        "| Name | Defined in | Summary |",
        "| --- | --- | --- |",
    ]
    for name, target in rows:
        where = target.rsplit(".", 1)[0]
        summary = _summary(module.name, name)
        out.append(f"| [`{name}`][{target}] | `{where}` | {summary} |")
    return "\n".join(out)


_INTRO = """\
Every public name of rsrkit, one page per package, generated from each public module's
`__all__`: a name a module exports but defines elsewhere is listed
under it and linked to where it is documented. The names a newcomer needs are exported
by the top-level package, below; units are SI and radians throughout. The pages:"""


def pages() -> dict[str, str]:
    """The generated pages: path under docs/ -> Markdown."""
    by_page: dict[str, list[Module]] = {page: [] for page in PAGES}
    for module in modules().values():
        by_page[page_of(module.name)].append(module)
    out = {}
    for page, found in by_page.items():
        title = PAGES[page][0]
        parts = [f"# {title}", "", "<!-- generated by docs/hooks/api.py from __all__ -->", ""]
        if page == "index.md":
            parts += [_INTRO, ""]
            parts += [f"- [{PAGES[p][0]}]({p})" for p in PAGES if p != "index.md"]
            parts.append("")
        for module in found:
            table = _exports_table(module)
            parts += [_block(module), ""]
            if table:
                parts += [table, ""]
        out[f"api/{page}"] = "\n".join(parts)
    return out


def on_files(files, config):  # mkdocs hook
    from mkdocs.exceptions import PluginError
    from mkdocs.structure.files import File

    for cached in (source_tree, modules, _every_module):  # `mkdocs serve` rebuilds in-process
        cached.cache_clear()
    for src_uri, content in pages().items():
        if files.get_file_from_path(src_uri) is not None:
            raise PluginError(f"docs/{src_uri} is generated from __all__: remove the file")
        files.append(File.generated(config, src_uri, content=content))
    return files

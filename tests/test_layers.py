"""Every import of every module against the layer table of docs/architecture.md, and no cycle
between layers.

The table is read from the document itself, so the document is the rule. Imports are read with ast,
not by importing: those inside functions and `if TYPE_CHECKING:` blocks count too (a late import is
still a dependency), and the test needs none of the project's dependencies installed."""
from __future__ import annotations

import ast
import functools
import importlib.util
import re
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
TABLE = ROOT / "docs" / "architecture.md"
ANYTHING = "*"
PROJECT_PACKAGES = ("bodyformer", "service")  # the import names whose modules are the project's


@dataclass(frozen=True)
class Layer:
    name: str
    files: tuple[str, ...]  # paths from the root; a folder ends with "/"
    may_import: frozenset[str]  # layers and third-party top-level modules; ANYTHING for clients


@dataclass(frozen=True)
class Import:
    source: Path  # the importing file, from the root
    line: int
    module: str  # the imported module's dotted name (resolved for relative imports)


def read_table(text: str) -> list[Layer]:
    """The rows of the first table under the "## Layers" heading."""
    section = re.split(r"^## Layers.*$", text, maxsplit=1, flags=re.M)[1]
    section = re.split(r"^## ", section, maxsplit=1, flags=re.M)[0]
    lines = section.splitlines()
    first = next(i for i, line in enumerate(lines) if line.startswith("|"))
    rows = []
    for line in lines[first:]:  # the first table: its lines up to the first that is not a row
        if not line.startswith("|"):
            break
        rows.append(line)
    header = [cell.strip() for cell in rows[0].strip("|").split("|")]
    name, files, may = (header.index(column) for column in ("layer", "files", "may import"))
    layers = []
    for row in rows[2:]:  # past the header and its --- line
        cells = [cell.strip() for cell in row.strip("|").split("|")]
        ticked = [re.findall(r"`([^`]+)`", cells[i]) for i in (name, files, may)]
        layers.append(Layer(ticked[0][0], tuple(ticked[1]), frozenset(ticked[2])))
    return layers


def python_files() -> list[Path]:
    """Every module a row could name: all of each top-level package and of each folder the table
    names, and the top-level scripts."""
    folders = {p.parent for p in ROOT.glob("*/__init__.py")} | {ROOT / d for d in ("bench", "scripts", "examples",
                                                                                   "tests")}
    found = {p for folder in folders for p in folder.rglob("*.py")} | set(ROOT.glob("*.py"))
    return sorted(p.relative_to(ROOT) for p in found if not any(part.startswith(".") for part in p.parts))


def layer_of(path: Path, layers: list[Layer]) -> Layer | None:
    """The row naming `path` itself, else the one naming the folder closest above it."""
    text = path.as_posix()
    matches = [(len(f), layer) for layer in layers for f in layer.files
               if text == f or (f.endswith("/") and text.startswith(f))]
    return max(matches, key=lambda match: match[0])[1] if matches else None


def module_name(path: Path) -> str:
    parts = path.with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def imports(path: Path, modules: dict[str, Path]) -> list[Import]:
    """Every import in the file, anywhere in it; `from X import Y` counts as importing X.Y where that
    is a module (`from bodyformer import constants`), else X."""
    tree = ast.parse((ROOT / path).read_text(), str(path))
    package = module_name(path) if path.name == "__init__.py" else module_name(path).rpartition(".")[0]
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found += [Import(path, node.lineno, alias.name) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:  # relative: from the package, one level up per dot past the first
                base = package.split(".")[:len(package.split(".")) - node.level + 1]
                module = ".".join(base + ([node.module] if node.module else []))
            else:
                module = node.module
            for alias in node.names:
                child = f"{module}.{alias.name}"
                found.append(Import(path, node.lineno, child if child in modules else module))
    return list(dict.fromkeys(found))  # `from x import a, b` once


@functools.cache
def project_imports() -> tuple[list[Layer], dict[Path, Layer], list[tuple[Import, Layer | None]]]:
    """The table, each file's layer, and each import of a project package with the layer it reaches
    (None for a third-party module)."""
    layers = read_table(TABLE.read_text())
    files = python_files()
    owners = {path: layer_of(path, layers) for path in files}
    unowned = [str(path) for path, layer in owners.items() if layer is None]
    assert not unowned, f"no row of {TABLE.name}'s layer table names these modules: {unowned}"
    modules = {module_name(path): path for path in files if path.parts[0] in PROJECT_PACKAGES}
    reached = []
    for path in files:
        for found in imports(path, modules):
            top = found.module.split(".")[0]
            if top in PROJECT_PACKAGES:
                # the closest module that exists: the gRPC stubs (service._generated) are built, not tracked
                parts = found.module.split(".")
                target = next(modules[name] for name in (".".join(parts[:n]) for n in range(len(parts), 0, -1))
                              if name in modules)
                reached.append((found, owners[target]))
            elif top not in sys.stdlib_module_names:
                reached.append((found, None))
    return layers, owners, reached


def test_the_table_names_layers_or_modules_something_imports():
    # a layer's name misspelt in a row would otherwise read as a third-party module nobody imports
    layers, _, reached = project_imports()
    names = {layer.name for layer in layers}
    imported = {found.module.split(".")[0] for found, target in reached if target is None}
    unknown = {name for layer in layers for name in layer.may_import} - names - imported - {ANYTHING}
    unknown = {name for name in unknown if importlib.util.find_spec(name) is None}  # e.g. the stubs' not yet built
    assert not unknown, f"the layer table names {sorted(unknown)}: no layer, nothing imports them, not installed"


def test_every_import_is_one_the_table_allows():
    _, owners, reached = project_imports()
    broken = []
    for found, target in reached:
        layer = owners[found.source]
        allowed = layer.may_import
        name = found.module.split(".")[0] if target is None else target.name
        if ANYTHING not in allowed and name != layer.name and name not in allowed:
            broken.append(f"{found.source}:{found.line} imports {found.module} ({name}): "
                          f"{layer.name} may import {', '.join(sorted(allowed)) or 'nothing'}")
    assert not broken, "imports the layer table (docs/architecture.md) does not allow:\n" + "\n".join(broken)


def cycles(edges: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one node (Tarjan's algorithm)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    found: list[list[str]] = []

    def visit(node: str) -> None:
        index[node] = low[node] = len(index)
        stack.append(node)
        for successor in edges.get(node, ()):
            if successor not in index:
                visit(successor)
                low[node] = min(low[node], low[successor])
            elif successor in stack:
                low[node] = min(low[node], index[successor])
        if low[node] == index[node]:
            component = []
            while not component or component[-1] != node:
                component.append(stack.pop())
            if len(component) > 1:
                found.append(sorted(component))

    for node in sorted(edges):
        if node not in index:
            visit(node)
    return found


def test_no_cycle_between_layers():
    layers, owners, reached = project_imports()
    edges: dict[str, set[str]] = {}
    where: dict[tuple[str, str], str] = {}
    for found, target in reached:
        source = owners[found.source].name
        if target is not None and target.name != source:
            edges.setdefault(source, set()).add(target.name)
            where.setdefault((source, target.name), f"{found.source}:{found.line}")
    loops = cycles(edges)
    assert not loops, "cycles between layers: " + "; ".join(
        " <-> ".join(loop) + " (" + ", ".join(v for (a, b), v in where.items() if a in loop and b in loop) + ")"
        for loop in loops)
    # and the table itself allows none, so no change that keeps to it can make one
    allowed = {layer.name: set(layer.may_import) & {other.name for other in layers} - {layer.name}
               for layer in layers if ANYTHING not in layer.may_import}
    assert not cycles(allowed), f"the layer table allows cycles: {cycles(allowed)}"


@pytest.mark.parametrize("source, expected", [
    ("| layer | holds | files | may import |\n| --- | --- | --- | --- |\n"
     "| `a` | x | `pkg/`, `a.py` | `numpy`, `b` |\n| `b` | y | `pkg/b.py` | nothing |\n",
     [Layer("a", ("pkg/", "a.py"), frozenset({"numpy", "b"})), Layer("b", ("pkg/b.py",), frozenset())]),
])
def test_the_table_reader_reads_rows_as_written(source, expected):
    assert read_table("# t\n\n## Layers\n\nsome text\n\n" + source + "\n## Next\n| `c` | | | |\n") == expected
    layers = read_table("## Layers\n" + source)
    assert layer_of(Path("pkg/b.py"), layers).name == "b"  # a file's own row before its folder's
    assert layer_of(Path("pkg/a/x/y.py"), layers).name == "a"
    assert layer_of(Path("pkg2/c.py"), layers) is None  # a folder's name is a whole name


def test_a_cycle_is_found():
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert cycles({"a": {"b"}, "b": set()}) == []

"""The Python package's layers: imports go one way (cli -> bench, report, analysis -> sim ->
quadfmu), the three middle subpackages do not import each other, no module imports another in
a cycle, and only cli/ holds command lines."""

import ast
import pathlib

import pytest

import quadfmu

PACKAGE = pathlib.Path(quadfmu.__file__).parent
RANK = {"quadfmu": 0, "sim": 1, "analysis": 2, "report": 2, "bench": 2, "cli": 3}


def module_name(path: pathlib.Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES = {module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def layer(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else "quadfmu"


def imports(module: str) -> set[str]:
    """The quadfmu modules `module` imports, anywhere in its body (relative imports resolved)."""
    path = MODULES[module]
    package = module if path.name == "__init__.py" else module.rsplit(".", 1)[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                base = ".".join(package.split(".")[: len(package.split(".")) - node.level + 1] + ([base] if base else []))
            names = [f"{base}.{a.name}" if f"{base}.{a.name}" in MODULES else base for a in node.names]
        else:
            continue
        found |= {n for n in names if n in MODULES and n != module}
    return found


def test_every_module_is_in_a_known_layer():
    assert {layer(m) for m in MODULES} == set(RANK)
    assert all(p.parent == PACKAGE or p.parent.parent == PACKAGE for p in MODULES.values())  # no deeper nesting


@pytest.mark.parametrize("module", sorted(MODULES))
def test_imports_point_down_the_layers(module):
    for target in imports(module):
        if layer(target) == layer(module):
            continue
        assert RANK[layer(target)] < RANK[layer(module)], f"{module} imports {target}: {layer(module)} -> {layer(target)}"


def test_no_import_cycle():
    graph = {m: imports(m) for m in MODULES}
    state: dict[str, int] = {}

    def visit(m, trail):
        state[m] = 1
        for n in graph[m]:
            assert state.get(n) != 1, " -> ".join(trail + [m, n])
            if n not in state:
                visit(n, trail + [m])
        state[m] = 2

    for m in graph:
        if m not in state:
            visit(m, [])


def test_only_cli_modules_have_a_command_line():
    for module, path in MODULES.items():
        tree = ast.parse(path.read_text())
        has_main = any(isinstance(n, ast.FunctionDef) and n.name == "main" for n in tree.body)
        parses = any(isinstance(n, ast.alias) and n.name == "argparse" for n in ast.walk(tree))
        runs = any(isinstance(n, ast.If) and "__main__" in ast.unparse(n.test) for n in tree.body)
        if layer(module) != "cli" or module == "quadfmu.cli":
            assert not (has_main or parses or runs), f"{module} has a command line; it belongs in quadfmu.cli"
        elif module != "quadfmu.cli.options":
            assert has_main and runs, f"{module} is in cli/ but is not a command (main and __main__)"

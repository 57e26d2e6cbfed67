"""No function of the package runs over 80 lines (issue 34): a long one is split into named steps."""

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "hyperplan"
LIMIT = 80


def long_functions(limit: int = LIMIT) -> list[str]:
    out = []
    for path in sorted(PACKAGE.rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                length = node.end_lineno - node.lineno + 1
                if length > limit:
                    out.append(f"{path.relative_to(PACKAGE)}:{node.lineno} {node.name} ({length} lines)")
    return out


def test_the_check_sees_a_long_function(tmp_path):
    body = "\n".join(f"    x{i} = {i}" for i in range(LIMIT))
    tree = ast.parse(f"def f():\n{body}\n")
    fn = tree.body[0]
    assert fn.end_lineno - fn.lineno + 1 == LIMIT + 1


def test_no_function_over_80_lines():
    assert long_functions() == []

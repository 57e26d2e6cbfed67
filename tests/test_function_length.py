"""No function of the package runs over 80 lines (issue 34): a long one is split into named steps."""

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "hyperplan"
LIMIT = 80


def long_functions(root: Path = PACKAGE, limit: int = LIMIT) -> list[str]:
    out = []
    for path in sorted(root.rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                length = node.end_lineno - node.lineno + 1
                if length > limit:
                    out.append(f"{path.relative_to(root)}:{node.lineno} {node.name} ({length} lines)")
    return out


def test_the_check_sees_a_long_function_and_passes_a_short_one(tmp_path):
    (tmp_path / "m.py").write_text("def long():\n" + "".join(f"    x{i} = {i}\n" for i in range(LIMIT))
                                   + "\n\ndef short():\n" + "".join(f"    y{i} = {i}\n" for i in range(LIMIT - 1)))
    assert long_functions(tmp_path) == [f"m.py:1 long ({LIMIT + 1} lines)"]


def test_no_function_over_80_lines():
    assert long_functions() == []

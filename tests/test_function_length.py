"""No function of the package runs over 80 lines, nor one of the native engine's C++ over 100 (issue 34):
a long one is split into named steps."""

import ast
import re
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "hyperplan"
LIMIT = 80
NATIVE = PACKAGE / "engines" / "native" / "src"
CPP_LIMIT = 100
#: functions allowed over the limit for now (the vampspeed branch split the last two, SphereChecker's
#: constructor and collides())
CPP_ALLOWED: set[tuple[str, str]] = set()


def long_functions(root: Path = PACKAGE, limit: int = LIMIT) -> list[str]:
    out = []
    for path in sorted(root.rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                length = node.end_lineno - node.lineno + 1
                if length > limit:
                    out.append(f"{path.relative_to(root)}:{node.lineno} {node.name} ({length} lines)")
    return out


# -- C++: a brace-matching scan, enough for our own sources (no parser) ---------------------------
_LITERALS = re.compile(r'//[^\n]*|/\*.*?\*/|R"(\w*)\(.*?\)\1"|"(?:\\.|[^"\\\n])*"|\'(?:\\.|[^\'\\\n])*\''
                       r'|^[ \t]*#[^\n]*', re.S | re.M)
_SCOPE = re.compile(r"(?:template\s*<.*>\s*)?(?:namespace|class|struct|union|enum|extern)\b", re.S)
_CONTROL = re.compile(r"(?:if|for|while|switch|catch|do|else|try)\b")
_ACCESS = re.compile(r"\s*(?:public|private|protected)\s*:(?!:)")


def _blanked(source: str) -> str:
    """The source with comments, string and character literals and preprocessor lines made spaces
    (newlines kept, so offsets still give line numbers)."""
    return _LITERALS.sub(lambda m: re.sub(r"[^\n]", " ", m.group()), source)


def _outside_parens(text: str) -> str:
    depth, out = 0, []
    for ch in text:
        depth += ch == "("
        out.append(ch if depth == 0 else " ")
        if ch == ")" and depth:
            depth -= 1
    return "".join(out)


def _is_function(head: str) -> bool:
    """Whether the text before a ``{`` at namespace or class scope heads a function body (not a class,
    namespace, control statement or initialiser such as ``x = {...}``)."""
    if not head or _SCOPE.match(head) or _CONTROL.match(head) or "(" not in head:
        return False
    return "=" not in _outside_parens(head).replace("operator", "")


def _name(head: str) -> str:
    while re.search(r"<[^<>]*>", head):
        head = re.sub(r"<[^<>]*>", "", head)
    words = head[:head.find("(")].split() if "(" in head else []
    return words[-1] if words else "?"


def cpp_functions(source: str) -> list[tuple[str, int, int]]:
    """(name, first line, last line) of every function body at namespace or class scope; a lambda or a
    local class is part of the function it is in. First line: the declaration's first (a ``template``
    line included); last: the closing brace's."""
    text = _blanked(source)
    out, stack, head_at = [], [], 0   # stack: (is a function, where its head starts)
    for i, ch in enumerate(text):
        if ch == ";":
            head_at = i + 1
        elif ch == "{":
            access = _ACCESS.match(text, head_at)
            if access:
                head_at = access.end()
            start = head_at + len(text[head_at:i]) - len(text[head_at:i].lstrip())
            in_function = any(f for f, _ in stack)
            stack.append((not in_function and _is_function(text[start:i].strip()), start))
            head_at = i + 1
        elif ch == "}":
            if not stack:
                raise ValueError(f"unbalanced '}}' on line {text.count(chr(10), 0, i) + 1}")
            function, start = stack.pop()
            if function:
                out.append((_name(text[start:i]), text.count("\n", 0, start) + 1, text.count("\n", 0, i) + 1))
            head_at = i + 1
    if stack:
        raise ValueError("unbalanced '{'")
    return out


def long_cpp_functions(root: Path = NATIVE, limit: int = CPP_LIMIT) -> list[tuple[str, str, int, int]]:
    """(file, function, first line, lines) of every C++ function under ``root`` over ``limit`` lines."""
    out = []
    for path in sorted(p for p in root.rglob("*") if p.suffix in (".cpp", ".hpp", ".h", ".cc")):
        for name, first, last in cpp_functions(path.read_text()):
            if last - first + 1 > limit:
                out.append((str(path.relative_to(root)), name, first, last - first + 1))
    return out


def test_the_check_sees_a_long_function_and_passes_a_short_one(tmp_path):
    (tmp_path / "m.py").write_text("def long():\n" + "".join(f"    x{i} = {i}\n" for i in range(LIMIT))
                                   + "\n\ndef short():\n" + "".join(f"    y{i} = {i}\n" for i in range(LIMIT - 1)))
    assert long_functions(tmp_path) == [f"m.py:1 long ({LIMIT + 1} lines)"]


def test_no_function_over_80_lines():
    assert long_functions() == []


def test_the_cpp_scan_finds_functions_not_classes_lambdas_or_braces_in_text():
    source = '''#include <map>
namespace hp {
namespace {
// a comment with a { brace
const std::map<int, int> kTable = {{1, 2}, {3, 4}};
template <typename T>
std::function<std::string()> make(T x) {
    auto f = [x](int y) { return y; };
    if (x) { return "}"; }
    return nullptr;
}
}  // namespace
class Poller {
public:
    Poller(int a) : a_(a) {
        for (;;) {}
    }
    int get() const override { return '{'; }
private:
    struct Inner { int f() { return 1; } };
    int a_;
};
bool World::firstContact(const double* q,
                         std::string* what) const {
    /* } */
    return true;
}
}  // namespace hp
'''
    assert cpp_functions(source) == [("make", 6, 11), ("Poller", 15, 17), ("get", 18, 18), ("f", 20, 20),
                                     ("World::firstContact", 23, 27)]


def test_the_cpp_check_sees_a_function_over_100_lines(tmp_path):
    body = "".join(f"    x += {i};\n" for i in range(CPP_LIMIT - 2))
    (tmp_path / "a.cpp").write_text(f"int longer(int x) {{\n{body}    x += 1;\n}}\nint ok(int x) {{\n{body}}}\n")
    assert long_cpp_functions(tmp_path) == [("a.cpp", "longer", 1, CPP_LIMIT + 1)]


def test_no_cpp_function_over_100_lines():
    found = long_cpp_functions()
    assert [f for f in found if (f[0], f[1]) not in CPP_ALLOWED] == []


def test_the_allow_list_names_only_long_functions():
    """An entry of CPP_ALLOWED whose function is short now is stale: remove it."""
    long = {(f[0], f[1]) for f in long_cpp_functions()}
    assert CPP_ALLOWED <= long, f"no longer over {CPP_LIMIT} lines, remove from CPP_ALLOWED: {CPP_ALLOWED - long}"

#!/usr/bin/env python3
"""Checks that no function body in src/ is longer than the limit (docs/architecture.md: one
function per step). Prints every function over the warning length as file:line: name (lines),
and exits 1 if any is over the limit.

    tools/check_function_length.py [src-dir] [--limit 100] [--warn 80]

A function is a brace block at namespace or class scope whose opening line (or the lines just
before it) holds a parameter list: `name(...) ... {`. Lambdas and blocks inside a function count
towards the function that holds them. Comments, strings and character literals are blanked
before braces are counted, so a brace in a message does not open a block.
"""
import argparse
import pathlib
import re
import sys

# Blanks comments, string and character literals (raw strings included), keeping newlines.
TOKEN = re.compile(
    r'//[^\n]*|/\*.*?\*/|R"(?P<delim>[^(]*)\(.*?\)(?P=delim)"|"(?:\\.|[^"\\\n])*"|'
    r"'(?:\\.|[^'\\\n])*'",
    re.S,
)


def blank(text: str) -> str:
    return TOKEN.sub(lambda m: re.sub(r"[^\n]", " ", m.group(0)), text)


# Scopes that hold functions rather than being one.
SCOPE = re.compile(r"\b(namespace|struct|class|union|enum)\b[^;(){}]*$")
SIGNATURE = re.compile(r"([A-Za-z_~][\w:<>~]*|operator\s*[^\s(]+)\s*\(")


def functions(text: str):
    """Yields (name, first line, line count) for each function body in `text`."""
    code = blank(text)
    # Depth of scope braces (namespace, class) versus function braces.
    stack = []  # per open brace: True if it opens a function body
    start = 0  # where the text before the current brace begins
    in_function = 0
    line_of = lambda pos: code.count("\n", 0, pos) + 1
    for m in re.finditer(r"[{};]", code):
        ch, pos = m.group(0), m.start()
        if ch == ";":
            if not in_function:
                start = pos + 1
            continue
        if ch == "{":
            head = code[start:pos]
            if in_function:
                stack.append((False, pos, None))
            elif SCOPE.search(head.strip().splitlines()[-1] if head.strip() else "") or "=" in head.split(")")[-1] and "(" not in head:
                stack.append((False, pos, None))
            else:
                sig = SIGNATURE.findall(head)
                # A parameter list before the brace: a function body (constructors with
                # initialiser lists included); else an initialiser or an enum body.
                if sig and ")" in head:
                    name = sig[0].strip()
                    stack.append((True, pos, name))
                    in_function += 1
                else:
                    stack.append((False, pos, None))
            start = pos + 1
        else:  # "}"
            if not stack:
                continue
            is_function, open_pos, name = stack.pop()
            if is_function:
                in_function -= 1
                first, last = line_of(open_pos), line_of(pos)
                yield name, first, last - first + 1
            if not in_function:
                start = pos + 1


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("src", nargs="?", default="src")
    parser.add_argument("--limit", type=int, default=100)
    parser.add_argument("--warn", type=int, default=80)
    args = parser.parse_args()
    over = 0
    rows = []
    for path in sorted(pathlib.Path(args.src).rglob("*")):
        if path.suffix not in (".h", ".cpp"):
            continue
        for name, line, count in functions(path.read_text()):
            if count > args.warn:
                rows.append((count, f"{path}:{line}: {name} ({count} lines)"))
                over += count > args.limit
    for count, row in sorted(rows, reverse=True):
        print(("OVER LIMIT  " if count > args.limit else "over warn   ") + row)
    print(f"check_function_length: {over} functions over {args.limit} lines")
    return 1 if over else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Lists the C++ function bodies of the repository that are longer than a limit, and fails when there is one.

Reads the .hpp, .hxx and .cpp files that git tracks, except those in test folders (a path component `test` or
`tests`), and prints each function body of more than --max lines (default 80) as

    file:line: name (L lines)

where line is that of the function's name and L counts the lines from the body's `{` to its `}`. The exit status
is 1 when any body is listed, 0 otherwise.

The reading is a brace-matching heuristic, not a parser: comments, string and character literals (raw strings
too) and preprocessor lines are blanked first, and of an #if group only the first branch is read. A `{` at
namespace or class scope opens a function body when what precedes it ends in a parameter list `)` (after
qualifiers such as const, noexcept, override, a trailing `-> type`, a requires clause) or in a constructor's
member-initialiser list. Everything inside a function body, lambdas and local classes included, counts toward
that function.

Usage: function_lengths.py [--max N] [path ...]   (paths limit the listing to files under them)
"""

import argparse
import bisect
import os
import re
import subprocess
import sys

EXTENSIONS = (".hpp", ".hxx", ".cpp")
TEST_FOLDERS = {"test", "tests"}
SCOPE_KEYWORDS = {"namespace", "class", "struct", "union", "enum", "extern"}
TRAILING_QUALIFIERS = {"const", "volatile", "noexcept", "override", "final", "mutable", "constexpr", "consteval"}
NOT_FUNCTION_NAMES = {
    "requires", "if", "for", "while", "switch", "catch", "return", "sizeof", "alignof", "decltype", "noexcept",
    "static_assert", "alignas", "throw", "__attribute__",
}
IDENTIFIER = re.compile(r"[A-Za-z_]\w*")
RAW_STRING_START = re.compile(r'(?:u8|[uUL])?R"([^()\\\s]{0,16})\(')


def quoted_end(text, i, quote):
    """The index after the literal that opens with `quote` at text[i] (escapes skipped; a line end closes it)."""
    n, j = len(text), i + 1
    while j < n and text[j] != quote and text[j] != "\n":
        j += 2 if text[j] == "\\" else 1
    return min(j + 1, n)


def strip_literals_and_comments(text):
    """The source with comments, string, character and raw string literals blanked (newlines kept)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c == '"' or c == "R" or c in "uUL":
            raw = RAW_STRING_START.match(text, i)
            if raw and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
                close = text.find(")" + raw.group(1) + '"', raw.end())
                j = n if close < 0 else close + len(raw.group(1)) + 2
                out.append(re.sub(r"[^\n]", " ", text[i:j]))
                i = j
            elif c == '"':
                j = quoted_end(text, i, '"')
                out.append(" " * (j - i))
                i = j
            else:
                out.append(c)
                i += 1
        elif c == "'":
            # A quote inside a number (1'000'000) is a digit separator, not a character literal.
            k = i
            while k > 0 and (text[k - 1].isalnum() or text[k - 1] in "_.'"):
                k -= 1
            if k < i and text[k].isdigit():
                out.append(c)
                i += 1
                continue
            j = quoted_end(text, i, "'")
            out.append(" " * (j - i))
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def strip_preprocessor(text):
    """The text with preprocessor lines blanked, and of each #if group every branch after the first."""
    lines = text.split("\n")
    result = []
    # One entry per open #if: whether the lines of its current branch are skipped.
    groups = []
    continued = False
    for line in lines:
        directive = line.lstrip()
        if continued or directive.startswith("#"):
            continued = line.endswith("\\")
            if directive.startswith("#"):
                word = directive[1:].lstrip().split(" ", 1)[0].split("(", 1)[0]
                if word in ("if", "ifdef", "ifndef"):
                    groups.append(bool(groups and groups[-1]))
                elif word in ("elif", "else", "elifdef", "elifndef") and groups:
                    groups[-1] = True
                elif word == "endif" and groups:
                    groups.pop()
            result.append(" " * len(line))
        elif groups and groups[-1]:
            result.append(" " * len(line))
        else:
            result.append(line)
    return "\n".join(result)


def skip_balanced_backward(text, end, open_char, close_char):
    """The index of the open_char matching the close_char at text[end - 1], or -1."""
    depth = 0
    for k in range(end - 1, -1, -1):
        if text[k] == close_char:
            depth += 1
        elif text[k] == open_char:
            depth -= 1
            if depth == 0:
                return k
    return -1


def remove_template_heads(head):
    """The head without its `template <...>` parameter lists."""
    while True:
        m = re.search(r"\btemplate\s*<", head)
        if not m:
            return head
        depth, parens, k = 0, 0, m.end() - 1
        while k < len(head):
            ch = head[k]
            if ch == "(":
                parens += 1
            elif ch == ")":
                parens -= 1
            elif ch == "<" and parens == 0:
                depth += 1
            elif ch == ">" and parens == 0:
                depth -= 1
                if depth == 0:
                    break
            k += 1
        head = head[: m.start()] + " " * (k + 1 - m.start()) + head[k + 1 :]


def top_level_positions(head, token):
    """Positions of token in head outside parentheses, brackets and braces."""
    positions, depth, k = [], 0, 0
    while k < len(head):
        ch = head[k]
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
        elif depth == 0 and head.startswith(token, k):
            positions.append(k)
            k += len(token)
            continue
        k += 1
    return positions


def parameter_list_end(head):
    """The end index of the parameter list's `)` when head ends like a function declarator, else -1."""
    h = head.rstrip()
    while True:
        m = re.search(r"(?:\b(\w+)|(&&?))$", h)
        if m and (m.group(2) or m.group(1) in TRAILING_QUALIFIERS):
            h = h[: m.start()].rstrip()
            continue
        if h.endswith(")"):
            open_at = skip_balanced_backward(h, len(h), "(", ")")
            if open_at < 0:
                return -1
            before = h[:open_at].rstrip()
            if re.search(r"\b(?:noexcept|throw|__attribute__|alignas)$", before):
                h = re.sub(r"\w+$", "", before).rstrip()
                continue
            return len(h)
        if h.endswith("]]"):
            open_at = h.rfind("[[")
            if open_at < 0:
                return -1
            h = h[:open_at].rstrip()
            continue
        return -1


def declarator_end(head):
    """The end index of the function's parameter list when head (text before a `{`) opens a function body, else -1."""
    # A constructor's member-initialiser list: `) : a_(x), b_{y}` (looked for first: it ends in `)` too).
    if head.rstrip().endswith((")", "}")):
        for p in top_level_positions(head, ":"):
            if head[p - 1 : p] == ":" or head[p + 1 : p + 2] == ":":
                continue
            end = parameter_list_end(head[:p])
            if end >= 0:
                return end
    end = parameter_list_end(head)
    if end >= 0:
        return end
    # A trailing return type or a requires clause after the parameter list.
    for token in ("->", "requires"):
        for p in reversed(top_level_positions(head, token)):
            if token == "requires" and (re.match(r"\w", head[p - 1 : p] or " ") or re.match(r"\w", head[p + 8 : p + 9] or " ")):
                continue
            end = parameter_list_end(head[:p])
            if end >= 0:
                return end
    return -1


def template_arguments_start(text):
    """The index of the `<` that opens the template argument list with which text ends (text ends with `>`)."""
    depth, k = 0, len(text) - 1
    while k >= 0:
        if text[k] == ">":
            depth += 1
        elif text[k] == "<":
            depth -= 1
            if depth == 0:
                break
        k -= 1
    return k


def function_name(head, end):
    """(index, qualified name) of the name before the parameter list that ends at head[end - 1]; name "" if none."""
    open_at = skip_balanced_backward(head, end, "(", ")")
    before = head[:open_at].rstrip()
    operator = list(re.finditer(r"\boperator\b", before))
    if operator and "(" not in before[operator[-1].end() :].replace("()", ""):
        start = operator[-1].start()
        symbol = before[operator[-1].end() :].strip()
        name = "operator" + (" " + re.sub(r"\s+", " ", symbol) if re.match(r"\w", symbol) else symbol.replace(" ", ""))
    elif before.endswith("]"):
        m = re.search(r"(\w+)\s*=\s*\[[^\]]*\]$", before)
        return (m.start(), m.group(1) + " (lambda)") if m else (open_at, "(lambda)")
    else:
        # An explicit specialisation names its template arguments after the name: `load<double>(`.
        explicit = ""
        if before.endswith(">"):
            k = template_arguments_start(before)
            explicit = re.sub(r"\s+", "", before[k:])
            before = before[:k].rstrip()
        m = re.search(r"(?:~\s*)?[A-Za-z_]\w*$", before)
        if not m:
            return open_at, ""
        start, name = m.start(), re.sub(r"\s+", "", m.group(0)) + explicit
    # The qualification: `A<...>::B::` before the name.
    while True:
        prefix = before[:start].rstrip()
        if not prefix.endswith("::"):
            break
        prefix = prefix[:-2].rstrip()
        arguments = ""
        if prefix.endswith(">"):
            k = template_arguments_start(prefix)
            arguments = re.sub(r"\s+", " ", prefix[k:])
            prefix = prefix[:k].rstrip()
        m = re.search(r"[A-Za-z_]\w*$", prefix)
        if not m:
            break
        start, name = m.start(), m.group(0) + arguments + "::" + name
    return start, name


def is_scope_head(head):
    """Whether head (text before a `{`) opens a namespace, class, enumeration or linkage block."""
    h = remove_template_heads(head)
    first_paren = h.find("(")
    words = IDENTIFIER.findall(h if first_paren < 0 else h[:first_paren])
    return any(w in SCOPE_KEYWORDS for w in words)


def long_functions(text, limit):
    """(line of the name, name, lines of the body) of each function body of more than limit lines in text."""
    code = strip_preprocessor(strip_literals_and_comments(text))
    line_starts = [0] + [m.end() for m in re.finditer("\n", code)]

    def line_of(index):
        return bisect.bisect_right(line_starts, index)

    found = []
    # Open blocks outside function bodies: "scope" (namespace, class) or "init" (braced initialiser).
    stack = []
    head_start, parens = 0, 0
    # While inside a function body: its opening index, its name's index, its name, and the brace depth.
    function = None
    depth = 0
    for i, ch in enumerate(code):
        if function is not None:
            if ch == "{":
                depth += 1
            elif ch == "}":
                depth -= 1
                if depth == 0:
                    opened, name_at, name = function
                    lines = line_of(i) - line_of(opened) + 1
                    if lines > limit:
                        found.append((line_of(name_at), name, lines))
                    function = None
                    head_start = i + 1
            continue
        in_init = bool(stack) and stack[-1] == "init"
        if ch == "{":
            head = code[head_start:i]
            if in_init or parens > 0:
                stack.append("init")
                continue
            scope = is_scope_head(head)
            end = -1 if scope else declarator_end(head)
            name_at, name = function_name(head, end) if end >= 0 else (0, "")
            if name and name.split("::")[-1] not in NOT_FUNCTION_NAMES:
                function = (i, head_start + name_at, name)
                depth = 1
            elif scope:
                stack.append("scope")
                head_start, parens = i + 1, 0
            else:
                stack.append("init")
        elif ch == "}":
            kind = stack.pop() if stack else "scope"
            if kind == "scope":
                head_start, parens = i + 1, 0
        elif in_init:
            continue
        elif ch == "(":
            parens += 1
        elif ch == ")":
            parens = max(parens - 1, 0)
        elif ch == ";" and parens == 0:
            head_start = i + 1
    return found


def source_files(root, paths):
    """The tracked C++ sources outside test folders, relative to root, limited to those under paths."""
    listed = subprocess.run(["git", "ls-files", "-z"], cwd=root, check=True, capture_output=True).stdout
    prefixes = [os.path.relpath(os.path.abspath(p), root) for p in paths]
    for path in sorted(listed.decode("utf-8").split("\0")):
        if not path.endswith(EXTENSIONS) or TEST_FOLDERS & set(path.split("/")[:-1]):
            continue
        if prefixes and not any(p == "." or path == p or path.startswith(p.rstrip("/") + "/") for p in prefixes):
            continue
        yield path


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    parser.add_argument("--max", type=int, default=80, metavar="N", help="longest body allowed, in lines (80)")
    parser.add_argument("paths", nargs="*", help="list only files under these paths")
    arguments = parser.parse_args()
    here = os.path.dirname(os.path.abspath(__file__))
    root = subprocess.run(
        ["git", "rev-parse", "--show-toplevel"], cwd=here, check=True, capture_output=True, text=True
    ).stdout.strip()
    any_found = False
    for path in source_files(root, arguments.paths):
        with open(os.path.join(root, path), encoding="utf-8", errors="replace") as f:
            text = f.read()
        for line, name, lines in long_functions(text, arguments.max):
            print(f"{path}:{line}: {name} ({lines} lines)")
            any_found = True
    return 1 if any_found else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""The guard of the README: fails when a public feature loses its
documentation or a reference points to a section that does not exist.

Checks, naming every problem:
1. every public class, struct and enum (declared at namespace scope in a
   public header: under SOURCE, outside detail/ folders) is named in the
   README;
2. every field of the option structs (BeamOptions, BeamSection,
   ModalOptions, and any other struct given with --fields) is named in the
   README;
3. every reference to a README section -- ``README, "X"`` or ``README ("X")``
   in the sources, examples, validation programs, tests and design notes,
   and ``*X*, below`` / ``*X*, above`` / ``(see *X*)`` inside the README and
   the design notes -- points to a heading that exists (a heading whose text,
   without markdown, starts with X).

Usage: check_readme.py README SOURCE_DIR [OTHER_FILES_OR_DIRS...] [--fields S1,S2]
Exit 0: all documented; 1: problems (listed).
"""
import os
import re
import sys

CODE_EXT = (".h", ".cpp", ".py", ".sh", ".cmake", ".txt", ".md")
DEFAULT_FIELDS = ["BeamOptions", "BeamSection", "ModalOptions"]


def plain(heading):
    """A heading's text without markdown: backticks, emphasis, links."""
    h = re.sub(r"`([^`]*)`", r"\1", heading)
    h = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", h)
    return h.replace("*", "").strip()


def headings(readme_text):
    out, fence = [], False
    for line in readme_text.splitlines():
        if line.startswith("```"):
            fence = not fence
        elif not fence and re.match(r"#{1,6} ", line):
            out.append(plain(line.lstrip("#")))
    return out


def files_under(paths):
    for p in paths:
        if os.path.isfile(p):
            yield p
        else:
            for root, dirs, names in os.walk(p):
                dirs[:] = [d for d in dirs if not d.startswith(".") and d != "build"]
                for n in sorted(names):
                    if n.endswith(CODE_EXT):
                        yield os.path.join(root, n)


def public_headers(source):
    for root, dirs, names in os.walk(source):
        dirs[:] = [d for d in dirs if d != "detail"]
        for n in sorted(names):
            if n.endswith(".h"):
                yield os.path.join(root, n)


def strip_comments(code):
    code = re.sub(r"/\*.*?\*/", "", code, flags=re.S)
    return re.sub(r"//[^\n]*", "", code)


def struct_fields(headers, name):
    """Data members of struct/class `name` (depth-1 declarations)."""
    for h in headers:
        code = strip_comments(open(h, encoding="utf-8").read())
        m = re.search(r"\b(?:struct|class)\s+" + name + r"\b[^;{]*\{", code)
        if not m:
            continue
        depth, i, body = 1, m.end(), []
        while i < len(code) and depth:
            c = code[i]
            depth += c == "{"
            depth -= c == "}"
            body.append(c if depth == 1 else ("" if c != "}" or depth else ""))
            i += 1
        text = "".join(body)
        fields = []
        for decl in text.split(";"):
            decl = " ".join(decl.split())
            decl = re.sub(r"^(public|private|protected):\s*", "", decl)
            decl = re.split(r"[={]", decl, maxsplit=1)[0].strip()  # drop the initializer
            if not decl or "(" in decl or decl.startswith(("using", "friend", "static")):
                continue
            m2 = re.match(r"[\w:<>, ]+?\s+(\w+)$", decl)
            if m2:
                fields.append(m2.group(1))
        return fields
    return None


def main():
    args = sys.argv[1:]
    fields = list(DEFAULT_FIELDS)
    if "--fields" in args:
        i = args.index("--fields")
        fields += [f for f in args[i + 1].split(",") if f]
        del args[i:i + 2]
    if len(args) < 2:
        print(__doc__)
        return 2
    readme, source, others = args[0], args[1], args[2:]
    text = open(readme, encoding="utf-8").read()
    heads = headings(text)
    words = set(re.findall(r"[A-Za-z_][A-Za-z_0-9]*", text))
    problems = []
    headers = list(public_headers(source))

    # 1. Public types.
    for h in headers:
        code = strip_comments(open(h, encoding="utf-8").read())
        for m in re.finditer(r"^(?:class|struct|enum class|enum)\s+([A-Z]\w*)\s*[:{]",
                             code, flags=re.M):
            if m.group(1) not in words:
                problems.append(f"{os.path.relpath(h)}: public type {m.group(1)} is not named "
                                f"in {os.path.basename(readme)}")
    # 2. Option fields.
    for s in fields:
        fs = struct_fields(headers, s)
        if fs is None:
            problems.append(f"no public struct {s} in {source}")
            continue
        for f in fs:
            if f not in words:
                problems.append(f"{s}::{f} is not named in {os.path.basename(readme)}")

    # 3. References to sections.
    def exists(title):
        t = plain(title)
        return any(h == t or h.startswith(t) for h in heads)

    ref = re.compile(r"README(?:,\s*|\s*\(\s*)[\"“']([^\"”'\n]{3,80})[\"”']")
    local = re.compile(r"(?:\(see \*([^*\n]{3,80})\*)|(?:\*([A-Z][^*\n]{2,80})\*,? (?:below|above))")
    me = os.path.abspath(__file__)
    scanned = [f for f in files_under([source] + others) if os.path.abspath(f) != me]
    for path in scanned + [readme]:
        raw = open(path, encoding="utf-8", errors="replace").read()
        # Join comment continuation lines so that a quoted title may wrap.
        joined = re.sub(r"\n\s*(?://+|\*|#)?\s*", " ", raw)
        is_readme = os.path.abspath(path) == os.path.abspath(readme)
        if not is_readme:
            for m in ref.finditer(joined):
                if not exists(m.group(1)):
                    problems.append(f"{os.path.relpath(path)}: refers to README section "
                                    f"\"{m.group(1)}\", which does not exist")
        if is_readme or path.endswith(".md"):
            for m in local.finditer(joined):
                title = m.group(1) or m.group(2)
                if is_readme and not exists(title):
                    problems.append(f"{os.path.relpath(path)}: refers to section *{title}*, "
                                    f"which does not exist in the README")
    for p in problems:
        print("check_readme: " + p)
    print(f"check_readme: {len(headers)} public headers, {len(heads)} headings, "
          f"{len(scanned)} files scanned, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())

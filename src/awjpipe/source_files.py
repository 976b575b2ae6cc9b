"""The package's own files: the listing that the compose cache digests with the config
tree (config/cache.py), the digest of the code that a checkpoint was written by
(io/checkpoint.py; comments do not count), and the files a module runs, read from its
imports (the code a Snakemake rule depends on). Free of the other packages and of numba,
so that any of them, and the Snakefile, can use it."""

import ast
import functools
import hashlib
import os
from pathlib import Path

PACKAGE_DIR = Path(__file__).resolve().parent


def files_under(root, suffix):
    """[(path relative to root, path)] of the files under root ending in suffix, sorted."""
    root = str(root)
    found = []
    for folder, subfolders, names in os.walk(root, followlinks=True):
        subfolders[:] = [d for d in subfolders if d != "__pycache__"]   # numba's cache
        found += [(os.path.relpath(os.path.join(folder, n), root), os.path.join(folder, n))
                  for n in names if n.endswith(suffix)]
    return sorted(found)


@functools.cache
def code_digest(code_dir=PACKAGE_DIR):
    """sha256 (16 hex digits) over the package's Python files: path and parsed code, so
    that an edit to a comment or to the layout is not a change of code."""
    h = hashlib.sha256()
    for relative, path in files_under(code_dir, ".py"):
        with open(path, "rb") as f:
            code = ast.dump(ast.parse(f.read()))
        h.update(relative.encode() + b"\0" + code.encode() + b"\0")
    return h.hexdigest()[:16]


def _roots(src):
    """{top-level package: its folder}: awjpipe, and the repository's benchmarks beside
    src/ (scripts there import each other as benchmarks.<room>.<name>)."""
    return {"awjpipe": src, "benchmarks": src.parents[1] / "benchmarks"}


def _module_path(name, src):
    """The file of awjpipe or benchmarks module `name` (dotted), or None where it is not
    one."""
    top, *parts = name.split(".")
    root = _roots(src).get(top)
    if root is None or not parts:
        return None
    base = root.joinpath(*parts)
    for path in (base.with_suffix(".py"), base / "__init__.py"):
        if path.is_file():
            return path
    return None


def imported_files(path, src=PACKAGE_DIR):
    """The awjpipe (and benchmarks) files that the file at `path` imports, inside
    functions too. `from awjpipe.a import b` is a.b's file where b is a module, else a's
    __init__."""
    return list(_imported(Path(path).read_text(), Path(src)))


@functools.lru_cache(maxsize=None)
def _imported(text, src):
    """imported_files of a file's text, kept per text: every Snakemake job parses the
    Snakefile, whose rules follow the same modules' imports many times over."""
    found = []
    for node in ast.walk(ast.parse(text)):
        if isinstance(node, ast.Import):
            names = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module:
            names = [f"{node.module}.{alias.name}" for alias in node.names]
            names = [n if _module_path(n, src) else node.module for n in names]
        else:
            continue
        found += [path for path in map(lambda n: _module_path(n, src), names) if path]
    return tuple(found)


def code_of(*starts, src=PACKAGE_DIR):
    """Sorted paths of the files that the starts run: each start (a dotted awjpipe module,
    or the path of a script) and every awjpipe or benchmarks file it imports, along every
    chain. The package's files are named src/awjpipe/... and the benchmarks'
    benchmarks/... (as from the repository's root); a package's __init__ counts only
    where it is imported itself."""
    src = Path(src)
    seen, scripts = set(), []
    for start in starts:
        path = _module_path(start, src) if start.startswith("awjpipe.") else Path(start)
        if path is None or not path.is_file():
            raise ValueError(f"{start}: not a module of {src} nor a file")
        if start.startswith("awjpipe."):
            seen.add(path)
        else:
            scripts.append(start)
    todo = list(seen) + [Path(s) for s in scripts]
    while todo:
        for found in imported_files(todo.pop(), src):
            if found not in seen:
                seen.add(found)
                todo.append(found)
    named = {str(Path(s)) for s in scripts}
    benchmarks = _roots(src)["benchmarks"]
    for path in seen:
        name = (Path("src/awjpipe") / path.relative_to(src) if path.is_relative_to(src)
                else Path("benchmarks") / path.relative_to(benchmarks))
        named.add(str(name))
    return sorted(named)

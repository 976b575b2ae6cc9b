"""The configuration reference, docs/config.md, generated from the configuration itself:
every key of the Snakemake config and of each Hydra group under conf/, with its value
in each option, its allowed values and its description.

A key's description is the comment on its line and the comment lines aligned below it,
or the comment block right above it. A key that has none takes the comment of the same
field in the group's structured schema (config/store.py, sph/numerics.py), then that of
the same key in another option of the group. The allowed values come from the JSON
schema of the Snakemake config, from the one-line error that the `sph` group's
validator gives for a value of the wrong kind, and, for the other groups, from the
range checks in the code that reads the key (`checked_ranges`: each call of
awjpipe.checks' number, integer, numbers or choice, or of a scene's `layers`, whose key
and prefix it can read).

    python -m awjpipe.config.reference > docs/config.md
"""

import ast
import fnmatch
import importlib
import inspect
import re
import sys
from dataclasses import dataclass
from pathlib import Path

import yaml

from awjpipe import CONF_DIR, scene_registry
from awjpipe.checks import ConfigError, _range
from awjpipe.source_files import PACKAGE_DIR

KEY = re.compile(r"^(?P<indent> *)(?P<key>[A-Za-z_][\w.@/-]*)\s*:(?:\s+|$)(?P<rest>.*)$")
COMMENT = re.compile(r"^(?P<indent> *)#\s?(?P<text>.*)$")
SKIPPED = {"defaults", "hydra"}   # Hydra's own keys: the defaults list, its run settings
COMBINED_UP_TO = 6                # a group of at most this many options gets one table


@dataclass
class Key:
    name: str            # dotted, from the file's root (or its `# @package`)
    value: str           # as written; "" for a section or a block list
    description: str
    parent: str          # the dotted key of the section it sits in ("" at the root)
    leaf: bool = True    # False for a section: a key with keys under it


def _split_comment(rest):
    """(value, comment, the comment's index or None) of what follows a key's colon; a
    '#' inside quotes is text."""
    quote = None
    for k, ch in enumerate(rest):
        if ch in "\"'" and quote in (None, ch):
            quote = None if quote else ch
        elif ch == "#" and quote is None and (k == 0 or rest[k - 1] in " \t"):
            return rest[:k].strip(), rest[k + 1:].strip(), k
    return rest.strip(), "", None


def header(text):
    """The comment block a file opens with, less `# @package` lines."""
    lines = []
    for line in text.splitlines():
        m = COMMENT.match(line)
        if not m:
            break
        if not m.group("text").startswith("@package"):
            lines.append(m.group("text").strip())
    return " ".join(lines)


def keys_of(text):
    """[Key] of a YAML file, in order, with the descriptions its comments give."""
    found, stack, pending, last = [], [], [], None
    lines = text.splitlines()
    start = next((k for k, ln in enumerate(lines) if not COMMENT.match(ln)), len(lines))
    for line in lines[start:]:
        if not line.strip():
            pending, last = [], None
            continue
        comment = COMMENT.match(line)
        if comment:
            column = len(comment.group("indent"))
            if last is not None and last[1] is not None and column == last[1]:
                last[0].description += " " + comment.group("text").strip()
            else:
                pending.append(comment.group("text").strip())
                last = None
            continue
        m = KEY.match(line)
        if not m or line.lstrip().startswith("-"):
            pending, last = [], None
            continue
        indent = len(m.group("indent"))
        while stack and stack[-1][0] >= indent:
            stack.pop()
        path = [k for _, k in stack] + [m.group("key")]
        stack.append((indent, m.group("key")))
        value, note, at = _split_comment(m.group("rest"))
        key = Key(".".join(path), value, " ".join([*pending, note]).strip(),
                  ".".join(path[:-1]))
        pending = []
        if path[0] not in SKIPPED:
            found.append(key)
        # a comment-only line below, at this comment's column, continues it
        last = (key, None if at is None else len(line) - len(m.group("rest")) + at)
    # a key with deeper keys under it is a section, whatever its line says
    names = {k.name for k in found}
    for k in found:
        k.leaf = not any(n.startswith(k.name + ".") for n in names)
    return found


def schema_comments(cls):
    """{field: the comment on its line} of a dataclass's source."""
    source = inspect.getsource(cls)
    out = {}
    for node in ast.parse(source).body[0].body:
        if isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            line = source.splitlines()[node.lineno - 1]
            if "#" in line:
                out[node.target.id] = line.split("#", 1)[1].strip()
    return out


def schemas():
    """{group: {field: comment}} of the groups that have a structured schema."""
    from awjpipe.config.store import AWJSceneSchema, FidelitySchema
    from awjpipe.sph.numerics import Numerics
    return {"sph": schema_comments(Numerics), "fidelity": schema_comments(FidelitySchema),
            "scene/awj": schema_comments(AWJSceneSchema)}


def sph_allowed(key):
    """The allowed values of sph.<key>, from the error its validator gives for a value of
    the wrong kind ('' where it takes anything)."""
    from awjpipe.sph.numerics import numerics_from_config

    class Wrong:
        def __repr__(self):
            return "?"

    try:
        numerics_from_config({key: Wrong()})
    except ConfigError as err:
        text = str(err).split(": ", 1)[1]
        text = re.sub(r"^(must be |allowed )", "", text)
        text = re.sub(r",? got .*$", "", text)
        return re.sub(r"^\[(.*)\]$", lambda m: m.group(1).replace("'", ""), text)
    return ""


CHECKS = {"number", "integer", "numbers", "choice"}
# the dotted root that a group's keys are read under (material: materials.<name>)
PACKAGE = {"material": "materials.*"}


def _literal_prefixes(func):
    """{name: str} of a function's names that hold a literal prefix: a parameter's string
    default, `pre = "process.path"` or `cfg, pre = ..., "process.strip"`, and the
    literal of `pre = prefix or f"materials.{name}"`."""
    out = {}
    args = func.args.args[len(func.args.args) - len(func.args.defaults):]
    for arg, default in zip(args, func.args.defaults):
        if isinstance(default, ast.Constant) and isinstance(default.value, str):
            out[arg.arg] = default.value
    for node in ast.walk(func):
        if not isinstance(node, ast.Assign) or len(node.targets) != 1:
            continue
        target, value = node.targets[0], node.value
        pairs = (zip(target.elts, value.elts)
                 if isinstance(target, ast.Tuple) and isinstance(value, ast.Tuple)
                 else [(target, value)])
        for t, v in pairs:
            if isinstance(v, ast.BoolOp):
                v = v.values[-1]
            text = _pattern(v, out)
            if isinstance(t, ast.Name) and text is not None:
                out[t.id] = text
    return out


def _pattern(node, names):
    """A prefix argument as text, with `*` for what only a run knows; None if unknown."""
    if isinstance(node, ast.Constant) and isinstance(node.value, str):
        return node.value
    if isinstance(node, ast.Name):
        return names.get(node.id)
    if isinstance(node, ast.JoinedStr):
        parts = [_pattern(v.value, names) if isinstance(v, ast.FormattedValue) else v.value
                 for v in node.values]
        return "".join("*" if p is None else p for p in parts)
    return None


def _allowed_text(kind, call, namespace):
    """The allowed values a check call enforces, as its error states them; None where
    they depend on a run's values."""
    def value(node):
        expression = ast.fix_missing_locations(ast.Expression(node))
        return eval(compile(expression, "<check>", "eval"), namespace)  # noqa: S307
    try:
        if kind == "choice":
            return " | ".join(map(str, sorted(value(call.args[3]), key=str)))
        kw = {k.arg: value(k.value) for k in call.keywords
              if k.arg in ("low", "high", "low_open", "high_open")}
    except Exception:   # a bound that a local variable holds
        return None
    span = _range(kw.get("low"), kw.get("high"), kw.get("low_open", False),
                  kw.get("high_open", False))
    if kind == "integer":
        lo, hi = kw.get("low"), kw.get("high")
        return f"integers in [{lo:g}, {'inf' if hi is None else f'{hi:g}'}]"
    return f"a list of numbers in {span}" if kind == "numbers" else span


def _as_integer_check(call):
    """scenes.parts.common.layers(cfg, key, minimum=3, prefix="scene") as the integer
    check it makes; None where its arguments are not as written there."""
    names = ("cfg", "key", "minimum", "prefix")
    given = dict(zip(names, call.args)) | {k.arg: k.value for k in call.keywords}
    if "cfg" not in given or "key" not in given:
        return None
    prefix = given.get("prefix", ast.Constant("scene"))
    low = ast.keyword("low", given.get("minimum", ast.Constant(3)))
    return ast.Call(ast.Name("integer"), [given["cfg"], given["key"], prefix], [low])


def _loop_keys(func):
    """{name: [str]} of the names a `for` loop of `func` binds to literal strings:
    `for key in ("a", "b")` and `for col, key in ((A, "a"), (B, "b"))`."""
    out = {}
    for loop in (n for n in ast.walk(func) if isinstance(n, ast.For)):
        items = loop.iter.elts if isinstance(loop.iter, (ast.Tuple, ast.List)) else []
        targets = loop.target.elts if isinstance(loop.target, ast.Tuple) else [loop.target]
        for k, target in enumerate(targets):
            values = [(item.elts[k] if isinstance(item, ast.Tuple) else item) for item in items]
            if isinstance(target, ast.Name) and values and all(
                    isinstance(v, ast.Constant) and isinstance(v.value, str) for v in values):
                out[target.id] = [v.value for v in values]
    return out


def _passed_prefixes(functions):
    """{(function, parameter): prefix} for a module's own functions whose callers in the
    module pass one readable prefix (`_jh2_row(cfg, row, f"{pre}.jh2")`)."""
    passed = {}
    for caller in functions.values():
        names = _literal_prefixes(caller)
        for call in (n for n in ast.walk(caller) if isinstance(n, ast.Call)):
            callee = functions.get(getattr(call.func, "id", None))
            if callee is None:
                continue
            for param, arg in zip(callee.args.args, call.args):
                text = _pattern(arg, names)
                if text is not None:
                    passed.setdefault((callee.name, param.arg), set()).add(text)
    return {k: v.pop() for k, v in passed.items() if len(v) == 1}


def checked_ranges(package_dir=PACKAGE_DIR):
    """{dotted key (may hold `*`): {module: allowed}} from every check call in the
    package whose key and prefix can be read: literals, a literal loop over keys, and a
    prefix that the module's own callers pass in."""
    found = {}
    for path in sorted(Path(package_dir).rglob("*.py")):
        module = ".".join(path.relative_to(Path(package_dir).parent).with_suffix("").parts)
        if module in ("awjpipe.checks", __name__):
            continue
        tree = ast.parse(path.read_text())
        functions = {n.name: n for n in ast.walk(tree) if isinstance(n, ast.FunctionDef)}
        passed, namespace = _passed_prefixes(functions), None
        for func in functions.values():
            names = {**{param: text for (name, param), text in passed.items()
                        if name == func.name}, **_literal_prefixes(func)}
            loops = _loop_keys(func)
            for call in ast.walk(func):
                kind = getattr(call.func, "id", None) if isinstance(call, ast.Call) else None
                if kind == "layers":
                    call = _as_integer_check(call)
                    kind = "integer" if call else None
                if kind not in CHECKS or len(call.args) < 3:
                    continue
                key, prefix = call.args[1], _pattern(call.args[2], names)
                keys = ([key.value] if isinstance(key, ast.Constant) and isinstance(key.value, str)
                        else loops.get(getattr(key, "id", None), []))
                if not (keys and prefix):
                    continue
                namespace = namespace or vars(importlib.import_module(module))
                allowed = _allowed_text(kind, call, namespace)
                for name in keys if allowed else []:
                    found.setdefault(f"{prefix}.{name}", {})[module] = allowed
    return found


def allowed_for(group, option, key, ranges):
    """The allowed values of `key` in conf/<group>/<option>.yaml from `checked_ranges`;
    where modules differ, the one named after the option (scene awj: the awj scene's),
    else each with its module."""
    head = key.split(".")[0]
    full = key if head in ("scene", "fidelity", "sph", "materials", "analysis", "process",
                           "impact") else f"{PACKAGE.get(group, group.replace('/', '.'))}.{key}"
    hits = {}
    for pattern, by_module in ranges.items():
        if fnmatch.fnmatchcase(full, pattern):
            hits.update(by_module)
    distinct = set(hits.values())
    if len(distinct) <= 1:
        return next(iter(distinct), "")
    own = [text for module, text in hits.items() if module.rsplit(".", 1)[-1] == option]
    return own[0] if own else "; ".join(f"{text} ({module.rsplit('.', 1)[-1]})"
                                        for module, text in sorted(hits.items()))


def groups(conf_dir=CONF_DIR):
    """{group: {option: path}} of the Hydra groups under conf/, a group's `default`
    option first; the primary config.yaml as the group `config`."""
    out = {"config": {"config": Path(conf_dir) / "config.yaml"}}
    paths = sorted(Path(conf_dir).rglob("*.yaml"), key=lambda p: (p.parent, p.stem != "default",
                                                                   p.stem))
    for path in paths:
        group = str(path.parent.relative_to(conf_dir))
        if group != "." and not group.startswith("hydra"):
            out.setdefault(group, {})[path.stem] = path
    return out


NAME = "the option's own name, which the scene builders and the outputs go by"


def described(keys):
    """{dotted key: description} over a group's options, the first option's first."""
    out = {}
    for option_keys in keys.values():
        for k in option_keys:
            if k.description:
                out.setdefault(k.name, k.description)
    return out


def resolve(group, options, schema, others=None):
    """{option: [Key]} with every key's description filled from the fallbacks, in order:
    the group's schema; the same key in another option; for a key of another group (a
    `_global_` package: scene.angle) that group's description of it; `name`; the section
    it sits in. The keys still without one keep an empty description."""
    keys = {name: keys_of(Path(path).read_text()) for name, path in options.items()}
    by_name = described(keys)
    for option, option_keys in keys.items():
        fields = schema.get(f"{group}/{option}", schema.get(group, {}))
        own = {k.name: k for k in option_keys}
        for k in option_keys:
            k.description = (k.description or fields.get(k.name, "") or by_name.get(k.name, "")
                             or _elsewhere(k.name, others or {})
                             or (NAME if k.name.split(".")[-1] == "name" else ""))
        for k in option_keys:
            if not k.description and k.parent in own:
                k.description = own[k.parent].description
    return keys


def _elsewhere(name, others):
    """The description of a key that belongs to another group: scene.angle in the scene
    group, materials.abrasive.density_floor in the material group."""
    head, _, rest = name.partition(".")
    if head == "materials":
        return others.get("material", {}).get(rest.partition(".")[2], "")
    return others.get(head, {}).get(rest, "")


def all_groups(conf_dir=CONF_DIR):
    """{group: {option: [Key]}}, each key described as `resolve` does, the groups that
    other groups' options set (scene, fidelity) resolved first."""
    schema, found = schemas(), groups(conf_dir)
    done = {g: resolve(g, found.get(g, {}), schema) for g in ("material", "fidelity", "sph")}
    others = {g: described(done[g]) for g in done}
    done["scene"] = resolve("scene", found.get("scene", {}), schema, others)
    others["scene"] = {**described({"awj": done["scene"].get("awj", [])}),
                       **described(done["scene"])}
    return {g: done[g] if g in done else resolve(g, options, schema, others)
            for g, options in found.items()}


def undescribed(conf_dir=CONF_DIR):
    """['group/option: key'] of the leaf keys that no source describes."""
    missing = []
    for group, options in all_groups(conf_dir).items():
        for option, option_keys in options.items():
            missing += [f"{group}/{option}: {k.name}" for k in option_keys
                        if k.leaf and not k.description]
    return missing


def _cell(text):
    return str(text).replace("|", "\\|").replace("\n", " ")


def _table(header_row, rows):
    lines = ["| " + " | ".join(header_row) + " |", "|" + "---|" * len(header_row)]
    return "\n".join(lines + ["| " + " | ".join(_cell(c) for c in r) + " |" for r in rows])


def schema_allowed(prop):
    """What a JSON-schema property of the Snakemake config allows, in words."""
    if "oneOf" in prop:
        return " or ".join(schema_allowed(p) for p in prop["oneOf"])
    if "enum" in prop:
        return " | ".join(map(str, prop["enum"]))
    if "const" in prop:
        return str(prop["const"])
    if "pattern" in prop:
        return f"matches `{prop['pattern']}`"
    if "minimum" in prop:
        return f"≥ {prop['minimum']}"
    if "exclusiveMinimum" in prop:
        return f"> {prop['exclusiveMinimum']}"
    return ""


def snakemake_section(root):
    """The Snakemake config's keys: default, allowed values from its schema, meaning."""
    cfg = root / "workflow" / "config.yaml"
    schema = yaml.safe_load((root / "workflow" / "schemas" / "config.schema.yaml").read_text())
    rows = []
    for k in keys_of(cfg.read_text()):
        allowed = schema_allowed(schema["properties"].get(k.name, {}))
        if k.name == "verification":
            allowed = "all, or a comma-separated list of " + ", ".join(
                scene_registry.names("verification"))
        rows.append((f"`{k.name}`", f"`{k.value}`", allowed,
                     k.description or prop.get("description", "")))
    return ("## The Snakemake config (`--config KEY=VALUE`)\n\n" + header(cfg.read_text())
            + "\n\n" + _table(["key", "default", "allowed", "description"], rows))


def group_section(group, options, keys, ranges):
    """One group: its options and a table of its keys (one value column per option, or a
    table per option where the group has many), with the values each key allows."""
    title = f"### `{group}`: " + ", ".join(f"`{o}`" for o in options)
    text = [title, ""]

    def allowed(option, key):
        return sph_allowed(key) if group == "sph" else allowed_for(group, option, key, ranges)
    if len(options) <= COMBINED_UP_TO:
        text += [f"- `{o}`: {header(Path(p).read_text()) or '(no header)'}"
                 for o, p in options.items()]
        names = list(dict.fromkeys(k.name for ks in keys.values() for k in ks if k.leaf))
        info = {}
        for option_keys in keys.values():
            for k in option_keys:
                info.setdefault(k.name, k)
        values = {o: {k.name: k.value for k in ks} for o, ks in keys.items()}
        only = next(iter(options)) if len(options) == 1 else None
        rows = [(f"`{n}`", *(f"`{values[o][n]}`" if n in values[o] else "" for o in options),
                 allowed(only, n), info[n].description) for n in names]
        text += ["", _table(["key", *options, "allowed", "description"], rows)]
    else:
        for option, path in options.items():
            text += [f"#### `{group}={option}`", "", header(Path(path).read_text()), ""]
            rows = [(f"`{k.name}`", f"`{k.value}`", allowed(option, k.name), k.description)
                    for k in keys[option] if k.leaf]
            text += [_table(["key", "value", "allowed", "description"], rows) if rows
                     else "(sets no keys of its own)", ""]
    return "\n".join(text).rstrip()


def reference(root, conf_dir=CONF_DIR):
    """docs/config.md's text."""
    parts = ["# Configuration reference", "",
             "Generated by `python -m awjpipe.config.reference > docs/config.md` from conf/, "
             "workflow/config.yaml and its schema; do not edit it by hand. A test fails when "
             "this page is out of date or a key has no description. Units are in the "
             "descriptions; a value out of range is refused in one line that names the key.",
             "", snakemake_section(root), "",
             "## The Hydra groups (`awjpipe-run GROUP=OPTION KEY=VALUE`)", "",
             "Each group's options are files in conf/GROUP/; a key is set on the command "
             "line as `GROUP.KEY=VALUE` (the case and hard groups set keys of other groups "
             "through `# @package _global_`).", ""]
    primary = Path(conf_dir) / "config.yaml"
    resolved = all_groups(conf_dir)
    rows = [(f"`{k.name}`", f"`{k.value}`", k.description)
            for k in resolved.pop("config")["config"] if k.leaf]
    parts += ["### `config.yaml` (the primary config)", "", header(primary.read_text()), "",
              _table(["key", "value", "description"], rows), "",
              "In the tables below a blank cell means that the option does not set the key: "
              "it takes it from the option it builds on or from the group's schema.", ""]
    paths, ranges = groups(conf_dir), checked_ranges()
    for group, keys in resolved.items():
        parts += [group_section(group, paths[group], keys, ranges), ""]
    return "\n".join(parts).rstrip() + "\n"


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    root = Path(argv[0]) if argv else Path(CONF_DIR).resolve().parent
    sys.stdout.write(reference(root))


if __name__ == "__main__":
    main()

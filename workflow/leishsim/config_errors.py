"""A config that fails its schema, told in a few lines: the key, what it holds, what is allowed.

Snakemake's own message for a failed ``validate`` prints the whole failing subschema and the
instance, which for a misspelt top-level key is the entire schema and merged config. The
workflow (``Snakefile``) turns the underlying :class:`jsonschema.ValidationError` into
:func:`config_error_message` instead.

A config file that is not YAML, or holds a list or a scalar, Snakemake refuses before the
workflow is read, in a message that names no file; ``python -m leishsim.config_errors FILE...``
names the file and the line (:func:`config_file_problem`).
"""

import json
import sys

import yaml

#: Schema keywords that state what a value may be, in the words of the message.
_BOUNDS = {"minimum": "≥", "exclusiveMinimum": ">", "maximum": "≤", "exclusiveMaximum": "<",
           "minItems": "at least this many items:", "maxItems": "at most this many items:"}


def key_path(path):
    """The dotted config key of a jsonschema error path: ("long_time", "runs", "a", "h")
    -> "long_time.runs.a.h"; list positions as [k]."""
    text = ""
    for part in path:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else str(part))
    return text or "(top level)"


def allowed_values(schema):
    """What ``schema`` allows, in a phrase: its type, enum, bounds and pattern."""
    phrases = []
    if "enum" in schema:
        phrases.append("one of " + ", ".join(json.dumps(value) for value in schema["enum"]))
    elif "type" in schema:
        types = schema["type"] if isinstance(schema["type"], list) else [schema["type"]]
        phrases.append(" or ".join(types))
    phrases += [f"{word} {schema[keyword]}" for keyword, word in _BOUNDS.items() if keyword in schema]
    if "pattern" in schema:
        phrases.append(f"matching {schema['pattern']}")
    return ", ".join(phrases)


def _deepest(error):
    """The most specific error of an anyOf/oneOf failure: its best-matching sub-error."""
    from jsonschema.exceptions import best_match

    while error.context:
        error = best_match(error.context)
    return error


def config_value_message(key, value, problem, allowed):
    """The lines of a config value that passes the schema but not a check of the workflow's
    own (a start in the wall, a grid below contact): the dotted ``key``, its ``value``, the
    ``problem`` and what is ``allowed``, laid out as :func:`config_error_message`'s."""
    shown = json.dumps(value, default=str)
    shown = shown if len(shown) <= 120 else shown[:117] + "..."
    return f"config key {key} = {shown}: {problem}\nallowed: {allowed}"


def unemptied_mappings(content, merged, path=()):
    """The dotted keys at which a config file's ``content`` sets an empty mapping, ``{}``,
    while the ``merged`` config still holds entries there. Snakemake merges config files key
    by key, so such an entry removes nothing from the file below it, though it reads as if it
    did. (An empty mapping that the merge keeps empty, such as an imaging condition without
    overrides, is meant as written.)"""
    keys = []
    for key, value in content.items() if isinstance(content, dict) else ():
        below = merged.get(key) if isinstance(merged, dict) else None
        if isinstance(value, dict) and value:
            keys += unemptied_mappings(value, below, (*path, key))
        elif isinstance(value, dict) and below:
            keys.append(key_path((*path, key)))
    return keys


def config_error_message(error):
    """A few lines naming the config key of a :class:`jsonschema.ValidationError`, its value
    and what the schema allows there, with the key's description."""
    error = _deepest(error)
    key = key_path(error.absolute_path)
    if error.validator == "additionalProperties":
        allowed = sorted(error.schema.get("properties", {}))
        unknown = sorted(set(error.instance) - set(allowed))
        where = "at the top level" if key == "(top level)" else f"under {key}"
        lines = [f"unknown config key {', '.join(repr(name) for name in unknown)} {where}",
                 f"allowed keys there: {', '.join(allowed)}"]
    elif error.validator == "required":
        lines = [f"config key {key}: {error.message}"]
    else:
        shown = json.dumps(error.instance, default=str)
        shown = shown if len(shown) <= 80 else shown[:77] + "..."
        lines = [f"config key {key} = {shown}: {error.message}"]
        allowed = allowed_values(error.schema)
        if allowed:
            lines.append(f"allowed: {allowed}")
    if error.schema.get("description") and error.validator != "additionalProperties":
        lines.append(f"{key}: {' '.join(error.schema['description'].split())}")
    lines.append("every key, with its type and default: workflow/schemas/config.schema.yaml")
    return "\n".join(lines)


def config_file_problem(path):
    """What makes the file at ``path`` unusable as a config file, in a line that names it
    (and, for YAML that does not parse, the line and column), or None if it is a mapping."""
    try:
        with open(path, "rb") as file:  # bytes: PyYAML then reports text that is not UTF-8 as a YAMLError
            content = yaml.safe_load(file)
    except OSError as error:
        return f"{path}: cannot be read ({error.strerror})"
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        where = f", line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        return f"{path}{where}: not valid YAML ({getattr(error, 'problem', None) or error})"
    if isinstance(content, dict):
        return None
    held = ("nothing" if content is None else "a list" if isinstance(content, list)
            else f"a single value ({json.dumps(content, default=str)[:40]})")
    return f"{path}: holds {held}, not a mapping of config keys"


if __name__ == "__main__":
    if len(sys.argv) < 2:
        print("usage: python -m leishsim.config_errors CONFIG_FILE...", file=sys.stderr)
        sys.exit(2)
    problems = [problem for problem in map(config_file_problem, sys.argv[1:]) if problem]
    print("\n".join(problems) or f"{len(sys.argv) - 1} config file(s), each a mapping of keys")
    sys.exit(1 if problems else 0)

"""The pipeline's contracts as data: JSON Schemas (pipeline/schemas/) of its config
(config.schema.yaml) and of a run's summary.json (summary.schema.json), checked with the
jsonschema library, and their errors as one readable line: the key's path, what was found,
what is allowed (the schema's own description of the key).

The Snakefile checks the config with snakemake.utils.validate against the same file; its error
is turned into the same line (`from_error`). This module imports no other module of the
pipeline, so that any of them may use it.
"""
from __future__ import annotations

import functools
import json
import math
from pathlib import Path
from typing import Any, Iterable

import jsonschema
import yaml
from jsonschema import Draft202012Validator
from jsonschema.exceptions import best_match

DIR = Path(__file__).resolve().parents[2] / "schemas"
CONFIG = DIR / "config.schema.yaml"
SUMMARY = DIR / "summary.schema.json"


@functools.cache
def load(path: Path) -> dict:
    """A schema file (YAML or JSON), checked against its meta-schema."""
    text = Path(path).read_text()
    schema = json.loads(text) if Path(path).suffix == ".json" else yaml.safe_load(text)
    Draft202012Validator.check_schema(schema)
    return schema


@functools.cache
def validator(path: Path) -> Draft202012Validator:
    return Draft202012Validator(load(path))


def key_path(parts: Iterable[Any]) -> str:
    return ".".join(str(p) for p in parts)


def _resolved(node: Any, root: dict) -> Any:
    """A schema node with its local $ref merged in (jsonschema's schema paths go through a $ref
    as if its target's keywords were the node's own; the node's own keywords win)."""
    while isinstance(node, dict) and isinstance(node.get("$ref"), str) and node["$ref"].startswith("#/"):
        target = functools.reduce(lambda n, part: n[part], node["$ref"][2:].split("/"), root)
        own = {k: v for k, v in node.items() if k != "$ref"}
        node = {**target, **{k: ({**target[k], **v} if isinstance(v, dict) and isinstance(target.get(k), dict) else v)
                             for k, v in own.items()}}
    return node


# The keywords whose subschema applies to a member of the instance (the next step of the
# instance's path); the others (allOf, then, not, ...) apply to the instance itself.
_MEMBER = {"properties": 2, "additionalProperties": 1, "items": 1, "prefixItems": 2}


def _description(root: dict, schema_path: Iterable[Any]) -> str | None:
    """The description of the failing key: the deepest one along the schema path at the key's
    own place in the instance (not a description of the object that holds it)."""
    node: Any = _resolved(root, root)
    steps = list(schema_path)[:-1]  # the last step is the failing keyword itself
    found, i = None, 0
    while i < len(steps):
        n = _MEMBER.get(steps[i], 0) if isinstance(steps[i], str) else 0
        take = steps[i:i + max(n, 1)]
        try:
            for step in take:
                node = _resolved(node[step], root)
        except (KeyError, IndexError, TypeError):
            return found
        if n:
            found = None  # a member's schema: the holder's description is not the member's
        if isinstance(node, dict) and node.get("description"):
            found = node["description"]
        i += len(take)
    return found


def describe(err: jsonschema.ValidationError, root: dict) -> str:
    """One line for a validation error: `key.path: what is wrong (what the key is)`."""
    path = key_path(err.absolute_path)
    v, inst = err.validator, err.instance
    if v == "required":
        missing = [k for k in err.validator_value if not (isinstance(inst, dict) and k in inst)]
        msg = f"missing key '{missing[0] if missing else '?'}'"
    elif v == "additionalProperties" and isinstance(inst, dict):
        allowed = sorted(err.schema.get("properties") or {})
        extra = sorted(k for k in inst if k not in allowed)
        more = f" and {len(extra) - 5} more" if len(extra) > 5 else ""
        listed = ", ".join(allowed) if len(allowed) <= 40 else f"the {len(allowed)} keys of the schema"
        msg = f"unknown key {', '.join(repr(k) for k in extra[:5])}{more} (allowed: {listed or 'none'})"
    elif v == "enum":
        msg = f"{inst!r} is not one of {', '.join(str(x) for x in err.validator_value)}"
    elif v == "not" and isinstance(err.validator_value, dict) and "required" in err.validator_value:
        msg = f"key {', '.join(repr(k) for k in err.validator_value['required'])} may not be given here"
    elif v == "propertyNames" or (err.relative_schema_path and "propertyNames" in err.relative_schema_path):
        msg = f"key {inst!r}: {err.message}"
    else:
        msg = err.message
    desc = _description(root, err.absolute_schema_path)
    out = f"{path}: {msg}" if path else msg
    return out + (f" ({desc})" if desc else "")


def first_error(instance: Any, path: Path) -> jsonschema.ValidationError | None:
    """The error jsonschema's own validate() would raise (the best match), or None."""
    return best_match(validator(path).iter_errors(instance))


def problem(instance: Any, path: Path) -> str | None:
    """What is wrong with `instance` by the schema at `path`, as one line, or None."""
    err = first_error(instance, path)
    return None if err is None else describe(err, load(path))


def from_error(e: BaseException | None, path: Path) -> str | None:
    """The line of a jsonschema error, or of an error raised while handling one (snakemake's
    WorkflowError from snakemake.utils.validate), else None."""
    seen = 0
    while e is not None and seen < 8:
        if isinstance(e, jsonschema.ValidationError):
            return describe(e, load(path))
        e, seen = e.__cause__ or e.__context__, seen + 1
    return None


# ---- what JSON Schema cannot say ---------------------------------------------------------
def _strict_int(checker: Any, instance: Any) -> bool:
    return isinstance(instance, int) and not isinstance(instance, bool)


# JSON Schema's integer is any whole number, 2.0 among them; Python's range() and counts need an int.
_STRICT = jsonschema.validators.extend(
    Draft202012Validator, type_checker=Draft202012Validator.TYPE_CHECKER.redefine("integer", _strict_int))


def float_for_integer(instance: Any, path: Path) -> str | None:
    """A whole number written as a float (2.0) where the schema asks for an integer, as one
    line, or None: the one type a schema cannot tell from JSON's own."""
    for err in _STRICT(load(path)).iter_errors(instance):
        if err.validator == "type" and "integer" in (err.validator_value if isinstance(err.validator_value, list)
                                                     else [err.validator_value]):
            return f"{key_path(err.absolute_path)}: {err.instance!r}: a whole number, written without a decimal point"
    return None


def nonfinite(instance: Any, where: tuple = ()) -> str | None:
    """The first number that is not finite (YAML's .inf, .nan; JSON has none, and a schema's
    minimum lets NaN through), as one line, or None."""
    if isinstance(instance, float) and not math.isfinite(instance):
        return f"{key_path(where)}: {instance!r}: a finite number"
    items = instance.items() if isinstance(instance, dict) else enumerate(instance) if isinstance(instance, list) else ()
    for k, v in items:
        why = nonfinite(v, (*where, k))
        if why:
            return why
    return None

#!/usr/bin/env python3
"""json-schema-check.py SCHEMA FILE...: check JSON files against a JSON Schema.

Only the standard library: a validator for the subset of JSON Schema (draft 2020-12
keywords) that docs/*.schema.json use: type (one or a list), required, properties,
additionalProperties (boolean or a schema), items, minItems, maxItems, enum, const,
minimum, maximum, pattern, $ref to "#/$defs/NAME".  An unknown keyword in the schema is an
error (so the schema cannot use more than is checked).  Prints one line per problem
("FILE: PATH: message"); exit 0 when every file conforms, 1 otherwise, 2 on bad usage."""
import json
import re
import sys

KNOWN = {"$schema", "$id", "title", "description", "$defs", "$comment", "type", "required",
         "properties", "additionalProperties", "items", "minItems", "maxItems", "enum", "const",
         "minimum", "maximum", "pattern", "$ref"}

TYPES = {
    "object": lambda v: isinstance(v, dict),
    "array": lambda v: isinstance(v, list),
    "string": lambda v: isinstance(v, str),
    "boolean": lambda v: isinstance(v, bool),
    "null": lambda v: v is None,
    "number": lambda v: isinstance(v, (int, float)) and not isinstance(v, bool),
    "integer": lambda v: (isinstance(v, int) and not isinstance(v, bool))
                         or (isinstance(v, float) and v.is_integer()),
}


def check(value, schema, root, path, errors):
    unknown = set(schema) - KNOWN
    if unknown:
        raise ValueError("schema at %s uses unsupported keywords: %s" % (path, ", ".join(sorted(unknown))))
    if "$ref" in schema:
        ref = schema["$ref"]
        if not ref.startswith("#/$defs/"):
            raise ValueError("unsupported $ref %s" % ref)
        check(value, root["$defs"][ref[len("#/$defs/"):]], root, path, errors)
    if "type" in schema:
        types = schema["type"] if isinstance(schema["type"], list) else [schema["type"]]
        if not any(TYPES[t](value) for t in types):
            errors.append("%s: %s is not of type %s" % (path, json.dumps(value)[:60], " or ".join(types)))
            return
    if "const" in schema and value != schema["const"]:
        errors.append("%s: %s is not %s" % (path, json.dumps(value), json.dumps(schema["const"])))
    if "enum" in schema and value not in schema["enum"]:
        errors.append("%s: %s is not one of %s" % (path, json.dumps(value), json.dumps(schema["enum"])))
    if TYPES["number"](value):
        if "minimum" in schema and value < schema["minimum"]:
            errors.append("%s: %s is below the minimum %s" % (path, value, schema["minimum"]))
        if "maximum" in schema and value > schema["maximum"]:
            errors.append("%s: %s is above the maximum %s" % (path, value, schema["maximum"]))
    if isinstance(value, str) and "pattern" in schema and not re.search(schema["pattern"], value):
        errors.append("%s: %s does not match %s" % (path, json.dumps(value), schema["pattern"]))
    if isinstance(value, dict):
        for key in schema.get("required", []):
            if key not in value:
                errors.append("%s: required key %s missing" % (path, json.dumps(key)))
        props = schema.get("properties", {})
        extra = schema.get("additionalProperties", True)
        for key, v in value.items():
            if key in props:
                check(v, props[key], root, "%s.%s" % (path, key), errors)
            elif extra is False:
                errors.append("%s: key %s not allowed" % (path, json.dumps(key)))
            elif isinstance(extra, dict):
                check(v, extra, root, "%s.%s" % (path, key), errors)
    if isinstance(value, list):
        if "minItems" in schema and len(value) < schema["minItems"]:
            errors.append("%s: %d items, fewer than %d" % (path, len(value), schema["minItems"]))
        if "maxItems" in schema and len(value) > schema["maxItems"]:
            errors.append("%s: %d items, more than %d" % (path, len(value), schema["maxItems"]))
        if "items" in schema:
            for i, v in enumerate(value):
                check(v, schema["items"], root, "%s[%d]" % (path, i), errors)


def main(argv):
    if len(argv) < 3:
        print(__doc__.splitlines()[0], file=sys.stderr)
        return 2
    try:
        with open(argv[1]) as f:
            schema = json.load(f)
    except (OSError, ValueError) as e:
        print("%s: %s" % (argv[1], e), file=sys.stderr)
        return 2
    bad = 0
    for name in argv[2:]:
        try:
            with open(name) as f:
                value = json.load(f)
        except (OSError, ValueError) as e:
            print("%s: not JSON: %s" % (name, e))
            bad += 1
            continue
        errors = []
        try:
            check(value, schema, schema, "$", errors)
        except (ValueError, KeyError) as e:
            print("%s: schema error: %s" % (argv[1], e), file=sys.stderr)
            return 2
        for e in errors:
            print("%s: %s" % (name, e))
        bad += bool(errors)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

"""Every shipped mechanism file, and what `kj convert` writes for the third-party models, validates
against docs/kinematic-joints.schema.json; and the schema refuses what the loader refuses."""
import json
import sys

import jsonschema


def main(schema_path, *files):
    schema = json.load(open(schema_path))
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    for path in files:
        validator.validate(json.load(open(path)))
    for bad in ({"bodies": [{"mass": 1}]}, {"joints": [{"type": "hinge"}]}, {"units": {"length": "inch"}}, {"joints": [{}]}):
        assert not validator.is_valid(bad), bad
    print(f"{len(files)} files valid")


if __name__ == "__main__":
    main(*sys.argv[1:])

#!/usr/bin/env python3
"""Independent check of assets/schema/device-config.schema.json with Python's jsonschema:
the schema is valid draft 2020-12, the given device files validate, and typical mistakes are
rejected. Run by CTest when python3-jsonschema is installed (tests/config/CMakeLists.txt)."""
import copy
import json
import sys

import jsonschema

schema = json.load(open(sys.argv[1]))
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)
failures = 0
for path in sys.argv[2:]:
    doc = json.load(open(path))
    errors = [e.message for e in validator.iter_errors(doc)]
    if errors:
        print(f"{path}: expected valid, got {errors[:3]}")
        failures += 1
    body = doc["body"]
    kind = body["device"]["kind"]
    mutations = [("unknown body key", lambda b: b.__setitem__("extra", 1)),
                 ("flexion limit above 170 deg", lambda b: b["limits"].__setitem__("max_flexion_rad", 3.1)),
                 ("stature as text", lambda b: b["wearer"].__setitem__("height_m", "1.75")),
                 ("no wearer", lambda b: b.pop("wearer"))]
    if kind == "semi_active":
        mutations += [("settings on a semi-active file", lambda b: b.__setitem__("settings", {})),
                      ("two levels", lambda b: b["levels"].pop()),
                      ("counts as a real", lambda b: b["levels"][0].__setitem__("motor_target_counts", 1.5)),
                      ("no free mode", lambda b: b.pop("free_mode"))]
    else:
        mutations += [("levels on a passive file", lambda b: b.__setitem__("levels", [])),
                      ("no settings", lambda b: b.pop("settings"))]
    for name, change in mutations:
        bad = copy.deepcopy(doc)
        change(bad["body"])
        if validator.is_valid(bad):
            print(f"{path}: '{name}' should be rejected by the schema")
            failures += 1
print(f"checked {len(sys.argv) - 2} files, {failures} failures")
sys.exit(1 if failures else 0)

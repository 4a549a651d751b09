"""docs/mechanism.schema.json against the mechanism files: every example validates, and files the
reader refuses for their shape are refused by the schema too (so that it is not vacuous)."""
import json
import pathlib
import re
import sys
import unittest

import jsonschema
import yaml

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCHEMA = json.loads((ROOT / "docs" / "mechanism.schema.json").read_text())
EXAMPLES = sorted(p for p in (ROOT / "examples").rglob("*.yaml"))


class Yaml12Loader(yaml.SafeLoader):
    """PyYAML reads YAML 1.1, where `y`, `n`, `yes`, `on` ... are booleans; suspopt's reader
    (yaml-cpp) and editors read YAML 1.2, where only true and false are: `frame: {y: left}`."""


Yaml12Loader.yaml_implicit_resolvers = {
    first: [(tag, regexp) for tag, regexp in resolvers if tag != "tag:yaml.org,2002:bool"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
Yaml12Loader.add_implicit_resolver(
    "tag:yaml.org,2002:bool", re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"),
    list("tTfF"))


def load(text):
    return yaml.load(text, Loader=Yaml12Loader)


def errors(document):
    validator = jsonschema.Draft202012Validator(SCHEMA)
    return [e.message for e in validator.iter_errors(document)]


class MechanismSchemaTest(unittest.TestCase):
    def test_the_schema_is_a_valid_draft_2020_12_schema(self):
        jsonschema.Draft202012Validator.check_schema(SCHEMA)

    def test_every_example_validates(self):
        self.assertGreaterEqual(len(EXAMPLES), 9)
        for path in EXAMPLES:
            with self.subTest(example=str(path.relative_to(ROOT))):
                self.assertEqual(errors(load(path.read_text())), [])

    def test_every_example_names_the_schema_for_editors(self):
        for path in EXAMPLES:
            with self.subTest(example=str(path.relative_to(ROOT))):
                first = path.read_text().splitlines()[0]
                self.assertTrue(first.startswith("# yaml-language-server: $schema="), first)
                target = (path.parent / first.split("=", 1)[1]).resolve()
                self.assertEqual(target, ROOT / "docs" / "mechanism.schema.json")

    def test_wrong_shapes_are_refused(self):
        good = load((ROOT / "examples" / "mcpherson_front.yaml").read_text())

        def edited(edit):
            document = json.loads(json.dumps(good))
            edit(document)
            return document

        cases = {
            "links as a mapping": lambda d: d.update(links={"strut": d["links"][0]}),
            "carrier as a list": lambda d: d.update(carrier=list(d["carrier"].values())),
            "envelope half_width as a number": lambda d: d["synthesis"].update(
                envelope={"half_width": 40}),
            "default half_width as a number": lambda d: d["synthesis"]["envelope"].update(
                default={"half_width": 40}),
            "an unknown key": lambda d: d.update(colour="red"),
            "a left-handed frame": lambda d: d.update(frame={"x": "forward", "y": "right"}),
            "a quoted number": lambda d: d["wheel"].update(radius="300"),
            "a dotted link name": lambda d: d["links"][1].update(name="lower.arm"),
            "an RS arm with one chassis joint": lambda d: d["links"][1].update(
                chassis={"front": [160.0, 360.0, -115.0]}),
            "q above 1": lambda d: d["synthesis"]["scale"].update(track=1.5),
            "a travel that misses the design": lambda d: d.update(
                travel={"from": 10, "to": 80, "step": 1}),
            "a centre of gravity of 1e-300 mm": lambda d: d["vehicle"].update(cg_height=1e-300),
            "a name with a newline": lambda d: d.update(name="x\n!touch"),
            "both axis_point and static": lambda d: d["wheel"].update(axis_point=[0, 800, 0]),
        }
        for label, edit in cases.items():
            with self.subTest(case=label):
                self.assertNotEqual(errors(edited(edit)), [])


if __name__ == "__main__":
    sys.exit(unittest.main())

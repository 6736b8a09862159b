"""`shellseg recognize --json` and the table: well-formed, the .proto's field names,
and per-type counts that add up to the face count."""

import collections
import json
import math
import os
import re
import tempfile
import unittest

import harness
from shellseg.v1 import shellseg_pb2


def field_names(message_class):
    return {f.name for f in message_class.DESCRIPTOR.fields}


class JsonOutputTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.parts = harness.test_parts()
        if not cls.parts:
            raise AssertionError("no STEP parts in tests/data or examples/")
        cls.documents = {}
        for part in cls.parts:
            result = harness.run_cli(["recognize", part, "--json"])
            if result.returncode != 0:
                raise AssertionError(f"{part}: exit {result.returncode}: {result.stderr}")
            cls.documents[part] = result.stdout

    def test_json_parses_and_counts_add_up_to_face_count(self):
        for part, text in self.documents.items():
            with self.subTest(part=part):
                document = json.loads(text)
                self.assertEqual(document["file"], part)
                for solid in document["solids"]:
                    summary, faces = solid["summary"], solid["faces"]
                    counts = {c["type"]: c["count"] for c in summary["face_type_counts"]}
                    self.assertEqual(sum(counts.values()), summary["face_count"])
                    self.assertEqual(len(faces), summary["face_count"])
                    self.assertEqual([f["index"] for f in faces], list(range(len(faces))))
                    self.assertEqual(dict(collections.Counter(f["type"] for f in faces)), counts)
                    self.assertGreater(summary["face_count"], 0)

    def test_field_names_and_enum_values_are_those_of_the_proto(self):
        face_fields = field_names(shellseg_pb2.FaceResult)
        summary_fields = field_names(shellseg_pb2.SolidSummary)
        face_types = set(shellseg_pb2.FaceType.keys()) - {"FACE_TYPE_UNSPECIFIED"}
        sides = set(shellseg_pb2.Side.keys()) - {"SIDE_UNSPECIFIED"}
        transitions = set(shellseg_pb2.TransitionType.keys()) - {"TRANSITION_TYPE_UNSPECIFIED"}
        concavity = set(shellseg_pb2.ConcavityType.keys()) - {"CONCAVITY_TYPE_UNSPECIFIED"}
        for part, text in self.documents.items():
            with self.subTest(part=part):
                for solid in json.loads(text)["solids"]:
                    summary = solid["summary"]
                    self.assertLessEqual(set(summary), summary_fields)
                    # Primitive and repeated fields are always printed.
                    for name in ("solid_index", "face_count", "edge_count", "transition_type",
                                 "outer_bottom_type", "outer_wall_type", "parting_line_edges",
                                 "face_type_counts", "timings", "server_version"):
                        self.assertIn(name, summary)
                    self.assertIn(summary["transition_type"], transitions)
                    self.assertIn(summary["outer_bottom_type"], concavity)
                    self.assertIn(summary["outer_wall_type"], concavity)
                    for face in solid["faces"]:
                        self.assertLessEqual(set(face), face_fields)
                        self.assertLessEqual({"index", "type", "side", "is_fillet", "centroid",
                                              "area_mm2"}, set(face))
                        self.assertIn(face["type"], face_types)
                        self.assertIn(face["side"], sides)
                        self.assertGreater(face["area_mm2"], 0)

    def test_out_writes_the_same_document_as_stdout(self):
        part = self.parts[0]
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "result.json")
            result = harness.run_cli(["recognize", part, "--json", "--out", out])
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertEqual(result.stdout, "")
            with open(out) as f:
                written = json.load(f)
        harness.assert_same_result(self, json.loads(self.documents[part]), written, "--out")

    def test_table_counts_add_up_to_the_total_and_match_json(self):
        for part in self.parts:
            with self.subTest(part=part):
                result = harness.run_cli(["recognize", part])
                self.assertEqual(result.returncode, 0, result.stderr)
                document = json.loads(self.documents[part])
                blocks = re.split(r"\n(?=\S)", result.stdout.strip())
                self.assertEqual(len(blocks), len(document["solids"]))
                for block, solid in zip(blocks, document["solids"]):
                    rows = dict(re.findall(r"^    ([A-Z_]+|total)\s+(\d+)$", block, re.M))
                    total = int(rows.pop("total"))
                    self.assertEqual(len(rows), len(shellseg_pb2.FaceType.keys()) - 1)
                    self.assertEqual(sum(int(v) for v in rows.values()), total)
                    self.assertEqual(total, solid["summary"]["face_count"])
                    for c in solid["summary"]["face_type_counts"]:
                        self.assertEqual(int(rows[c["type"][len("FACE_TYPE_"):]]), c["count"])
                    transition = solid["summary"]["transition_type"][len("TRANSITION_TYPE_"):]
                    self.assertRegex(block, rf"transition type\s+{transition}\n")
                    summary = solid["summary"]
                    d = summary["opening_direction"]
                    shown = re.search(r"^  opening direction\s+(\S+) (\S+) (\S+)  \((.*)\)$",
                                      block, re.M)
                    self.assertIsNotNone(shown, block)
                    for text, axis in zip(shown.groups()[:3], "xyz"):
                        self.assertAlmostEqual(float(text), d.get(axis, 0.0), places=3)
                    if summary["opening_direction_auto"]:
                        self.assertEqual(
                            shown.group(4),
                            f"automatic, confidence {summary['opening_direction_confidence']:.2f}")
                    else:
                        self.assertEqual(shown.group(4), "not automatic")

    def test_json_reports_the_opening_direction_used(self):
        for part, text in self.documents.items():
            with self.subTest(part=part):
                for solid in json.loads(text)["solids"]:
                    summary = solid["summary"]
                    d = summary["opening_direction"]
                    norm = math.sqrt(sum(d.get(axis, 0.0) ** 2 for axis in "xyz"))
                    self.assertAlmostEqual(norm, 1.0, places=9)
                    # Shipped parts have a clear cavity: the direction is chosen, not kept.
                    self.assertIs(summary["opening_direction_auto"], True)
                    self.assertGreater(summary["opening_direction_confidence"], 0)
                    self.assertLessEqual(summary["opening_direction_confidence"], 1)


if __name__ == "__main__":
    unittest.main()

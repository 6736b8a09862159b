"""`shellseg batch`: one JSON per part plus summary.csv, failures listed and not
fatal, the documented exit codes; embedded and against a real server."""

import csv
import json
import os
import shutil
import tempfile
import unittest

import harness

FACE_TYPES = ["TRANSITION", "INNER_WALL", "INNER_STEP_WALL", "INNER_BOTTOM",
              "INNER_PROTRUSION", "OUTER_WALL", "OUTER_BOTTOM", "FLANGE", "OUTER_PROTRUSION",
              "THROUGH_HOLE"]


def read_summary(out_dir):
    with open(os.path.join(out_dir, "summary.csv"), newline="") as f:
        return list(csv.DictReader(f))


class BatchTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.parts = harness.test_parts()
        if not cls.parts:
            raise AssertionError("no STEP parts in tests/data or examples/")
        cls.tmp = tempfile.TemporaryDirectory()
        # An input folder: every test part, one file that is not STEP, one file that
        # is not a part at all (ignored: wrong extension).
        cls.inputs = os.path.join(cls.tmp.name, "inputs")
        os.makedirs(cls.inputs)
        for part in cls.parts:
            shutil.copy(part, cls.inputs)
        cls.broken = os.path.join(cls.inputs, "broken.step")
        with open(cls.broken, "w") as f:
            f.write("ISO-10303-21;\nHEADER;\nthis file stops making sense here\n")
        with open(os.path.join(cls.inputs, "readme.txt"), "w") as f:
            f.write("not an input\n")
        cls.good = sorted(os.path.join(cls.inputs, os.path.basename(p)) for p in cls.parts)
        cls.server = harness.ServerProcess().start()

    @classmethod
    def tearDownClass(cls):
        cls.server.stop()
        cls.tmp.cleanup()

    def out_dir(self, name):
        return os.path.join(self.tmp.name, name)

    def check_batch(self, out_dir, result):
        self.assertEqual(result.returncode, harness.EXIT_OK, result.stderr)
        rows = read_summary(out_dir)
        # The broken file is listed as failed, with why, and on stderr.
        broken_rows = [r for r in rows if r["file"] == self.broken]
        self.assertEqual(len(broken_rows), 1)
        self.assertEqual(broken_rows[0]["status"], "bad_input")
        self.assertEqual(broken_rows[0]["exit_code"], str(harness.EXIT_BAD_INPUT))
        self.assertNotEqual(broken_rows[0]["error"], "")
        self.assertIn(f"FAILED {self.broken}", result.stderr)
        self.assertFalse(os.path.exists(os.path.join(out_dir, "broken.json")))
        self.assertNotIn("readme.txt", {os.path.basename(r["file"]) for r in rows})
        # Every good part: rows that add up, and a JSON equal to `recognize --json`.
        for part in self.good:
            part_rows = [r for r in rows if r["file"] == part]
            self.assertGreater(len(part_rows), 0, part)
            stem = os.path.splitext(os.path.basename(part))[0]
            with open(os.path.join(out_dir, stem + ".json")) as f:
                document = json.load(f)
            self.assertEqual(len(part_rows), len(document["solids"]))
            for row, solid in zip(part_rows, document["solids"]):
                summary = solid["summary"]
                self.assertEqual(row["status"], "ok")
                self.assertEqual(int(row["solid"]), summary["solid_index"])
                self.assertEqual(int(row["faces"]), summary["face_count"])
                self.assertEqual(sum(int(row[t]) for t in FACE_TYPES), summary["face_count"])
                for count in summary["face_type_counts"]:
                    self.assertEqual(int(row[count["type"][len("FACE_TYPE_"):]]), count["count"])
                self.assertEqual(row["transition_type"],
                                 summary["transition_type"][len("TRANSITION_TYPE_"):])
                self.assertGreater(float(row["wall_ms"]), 0)
            single = harness.run_cli(["recognize", part, "--json"])
            self.assertEqual(single.returncode, 0, single.stderr)
            harness.assert_same_result(self, json.loads(single.stdout), document, f"batch {part}")
        self.assertEqual(len(rows), sum(1 for _ in rows))

    def test_embedded_batch_over_a_directory_with_a_broken_file(self):
        out = self.out_dir("embedded")
        result = harness.run_cli(["batch", self.inputs, "--out", out, "--concurrency=2"])
        self.check_batch(out, result)

    def test_remote_batch_over_files_with_a_broken_file(self):
        out = self.out_dir("remote")
        result = harness.run_cli(["batch", *self.good, self.broken, "--out", out,
                                  f"--server={self.server.address}", "--concurrency=3",
                                  "--chunk-size=8192"])
        self.check_batch(out, result)

    def test_strict_turns_any_failure_into_exit_10(self):
        out = self.out_dir("strict")
        result = harness.run_cli(["batch", self.good[0], self.broken, "--out", out, "--strict",
                                  f"--server={self.server.address}"])
        self.assertEqual(result.returncode, harness.EXIT_BATCH_FAILURES, result.stderr)

    def test_all_failed_for_one_reason_exits_with_that_reason(self):
        out = self.out_dir("all-broken")
        result = harness.run_cli(["batch", self.broken, self.broken, "--out", out])
        self.assertEqual(result.returncode, harness.EXIT_BAD_INPUT, result.stderr)
        rows = read_summary(out)
        self.assertEqual([r["status"] for r in rows], ["bad_input", "bad_input"])

    def test_all_failed_for_different_reasons_exits_10(self):
        out = self.out_dir("mixed")
        missing = os.path.join(self.tmp.name, "missing.step")
        result = harness.run_cli(["batch", self.broken, missing, "--out", out])
        self.assertEqual(result.returncode, harness.EXIT_BATCH_FAILURES, result.stderr)
        statuses = {r["file"]: r["status"] for r in read_summary(out)}
        self.assertEqual(statuses, {self.broken: "bad_input", missing: "file_unreadable"})

    def test_unreachable_server_fails_the_batch_at_once(self):
        out = self.out_dir("unreachable")
        result = harness.run_cli(["batch", *self.good, "--out", out, "--connect_timeout=2s",
                                  f"--server=127.0.0.1:{harness.free_port()}"])
        self.assertEqual(result.returncode, harness.EXIT_SERVER_UNAVAILABLE, result.stderr)
        self.assertFalse(os.path.exists(os.path.join(out, "summary.csv")))

    def test_bad_parameter_fails_the_batch_before_any_part(self):
        out = self.out_dir("bad-param")
        result = harness.run_cli(["batch", *self.good, "--out", out, "--draft_angle_deg=-1"])
        self.assertEqual(result.returncode, harness.EXIT_USAGE, result.stderr)
        self.assertFalse(os.path.exists(os.path.join(out, "summary.csv")))

    def test_deadline_applies_to_each_part(self):
        out = self.out_dir("deadline")
        result = harness.run_cli(["batch", *self.good, "--out", out, "--deadline=1ms",
                                  f"--server={self.server.address}"])
        self.assertEqual(result.returncode, harness.EXIT_DEADLINE, result.stderr)
        self.assertEqual({r["status"] for r in read_summary(out)}, {"deadline_exceeded"})

    def test_same_file_names_in_two_folders_get_distinct_outputs(self):
        other = os.path.join(self.tmp.name, "other")
        os.makedirs(other, exist_ok=True)
        twin = os.path.join(other, os.path.basename(self.good[0]))
        shutil.copy(self.good[0], twin)
        out = self.out_dir("twins")
        result = harness.run_cli(["batch", self.good[0], twin, "--out", out])
        self.assertEqual(result.returncode, harness.EXIT_OK, result.stderr)
        stem = os.path.splitext(os.path.basename(twin))[0]
        self.assertTrue(os.path.exists(os.path.join(out, stem + ".json")))
        self.assertTrue(os.path.exists(os.path.join(out, stem + "-2.json")))


if __name__ == "__main__":
    unittest.main()

"""The same part gives the same answer embedded (`shellseg recognize`), through the
service with the C++ CLI (`shellseg --server`) and through the service with the
independent Python client: per-face results and the summary, field by field."""

import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

import grpc

import harness
import shellseg_client


def recognize_cli(test, part, *flags):
    result = harness.run_cli(["recognize", part, "--json", *flags])
    test.assertEqual(result.returncode, harness.EXIT_OK, f"{part} {flags}: {result.stderr}")
    return json.loads(result.stdout)


def recognize_python(address, part, solids=(), params=None, chunk_size=64 * 1024):
    with grpc.insecure_channel(address) as channel:
        summaries, faces = shellseg_client.recognize(
            channel, part, shellseg_client.make_options(solids, params), chunk_size,
            timeout=harness.CALL_TIMEOUT_S)
    return shellseg_client.to_document(part, summaries, faces)


# Within the paper's draft angle (4.1.1) a direction reads the part the same.
OPENING_TOLERANCE_DEG = 3.0


def direction(summary):
    """SolidSummary.opening_direction of a JSON summary (proto3 JSON leaves zeros out
    of a message only when printing defaults is off; be safe either way)."""
    d = summary["opening_direction"]
    return (d.get("x", 0.0), d.get("y", 0.0), d.get("z", 0.0))


def angle_deg(a, b):
    dot = sum(x * y for x, y in zip(a, b))
    norms = math.sqrt(sum(x * x for x in a)) * math.sqrt(sum(y * y for y in b))
    return math.degrees(math.acos(max(-1.0, min(1.0, dot / norms))))


def counts(summary):
    return {c["type"]: c["count"] for c in summary["face_type_counts"]}


def table_without_timings(text):
    return [line for line in text.splitlines() if "timings (ms)" not in line]


class ParityTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.parts = harness.test_parts()
        if not cls.parts:
            raise AssertionError("no STEP parts in tests/data or examples/")
        cls.server = harness.ServerProcess().start()

    @classmethod
    def tearDownClass(cls):
        cls.server.stop()

    def test_embedded_remote_cpp_and_remote_python_agree(self):
        for part in self.parts:
            with self.subTest(part=part):
                embedded = recognize_cli(self, part)
                self.assertGreater(len(embedded["solids"]), 0)
                remote = recognize_cli(self, part, f"--server={self.server.address}")
                harness.assert_same_result(self, embedded, remote, "remote C++")
                # Small chunks: the upload is split across hundreds of messages.
                remote_small = recognize_cli(self, part, f"--server={self.server.address}",
                                             "--chunk-size=4096")
                harness.assert_same_result(self, embedded, remote_small, "remote C++ 4 KiB")
                python = recognize_python(self.server.address, part)
                harness.assert_same_result(self, embedded, python, "remote Python")

    def test_parameters_reach_the_recognizer_in_every_mode(self):
        part = self.parts[0]
        # Flipping the mold opening direction swaps what is inner and outer, so a
        # mode that dropped the parameter could not agree with the others. Both
        # directions are given (so the automatic choice is off): left to itself, the
        # recognizer may pick either.
        flipped_flags = ["--opening_direction=0,0,-1", "--samples_per_face=3"]
        flipped_params = {"opening_direction": (0, 0, -1), "samples_per_face": 3}
        default = recognize_cli(self, part, "--opening_direction=0,0,1")
        embedded = recognize_cli(self, part, *flipped_flags)
        self.assertNotEqual([f["type"] for s in default["solids"] for f in s["faces"]],
                            [f["type"] for s in embedded["solids"] for f in s["faces"]],
                            "flipping the opening direction changed nothing")
        remote = recognize_cli(self, part, f"--server={self.server.address}", *flipped_flags)
        harness.assert_same_result(self, embedded, remote, "remote C++ flipped")
        python = recognize_python(self.server.address, part, params=flipped_params)
        harness.assert_same_result(self, embedded, python, "remote Python flipped")

    def test_turned_part_gets_its_opening_direction_in_every_mode(self):
        # The two-solid part (an enclosure opening along +Z and its lid, -Z) turned so
        # the enclosure opens along -Y: every mode finds the opening, reports it in
        # the file's coordinates, and reads the part as it reads the upright one.
        source = os.path.join(harness.SOURCE_DIR, "tests/data/ut61e-adaptor-enclosure-fusion.step")
        upright = recognize_cli(self, source)
        with tempfile.TemporaryDirectory() as tmp:
            turned_part = os.path.join(tmp, "turned.step")
            harness.write_quarter_turned_step(source, turned_part)
            embedded = recognize_cli(self, turned_part)
            remote = recognize_cli(self, turned_part, f"--server={self.server.address}")
            python = recognize_python(self.server.address, turned_part)
            harness.assert_same_result(self, embedded, remote, "remote C++ turned")
            harness.assert_same_result(self, embedded, python, "remote Python turned")

            self.assertEqual(len(embedded["solids"]), len(upright["solids"]))
            for before, after in zip(upright["solids"], python["solids"]):
                b, a = before["summary"], after["summary"]
                with self.subTest(solid=b["solid_index"]):
                    self.assertTrue(b["opening_direction_auto"])
                    self.assertTrue(a["opening_direction_auto"])
                    d = b["opening_direction"]
                    expected = (d.get("x", 0.0), -d.get("z", 0.0), d.get("y", 0.0))
                    self.assertLess(angle_deg(direction(a), expected), OPENING_TOLERANCE_DEG,
                                    a["opening_direction"])
                    self.assertGreater(a["opening_direction_confidence"], 0)
                    self.assertEqual(counts(a), counts(b))
            self.assertLess(angle_deg(direction(python["solids"][0]["summary"]), (0, -1, 0)),
                            OPENING_TOLERANCE_DEG)

            # Auto off: +Z is used as given, though the part opens along -Y.
            fixed_flags = ["--solids=0", "--opening_direction=0,0,1", "--noauto_opening_direction"]
            fixed_params = {"opening_direction": (0, 0, 1), "auto_opening_direction": "false"}
            fixed = recognize_cli(self, turned_part, *fixed_flags)
            fixed_remote = recognize_cli(self, turned_part, f"--server={self.server.address}",
                                         *fixed_flags)
            fixed_python = recognize_python(self.server.address, turned_part, solids=[0],
                                            params=fixed_params)
            harness.assert_same_result(self, fixed, fixed_remote, "remote C++ fixed +Z")
            harness.assert_same_result(self, fixed, fixed_python, "remote Python fixed +Z")
            summary = fixed_python["solids"][0]["summary"]
            self.assertFalse(summary["opening_direction_auto"])
            self.assertEqual(summary["opening_direction_confidence"], 0)
            self.assertLess(angle_deg(direction(summary), (0, 0, 1)), 1e-9)
            self.assertNotEqual(counts(summary), counts(upright["solids"][0]["summary"]),
                                "reading the turned part along +Z changed nothing")

    def test_solid_selection_returns_exactly_the_requested_solids(self):
        for part in self.parts:
            with self.subTest(part=part):
                everything = recognize_cli(self, part)
                count = everything["solids"][0]["summary"]["solid_count"]
                # The last solid only: a strict subset for multi-solid files. Named
                # twice, since duplicates are to be ignored.
                wanted = [count - 1]
                flag = f"--solids={count - 1},{count - 1}"
                expected = {"solids": [s for s in everything["solids"]
                                       if s["summary"]["solid_index"] in wanted]}
                for args in ([flag], [flag, f"--server={self.server.address}"]):
                    got = recognize_cli(self, part, *args)
                    self.assertEqual([s["summary"]["solid_index"] for s in got["solids"]], wanted)
                    harness.assert_same_result(self, expected, got, f"{args}")
                python = recognize_python(self.server.address, part, solids=wanted)
                harness.assert_same_result(self, expected, python, "Python --solids")

    def test_python_client_command_line(self):
        # The script as a user runs it, with parameters and a solid selection.
        part = self.parts[-1]
        script = os.path.join(os.path.dirname(shellseg_client.__file__), "shellseg_client.py")
        result = subprocess.run(
            [sys.executable, script, "--server", self.server.address, part, "--chunk-size=1000",
             "--solids=0", "--param=opening_direction=0,0,-1", "--param=edge_samples=4"],
            capture_output=True, text=True, timeout=harness.CALL_TIMEOUT_S)
        self.assertEqual(result.returncode, 0, result.stderr)
        embedded = recognize_cli(self, part, "--solids=0", "--opening_direction=0,0,-1",
                                 "--edge_samples=4")
        harness.assert_same_result(self, embedded, json.loads(result.stdout), "Python script")

    def test_table_is_the_same_embedded_and_remote(self):
        part = self.parts[0]
        embedded = harness.run_cli(["recognize", part])
        remote = harness.run_cli(["recognize", part, f"--server={self.server.address}"])
        self.assertEqual(embedded.returncode, 0, embedded.stderr)
        self.assertEqual(remote.returncode, 0, remote.stderr)
        self.assertEqual(table_without_timings(embedded.stdout),
                         table_without_timings(remote.stdout))


if __name__ == "__main__":
    unittest.main()

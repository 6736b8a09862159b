"""Each error class ends `shellseg` with its documented exit code and a message
naming the problem: against the real server where it can produce the error, and
against a fake ShellSegService for statuses the real one gives only under
conditions a test cannot stage on demand (a worker dying, a full queue)."""

import os
import re
import tempfile
import unittest

import grpc

import harness
from shellseg.v1 import shellseg_pb2


def drain(request_iterator):
    for _ in request_iterator:
        pass


class ExitCodeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.parts = harness.test_parts()
        if not cls.parts:
            raise AssertionError("no STEP parts in tests/data or examples/")
        cls.part = cls.parts[0]
        cls.tmp = tempfile.TemporaryDirectory()
        cls.not_step = os.path.join(cls.tmp.name, "notes.step")
        with open(cls.not_step, "w") as f:
            f.write("these are meeting notes, not ISO-10303-21\n" * 20)
        cls.missing = os.path.join(cls.tmp.name, "does-not-exist.step")
        cls.server = harness.ServerProcess().start()

    @classmethod
    def tearDownClass(cls):
        cls.server.stop()
        cls.tmp.cleanup()

    def expect(self, args, code, message_pattern=None):
        result = harness.run_cli(args)
        self.assertEqual(result.returncode, code,
                         f"shellseg {' '.join(args)}\nstdout: {result.stdout}\n"
                         f"stderr: {result.stderr}")
        if message_pattern:
            self.assertRegex(result.stderr, message_pattern)
        return result

    def remote(self):
        return f"--server={self.server.address}"

    # Success, both modes.
    def test_ok(self):
        self.expect(["recognize", self.part], harness.EXIT_OK)
        self.expect(["recognize", self.part, self.remote()], harness.EXIT_OK)

    # Usage errors: flags, parameters, arguments.
    def test_unknown_flag_is_usage(self):
        self.expect(["recognize", self.part, "--no-such-flag"], harness.EXIT_USAGE,
                    "unknown flag --no-such-flag")

    def test_malformed_flag_value_is_usage(self):
        self.expect(["recognize", self.part, "--chunk-size=lots"], harness.EXIT_USAGE,
                    "chunk_size")
        self.expect(["recognize", self.part, "--deadline=soon"], harness.EXIT_USAGE, "deadline")
        self.expect(["recognize", self.part, "--solids=first"], harness.EXIT_USAGE, "solids")
        self.expect(["recognize", self.part, "--opening_direction=0,1"], harness.EXIT_USAGE,
                    "opening_direction")

    def test_parameter_out_of_range_is_usage_in_both_modes(self):
        for mode in ([], [self.remote()]):
            self.expect(["recognize", self.part, "--draft_angle_deg=45", *mode],
                        harness.EXIT_USAGE, r"draft_angle_deg = 45 is out of range \[0, 30\]")
            self.expect(["recognize", self.part, "--samples_per_face=0", *mode],
                        harness.EXIT_USAGE, "samples_per_face")
            self.expect(["recognize", self.part, "--opening_direction=0,0,0", *mode],
                        harness.EXIT_USAGE, "opening_direction")

    def test_bad_arguments_are_usage(self):
        self.expect([], harness.EXIT_USAGE)
        self.expect(["recognise", self.part], harness.EXIT_USAGE, "unknown command 'recognise'")
        self.expect(["recognize"], harness.EXIT_USAGE, "exactly one")
        self.expect(["recognize", self.part, self.part], harness.EXIT_USAGE, "exactly one")
        self.expect(["recognize", self.part, "--chunk-size=0"], harness.EXIT_USAGE, "chunk_size")
        self.expect(["batch", self.part], harness.EXIT_USAGE, "--out")

    # Input errors.
    def test_missing_file(self):
        for mode in ([], [self.remote()]):
            self.expect(["recognize", self.missing, *mode], harness.EXIT_FILE_UNREADABLE,
                        "does-not-exist.step.*No such file")

    def test_directory_is_unreadable_input(self):
        self.expect(["recognize", self.tmp.name], harness.EXIT_FILE_UNREADABLE,
                    "not a regular file")

    def test_not_step_is_bad_input_in_both_modes(self):
        for mode in ([], [self.remote()]):
            self.expect(["recognize", self.not_step, *mode], harness.EXIT_BAD_INPUT,
                        "notes.step")

    def test_truncated_step_is_bad_input(self):
        with open(self.part, "rb") as f:
            data = f.read()
        truncated = os.path.join(self.tmp.name, "truncated.step")
        with open(truncated, "wb") as f:
            f.write(data[: len(data) // 3])
        for mode in ([], [self.remote()]):
            self.expect(["recognize", truncated, *mode], harness.EXIT_BAD_INPUT)

    def test_solid_index_the_file_lacks_is_bad_input(self):
        for mode in ([], [self.remote()]):
            self.expect(["recognize", self.part, "--solids=999", *mode], harness.EXIT_BAD_INPUT,
                        "no solid 999")

    # Service errors.
    def test_server_unavailable(self):
        address = f"127.0.0.1:{harness.free_port()}"
        self.expect(["recognize", self.part, f"--server={address}", "--connect_timeout=2s"],
                    harness.EXIT_SERVER_UNAVAILABLE, f"cannot connect to {address}")

    def test_deadline_in_both_modes(self):
        for mode in ([], [self.remote()]):
            self.expect(["recognize", self.part, "--deadline=1ms", *mode], harness.EXIT_DEADLINE,
                        "deadline")

    def fake(self, behaviour, *flags):
        with harness.FakeServer(behaviour) as fake:
            return harness.run_cli(["recognize", self.part, f"--server={fake.address}", *flags])

    def test_service_statuses_map_to_their_codes(self):
        cases = [
            (grpc.StatusCode.INTERNAL, harness.EXIT_SERVER_ERROR,
             "worker process died: killed by signal 11"),
            (grpc.StatusCode.RESOURCE_EXHAUSTED, harness.EXIT_RESOURCE_EXHAUSTED,
             "queue is full"),
            (grpc.StatusCode.CANCELLED, harness.EXIT_CANCELLED, "cancelled by the operator"),
            (grpc.StatusCode.UNAVAILABLE, harness.EXIT_SERVER_UNAVAILABLE, "shutting down"),
            (grpc.StatusCode.INVALID_ARGUMENT, harness.EXIT_BAD_INPUT, "not a STEP file"),
            (grpc.StatusCode.DEADLINE_EXCEEDED, harness.EXIT_DEADLINE, "job time limit"),
            # Codes outside the contract are server errors, never "file unreadable".
            (grpc.StatusCode.NOT_FOUND, harness.EXIT_SERVER_ERROR, "no such thing"),
            (grpc.StatusCode.UNIMPLEMENTED, harness.EXIT_SERVER_ERROR, "not here"),
        ]
        for code, exit_code, message in cases:
            with self.subTest(code=code.name):
                def behaviour(requests, context, code=code, message=message):
                    drain(requests)
                    context.abort(code, message)
                    yield  # a generator, like the real service
                result = self.fake(behaviour)
                self.assertEqual(result.returncode, exit_code, result.stderr)
                self.assertIn(message, result.stderr)

    def test_reply_breaking_the_protocol_is_server_error(self):
        def missing_faces(requests, context):
            drain(requests)
            summary = shellseg_pb2.SolidSummary(solid_index=0, solid_count=1, face_count=3)
            yield shellseg_pb2.RecognizeResponse(faces=shellseg_pb2.FaceResults(
                solid_index=0, faces=[shellseg_pb2.FaceResult(index=0),
                                      shellseg_pb2.FaceResult(index=2)]))
            yield shellseg_pb2.RecognizeResponse(summary=summary)

        def no_results(requests, context):
            drain(requests)
            return
            yield

        for behaviour, message in ((missing_faces, "has 3 faces but 2 results"),
                                   (no_results, "got results for 0 solid")):
            with self.subTest(behaviour=behaviour.__name__):
                result = self.fake(behaviour)
                self.assertEqual(result.returncode, harness.EXIT_SERVER_ERROR, result.stderr)
                self.assertIn("breaks the protocol", result.stderr)
                self.assertIn(message, result.stderr)

    def test_upload_sends_options_first_then_the_exact_bytes(self):
        received = {}

        def recorder(requests, context):
            chunks = []
            for i, request in enumerate(requests):
                kind = request.WhichOneof("payload")
                if i == 0:
                    received["first"] = kind
                    received["options"] = request.options
                elif kind == "chunk":
                    chunks.append(request.chunk)
                else:
                    received["late_options"] = True
            received["sizes"] = [len(c) for c in chunks]
            received["bytes"] = b"".join(chunks)
            context.abort(grpc.StatusCode.INVALID_ARGUMENT, "recorded")
            yield

        result = self.fake(recorder, "--chunk-size=1000", "--solids=0,0", "--edge_samples=7",
                           "--request_id=exit-code-test")
        self.assertEqual(result.returncode, harness.EXIT_BAD_INPUT, result.stderr)
        with open(self.part, "rb") as f:
            data = f.read()
        self.assertEqual(received["first"], "options")
        self.assertNotIn("late_options", received)
        self.assertEqual(received["bytes"], data)
        self.assertTrue(all(size <= 1000 for size in received["sizes"]))
        options = received["options"]
        self.assertEqual(options.step_size_bytes, len(data))
        self.assertEqual(list(options.solids), [0, 0])
        self.assertEqual(options.edge_samples, 7)
        self.assertEqual(options.request_id, "exit-code-test")
        # Parameters not given stay unset, so the server applies the paper's defaults.
        self.assertFalse(options.HasField("draft_angle_deg"))
        self.assertFalse(options.HasField("opening_direction"))
        self.assertFalse(options.HasField("auto_opening_direction"))

    # Documentation.
    def test_help_documents_every_exit_code_and_docs_agree(self):
        result = harness.run_cli(["--help"])
        self.assertEqual(result.returncode, harness.EXIT_OK)
        help_codes = dict(re.findall(r"^\s+(\d+)\s+(\S.*)$", result.stdout.split("Exit codes:")[1],
                                     re.M))
        self.assertEqual(sorted(int(c) for c in help_codes), list(range(0, 11)))
        with open(os.path.join(harness.SOURCE_DIR, "docs", "CLI.md")) as f:
            docs = f.read()
        doc_codes = set(int(c) for c in re.findall(r"^\|\s*(\d+)\s*\|", docs, re.M))
        self.assertEqual(doc_codes, set(range(0, 11)))
        for flag in re.findall(r"^    --(\w+)", result.stdout, re.M):
            self.assertIn(f"--{flag}", docs, f"--{flag} is not documented in docs/CLI.md")


if __name__ == "__main__":
    unittest.main()

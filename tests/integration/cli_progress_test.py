"""The progress bar: drawn on stderr when it is a terminal, never otherwise, and
never mixed into the result on stdout."""

import json
import os
import pty
import select
import subprocess
import tempfile
import time
import unittest

import harness


def run_with_terminal_stderr(args, timeout_s=harness.CALL_TIMEOUT_S):
    """Runs shellseg with stderr on a pseudo-terminal; returns (code, stdout, stderr).

    stdout goes to a file, not a pipe: a result bigger than a pipe's buffer would
    block the child while this loop reads only the terminal.
    """
    master, slave = pty.openpty()
    with tempfile.TemporaryFile() as stdout:
        process = subprocess.Popen([harness.CLI] + args, stdout=stdout, stderr=slave)
        os.close(slave)
        terminal = b""
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            ready, _, _ = select.select([master], [], [], 0.2)
            if ready:
                try:
                    data = os.read(master, 65536)
                except OSError:  # EIO: the child closed the terminal
                    break
                if not data:
                    break
                terminal += data
            elif process.poll() is not None:
                break
        try:
            process.wait(timeout=max(1, deadline - time.monotonic()))
        finally:
            if process.poll() is None:
                process.kill()
                process.wait()
        os.close(master)
        stdout.seek(0)
        return process.returncode, stdout.read().decode(), terminal.decode(errors="replace")


class ProgressTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        parts = harness.test_parts()
        if not parts:
            raise AssertionError("no STEP parts in tests/data or examples/")
        cls.part = parts[0]
        cls.server = harness.ServerProcess().start()

    @classmethod
    def tearDownClass(cls):
        cls.server.stop()

    def test_bar_on_a_terminal_in_both_modes(self):
        plain = harness.run_cli(["recognize", self.part, "--json"])
        for mode in ([], [f"--server={self.server.address}"]):
            with self.subTest(mode=mode):
                code, stdout, terminal = run_with_terminal_stderr(
                    ["recognize", self.part, "--json", *mode])
                self.assertEqual(code, 0, terminal)
                self.assertRegex(terminal, r"\[[#.]{30}\]\s+\d+%")
                self.assertIn("solid", terminal)
                # The line is cleared at the end and the result is untouched.
                self.assertTrue(terminal.endswith("\r\x1b[K"), repr(terminal[-40:]))
                harness.assert_same_result(self, json.loads(plain.stdout), json.loads(stdout),
                                           "stdout with a terminal stderr")

    def test_no_bar_when_stderr_is_not_a_terminal(self):
        result = harness.run_cli(["recognize", self.part, f"--server={self.server.address}"])
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(result.stderr, "")

    def test_noprogress_turns_it_off_on_a_terminal(self):
        code, _, terminal = run_with_terminal_stderr(["recognize", self.part, "--noprogress"])
        self.assertEqual(code, 0, terminal)
        self.assertEqual(terminal, "")


if __name__ == "__main__":
    unittest.main()

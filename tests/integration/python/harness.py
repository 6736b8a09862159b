"""Shared pieces of the CLI integration tests: the binaries under test, a real
shellseg-server on a loopback port, a fake server for failure modes the real one
cannot be made to produce on demand, and result comparison.

Every process started here is bounded: subprocess timeouts on each call, and the
server gets SIGTERM when the test process dies (setpriv --pdeathsig), so a test
killed by ctest's TIMEOUT leaves nothing behind.

No subprocess here uses preexec_fn: that makes Python fork() rather than vfork(),
and grpcio's fork handlers then deadlock against its own threads.
"""

import concurrent.futures
import glob
import json
import math
import os
import re
import shutil
import signal
import subprocess
import threading
import time

# Belt and braces for the note above: grpcio's fork support is for programs that
# fork while using gRPC; these tests only spawn.
os.environ.setdefault("GRPC_ENABLE_FORK_SUPPORT", "false")

import grpc  # noqa: E402

from grpc_health_v1 import health_pb2  # noqa: E402
from grpc_health_v1 import health_pb2_grpc  # noqa: E402
from shellseg.v1 import shellseg_pb2  # noqa: E402,F401
from shellseg.v1 import shellseg_pb2_grpc  # noqa: E402

CLI = os.environ.get("SHELLSEG_CLI", "")
SERVER = os.environ.get("SHELLSEG_SERVER", "")
SOURCE_DIR = os.environ.get("SHELLSEG_SOURCE_DIR", "")

# Exit codes of `shellseg` (client/exit_codes.h, docs/CLI.md).
EXIT_OK = 0
EXIT_OTHER = 1
EXIT_USAGE = 2
EXIT_FILE_UNREADABLE = 3
EXIT_BAD_INPUT = 4
EXIT_SERVER_UNAVAILABLE = 5
EXIT_SERVER_ERROR = 6
EXIT_DEADLINE = 7
EXIT_RESOURCE_EXHAUSTED = 8
EXIT_CANCELLED = 9
EXIT_BATCH_FAILURES = 10

# Per call; real parts in tests/data are small, so this is a hang detector.
CALL_TIMEOUT_S = 240


def test_parts():
    """The real parts the tests run on: tests/data and examples/ of the source tree."""
    parts = []
    for folder in ("tests/data", "examples"):
        for pattern in ("*.step", "*.stp", "*.STEP", "*.STP"):
            parts.extend(glob.glob(os.path.join(SOURCE_DIR, folder, pattern)))
    return sorted(set(parts))


def die_with_test(command):
    """`command` prefixed so that it gets SIGTERM if the test process dies
    (util-linux setpriv sets PR_SET_PDEATHSIG and execs the command)."""
    setpriv = shutil.which("setpriv")
    return ([setpriv, "--pdeathsig", "SIGTERM", "--"] if setpriv else []) + list(command)


def run_cli(args, timeout=CALL_TIMEOUT_S, **kwargs):
    """Runs `shellseg ARGS` (killed after `timeout`); returns the CompletedProcess."""
    return subprocess.run([CLI] + list(args), capture_output=True, text=True, timeout=timeout,
                          **kwargs)


class ServerProcess:
    """shellseg-server on 127.0.0.1 with a port chosen by the kernel (port 0).

    The port is read from the server's structured "serving" log line; the server is
    ready once grpc.health.v1 says SERVING.
    """

    def __init__(self, extra_args=(), workers=2, queue_length=8, startup_timeout_s=60,
                 credentials=None):
        self.args = [SERVER, "--listen=127.0.0.1:0", "--metrics_listen=127.0.0.1:0",
                     f"--workers={workers}", f"--queue_length={queue_length}"]
        self.args += list(extra_args)
        self.startup_timeout_s = startup_timeout_s
        self.credentials = credentials  # grpc.ChannelCredentials for a TLS server
        self.process = None
        self.port = None
        self.log_lines = []
        self._serving = threading.Event()
        self._reader = None

    @property
    def address(self):
        return f"127.0.0.1:{self.port}"

    def _read_log(self):
        for line in self.process.stderr:
            self.log_lines.append(line)
            try:
                event = json.loads(line)
            except ValueError:
                continue
            if event.get("event") == "serving" and self.port is None:
                self.port = int(event["grpc_port"])
                self._serving.set()

    def start(self):
        self.process = subprocess.Popen(die_with_test(self.args), stdout=subprocess.DEVNULL,
                                        stderr=subprocess.PIPE, text=True)
        self._reader = threading.Thread(target=self._read_log, daemon=True)
        self._reader.start()
        if not self._serving.wait(self.startup_timeout_s):
            self.stop()
            raise RuntimeError("shellseg-server did not start:\n" + "".join(self.log_lines))
        deadline = time.monotonic() + self.startup_timeout_s
        channel = (grpc.secure_channel(self.address, self.credentials) if self.credentials
                   else grpc.insecure_channel(self.address))
        with channel:
            stub = health_pb2_grpc.HealthStub(channel)
            while True:
                try:
                    reply = stub.Check(health_pb2.HealthCheckRequest(service=""), timeout=2)
                    if reply.status == health_pb2.HealthCheckResponse.SERVING:
                        return self
                except grpc.RpcError:
                    pass
                if time.monotonic() > deadline:
                    self.stop()
                    raise RuntimeError("shellseg-server never reported SERVING")
                time.sleep(0.1)

    def stop(self):
        if self.process is None or self.process.poll() is not None:
            return
        self.process.send_signal(signal.SIGTERM)
        try:
            self.process.wait(timeout=30)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait(timeout=10)

    def __enter__(self):
        return self.start()

    def __exit__(self, *exc):
        self.stop()


class FakeServer:
    """A ShellSegService that answers every call with `behaviour(request_iterator,
    context)`: a generator of RecognizeResponses that may abort with any status.
    Used for INTERNAL, RESOURCE_EXHAUSTED, CANCELLED and contract violations."""

    def __init__(self, behaviour):
        self.behaviour = behaviour
        self.server = None
        self.port = None

    @property
    def address(self):
        return f"127.0.0.1:{self.port}"

    def __enter__(self):
        behaviour = self.behaviour

        class Servicer(shellseg_pb2_grpc.ShellSegServiceServicer):
            def Recognize(self, request_iterator, context):
                yield from behaviour(request_iterator, context)

        self.server = grpc.server(concurrent.futures.ThreadPoolExecutor(max_workers=4))
        shellseg_pb2_grpc.add_ShellSegServiceServicer_to_server(Servicer(), self.server)
        self.port = self.server.add_insecure_port("127.0.0.1:0")
        self.server.start()
        return self

    def __exit__(self, *exc):
        self.server.stop(grace=1).wait(5)


def free_port():
    """A loopback port nothing listens on (for 'server unavailable')."""
    import socket
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def assert_same_value(test, expected, actual, where, rel=1e-9, abs_tol=1e-9):
    """Field-by-field equality of two JSON values; floats to a relative tolerance
    (the runs are the same code on the same bytes, the tolerance only absorbs
    JSON float printing)."""
    if isinstance(expected, dict):
        test.assertIsInstance(actual, dict, where)
        test.assertEqual(sorted(expected.keys()), sorted(actual.keys()), f"{where}: keys")
        for key in expected:
            assert_same_value(test, expected[key], actual[key], f"{where}.{key}", rel, abs_tol)
    elif isinstance(expected, list):
        test.assertIsInstance(actual, list, where)
        test.assertEqual(len(expected), len(actual), f"{where}: length")
        for i, (e, a) in enumerate(zip(expected, actual)):
            assert_same_value(test, e, a, f"{where}[{i}]", rel, abs_tol)
    elif isinstance(expected, float) or isinstance(actual, float):
        test.assertTrue(math.isclose(float(expected), float(actual), rel_tol=rel, abs_tol=abs_tol),
                        f"{where}: {expected} != {actual}")
    else:
        test.assertEqual(expected, actual, where)


def without_timings(summary):
    """A summary without its wall-clock timings, the one part that differs by run."""
    return {k: v for k, v in summary.items() if k != "timings"}


_STEP_POINT_OR_DIRECTION = re.compile(
    r"\b(CARTESIAN_POINT|DIRECTION)\s*\(\s*('(?:[^']|'')*')\s*,\s*\(([^()]*)\)\s*\)")


def write_quarter_turned_step(source, destination):
    """Writes `source` turned a quarter turn about +X, (x, y, z) -> (x, -z, y), so a
    part that opens along +Z opens along -Y. Every 3D CARTESIAN_POINT and DIRECTION
    of the file is turned (all of a STEP B-rep's positions and orientations are
    made of these; 2D ones are parameter-space points and stay). The coordinates are
    only swapped and negated as text, so the turn is exact and shares no code with
    OCCT's writer."""
    def negated(token):
        return token[1:] if token.startswith("-") else "-" + token

    def turn(match):
        coordinates = [c.strip() for c in match.group(3).split(",")]
        if len(coordinates) != 3:
            return match.group(0)
        x, y, z = coordinates
        return f"{match.group(1)}({match.group(2)},({x},{negated(z)},{y}))"

    with open(source, encoding="latin-1") as f:
        text = f.read()
    turned, count = _STEP_POINT_OR_DIRECTION.subn(turn, text)
    if count == 0:
        raise AssertionError(f"{source}: no CARTESIAN_POINT or DIRECTION to turn")
    with open(destination, "w", encoding="latin-1") as f:
        f.write(turned)


def assert_same_result(test, expected, actual, label):
    """Same solids, same per-face results and the same summary field by field."""
    test.assertEqual(len(expected["solids"]), len(actual["solids"]), f"{label}: solids")
    for e, a in zip(expected["solids"], actual["solids"]):
        solid = e["summary"]["solid_index"]
        where = f"{label} solid {solid}"
        test.assertEqual([f["type"] for f in e["faces"]], [f["type"] for f in a["faces"]],
                         f"{where}: per-face types")
        assert_same_value(test, e["faces"], a["faces"], f"{where}.faces")
        assert_same_value(test, without_timings(e["summary"]), without_timings(a["summary"]),
                          f"{where}.summary")
        test.assertEqual([t["stage"] for t in e["summary"]["timings"]],
                         [t["stage"] for t in a["summary"]["timings"]], f"{where}: stages")

"""`shellseg --server` over TLS: a server started with a certificate signed by a
test CA is reached with --tls_ca_cert (and by the Python client with the same CA),
and refused without it."""

import json
import os
import subprocess
import tempfile
import unittest

import grpc

import harness
import shellseg_client


def make_certificates(folder):
    """A CA and a server certificate for 127.0.0.1 / localhost signed by it."""
    def openssl(*args):
        subprocess.run(["openssl", *args], check=True, capture_output=True, timeout=60)

    ca_key, ca_cert = os.path.join(folder, "ca.key"), os.path.join(folder, "ca.pem")
    key, csr, cert = (os.path.join(folder, n) for n in ("server.key", "server.csr", "server.pem"))
    extensions = os.path.join(folder, "san.cnf")
    with open(extensions, "w") as f:
        f.write("subjectAltName=IP:127.0.0.1,DNS:localhost\n")
    openssl("req", "-x509", "-newkey", "rsa:2048", "-nodes", "-keyout", ca_key, "-out", ca_cert,
            "-days", "2", "-subj", "/CN=shellseg test CA")
    openssl("req", "-newkey", "rsa:2048", "-nodes", "-keyout", key, "-out", csr,
            "-subj", "/CN=localhost")
    openssl("x509", "-req", "-in", csr, "-CA", ca_cert, "-CAkey", ca_key, "-CAcreateserial",
            "-out", cert, "-days", "2", "-extfile", extensions)
    return ca_cert, cert, key


class TlsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.part = harness.test_parts()[0]
        cls.tmp = tempfile.TemporaryDirectory()
        cls.ca, cert, key = make_certificates(cls.tmp.name)
        with open(cls.ca, "rb") as f:
            cls.credentials = grpc.ssl_channel_credentials(root_certificates=f.read())
        cls.server = harness.ServerProcess(extra_args=[f"--tls_cert={cert}", f"--tls_key={key}"],
                                           credentials=cls.credentials).start()

    @classmethod
    def tearDownClass(cls):
        cls.server.stop()
        cls.tmp.cleanup()

    def test_cli_and_python_over_tls_agree_with_embedded(self):
        embedded = harness.run_cli(["recognize", self.part, "--json"])
        self.assertEqual(embedded.returncode, 0, embedded.stderr)
        remote = harness.run_cli(["recognize", self.part, "--json", f"--tls_ca_cert={self.ca}",
                                  f"--server={self.server.address}"])
        self.assertEqual(remote.returncode, 0, remote.stderr)
        expected = json.loads(embedded.stdout)
        harness.assert_same_result(self, expected, json.loads(remote.stdout), "TLS C++")
        with grpc.secure_channel(self.server.address, self.credentials) as channel:
            summaries, faces = shellseg_client.recognize(
                channel, self.part, shellseg_client.make_options(),
                timeout=harness.CALL_TIMEOUT_S)
        harness.assert_same_result(self, expected,
                                   shellseg_client.to_document(self.part, summaries, faces),
                                   "TLS Python")

    def test_plaintext_client_cannot_connect(self):
        result = harness.run_cli(["recognize", self.part, "--connect_timeout=2s",
                                  f"--server={self.server.address}"])
        self.assertEqual(result.returncode, harness.EXIT_SERVER_UNAVAILABLE, result.stderr)
        self.assertIn("cannot connect", result.stderr)

    def test_missing_ca_file_is_usage(self):
        result = harness.run_cli(["recognize", self.part, "--tls_ca_cert=/nonexistent/ca.pem",
                                  f"--server={self.server.address}"])
        self.assertEqual(result.returncode, harness.EXIT_USAGE, result.stderr)
        self.assertIn("tls_ca_cert", result.stderr)


if __name__ == "__main__":
    unittest.main()

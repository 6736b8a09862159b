#!/usr/bin/env python3
"""An independent shellseg client on Debian's python3-grpcio.

It shares no code with the C++ CLI: the messages and stubs are generated from
proto/shellseg/v1/shellseg.proto by protoc and grpc_python_plugin at build time,
and the JSON is printed by google.protobuf.json_format. The integration tests use
it to check that the service answers a client stack this project did not write the
same way it answers `shellseg --server`.

Usage: shellseg_client.py --server HOST:PORT PART.step [--chunk-size N]
       [--solids 0,2] [--deadline SECONDS] [--param NAME=VALUE ...]
       (e.g. --param opening_direction=0,-1,0 --param auto_opening_direction=false)
Prints {"file": ..., "solids": [{"summary": ..., "faces": [...]}]} like
`shellseg recognize --json`. Exit 0 on success, 1 with "CODE: message" on stderr
if the call fails.
"""

import argparse
import json
import sys

import grpc
from google.protobuf import json_format

from shellseg.v1 import shellseg_pb2
from shellseg.v1 import shellseg_pb2_grpc


class ProtocolError(Exception):
    """The server's stream broke the contract documented in shellseg.proto."""


def _requests(path, options, chunk_size):
    yield shellseg_pb2.RecognizeRequest(options=options)
    with open(path, "rb") as f:
        while True:
            chunk = f.read(chunk_size)
            if not chunk:
                return
            yield shellseg_pb2.RecognizeRequest(chunk=chunk)


def _parse_bool(name, value):
    if isinstance(value, bool):
        return value
    text = str(value).strip().lower()
    if text in ("true", "1", "yes"):
        return True
    if text in ("false", "0", "no"):
        return False
    raise ValueError(f"{name}: '{value}' is not true or false")


def make_options(solids=(), params=None, request_id="python-client"):
    """RecognizeOptions with the given solid indices and parameter overrides."""
    options = shellseg_pb2.RecognizeOptions(request_id=request_id, solids=list(solids))
    for name, value in (params or {}).items():
        if name == "opening_direction":
            x, y, z = (float(v) for v in value)
            options.opening_direction.CopyFrom(shellseg_pb2.Vec3(x=x, y=y, z=z))
        else:
            field = options.DESCRIPTOR.fields_by_name[name]
            if field.type == field.TYPE_BOOL:
                setattr(options, name, _parse_bool(name, value))
            elif field.type == field.TYPE_INT32:
                setattr(options, name, int(value))
            else:
                setattr(options, name, float(value))
    return options


def recognize(channel, path, options, chunk_size=64 * 1024, timeout=None, on_progress=None):
    """Runs one Recognize call; returns (summaries, faces by solid index).

    Raises grpc.RpcError for a failed call and ProtocolError for a stream that
    does not follow the contract.
    """
    stub = shellseg_pb2_grpc.ShellSegServiceStub(channel)
    faces = {}
    summaries = []
    for response in stub.Recognize(_requests(path, options, chunk_size), timeout=timeout):
        kind = response.WhichOneof("payload")
        if kind == "progress":
            if on_progress:
                on_progress(response.progress)
        elif kind == "faces":
            solid = response.faces.solid_index
            if any(s.solid_index >= solid for s in summaries):
                raise ProtocolError(f"faces of solid {solid} after its summary")
            faces.setdefault(solid, []).extend(response.faces.faces)
        elif kind == "summary":
            summary = response.summary
            got = sorted(f.index for f in faces.get(summary.solid_index, []))
            if got != list(range(summary.face_count)):
                raise ProtocolError(
                    f"solid {summary.solid_index}: {len(got)} face results for "
                    f"{summary.face_count} faces")
            summaries.append(summary)
        else:
            raise ProtocolError("response without payload")
    return summaries, faces


def to_document(path, summaries, faces):
    """The JSON document of `shellseg recognize --json` as a Python object."""
    def as_dict(message):
        return json_format.MessageToDict(
            message, preserving_proto_field_name=True, including_default_value_fields=True)

    solids = []
    for summary in summaries:
        ordered = sorted(faces.get(summary.solid_index, []), key=lambda f: f.index)
        solids.append({"summary": as_dict(summary), "faces": [as_dict(f) for f in ordered]})
    return {"file": path, "solids": solids}


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("part")
    parser.add_argument("--server", required=True)
    parser.add_argument("--chunk-size", type=int, default=64 * 1024)
    parser.add_argument("--solids", default="")
    parser.add_argument("--deadline", type=float, default=None, help="seconds")
    parser.add_argument("--param", action="append", default=[], help="NAME=VALUE")
    args = parser.parse_args(argv)

    params = {}
    for item in args.param:
        name, _, value = item.partition("=")
        params[name] = value.split(",") if name == "opening_direction" else value
    solids = [int(s) for s in args.solids.split(",") if s.strip()]
    with grpc.insecure_channel(args.server) as channel:
        try:
            summaries, faces = recognize(channel, args.part, make_options(solids, params),
                                         args.chunk_size, args.deadline)
        except grpc.RpcError as error:
            print(f"{error.code().name}: {error.details()}", file=sys.stderr)
            return 1
        except ProtocolError as error:
            print(f"PROTOCOL: {error}", file=sys.stderr)
            return 1
    json.dump(to_document(args.part, summaries, faces), sys.stdout, indent=2)
    sys.stdout.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

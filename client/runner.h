// The two ways of getting a part's result: in this process (embedded) or from
// shellseg-server. Both return the same proto messages, so the table and the JSON
// printed afterwards cannot differ by mode.
#ifndef SHELLSEG_CLIENT_RUNNER_H_
#define SHELLSEG_CLIENT_RUNNER_H_

#include <grpcpp/channel.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "absl/time/time.h"
#include "shellseg/v1/shellseg.pb.h"

namespace shellseg::cli {

struct SolidResult {
  v1::SolidSummary summary;
  std::vector<v1::FaceResult> faces;  // by face index, one per face
};

struct PartResult {
  std::string file;                 // path as given on the command line
  std::vector<SolidResult> solids;  // ascending solid index
};

// Told each stage as it starts. `solid_index` is -1 while the file is read.
using ProgressFn = std::function<void(int solid_index, absl::string_view stage, double fraction)>;

// Embedded: ReadWholeFile, LoadStep, SelectSolids, then Recognize per solid.
// `deadline` bounds the whole run (absl::InfiniteFuture() for none); the
// recognizer polls it at stage boundaries. Errors: NotFound/PermissionDenied
// (file), InvalidArgument (not STEP, no solid, bad solid index, bad parameter),
// DeadlineExceeded, Internal (OCCT failure).
absl::StatusOr<PartResult> RecognizeEmbedded(const std::string& path,
                                             const v1::RecognizeOptions& options,
                                             absl::Time deadline, const ProgressFn& progress);

struct RemoteConfig {
  std::string address;      // HOST:PORT
  std::string ca_cert_pem;  // non-empty: TLS with these roots
  absl::Duration connect_timeout = absl::Seconds(10);
};

// A channel to the server; Unavailable if it cannot connect within
// `connect_timeout`, NotFound/PermissionDenied if the CA file cannot be read.
absl::StatusOr<std::shared_ptr<grpc::Channel>> ConnectToServer(const RemoteConfig& config);

// Remote: streams the options, then the file in `chunk_size` pieces, and gathers
// the answer, checking it against the stream contract of the .proto (every face of
// every requested solid exactly once). Errors: the server's status (codes as in
// the .proto); NotFound/PermissionDenied only for the local file; Internal for a
// reply that breaks the contract.
absl::StatusOr<PartResult> RecognizeRemote(const std::shared_ptr<grpc::Channel>& channel,
                                           const std::string& path,
                                           const v1::RecognizeOptions& options, size_t chunk_size,
                                           absl::Time deadline, const ProgressFn& progress);

}  // namespace shellseg::cli

#endif  // SHELLSEG_CLIENT_RUNNER_H_

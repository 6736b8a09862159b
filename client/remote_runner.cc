// Remote mode: one Recognize call per part. A writer thread uploads the options and
// the file's chunks while this thread reads the answer, so progress shows during
// long uploads and an early rejection (queue full, too large) ends the upload.
#include <grpcpp/client_context.h>
#include <grpcpp/create_channel.h>
#include <grpcpp/security/credentials.h>
#include <grpcpp/support/channel_arguments.h>

#include <algorithm>
#include <map>
#include <mutex>
#include <thread>

#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "client/file_io.h"
#include "client/runner.h"
#include "proto/convert.h"
#include "shellseg/v1/shellseg.grpc.pb.h"

namespace shellseg::cli {
namespace {

// Replies are at most a summary or a batch of faces; big parts have big summaries
// (thousands of fillets), so allow well beyond gRPC's 4 MiB default.
constexpr int kMaxReceiveMessageBytes = 256 << 20;

absl::Status ContractError(absl::string_view what) {
  return absl::InternalError(absl::StrCat("server reply breaks the protocol: ", what));
}

// Collects the stream's messages per solid and checks them against the contract
// in shellseg.proto (service ShellSegService).
class ResultCollector {
 public:
  explicit ResultCollector(const v1::RecognizeOptions& options)
      : requested_(options.solids().begin(), options.solids().end()) {
    std::sort(requested_.begin(), requested_.end());
    requested_.erase(std::unique(requested_.begin(), requested_.end()), requested_.end());
  }

  absl::Status Add(v1::RecognizeResponse& response, const ProgressFn& progress) {
    switch (response.payload_case()) {
      case v1::RecognizeResponse::kProgress:
        if (progress) {
          progress(response.progress().solid_index(), response.progress().stage(),
                   response.progress().fraction());
        }
        return absl::OkStatus();
      case v1::RecognizeResponse::kFaces: {
        const int solid = response.faces().solid_index();
        if (solid <= last_finished_solid_) {
          return ContractError(absl::StrCat("faces of solid ", solid, " after its summary"));
        }
        std::vector<v1::FaceResult>& faces = pending_[solid];
        for (v1::FaceResult& face : *response.mutable_faces()->mutable_faces()) {
          faces.push_back(std::move(face));
        }
        return absl::OkStatus();
      }
      case v1::RecognizeResponse::kSummary:
        return FinishSolid(std::move(*response.mutable_summary()));
      case v1::RecognizeResponse::PAYLOAD_NOT_SET:
        break;
    }
    return ContractError("a response with no payload");
  }

  // After the stream ended with OK.
  absl::StatusOr<std::vector<SolidResult>> Done() {
    if (!pending_.empty()) {
      return ContractError(
          absl::StrCat("faces of solid ", pending_.begin()->first, " but no summary"));
    }
    std::vector<int> expected = requested_;
    if (expected.empty()) {
      const int count = solids_.empty() ? 0 : solids_.front().summary.solid_count();
      for (int i = 0; i < count; ++i) expected.push_back(i);
    }
    std::vector<int> received;
    for (const SolidResult& solid : solids_) received.push_back(solid.summary.solid_index());
    if (received != expected || expected.empty()) {
      return ContractError(absl::StrCat("got results for ", received.size(), " solid(s), expected ",
                                        expected.size()));
    }
    return std::move(solids_);
  }

 private:
  absl::Status FinishSolid(v1::SolidSummary summary) {
    const int solid = summary.solid_index();
    if (solid <= last_finished_solid_) {
      return ContractError(absl::StrCat("summary of solid ", solid, " out of order"));
    }
    SolidResult result;
    if (auto it = pending_.find(solid); it != pending_.end()) {
      result.faces = std::move(it->second);
      pending_.erase(it);
    }
    std::sort(
        result.faces.begin(), result.faces.end(),
        [](const v1::FaceResult& a, const v1::FaceResult& b) { return a.index() < b.index(); });
    if (static_cast<int>(result.faces.size()) != summary.face_count()) {
      return ContractError(absl::StrCat("solid ", solid, " has ", summary.face_count(),
                                        " faces but ", result.faces.size(), " results"));
    }
    for (size_t i = 0; i < result.faces.size(); ++i) {
      if (result.faces[i].index() != static_cast<int>(i)) {
        return ContractError(
            absl::StrCat("solid ", solid, ": face ", i, " missing or repeated in the results"));
      }
    }
    result.summary = std::move(summary);
    last_finished_solid_ = solid;
    solids_.push_back(std::move(result));
    return absl::OkStatus();
  }

  std::vector<int> requested_;
  std::map<int, std::vector<v1::FaceResult>> pending_;
  std::vector<SolidResult> solids_;
  int last_finished_solid_ = -1;
};

// The service's status as the CLI reports it. NOT_FOUND and PERMISSION_DENIED are
// reserved for the CLI's own input file (exit code 3), so they never pass through.
absl::Status ServerStatus(const grpc::Status& status) {
  const absl::Status s = FromGrpcStatus(status);
  if (absl::IsNotFound(s) || absl::IsPermissionDenied(s)) {
    return absl::UnknownError(
        absl::StrCat("server answered ", absl::StatusCodeToString(s.code()), ": ", s.message()));
  }
  return absl::Status(
      s.code(), absl::StrCat("server: ", absl::StatusCodeToString(s.code()), ": ", s.message()));
}

}  // namespace

absl::StatusOr<std::shared_ptr<grpc::Channel>> ConnectToServer(const RemoteConfig& config) {
  std::shared_ptr<grpc::ChannelCredentials> credentials;
  if (config.ca_cert_pem.empty()) {
    credentials = grpc::InsecureChannelCredentials();
  } else {
    grpc::SslCredentialsOptions ssl;
    ssl.pem_root_certs = config.ca_cert_pem;
    credentials = grpc::SslCredentials(ssl);
  }
  grpc::ChannelArguments arguments;
  arguments.SetMaxReceiveMessageSize(kMaxReceiveMessageBytes);
  std::shared_ptr<grpc::Channel> channel =
      grpc::CreateCustomChannel(config.address, credentials, arguments);
  if (!channel->WaitForConnected(absl::ToChronoTime(absl::Now() + config.connect_timeout))) {
    return absl::UnavailableError(absl::StrCat("cannot connect to ", config.address, " within ",
                                               absl::FormatDuration(config.connect_timeout)));
  }
  return channel;
}

absl::StatusOr<PartResult> RecognizeRemote(const std::shared_ptr<grpc::Channel>& channel,
                                           const std::string& path,
                                           const v1::RecognizeOptions& options, size_t chunk_size,
                                           absl::Time deadline, const ProgressFn& progress) {
  absl::StatusOr<InputFile> file = InputFile::Open(path);
  if (!file.ok()) return file.status();

  std::unique_ptr<v1::ShellSegService::Stub> stub = v1::ShellSegService::NewStub(channel);
  grpc::ClientContext context;
  if (deadline != absl::InfiniteFuture()) context.set_deadline(absl::ToChronoTime(deadline));
  auto stream = stub->Recognize(&context);

  // The writer thread's local error (reading the file), if any.
  std::mutex upload_mutex;
  absl::Status upload_status;
  std::thread uploader([&] {
    v1::RecognizeRequest request;
    *request.mutable_options() = options;
    request.mutable_options()->set_step_size_bytes(file->size());
    if (!stream->Write(request)) return;  // the call has ended; Finish says why
    std::string chunk;
    while (true) {
      if (absl::Status s = file->ReadChunk(chunk_size, &chunk); !s.ok()) {
        std::lock_guard<std::mutex> lock(upload_mutex);
        upload_status = s;
        context.TryCancel();
        return;
      }
      if (chunk.empty()) break;
      request.set_chunk(std::move(chunk));
      if (!stream->Write(request)) return;
      chunk = std::move(*request.mutable_chunk());
    }
    stream->WritesDone();
  });

  ResultCollector collector(options);
  absl::Status contract_status;
  v1::RecognizeResponse response;
  while (stream->Read(&response)) {
    if (!contract_status.ok()) continue;  // draining after TryCancel
    contract_status = collector.Add(response, progress);
    if (!contract_status.ok()) context.TryCancel();
  }
  uploader.join();
  const grpc::Status status = stream->Finish();

  {
    std::lock_guard<std::mutex> lock(upload_mutex);
    if (!upload_status.ok()) return upload_status;
  }
  if (!contract_status.ok()) return contract_status;
  if (!status.ok()) {
    if (status.error_code() == grpc::StatusCode::DEADLINE_EXCEEDED && absl::Now() >= deadline) {
      return absl::DeadlineExceededError("--deadline passed before the server finished");
    }
    return ServerStatus(status);
  }
  absl::StatusOr<std::vector<SolidResult>> solids = collector.Done();
  if (!solids.ok()) return solids.status();
  PartResult result;
  result.file = path;
  result.solids = std::move(*solids);
  return result;
}

}  // namespace shellseg::cli

// Conversions between the recognizer's C++ types (core/) and the wire contract
// (proto/shellseg/v1/shellseg.proto). Used by the server, its worker processes and
// the CLI's embedded mode, so all three print the same thing.
//
// The one function that turns RecognizeOptions into Params (validated) and the one
// helper that maps absl::Status onto grpc::Status live here (STYLE.md, item 7).
#ifndef SHELLSEG_PROTO_CONVERT_H_
#define SHELLSEG_PROTO_CONVERT_H_

#include <string_view>
#include <vector>

#include <grpcpp/support/status.h>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/face_type.h"
#include "core/params.h"
#include "core/recognition.h"
#include "core/step_loader.h"
#include "shellseg/v1/shellseg.pb.h"

namespace shellseg {

// Longest RecognizeOptions.request_id accepted.
inline constexpr size_t kMaxRequestIdLength = 128;

// Params from the options: unset fields keep the paper's defaults (core/params.h),
// then the whole is validated. An unset auto_opening_direction means
// !has_opening_direction() (a client that names a direction keeps it). Errors:
// InvalidArgument naming the field, e.g.
// "parameter draft_angle_deg = -1 is out of range [0, 30]".
absl::StatusOr<Params> ParamsFromOptions(const v1::RecognizeOptions& options);

// The reverse, for clients that gather parameters as Params (e.g. from flags):
// sets every parameter field of `options`, leaving request_id, solids and
// step_size_bytes untouched. auto_opening_direction is always set explicitly;
// opening_direction only when it is not the default +Z (cleared otherwise), so
// ParamsFromOptions gives `params` back (the direction normalized; fields the wire
// does not carry, such as grazing_ray_lift_rel, at their defaults) and an unset
// direction stays unset.
void SetParamsInOptions(const Params& params, v1::RecognizeOptions* options);

// The solid indices to recognize, ascending and without duplicates: the
// requested ones, or 0..solid_count-1 if none was requested. Errors:
// InvalidArgument naming an index the file does not have.
absl::StatusOr<std::vector<int>> SelectSolids(const v1::RecognizeOptions& options,
                                              int solid_count);

v1::FaceType ToProto(FaceType type);
v1::Side ToProto(Side side);
v1::TransitionType ToProto(TransitionType type);
v1::ConcavityType ToProto(ConcavityType type);

void ToProto(const FaceResult& face, v1::FaceResult* out);

// The per-face results of one solid in batches of at most `batch_size` faces
// (ascending index), so that no message approaches the 4 MiB limit.
inline constexpr int kDefaultFaceBatchSize = 2000;
std::vector<v1::FaceResults> FaceResultsToProto(int solid_index, const Recognition& recognition,
                                                int batch_size = kDefaultFaceBatchSize);

// The summary of one solid. `file` supplies the solid count, the length unit and
// the file-level timings ("read_step", "transfer_step") that precede the solid's
// own stage timings.
v1::SolidSummary SummaryToProto(const Part& part, const Recognition& recognition,
                                const LoadedStep& file, std::string_view server_version);

// absl::Status -> grpc::Status. The canonical codes are numbered alike in both
// libraries; the message is kept as is.
grpc::Status ToGrpcStatus(const absl::Status& status);
// grpc::Status -> absl::Status, for clients that report errors as absl::Status.
absl::Status FromGrpcStatus(const grpc::Status& status);

}  // namespace shellseg

#endif  // SHELLSEG_PROTO_CONVERT_H_

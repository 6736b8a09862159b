// Embedded mode: the recognizer runs in this process, and its result is turned into
// the same proto messages the server sends (proto/convert.h).
#include <exception>

#include <Standard_Failure.hxx>

#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "client/file_io.h"
#include "client/runner.h"
#include "core/recognition.h"
#include "core/step_loader.h"
#include "proto/convert.h"

namespace shellseg::cli {
namespace {

absl::Status DeadlineError(absl::string_view during) {
  return absl::DeadlineExceededError(absl::StrCat("--deadline passed during ", during));
}

}  // namespace

absl::StatusOr<PartResult> RecognizeEmbedded(const std::string& path,
                                             const v1::RecognizeOptions& options,
                                             absl::Time deadline, const ProgressFn& progress) {
  absl::StatusOr<Params> params = ParamsFromOptions(options);
  if (!params.ok()) return params.status();
  absl::StatusOr<std::string> bytes = ReadWholeFile(path);
  if (!bytes.ok()) return bytes.status();

  if (progress) progress(-1, "read_step", 0.0);
  absl::StatusOr<LoadedStep> file;
  try {
    file = LoadStep(*bytes);
  } catch (const Standard_Failure& failure) {
    // LoadStep catches OCCT's exceptions itself; this is the last line of defence.
    return absl::InternalError(
        absl::StrCat("OCCT failed reading ", path, ": ", failure.GetMessageString()));
  } catch (const std::exception& failure) {
    return absl::InternalError(absl::StrCat("reading ", path, " failed: ", failure.what()));
  }
  if (!file.ok()) return file.status();
  bytes->clear();
  bytes->shrink_to_fit();
  if (absl::Now() > deadline) return DeadlineError("read_step");

  absl::StatusOr<std::vector<int>> solids =
      SelectSolids(options, static_cast<int>(file->parts.size()));
  if (!solids.ok()) return solids.status();

  PartResult result;
  result.file = path;
  for (int solid_index : *solids) {
    const Part& part = file->parts[solid_index];
    Progress hooks;
    if (progress) {
      hooks.report = [&progress, solid_index](std::string_view stage, double fraction) {
        progress(solid_index, absl::string_view(stage.data(), stage.size()), fraction);
      };
    }
    hooks.cancelled = [deadline] { return absl::Now() > deadline; };
    absl::StatusOr<Recognition> recognition;
    try {
      recognition = Recognize(part, *params, hooks);
    } catch (const Standard_Failure& failure) {
      return absl::InternalError(absl::StrCat("OCCT failed recognizing solid ", solid_index, ": ",
                                              failure.GetMessageString()));
    } catch (const std::exception& failure) {
      return absl::InternalError(
          absl::StrCat("recognizing solid ", solid_index, " failed: ", failure.what()));
    }
    if (!recognition.ok()) {
      // The recognizer reports a stop requested through `cancelled` as Cancelled;
      // here the only reason to stop is the deadline.
      if (absl::IsCancelled(recognition.status()) && absl::Now() > deadline) {
        return DeadlineError(absl::StrCat("solid ", solid_index));
      }
      return recognition.status();
    }
    SolidResult solid;
    solid.summary = SummaryToProto(part, *recognition, *file, SHELLSEG_VERSION);
    for (v1::FaceResults& batch : FaceResultsToProto(solid_index, *recognition)) {
      for (v1::FaceResult& face : *batch.mutable_faces()) solid.faces.push_back(std::move(face));
    }
    result.solids.push_back(std::move(solid));
  }
  return result;
}

}  // namespace shellseg::cli

#include "server/worker.h"

#include <sys/prctl.h>
#include <unistd.h>

#include <csignal>
#include <map>
#include <string>

#include "absl/strings/str_cat.h"
#include "core/recognition.h"
#include "core/step_loader.h"
#include "proto/convert.h"
#include "server/frame_io.h"

namespace shellseg {
namespace {

// File-level stages happen once per job; the others are summed over solids.
bool IsFileStage(std::string_view stage) {
  return stage == "read_step" || stage == "transfer_step";
}

// The core reports exceptions from OCCT or the recognizer as Internal/Unknown.
// They come from this input's geometry, so the client gets INVALID_ARGUMENT
// naming what failed (INTERNAL is kept for a worker that died); the worker asks
// to be replaced since the exception may have left process-wide state suspect.
bool IsInternalFailure(const absl::Status& status) {
  return absl::IsInternal(status) || absl::IsUnknown(status);
}

void Finish(const absl::Status& status, int solids, int faces,
            const std::map<std::string, double>& stage_ms, EmitEvent emit, void* context,
            bool replace_worker = false) {
  worker::v1::WorkerEvent event;
  worker::v1::JobDone* done = event.mutable_done();
  done->set_replace_worker(replace_worker);
  done->set_code(static_cast<int>(status.code()));
  done->set_message(std::string(status.message()));
  done->set_solids(solids);
  done->set_faces(faces);
  for (const auto& [stage, ms] : stage_ms) {
    worker::v1::StageMs* s = done->add_stage_ms();
    s->set_stage(stage);
    s->set_ms(ms);
  }
  emit(context, event);
}

bool EmitProgress(int solid_index, std::string_view stage, double fraction, EmitEvent emit,
                  void* context) {
  worker::v1::WorkerEvent event;
  v1::Progress* progress = event.mutable_response()->mutable_progress();
  progress->set_solid_index(solid_index);
  progress->set_stage(std::string(stage));
  progress->set_fraction(fraction);
  return emit(context, event);
}

bool EmitToSocket(void* context, const worker::v1::WorkerEvent& event) {
  return WriteFrame(*static_cast<int*>(context), event).ok();
}

}  // namespace

void RunJob(const v1::RecognizeOptions& options, std::string_view step, EmitEvent emit,
            void* context) {
  std::map<std::string, double> stage_ms;
  absl::StatusOr<Params> params = ParamsFromOptions(options);
  if (!params.ok()) return Finish(params.status(), 0, 0, stage_ms, emit, context);

  if (!EmitProgress(-1, "read_step", 0.0, emit, context)) return;
  absl::StatusOr<LoadedStep> loaded = LoadStep(step);
  if (!loaded.ok()) {
    if (IsInternalFailure(loaded.status())) {
      return Finish(absl::InvalidArgumentError(absl::StrCat("the STEP file could not be read: ",
                                                            loaded.status().message())),
                    0, 0, stage_ms, emit, context, /*replace_worker=*/true);
    }
    return Finish(loaded.status(), 0, 0, stage_ms, emit, context);
  }
  stage_ms["read_step"] = loaded->read_ms;
  stage_ms["transfer_step"] = loaded->transfer_ms;

  absl::StatusOr<std::vector<int>> solids =
      SelectSolids(options, static_cast<int>(loaded->parts.size()));
  if (!solids.ok()) return Finish(solids.status(), 0, 0, stage_ms, emit, context);

  int solids_done = 0, faces_done = 0;
  bool server_gone = false;
  for (int solid_index : *solids) {
    const Part& part = loaded->parts[static_cast<size_t>(solid_index)];
    Progress progress;
    progress.report = [&](std::string_view stage, double fraction) {
      if (!server_gone) server_gone = !EmitProgress(solid_index, stage, fraction, emit, context);
    };
    progress.cancelled = [&] { return server_gone; };
    absl::StatusOr<Recognition> recognition = Recognize(part, *params, progress);
    if (server_gone) return;
    if (!recognition.ok()) {
      const absl::Status& s = recognition.status();
      const bool internal = IsInternalFailure(s);
      const absl::StatusCode code = internal ? absl::StatusCode::kInvalidArgument : s.code();
      return Finish(absl::Status(code, absl::StrCat("solid ", solid_index, " (", part.name,
                                                    ") could not be recognized: ", s.message())),
                    solids_done, faces_done, stage_ms, emit, context, internal);
    }
    for (v1::FaceResults& batch : FaceResultsToProto(solid_index, *recognition)) {
      worker::v1::WorkerEvent event;
      *event.mutable_response()->mutable_faces() = std::move(batch);
      if (!emit(context, event)) return;
    }
    worker::v1::WorkerEvent event;
    *event.mutable_response()->mutable_summary() =
        SummaryToProto(part, *recognition, *loaded, SHELLSEG_VERSION);
    if (!emit(context, event)) return;
    for (const StageTiming& timing : recognition->timings) {
      if (!IsFileStage(timing.stage)) stage_ms[timing.stage] += timing.ms;
    }
    ++solids_done;
    faces_done += recognition->face_count;
  }
  Finish(absl::OkStatus(), solids_done, faces_done, stage_ms, emit, context);
}

int RunWorker(int fd, pid_t server_pid) {
  // Die with the server: a worker outliving it would only hold memory. The
  // check after prctl closes the race with a server that died just before.
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != server_pid) return 1;
  InitStepReaderOnce();

  worker::v1::WorkerEvent ready;
  ready.set_ready(true);
  if (!WriteFrame(fd, ready).ok()) return 1;

  std::string step;
  while (true) {
    worker::v1::WorkerJob job;
    absl::StatusOr<bool> got = ReadFrame(fd, &job);
    if (!got.ok()) return 1;
    if (!*got) return 0;  // the server closed the socket: retire
    step.resize(job.step_size());
    if (!ReadExact(fd, step.data(), step.size()).ok()) return 1;
    RunJob(job.options(), step, &EmitToSocket, &fd);
    // Nothing of the job is kept for the next one (the service is stateless).
    std::string().swap(step);
  }
}

}  // namespace shellseg

// The worker process: runs recognition jobs sent by the server over a socket, one
// at a time, and streams the results back (server/worker_ipc.proto).
//
// Jobs run here rather than in the server because OCCT 7.6's STEP reader keeps
// process-global state (Interface_Static) and a malformed file can crash or hang
// OCCT: in a separate process neither can touch another job or the server.
#ifndef SHELLSEG_SERVER_WORKER_H_
#define SHELLSEG_SERVER_WORKER_H_

#include <sys/types.h>

#include <string_view>

#include "absl/status/status.h"
#include "server/worker_ipc.pb.h"
#include "shellseg/v1/shellseg.pb.h"

namespace shellseg {

// argv[1] that starts the server binary in worker mode:
// `shellseg-server --worker <server pid>`.
inline constexpr std::string_view kWorkerModeArg = "--worker";
// The socket to the server is this descriptor in the worker.
inline constexpr int kWorkerSocketFd = 3;

// Serves jobs on `fd` until the server closes it. Returns the process exit code.
// `server_pid` is the process that started the worker; if it is already gone the
// worker exits at once (it would never be asked for anything).
int RunWorker(int fd, pid_t server_pid);

// Runs one job and hands every event (responses, then one JobDone) to `emit`.
// A false return from `emit` (the server went away) stops the job. Exposed for
// the throughput benchmark's in-process mode, which runs the same code in threads.
using EmitEvent = bool (*)(void* context, const worker::v1::WorkerEvent& event);
void RunJob(const v1::RecognizeOptions& options, std::string_view step, EmitEvent emit,
            void* context);

}  // namespace shellseg

#endif  // SHELLSEG_SERVER_WORKER_H_

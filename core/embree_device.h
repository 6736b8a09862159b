// The process's one Embree device (the only singleton shellseg allows, STYLE.md 8)
// and the conversion of Embree's per-thread error codes into absl::Status.
#ifndef SHELLSEG_CORE_EMBREE_DEVICE_H_
#define SHELLSEG_CORE_EMBREE_DEVICE_H_

#include <embree3/rtcore.h>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace shellseg {

// Created on first use, thread-safely, with one build thread (Embree's default is one
// per core; jobs run one per worker process, see embree_device.cc); lives until the
// process exits (scenes hold their own reference, so a scene outliving static
// destruction is still valid).
// Fails (Internal) only if Embree cannot create a device at all, e.g. on a CPU
// below the ISA it was compiled for; the failure is remembered, not retried.
absl::StatusOr<RTCDevice> SharedEmbreeDevice();

// Embree keeps the first error raised by each thread on each device until it is
// read. Reads and clears it; returns OK if there was none, else an Internal (or
// ResourceExhausted for out-of-memory) status naming `what` and Embree's message.
absl::Status TakeEmbreeError(RTCDevice device, absl::string_view what);

}  // namespace shellseg

#endif  // SHELLSEG_CORE_EMBREE_DEVICE_H_

#include "core/embree_device.h"

#include <string>

#include "absl/strings/str_cat.h"

namespace shellseg {
namespace {

constexpr const char* kDeviceConfig = "threads=1";

// Embree raises errors on the calling thread, so the message of the call that just
// failed is kept per thread and never mixed with another thread's Build.
thread_local std::string last_embree_message;

void RecordEmbreeError(void* /*user*/, RTCError code, const char* message) {
  if (last_embree_message.empty() && message != nullptr) last_embree_message = message;
}

const char* EmbreeErrorName(RTCError code) {
  switch (code) {
    case RTC_ERROR_NONE: return "none";
    case RTC_ERROR_UNKNOWN: return "unknown error";
    case RTC_ERROR_INVALID_ARGUMENT: return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION: return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY: return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU: return "unsupported CPU";
    case RTC_ERROR_CANCELLED: return "cancelled";
  }
  return "unrecognized error code";
}

struct DeviceHolder {
  RTCDevice device = nullptr;
  absl::Status status;

  DeviceHolder() {
    // One build thread. A recognition job is sequential and the service runs one job
    // per worker process (server/worker_pool.h): Embree's own TBB pool would only
    // compete with the other workers for the cores (and spin-wait on them between
    // builds), while a commit of the ~10^4-10^5 triangles of a part takes a few ms on
    // one thread.
    device = rtcNewDevice(kDeviceConfig);
    if (device == nullptr) {
      // A failed construction reports its code on the null device.
      const RTCError code = rtcGetDeviceError(nullptr);
      status = absl::InternalError(
          absl::StrCat("cannot create the Embree device: ", EmbreeErrorName(code)));
      return;
    }
    rtcSetDeviceErrorFunction(device, RecordEmbreeError, nullptr);
  }
  ~DeviceHolder() {
    if (device != nullptr) rtcReleaseDevice(device);
  }
};

}  // namespace

absl::StatusOr<RTCDevice> SharedEmbreeDevice() {
  // C++11 guarantees thread-safe one-time initialization of a function-local static.
  static DeviceHolder holder;
  if (!holder.status.ok()) return holder.status;
  return holder.device;
}

absl::Status TakeEmbreeError(RTCDevice device, absl::string_view what) {
  const RTCError code = rtcGetDeviceError(device);
  std::string message;
  message.swap(last_embree_message);
  if (code == RTC_ERROR_NONE) return absl::OkStatus();
  std::string text = absl::StrCat("Embree failed at ", what, ": ", EmbreeErrorName(code));
  if (!message.empty()) absl::StrAppend(&text, " (", message, ")");
  if (code == RTC_ERROR_OUT_OF_MEMORY) return absl::ResourceExhaustedError(text);
  return absl::InternalError(text);
}

}  // namespace shellseg

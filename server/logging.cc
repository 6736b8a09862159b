#include "server/logging.h"

#include <memory>
#include <string>

#include <spdlog/sinks/stdout_sinks.h>

#include "absl/time/clock.h"
#include "absl/time/time.h"

namespace shellseg {

bool InitLogging(std::string_view level) {
  const spdlog::level::level_enum parsed = spdlog::level::from_str(std::string(level));
  // from_str answers "off" for names it does not know.
  if (parsed == spdlog::level::off && level != "off") return false;
  auto logger = std::make_shared<spdlog::logger>(
      "shellseg", std::make_shared<spdlog::sinks::stderr_sink_mt>());
  logger->set_pattern("%v");  // the line is the JSON object; LogEvent adds ts/level
  logger->set_level(parsed);
  logger->flush_on(spdlog::level::trace);  // one line per request: flush each
  spdlog::set_default_logger(logger);
  return true;
}

void LogEvent(spdlog::level::level_enum level, std::string_view event, nlohmann::json fields) {
  if (!spdlog::default_logger_raw()->should_log(level)) return;
  nlohmann::json line = {
      {"ts", absl::FormatTime("%Y-%m-%dT%H:%M:%E3SZ", absl::Now(), absl::UTCTimeZone())},
      {"level", spdlog::level::to_string_view(level).data()},
      {"event", std::string(event)}};
  if (fields.is_object()) line.update(fields);
  // error_handler_t::replace: a client's request id with invalid UTF-8 must not
  // throw inside the logger.
  spdlog::log(level, "{}", line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

}  // namespace shellseg

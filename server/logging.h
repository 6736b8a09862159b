// Structured logs: one JSON object per line on stderr (what container log
// collectors parse), written through spdlog.
#ifndef SHELLSEG_SERVER_LOGGING_H_
#define SHELLSEG_SERVER_LOGGING_H_

#include <string_view>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

namespace shellseg {

// Installs the JSON-lines logger; `level` is a spdlog level name ("info", ...).
// Returns false if the level name is unknown.
bool InitLogging(std::string_view level);

// Logs `fields` plus "ts", "level" and "event" as one line.
void LogEvent(spdlog::level::level_enum level, std::string_view event, nlohmann::json fields = {});

}  // namespace shellseg

#endif  // SHELLSEG_SERVER_LOGGING_H_

#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "report/run_report.hpp"

namespace glint {

nlohmann::json to_json(const RunReport& report);

}  // namespace glint

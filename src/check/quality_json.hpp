// The quality report for programs (JSON) and for people (a few lines).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "satinflow/check.hpp"

namespace satinflow {

// Every count, the category and the findings ({shape, what, detail}).
nlohmann::json quality_to_json(const QualityReport& report);

// One line per error count, the complexity figures and category, then at
// most 20 findings and "... N more".
std::string quality_to_text(const QualityReport& report);

}  // namespace satinflow

// Shared between calibrate_report.cpp (charts) and calibrate_report_page.cpp
// (tables, red box, style, check script).
#pragma once

#include <nlohmann/json.hpp>

#include "calibration_report_data.hpp"

#include <string>
#include <vector>

namespace sinew::report::calib_detail {

/// Validation errors of one moment arm (muscle, crossed coordinate) [mm]; NaN when absent.
struct ArmError {
  std::string muscle, coordinate;
  double model_mean, engine_mean;  ///< Eq. (17), from calibration.json
  double model_max, engine_max;    ///< max |error| over the validation rows of moment_arms.csv
  int configurations = 0;          ///< validation rows found in moment_arms.csv
};

/// One entry per muscle and coordinate of calibration.json that has validation data.
std::vector<ArmError> armErrors(const nlohmann::json& j, const MomentArmTable& ma);

/// j[key] as text ("" when absent / not a string).
std::string jsonString(const nlohmann::json& j, const char* key);

/// The short note under a muscle's heading (dim(p), structure notes, termination).
std::string muscleNote(const nlohmann::json& m);

/// The whole page around the validation charts and the muscle sections.
std::string renderPage(const nlohmann::json& j, const std::vector<ArmError>& arms, bool have_moment_arms,
                       bool have_history_csv, const std::string& validation, const std::string& muscles);

}  // namespace sinew::report::calib_detail

// `sinew calibrate` data: target generation from the engine (original model) and
// reading motions + OpenSim MuscleAnalysis moment-arm files (one per coordinate,
// one column per muscle, [m]) into per-muscle calibration problems.
#pragma once

#include <sinew/calibration/calibrate.hpp>
#include <sinew/calibration/osim_output.hpp>
#include <sinew/models/model.hpp>
#include <sinew/models/storage.hpp>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <ostream>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace sinew::calibration::tool {

/// Configurations (rows) and moment arms per coordinate, all in SI ([rad], [m]).
struct TargetSet {
  models::Storage motion;                        ///< radians
  std::map<std::string, models::Storage> arms;   ///< coordinate -> MomentArm storage
};

/// Reads a motion (degrees honoured as `sinew id` does) and moment-arm files
/// (coordinate from the file name "...MomentArm_<coord>.sto" or the header name
/// "MomentArm_<coord>"). Throws CalibrationError naming the file when rows
/// differ from the motion's or the coordinate is unknown.
TargetSet readTargets(const models::Model& model, const std::string& motion_file,
                      const std::vector<std::string>& arm_files);

/// --validate: readTargets of the motion validate[0] and the moment-arm files
/// after it; null when `validate` is empty.
std::unique_ptr<TargetSet> readValidationTargets(const models::Model& model, const std::vector<std::string>& validate);

/// --muscle: every muscle of the model for "all", else the comma list.
std::vector<std::string> muscleNames(const models::Model& model, const std::string& arg);

/// Header and separator rows of summary.md's per-muscle table (both methods).
std::string muscleTableHeader();

/// --make-targets: `n` configurations uniform over the coordinate ranges (seeded),
/// engine moment arms of the original model; configurations where any path fails
/// to converge are replaced (count returned in `rejected`).
TargetSet makeTargets(const models::Model& model, int n, std::uint64_t seed, int* rejected);

/// Writes <dir>/<stem>_q.mot and <dir>/<stem>_MuscleAnalysis_MomentArm_<coord>.sto; returns the paths.
std::vector<std::string> writeTargets(const TargetSet& t, const std::string& dir, const std::string& stem);

/// Per-muscle poses and targets [mm] in path->coordinates order. Noise
/// (Chen2025 §II-C): r (1 + U(-rel, rel)) + U(-abs, abs) [mm], seeded.
calibration::MuscleProblem makeProblem(const calibration::MusclePath& path, const calibration::Chain& chain,
                                       const TargetSet& t, double noise_rel, double noise_abs_mm,
                                       std::uint64_t noise_seed);

/// Engine segment assignment of each PathWrap of a muscle (0-based segment).
std::map<std::string, int> engineWrapSegments(const models::Model& model, const std::string& muscle);

/// Configurations (N x n_q, coordinate order `qnames`) of a target set [rad|m];
/// coordinates missing from the motion take the model's default values.
Eigen::MatrixXd configurations(const models::Model& model, const TargetSet& t, const std::vector<std::string>& qnames);

/// The engine on the model as given, at every configuration of `t`: per muscle, the
/// wrap objects in contact at none of them (wrap object names; one pass for all
/// muscles).
std::map<std::string, std::set<std::string>> idleWrapObjects(const models::Model& model, const TargetSet& t);

/// The engine on a written model (`osim`) at every configuration of `t`, each solved
/// cold (Engine::resetWarmStarts, as --make-targets): mean |engine - target| [mm] per
/// (muscle, coordinate) of `fitted` (Chen2025 Eq. 17), in that order; `by_name`
/// gets {"muscle/coordinate": value}. Coordinates missing from t.motion take their
/// default values. Throws CalibrationError naming a muscle or coordinate
/// missing from the model or the targets.
/// `one_sided_cylinders`: engine::EngineOptions::one_sided_cylinders (on for
/// obstacle-set models, whose cylinders are written with a quadrant).
std::vector<double> engineValidation(const std::string& osim, const TargetSet& t,
                                     const std::vector<std::pair<std::string, std::vector<std::string>>>& fitted,
                                     nlohmann::json& by_name, bool one_sided_cylinders = false);

/// Writes the calibrated .osim to `osim`, choosing per muscle whether its wrapping
/// cylinders are written one-sided (quadrant "x" on the obstacle set's side) or
/// two-sided (quadrant "all"): whichever the engine (one-sided cylinders on)
/// reproduces better at the calibration configurations `t` (sum over the muscle's
/// moment arms of Eq. 17's mean |error|). Returns a JSON record of the choice.
nlohmann::json writeCalibratedOsimChoosingSides(
    const std::string& model_file, std::vector<calibration::CalibratedMuscle>& calibrated,
    const std::vector<std::string>& body_names, const TargetSet& t,
    const std::vector<std::pair<std::string, std::vector<std::string>>>& fitted, const std::filesystem::path& osim);

/// Writes `text` to f atomically (temp file in the same directory, then rename);
/// throws models::WriteError naming f when the write fails.
void writeText(const std::filesystem::path& f, const std::string& text);
/// q-quantile (0..1) of v by linear interpolation between order statistics (0 if empty).
double percentile(std::vector<double> v, double q);
/// Non-empty fields of s separated by sep.
std::vector<std::string> split(const std::string& s, char sep);
/// Iteration history as [[iteration, J mm^2, fevals, time s], ...] (calibration.json).
nlohmann::json historyJson(const std::vector<calibration::IterationRecord>& h);

/// Validation statistics over per-moment-arm mean errors [mm] (Chen2025 Eq. 17,
/// Table I): {median, p95, max, count_over_5mm, count_over_10mm, moment_arms}.
nlohmann::json validationStatsJson(const std::vector<double>& v);

/// Both methods' closing summary: report["validation"] / ["engine_validation"],
/// the Table-I row appended to md (first column `first_header` = `first_value`),
/// and one line on stdout. `engine_what` names the engine check in md.
struct ValidationSummary {
  std::string first_header, first_value, noise, engine_what;
  double serial_s = 0, parallel_s = 0;
};
void addValidationSummary(nlohmann::json& report, std::ostream& md, const ValidationSummary& s,
                          const std::vector<double>& val_errors, const std::vector<double>& engine_errors);

}  // namespace sinew::calibration::tool

// The user-specific model against the hand it was fitted to: of a synthetic dataset, whose
// synth_info.json gives each subject's measurements (datasets/synth/subject_hand.h), each
// method's fitted model measured the same way (its info's user_model:
// tracker/hand_measurements.h) beside the subject's, per sequence and hand.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "eval/evaluation.h"
#include "tracker/user_model_fit.h"

namespace handtrack::eval {

// The measurements compared, as named in both JSONs.
inline constexpr const char* kHandMeasurementKeys[] = {"hand_length_mm", "palm_length_mm",
                                                       "palm_width_mm", "finger_thickness_mm"};

// A method's info "user_model": the model of these scales measured (hand_measurements.h),
// by kHandMeasurementKeys.
nlohmann::json UserModelJson(const UserScales& scales);

// summary.json, a method's overall "user_model": per measurement {"hands": n,
// "mean_abs_error_pct": e, "mean_error_pct": signed}; null when no sequence has both a
// subject and a fitted model.
nlohmann::json UserModelErrorJson(const EvalRun& run, const MethodRun& method);

// A method's fitted models, per sequence and hand, in mm (its info's user_model), for a
// recording without subjects: a markdown table, empty when no sequence has one. The same
// hand in several sequences should measure the same.
std::string FittedModelsMarkdown(const MethodRun& method);

// report.md's "## User model against the subject" section; empty when there is nothing to
// compare (not a synthetic dataset, or no method with a user model).
std::string UserModelMarkdown(const EvalRun& run);

}  // namespace handtrack::eval

// The published figures on the real Dexter 1 that every report shows beside ours:
//
//   results/paper_dexter1.json            the paper (Sridhar et al. 2014): its Table 1, the
//                                         frame counts its fractions imply, the overall
//                                         16.54 mm, the multi-view method of 2013 (13.24 mm)
//                                         and its timings; transcribed once, read by the
//                                         report and the plots
//   results/htrack_dexter1/summary.json   htrack (Tagliasacchi et al., SGP 2015): its
//                                         authors' outputs scored by `handtrack score`
//                                         (make htrack-dexter1), never typed in
//
// The table (report.md's "Published results on the real Dexter 1", summary.json's
// "published_real_dexter1") puts them per sequence, with the frames each was scored on,
// beside the primary method of the run at hand, labelled with that run's dataset.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "eval/evaluation.h"

namespace handtrack::eval {

inline constexpr const char* kPaperReferenceFile = "results/paper_dexter1.json";
inline constexpr const char* kHtrackReferenceFile = "results/htrack_dexter1/summary.json";

// A reference file's JSON: an empty object when the file does not exist (the report then
// says what is missing); std::runtime_error naming the file when it is not a JSON object.
nlohmann::json ReadReferenceJson(const std::filesystem::path& file);

// Fills run.paper and run.htrack from the two files under source_dir (nothing when it is
// empty).
void ReadPublishedReferences(const std::filesystem::path& source_dir, EvalRun& run);

// summary.json's "published_real_dexter1": {"sources": [{"source", "data", "from",
// "sequences": {NAME: {"frames", "mean_error_mm", "pct_below_mm"}}, "overall":
// {"mean_error_mm"}}, ...], "note"}. "frames" are the frames scored (the paper's: those its
// Table 1 implies); a figure a source does not give is null.
nlohmann::json PublishedResultsJson(const EvalRun& run);

// The same as a Markdown section (a heading, the table and its notes).
std::string PublishedResultsMarkdown(const EvalRun& run);

}  // namespace handtrack::eval

# Metrics, batch runners, reports, the subcommands (run_*) and the command-line program.
add_library(handtrack_eval
  alarms_report.cc
  baseline.cc
  batch.cc
  config_io.cc
  evaluation.cc
  failure_detection.cc
  failure_kinds.cc
  frame_drawing.cc
  frame_stream.cc
  gif_writer.cc
  hand_report.cc
  hand_scores.cc
  method_list.cc
  metrics.cc
  parallel.cc
  pictures.cc
  progress_line.cc
  provenance.cc
  published_results.cc
  real_frames.cc
  real_frames_figure.cc
  real_frames_report.cc
  regression.cc
  report.cc
  run_args.cc
  run_batch.cc
  run_eval.cc
  run_real_frames.cc
  run_regress.cc
  run_time_two_hands.cc
  run_score.cc
  run_track.cc
  score.cc
  sequence_result.cc
  track_outputs.cc
  tracker_method.cc
  user_model_report.cc
  write_predictions.cc
)
add_library(handtrack::eval ALIAS handtrack_eval)
target_include_directories(handtrack_eval PUBLIC ${HT_SOURCE_ROOT})
target_link_libraries(handtrack_eval
  PUBLIC handtrack::tracker handtrack::datasets nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt ${OpenCV_LIBS} GIF::GIF)

add_executable(handtrack main.cc)
# The synth subcommand runs the generator (datasets/synth/run_synth.h), which the eval
# library itself does not use.
target_link_libraries(handtrack PRIVATE handtrack::eval handtrack::synth CLI11::CLI11 fmt::fmt)
target_compile_definitions(handtrack PRIVATE
  HT_SOURCE_DIR="${HT_SOURCE_ROOT}"
  HT_ANNOTATIONS_DIR="${HT_SOURCE_ROOT}/datasets/dexter1_annotations")

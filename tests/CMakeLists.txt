include(GoogleTest)

# Tests find their data through this path, never relative to the working directory.
set(HT_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

function(ht_add_test name)
  add_executable(${name} ${name}.cc test_main.cc)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest)
  target_compile_definitions(${name} PRIVATE HT_TEST_DATA_DIR="${HT_TEST_DATA_DIR}"
                                             HT_SOURCE_DIR="${HT_SOURCE_ROOT}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

ht_add_test(dexter_reader_test handtrack::datasets GTest::gmock)
ht_add_test(png_io_test handtrack::datasets GTest::gmock)
ht_add_test(file_io_test handtrack::datasets GTest::gmock)
ht_add_test(depth_sequence_test handtrack::datasets GTest::gmock)
# The generator's tests link the generator alone: it needs nothing of the tracker.
ht_add_test(synth_test handtrack::synth GTest::gmock)
ht_add_test(metrics_test handtrack::eval)
ht_add_test(regression_test handtrack::eval GTest::gmock)
ht_add_test(batch_test handtrack::eval GTest::gmock)
ht_add_test(evaluation_test handtrack::eval)
# Two-hand sequences scored per hand, the overlap frames apart, the side warning.
ht_add_test(two_hand_eval_test handtrack::eval GTest::gmock)
ht_add_test(frame_stream_test handtrack::eval GTest::gmock)
ht_add_test(method_test handtrack::eval)
ht_add_test(method_list_test handtrack::eval GTest::gmock)
ht_add_test(score_test handtrack::eval GTest::gmock)
# htrack's outputs on the real Dexter 1 against its authors' own errors (vendored data).
ht_add_test(htrack_dexter1_test handtrack::eval)
ht_add_test(objective_test handtrack::tracker)
ht_add_test(energy_terms_test handtrack::tracker GTest::gmock)
ht_add_test(tip_extrema_test handtrack::tracker)
ht_add_test(failure_detector_test handtrack::tracker)
ht_add_test(hand_side_test handtrack::tracker)
# The two-hand tracker test reads eval/configs/two_hands.json (eval/config_io.h).
ht_add_test(two_hands_test handtrack::tracker handtrack::eval)
ht_add_test(tracker_test handtrack::tracker)
ht_add_test(held_object_test handtrack::tracker)
# The skeleton and its point Jacobian; the optimiser, the user-model fit and the hand blob.
ht_add_test(skeleton_test handtrack::tracker)
ht_add_test(optimizer_test handtrack::tracker)
# The user-specific fit on the generator's subjects, whose measurements it knows.
ht_add_test(user_model_test handtrack::tracker handtrack::synth)
ht_add_test(real_frames_test handtrack::eval GTest::gmock)
# The tracker on the vendored real sequences against their hand masks (floors).
ht_add_test(real_sequences_test handtrack::eval)
# The GIF writer's files are read back with giflib; the drawing is OpenCV's.
ht_add_test(pictures_test handtrack::eval GTest::gmock GIF::GIF ${OpenCV_LIBS})

# The handtrack program on bad input (it runs the binary).
ht_add_test(cli_test handtrack::datasets GTest::gmock nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE HT_HANDTRACK_BINARY="$<TARGET_FILE:handtrack>")
add_dependencies(cli_test handtrack)

# Durable batch results: the saved file, resuming, and the program killed and run again.
ht_add_test(resume_test handtrack::eval GTest::gmock)
target_compile_definitions(resume_test PRIVATE HT_HANDTRACK_BINARY="$<TARGET_FILE:handtrack>")
add_dependencies(resume_test handtrack)

# scripts/two_hands_vs_alone.py (two hands against each hand alone) on tiny CSVs it writes
# to a temp folder: a known case's figures and the error messages on bad input.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME two_hands_vs_alone_script
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/two_hands_vs_alone_test.py
                   ${HT_SOURCE_ROOT}/scripts/two_hands_vs_alone.py)
  # scripts/sweep_across.py (one sweep on several datasets) on tiny sweep.csv files.
  add_test(NAME sweep_across_script
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sweep_across_test.py
                   ${HT_SOURCE_ROOT}/scripts/sweep_across.py)
  # scripts/jitter_spread.py (make sensitivity's spread of each figure) on tiny sweep.csv files.
  add_test(NAME jitter_spread_script
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/jitter_spread_test.py
                   ${HT_SOURCE_ROOT}/scripts/jitter_spread.py)
  # scripts/label_motion.py (how fast the labelled hands move) on tiny label files.
  add_test(NAME label_motion_script
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/label_motion_test.py
                   ${HT_SOURCE_ROOT}/scripts/label_motion.py)
  # scripts/track_spread.py (make real-sequences' spread of each figure) on tiny
  # diagnostics.csv files.
  add_test(NAME track_spread_script
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/track_spread_test.py
                   ${HT_SOURCE_ROOT}/scripts/track_spread.py)
endif()

# Accuracy regression: first 150 frames of each synthdexter sequence against the committed
# reference figures (scripts/regression_run.sh).
add_test(NAME accuracy_regression
         COMMAND bash ${HT_SOURCE_ROOT}/scripts/regression_run.sh $<TARGET_FILE:handtrack>
                 ${CMAKE_BINARY_DIR}/regression_data)
# Serial: its frame-time check should not compete with other tests for the two cores.
# Labelled "accuracy" so that make test-sanitize can leave it out (ctest -LE accuracy).
set_tests_properties(accuracy_regression PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE LABELS accuracy)

# The fuzz targets' committed corpus (tests/fuzz/corpus/<target>/: seeds and crash
# regressions), replayed without libFuzzer in every build, the sanitizer build included.
foreach(target fuzz_labels fuzz_depth_png)
  add_executable(${target}_replay fuzz/${target}.cc fuzz/replay_main.cc)
  target_link_libraries(${target}_replay PRIVATE handtrack::datasets)
  add_test(NAME ${target}_corpus
           COMMAND ${target}_replay ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${target})
endforeach()

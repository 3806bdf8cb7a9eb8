# The plain image types (DepthImage, CameraIntrinsics): what the tracker and the readers
# of datasets/ share, so that the readers need not link the tracker.
add_library(handtrack_image
  depth_image.cc
)
add_library(handtrack::image ALIAS handtrack_image)
target_include_directories(handtrack_image PUBLIC ${HT_SOURCE_ROOT})
target_link_libraries(handtrack_image PUBLIC Eigen3::Eigen PRIVATE fmt::fmt)

# The tracker core: Eigen and fmt only; no files, no OpenCV, no global state.
add_library(handtrack_tracker
  collision_term.cc
  dangling_term.cc
  failure_detector.cc
  gradient_ascent.cc
  hand_blob.cc
  hand_measurements.cc
  hand_model.cc
  hand_pose.cc
  hand_skeleton.cc
  hand_tracker.cc
  held_object.cc
  largest_component.cc
  lbfgs_ascent.cc
  limit_term.cc
  objective.cc
  objective_reference.cc
  other_hand.cc
  pair_sums.cc
  preprocess.cc
  silhouette.cc
  similarity_term.cc
  smoothness_term.cc
  tip_extrema.cc
  tip_term.cc
  tracker.cc
  tracker_config.cc
  two_hand_tracker.cc
  user_model_fit.cc
)
add_library(handtrack::tracker ALIAS handtrack_tracker)
target_include_directories(handtrack_tracker PUBLIC ${HT_SOURCE_ROOT})
target_link_libraries(handtrack_tracker PUBLIC handtrack::image Eigen3::Eigen fmt::fmt)
# The objective's inner loops: vectorised only when the compiler may reassociate the sums
# (see pair_sums.h). With AVX-512 (only here: see CMakeLists.txt) 8 lanes, and 32 registers
# for the gradient loop's sums, which spill in its 16-register AVX2 form: value and
# gradient of E 44 -> 28 us on this machine (bench BM_ObjectiveValueAndGradient).
set(HT_PAIR_SUMS_OPTIONS -ffast-math)
if(HT_HAVE_AVX512)
  list(APPEND HT_PAIR_SUMS_OPTIONS -mavx512f -mavx512dq -mavx512vl -mprefer-vector-width=512)
endif()
set_source_files_properties(pair_sums.cc PROPERTIES COMPILE_OPTIONS "${HT_PAIR_SUMS_OPTIONS}")

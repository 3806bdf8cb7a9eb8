# The synthetic benchmark generators: the test set synthdexter (a subject fitted to the
# vendored Dexter 1 labels), the development set synthdev (other subjects, procedural
# motion) and the two-hand sets synthtwohands and synthtwohands_dev (and each hand alone),
# rendered with time-of-flight noise and written in the Dexter 1 layout (datasets/). The subjects have their own kinematics: nothing here links the tracker.
add_library(handtrack_synth
  dexter_fit.cc
  ground_truth_points.cc
  hands_overlap.cc
  label_ik.cc
  procedural_motion.cc
  run_synth.cc
  scene_mirror.cc
  subject_hand.cc
  subject_pose.cc
  surface_renderer.cc
  synth_dev.cc
  synth_dexter.cc
  synth_two_hands.cc
  synth_two_hands_dev.cc
  synth_writer.cc
  tof_noise.cc
  two_hand_scenes.cc
)
add_library(handtrack::synth ALIAS handtrack_synth)
target_include_directories(handtrack_synth PUBLIC ${HT_SOURCE_ROOT})
find_package(Threads REQUIRED)
target_link_libraries(handtrack_synth
  PUBLIC handtrack::datasets handtrack::image nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt Threads::Threads)

# The synthetic Dexter benchmark generator: renders the subject's hand along the vendored
# Dexter 1 labels, adds time-of-flight noise and writes the Dexter 1 layout (datasets/).
add_library(handtrack_synth
  label_ik.cc
  subject_hand.cc
  surface_renderer.cc
  synth_dexter.cc
  tof_noise.cc
)
add_library(handtrack::synth ALIAS handtrack_synth)
target_include_directories(handtrack_synth PUBLIC ${HT_SOURCE_ROOT})
find_package(Threads REQUIRED)
target_link_libraries(handtrack_synth
  PUBLIC handtrack::datasets handtrack::image
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)
# TEMPORARY: removed when the subject's own kinematics land (issue #13)
target_link_libraries(handtrack_synth PRIVATE handtrack::tracker)

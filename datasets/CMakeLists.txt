# Data I/O (Dexter 1 layout) and the synthetic Dexter benchmark generator.
add_library(handtrack_datasets
  contact_sheet.cc
  depth_format.cc
  dexter_reader.cc
  nyu_label.cc
  real_frames.cc
  png_header.cc
  png_io.cc
  synth/ground_truth_points.cc
  synth/label_ik.cc
  synth/procedural_motion.cc
  synth/subject_hand.cc
  synth/subject_pose.cc
  synth/surface_renderer.cc
  synth/synth_dev.cc
  synth/synth_dexter.cc
  synth/synth_writer.cc
  synth/tof_noise.cc
)
add_library(handtrack::datasets ALIAS handtrack_datasets)
target_include_directories(handtrack_datasets PUBLIC ${HT_SOURCE_ROOT})
find_package(Threads REQUIRED)
target_link_libraries(handtrack_datasets
  PUBLIC handtrack::tracker
  PRIVATE ${OpenCV_LIBS} PNG::PNG nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)

# Data I/O: the Dexter 1 layout's readers and writers (labels, camera.json, depth PNGs,
# label axes, sequences, the labels alone), prediction files, the depth formats, PNG files,
# the real-frames and NYU label readers and contact sheets. Plain images in and out
# (handtrack::image), no tracker.
add_library(handtrack_datasets
  camera_file.cc
  comma_list.cc
  contact_sheet.cc
  depth_files.cc
  depth_format.cc
  depth_png.cc
  depth_sequence.cc
  dexter_reader.cc
  file_io.cc
  hand_labels.cc
  hand_mask_rule.cc
  hands_overlap_text.cc
  label_axes.cc
  label_text.cc
  number_text.cc
  nyu_label.cc
  png_header.cc
  png_io.cc
  prediction_text.cc
  real_frames.cc
  sequence_labels.cc
)
add_library(handtrack::datasets ALIAS handtrack_datasets)
target_include_directories(handtrack_datasets PUBLIC ${HT_SOURCE_ROOT})
target_link_libraries(handtrack_datasets
  PUBLIC handtrack::image
  PRIVATE ${OpenCV_LIBS} PNG::PNG nlohmann_json::nlohmann_json fmt::fmt)

# One-off: the real sequences' hand masks from their colour images (tests/data/real_sequences/
# PROVENANCE.md). Not built by default.
add_executable(make_hand_masks EXCLUDE_FROM_ALL make_hand_masks.cc)
target_link_libraries(make_hand_masks PRIVATE handtrack::datasets fmt::fmt)

add_subdirectory(synth)

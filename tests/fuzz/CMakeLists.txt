# libFuzzer targets (HT_FUZZ=ON, clang): everything is built with coverage instrumentation
# and the sanitizers (top-level CMakeLists.txt); these link libFuzzer's main. Run by
# make fuzz; tests/CMakeLists.txt replays their corpus in ordinary builds.
foreach(target fuzz_labels fuzz_depth_png)
  add_executable(${target} ${target}.cc)
  target_link_libraries(${target} PRIVATE handtrack::datasets)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

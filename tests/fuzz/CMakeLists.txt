# libFuzzer targets (issue 13), built with PILSIM_FUZZ=ON by clang: tools/fuzz.sh builds and
# runs them; crashing inputs go into tests/data/fuzz_regressions/, which ctest replays
# through pilsim itself (tests/CMakeLists.txt).
foreach(target scenario learnt)
  add_executable(fuzz_${target} ${target}_fuzz.cpp)
  target_link_libraries(fuzz_${target} PRIVATE pilsim_input)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()

add_executable(pilsim_bench pil_bench.cpp sim_bench.cpp render_bench.cpp vision_bench.cpp)
target_link_libraries(pilsim_bench PRIVATE pilsim_app benchmark::benchmark)
add_dependencies(pilsim_bench pilsim)  # the vision benchmarks run `pilsim dataset` for their frames

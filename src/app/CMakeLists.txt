add_library(pilsim_app
  scenario.cpp json_reader.cpp knowledge_json.cpp factory.cpp outputs.cpp
  sweep.cpp figure.cpp check.cpp cli.cpp render_cmd.cpp dataset_cmd.cpp)
target_link_libraries(pilsim_app PUBLIC loop user task pil physical perception render vision
  nlohmann_json::nlohmann_json CLI11::CLI11 ${OpenCV_LIBS} Threads::Threads)
target_include_directories(pilsim_app SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(pilsim_app PUBLIC PILSIM_SOURCE_DIR="${PILSIM_SOURCE_DIR}")

add_executable(pilsim main.cpp)
target_link_libraries(pilsim PRIVATE pilsim_app)

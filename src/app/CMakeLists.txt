# reading what a user wrote (scenario files, learnt.json, strict values): a library of its
# own, so that the fuzz targets (tests/fuzz/) link it without the worlds and the renderer
add_library(pilsim_input
  scenario.cpp json_reader.cpp json_parse.cpp strict_parse.cpp knowledge_json.cpp)
target_link_libraries(pilsim_input PUBLIC loop user task pil plan nlohmann_json::nlohmann_json)

add_library(pilsim_app
  factory.cpp outputs.cpp interrupt.cpp sweep_cmd.cpp episode_files.cpp
  sweep.cpp study.cpp figure.cpp check.cpp learning.cpp stats.cpp charts.cpp cli.cpp
  render_cmd.cpp dataset_cmd.cpp eval_tally.cpp gesture_scene.cpp noise_sweep.cpp miss_picture.cpp)
target_link_libraries(pilsim_app PUBLIC pilsim_input loop user task pil physical perception
  render vision nlohmann_json::nlohmann_json CLI11::CLI11 ${OpenCV_LIBS} Threads::Threads)
target_include_directories(pilsim_app SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(pilsim_app PUBLIC PILSIM_SOURCE_DIR="${PILSIM_SOURCE_DIR}")

add_executable(pilsim main.cpp)
target_link_libraries(pilsim PRIVATE pilsim_app)

# pilsim view and pilsim demo (issue 7): a GLFW window with Dear ImGui panels (Debian's
# libimgui.a holds the GLFW and OpenGL3 backends), video through OpenCV's videoio
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(glfw3 3.3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS videoio)
target_sources(pilsim_app PRIVATE view/cue.cpp view/session.cpp view/viewer.cpp view/panels.cpp view/demo.cpp)
target_include_directories(pilsim_app SYSTEM PRIVATE ${IMGUI_INCLUDE_DIRS})
target_link_libraries(pilsim_app PUBLIC PkgConfig::IMGUI glfw opencv_videoio ${CMAKE_DL_LIBS})

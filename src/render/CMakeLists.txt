# The renderer: an EGL context (device platform, then Mesa surfaceless), GLSL programs from
# shaders/, meshes through assimp, colour + linear depth + instance ids read back to OpenCV.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(assimp REQUIRED)
include(GNUInstallDirs)
add_library(render context.cpp camera.cpp renderer.cpp targets.cpp gl_check.cpp image_io.cpp)
target_link_libraries(render PUBLIC Eigen3::Eigen ${OpenCV_LIBS} OpenGL::OpenGL OpenGL::EGL
  PRIVATE assimp::assimp)
target_include_directories(render PUBLIC ${PROJECT_SOURCE_DIR}/src SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(render PRIVATE PILSIM_SOURCE_DIR="${PILSIM_SOURCE_DIR}"
  PILSIM_SHADER_INSTALL_DIR="${CMAKE_INSTALL_FULLDATADIR}/pilsim/shaders")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/shaders/ DESTINATION ${CMAKE_INSTALL_DATADIR}/pilsim/shaders)

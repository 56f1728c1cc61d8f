# Perception from the head camera: sim snapshot -> render/ -> vision/.
add_library(perception scene_view.cpp)
target_link_libraries(perception PUBLIC task sim render)

# Perception from the head camera: sim snapshot -> render/ -> vision/.
add_library(perception scene_view.cpp gesture_view.cpp camera_perception.cpp hand_draws.cpp
  sensor_model.cpp workspace_model.cpp self_filter.cpp)
target_link_libraries(perception PUBLIC task sim render vision robot)

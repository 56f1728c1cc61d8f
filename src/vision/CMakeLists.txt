# The OpenCV gesture detector: RGB-D frame + camera -> hand, gesture, confidence, palm, ray.
# OpenCV (core, imgproc, ml) and Eigen only.
add_library(vision gesture_detector.cpp gesture_model.cpp hand_shape.cpp pixel_steps.cpp
  occluders.cpp geometry.cpp hand_parts.cpp components.cpp forest.cpp
  part_joins.cpp pointing_ray.cpp)
target_link_libraries(vision PUBLIC Eigen3::Eigen ${OpenCV_LIBS})
target_include_directories(vision PUBLIC ${PROJECT_SOURCE_DIR}/src SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})

# Robin's model from URDF: kinematic tree, forward and inverse kinematics, head gaze.
add_library(robot robot_model.cpp dynamics.cpp chain.cpp inverse_kinematics.cpp gaze.cpp)
target_include_directories(robot PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(robot PUBLIC Eigen3::Eigen PRIVATE urdfdom::urdfdom_model)
